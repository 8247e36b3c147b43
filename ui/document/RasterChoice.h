#pragma once

#include <QString>

#include <memory>

class QWidget;

namespace fp {

class GeoRaster;

// The raster file a mission should name for a file the operator picked (Set imagery, Set DEM, New mission from
// image). A mission names only rasters it can open again anywhere (GeoTIFF, PNG, JPEG, WebP, SRTM .hgt, MBTiles:
// planner/raster/GeoRaster.h); any other format GDAL reads (an Erdas .img, an ASCII grid, a VRT, a JPEG 2000) is
// copied to a GeoTIFF, and the copy is named. Without it the mission worked until it was saved and reopened, or
// planned from the command line, which then refused the file.
struct RasterChoice {
    QString gdalPath;   // what the mission names: the file itself, or the GeoTIFF copy
    std::shared_ptr<const GeoRaster> picked;  // the file picked, open (a copy has its georeference and extent)
    QString copyPath;   // the copy written, empty when the file is named as it is
    QString error;      // why neither works; gdalPath is then empty
    QString warning;    // a file named as it is though a mission cannot name it (a tile server's description, a
                        // file too large to copy): why, and the gdal_translate that makes a file it can
};

// gdalPath is what GDAL opens (a /vsizip/ path for a zipped DEM), chosenFile the file on disk that was picked (the
// copy's default folder and name). With a parent, the operator is asked where to write the copy, which shows its
// progress and can be cancelled (Cancel: an empty result without an error); without one (scripts, tests) the copy
// goes beside the file (geoTiffCopyPath). A tile server's description (a copy would download its whole extent)
// or a raster over kMaxGeoTiffCopyBytes is named as it is for this session, with a warning.
RasterChoice chooseNameableRaster(const QString& gdalPath, const QString& chosenFile, QWidget* parent);

} // namespace fp
