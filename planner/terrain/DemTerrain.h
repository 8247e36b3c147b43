#pragma once

#include "base/Diagnostic.h"
#include "terrain/GridTerrain.h"

#include <Eigen/Core>
#include <memory>
#include <string>

namespace fp {

class LocalFrame;
class GeoRaster;

// A DEM raster (GeoTIFF in any CRS, SRTM .hgt, zipped too: /vsizip/...) resampled bilinearly onto a grid in
// the local frame over the workspace and a margin round it. Holes (nodata) over the workspace are an error
// naming where; holes only in the margin take the nearest height inside. The grid spacing follows the DEM's
// own resolution (0.25 m to 5 m).
std::shared_ptr<GridTerrain> loadDemTerrain(const std::string& path, const LocalFrame& frame, const Eigen::Vector2d& boxMinM,
                                            const Eigen::Vector2d& boxMaxM, const std::string& fileForMessages,
                                            Diagnostics& diags);

// A DEM is one band of heights: an RGB image is refused here with the reason (before anything is resampled).
bool isHeightRaster(const GeoRaster& raster, const std::string& path, Diagnostics& diags);
// Opens the file and checks it is a DEM (what the app asks before it takes a file as the terrain).
bool checkDemFile(const std::string& path, Diagnostics& diags);

} // namespace fp
