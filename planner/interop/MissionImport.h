#pragma once

#include "interop/MissionItem.h"
#include "mission/Workspace.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fp {

// A ground station's mission as a path in the planner's frame: every item with a position, its height made
// absolute (terrain datum) from its frame: absolute minus the datum, relative to home plus the home's ground,
// above terrain plus the terrain under it. Used to show a reference path or to audit a drone's plan.
// A landing item is flown the way ArduPilot flies NAV_LAND: to the landing spot at the height it arrives at,
// then straight down; the path ends above the spot and the spot is listed in landingsM, so that a landing is
// never taken for a leg touching the ground (and the verdict does not hang on a land altitude of -0.00 m).
struct ImportedPath {
    std::vector<Eigen::Vector3d> points;
    std::vector<int> lines;              // source line of each point
    std::vector<Eigen::Vector2d> landingsM;  // where each landing item descends to the ground
    std::vector<std::string> notes;      // items not on the path, and why
};

ImportedPath missionItemsToPath(const Workspace& ws, const std::vector<MissionItem>& items);

} // namespace fp
