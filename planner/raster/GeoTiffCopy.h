#pragma once

#include "base/Diagnostic.h"

#include <functional>
#include <string>

namespace fp {

class GeoRaster;

// Whether a mission file may name this raster as it is: it opened with one of missionRasterDrivers(), so the same
// file opens again when the mission is reopened, or planned from the command line (RasterOrigin::NamedByMission).
// An Erdas .img, an ASCII grid, a VRT or a JPEG 2000 the operator picks does not: the app names a GeoTIFF copy.
bool missionCanName(const GeoRaster& raster);

// Where a GeoTIFF copy of path goes unless the operator says otherwise: beside it as NAME.tif, or NAME-2.tif,
// NAME-3.tif, ... when that name is taken (an existing file is never overwritten).
std::string geoTiffCopyPath(const std::string& path);

// The most a copy may hold uncompressed (width x height x bands x bytes a sample): beyond, the copy is refused
// with the gdal_translate that makes a smaller one, rather than filling the disk.
constexpr double kMaxGeoTiffCopyBytes = 4e9;

// What a copy would hold uncompressed (width x height x bands x bytes a sample).
double geoTiffCopyBytes(const GeoRaster& raster);

// Whether raster reads from a server (a GDAL WMS or WMTS description): a copy would download the whole extent,
// so it is not made.
bool rasterIsRemote(const GeoRaster& raster);

// Writes raster as a tiled, DEFLATE-compressed GeoTIFF at outPath, with its georeference and CRS (also a CRS read
// from a .prj beside a world-file image), atomically: into a temporary file in outPath's folder, renamed over it
// at the end, so a failure or a kill leaves no half file. False with a diagnostic naming the file and the fix.
// progress (when given) hears the fraction done, from GDAL's own callback; returning false cancels the copy (an
// error "cancelled", nothing left on disk).
bool writeGeoTiffCopy(const GeoRaster& raster, const std::string& outPath, Diagnostics& d,
                      const std::function<bool(double fraction)>& progress = {});

} // namespace fp
