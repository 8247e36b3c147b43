#pragma once

#include "formation/Formation.h"
#include "interop/MissionItem.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

enum class AltitudeFrame { RelativeToHome, Absolute, AboveTerrain };

struct WaypointsOptions {
    AltitudeFrame frame = AltitudeFrame::RelativeToHome;
    std::optional<double> cruiseSpeedMps;  // adds one DO_CHANGE_SPEED after take-off (when legSpeedsMps is empty)
    // The schedule's ground speed for each leg (FlightSchedule::drones[i].legSpeedMps): a DO_CHANGE_SPEED before
    // each NAV_WAYPOINT, which ArduCopter applies as the leg to that waypoint begins.
    std::vector<double> legSpeedsMps;
};

// One drone's mission: row 0 home (frame 0, AMSL) at the drone's own take-off spot; TAKEOFF to cruise height;
// DO_CHANGE_SPEED before each leg (or once); a NAV_WAYPOINT per waypoint of its path after take-off (the last above its
// landing spot); LAND at its landing spot. Altitudes in the chosen frame (absolute needs the terrain datum).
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
