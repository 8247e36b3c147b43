#pragma once

#include "flight/CopterModel.h"
#include "interop/MissionItem.h"
#include "mission/Workspace.h"

#include <string>
#include <vector>

namespace fp {

// A ground station's mission (.waypoints or .plan items) as the flight model flies it: home, TAKEOFF, each
// NAV_WAYPOINT with the ground speed a DO_CHANGE_SPEED before it set (or WPNAV_SPEED, defaultSpeedMps, when none
// has), LAND. Heights are made absolute as missionItemsToPath does. Commands the model does not fly (loiters,
// delays, RTL, jumps, splines) are reported in notes; a mission without TAKEOFF or LAND is an error.
struct FlightFromMission {
    bool ok = false;
    DroneFlightPlan plan;
    std::vector<std::string> notes;
    std::string error;
};

FlightFromMission flightFromMissionItems(const Workspace& ws, const std::vector<MissionItem>& items, const std::string& file,
                                         double defaultSpeedMps);

} // namespace fp
