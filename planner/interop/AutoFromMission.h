#pragma once

#include "flight/AutoMission.h"
#include "interop/MissionItem.h"
#include "mission/Workspace.h"

#include <string>
#include <vector>

namespace fp {

// A ground station's mission (.waypoints or .plan items) as ArduCopter's AUTO mode will run it, for the flight
// model (flight/AutoFlight.h): row 0 is home, where the drone stands; every other row a command, its position in
// the planner's frame with its height made absolute from its frame (absolute minus the datum, relative to home
// plus home's ground, above terrain plus the terrain under it: the autopilot's own terrain data is not ours, see
// docs/planner.md). A position of 0, 0 or an altitude of 0 is "where the drone is", as ArduPilot reads it.
// Navigation commands the model does not fly are kept (the flight stops there); the notes say so.
struct AutoFromMission {
    bool ok = false;
    AutoMission mission;
    Eigen::Vector3d homeGroundM{0, 0, 0};  // where the drone stands: row 0, or the first positioned row
    std::vector<std::string> notes;
    std::string error;                     // with the file and row
};

AutoFromMission autoFromMissionItems(const Workspace& ws, const std::vector<MissionItem>& items, const std::string& file);

} // namespace fp
