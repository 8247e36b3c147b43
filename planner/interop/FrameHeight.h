#pragma once

#include "mission/Workspace.h"

#include <Eigen/Core>
#include <optional>

namespace fp {

// A mission item's altitude in its MAVLink frame as a height in the workspace's local frame (the terrain datum, up):
// absolute frames less the datum's height above sea level, terrain frames over our DEM at that point, relative
// frames over home's ground. Nothing for a frame without a geographic height (local, mission).
std::optional<double> localHeightInFrameM(const Workspace& ws, int frame, const Eigen::Vector2d& enM, double altM, double homeGroundM);

} // namespace fp
