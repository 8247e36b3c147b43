#pragma once

#include "formation/Formation.h"
#include "interop/FenceSelection.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

// The plan for Google Earth and GIS users: each drone's path as a 3D LineString with absolute altitudes (the
// terrain datum plus its heights: what is flown; "relativeToGround" would bend straight legs over the terrain),
// its take-off and landing spots, the centroid's path, the workspace box, and obstacles as extruded circles of
// their radius and height.
struct KmlOptions {
    // The obstacles drawn (selectFenceCircles with kKmlObstacleLimit: those nearest the paths) and what it left
    // out, said in the folder's description; every obstacle when unset.
    std::optional<FenceSelection> drawn;
    // The obstacles the .plan's geofence holds (FenceSelection::kept). When some drawn ones are not among them,
    // those in the fence and the others go in two folders in two colours; unset: every one drawn is in it.
    std::optional<std::vector<size_t>> fence;
    std::string fenceNote;  // what the geofence left out, for the fence folder's description
};
std::string kmlText(const Workspace& ws, const FormationPath& path, const std::string& name, const KmlOptions& options = {});

} // namespace fp
