#pragma once

#include "formation/Formation.h"
#include "interop/MissionItem.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

enum class AltitudeFrame { RelativeToHome, Absolute, AboveTerrain };

// A stop in the formation's flight: at a path point the drones come to rest and leave again together.
struct WaypointStop {
    int pathPoint = 0;           // index into the path's points (1 .. the last but one)
    int secondsAfterStart = 0;   // they leave this many whole seconds after the start (a NAV_DELAY to that second)
};

struct WaypointsOptions {
    AltitudeFrame frame = AltitudeFrame::RelativeToHome;
    // The synchronised start: the UTC second of the day (0 .. 86,399) at which the drones leave their take-off
    // spots together. Written as a MAV_CMD_NAV_DELAY after the take-off and the first waypoint (the drone's own
    // spot at its take-off height), so each drone can be switched to AUTO by hand, in any order, beforehand.
    std::optional<int> startSecondOfDay;
    std::optional<double> cruiseSpeedMps;  // adds one DO_CHANGE_SPEED after the start (when legSpeedsMps is empty)
    // The schedule's ground speed for each leg (leg j from path point j to j + 1): a DO_CHANGE_SPEED before each
    // NAV_WAYPOINT, which AP_Mission runs when the waypoint before is reached (plan/FlightSchedule.h says what
    // ArduCopter makes of it).
    std::vector<double> legSpeedsMps;
    // Where the drones stop and re-synchronise: after that NAV_WAYPOINT a NAV_DELAY to its second (the second of
    // the minute only, so a drone later than planned waits at most a minute, never a day). Without a start time a
    // stop is a NAV_DELAY of one second, which stops the drone but does not synchronise it.
    std::vector<WaypointStop> stops;
};

// One drone's mission: row 0 home (frame 0, AMSL) at the drone's own take-off spot; TAKEOFF to its height there;
// a NAV_WAYPOINT to that same point (the drone's slot, which ends the take-off on every Copter release, 4.2-4.4
// included); the start's NAV_DELAY; then for each later path point a DO_CHANGE_SPEED (or one only) and its
// NAV_WAYPOINT, with a stop's NAV_DELAY where there is one; LAND at its landing spot. Altitudes in the chosen
// frame (absolute needs the terrain datum).
std::vector<MissionItem> droneMissionItems(const Workspace& ws, const FormationPath& path, size_t drone,
                                           const WaypointsOptions& options = {});

// The same as strict QGC WPL 110 text (interop/WaypointsFile.h).
std::string waypointsText(const Workspace& ws, const FormationPath& path, size_t drone, const WaypointsOptions& options = {});

// Why the absolute frame (0, AMSL) cannot be written for this workspace, with the fix, or empty when the
// mission states the site's height above sea level (Workspace::absoluteAltitudeBasis says how). Without it the
// terrain's heights default to 0 m above sea level and every AMSL altitude would be off by the site's elevation.
std::string absoluteFrameProblem(const Workspace& ws);

// A file name from a drone's name: letters, digits, '-' and '_' kept, the rest '_'.
std::string waypointsFileName(const std::string& droneName, const std::string& extension = ".waypoints");

} // namespace fp
