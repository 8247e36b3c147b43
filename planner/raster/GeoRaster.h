#pragma once

#include "geo/GeoPoint.h"
#include "base/Diagnostic.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class GDALDataset;
class OGRCoordinateTransformation;

namespace fp {

class LocalFrame;

// An RGBA image, rows from the top (north), 4 bytes a pixel.
struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;
};

// Any raster GDAL reads (GeoTIFF in any CRS, PNG/JPEG with a world file, MBTiles, a GDAL WMS/XYZ description)
// with its exact pixel <-> latitude/longitude mapping. Coordinate order is always latitude, longitude on our
// side: GDAL 3's authority axis order is switched off on every transformation (OAMS_TRADITIONAL_GIS_ORDER).
// Thread-compatible: one instance per thread.
// Who chose the file, which decides the GDAL drivers it is opened with (docs/reliability.md):
// - ChosenByUser: every driver GDAL has (a VRT, a GDAL WMS description, /vsi paths): the operator picked the
//   file themselves (the app's Mission > Set imagery / Set DEM, the tests of what GDAL reads).
// - NamedByMission: a path a mission file names (its DEM, its imagery), a file from someone else: only GeoTIFF,
//   PNG, JPEG, WebP, SRTM .hgt and MBTiles, no /vsi or XML path (a VRT or WMS names other files and hosts to read)
//   but a local zip (/vsizip/FILE.zip/MEMBER, a zipped SRTM tile), whose member opens with the same drivers.
//   A path the operator chose in this session (trustChosenRaster) is opened as ChosenByUser.
enum class RasterOrigin { ChosenByUser, NamedByMission };

// The drivers a NamedByMission raster is opened with, null-terminated (GDALOpenEx's list).
const char* const* missionRasterDrivers();

// The operator chose this file in the app (a file dialog): a mission naming it opens it as ChosenByUser.
void trustChosenRaster(const std::string& path);

class GeoRaster {
public:
    ~GeoRaster();
    GeoRaster(const GeoRaster&) = delete;
    GeoRaster& operator=(const GeoRaster&) = delete;

    // Opens and checks: readable, georeferenced, its CRS transformable to WGS 84, its first block decodable.
    // On failure null, with a diagnostic naming the file, what is wrong and what would fix it.
    static std::unique_ptr<GeoRaster> open(const std::string& path, Diagnostics& diags, RasterOrigin origin = RasterOrigin::ChosenByUser);

    const std::string& path() const { return path_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int bandCount() const { return bands_; }
    int overviewCount() const;
    std::string crsName() const { return crsName_; }
    const std::string& crsWkt() const { return wkt_; }  // the CRS it was read with (a .prj beside it included)
    double pixelSizeX() const { return gt_[1]; }   // in CRS units

    // Pixel coordinates (0, 0 the top-left corner of the top-left pixel) to WGS 84 and back.
    GeoPoint pixelToGeo(double px, double py) const;
    bool geoToPixel(const GeoPoint& g, double& px, double& py) const;
    std::array<GeoPoint, 4> cornersGeo() const;  // upper left, upper right, lower right, lower left

    // The whole raster, or a window of it, decoded to RGBA at a given size; GDAL picks an overview when
    // zoomed out. Greyscale and paletted rasters are expanded; a nodata value becomes transparent.
    bool readRgba(int x0, int y0, int w, int h, int outW, int outH, RgbaImage& out, std::string* error) const;

    // Resampled into the planner's local east/north frame: a north-up image covering [minM, maxM] at
    // resolutionM per pixel (bilinear), which is what the map view draws.
    bool warpToLocal(const LocalFrame& frame, const Eigen::Vector2d& minM, const Eigen::Vector2d& maxM, double resolutionM,
                     RgbaImage& out, std::string* error) const;

    // Band 1 as elevations over a local grid (bilinear), for DEMs; holes (nodata) reported as NaN. Every pixel
    // under the grid is read, in bands of rows; a DEM with too many there is refused (*fix says how to resample it).
    bool sampleLocalGrid(const LocalFrame& frame, const Eigen::Vector2d& originM, double spacingM, int cols, int rows,
                         std::vector<double>& heights, std::string* error, std::string* fix = nullptr) const;

    GDALDataset* dataset() const { return ds_; }

private:
    GeoRaster() = default;
    // The pixel window (clamped to the raster) a local-frame rectangle covers; false when it cannot be placed.
    bool sourceWindow(const LocalFrame& frame, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& x0, int& y0, int& w, int& h) const;
    // A window of the raster at about a warp destination's resolution (dstW x dstH pixels), in memory, read
    // within the decode budget; null on failure, with *why set.
    GDALDataset* reducedCopy(int x0, int y0, int w, int h, int dstW, int dstH, int srcBands, std::string* why) const;
    std::string path_;
    GDALDataset* ds_ = nullptr;
    int width_ = 0, height_ = 0, bands_ = 0;
    double gt_[6] = {0, 1, 0, 0, 0, 1};
    double inv_[6] = {0, 1, 0, 0, 0, 1};
    std::string crsName_;
    std::string wkt_;
    OGRCoordinateTransformation* toWgs84_ = nullptr;
    OGRCoordinateTransformation* fromWgs84_ = nullptr;
};

// Registers GDAL's drivers once; safe to call from anywhere.
void ensureGdalRegistered();

} // namespace fp
