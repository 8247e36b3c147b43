#pragma once

#include <string>
#include <vector>

namespace fp {

// One MAVLink mission item as ground stations store it (a row of a QGC WPL file, a SimpleItem of a .plan).
struct MissionItem {
    int seq = 0;
    bool current = false;
    int frame = 0;
    int command = 0;
    double param1 = 0, param2 = 0, param3 = 0, param4 = 0;
    double latDeg = 0, lonDeg = 0, altM = 0;   // x, y, z: for commands without a position these are parameters
    bool autoContinue = true;
    int line = 0;                                // where it was read from, 1-based; 0 when made here
};

// MAVLink ids by name (common.xml), so code and messages never carry magic numbers.
namespace mav {
enum Frame : int { GlobalAbsolute = 0, LocalNed = 1, Mission = 2, GlobalRelativeAlt = 3, GlobalInt = 5,
                   GlobalRelativeAltInt = 6, GlobalTerrainAlt = 10, GlobalTerrainAltInt = 11 };
enum Command : int {
    NavWaypoint = 16, NavLoiterUnlimited = 17, NavLoiterTurns = 18, NavLoiterTime = 19, NavReturnToLaunch = 20,
    NavLand = 21, NavTakeoff = 22, NavSplineWaypoint = 82, NavVtolLand = 85, NavPayloadPlace = 94, NavDelay = 93, ConditionDelay = 112, ConditionYaw = 115,
    DoJump = 177, DoChangeSpeed = 178, DoSetHome = 179, DoSetRoi = 201, DoLandStart = 189, ImageStartCapture = 2000,
};
} // namespace mav

// What MAVLink's own definitions say of a command (planner/interop/MavCmdTable.inc, generated from the MAV_CMD
// enum of mavlink/mavlink common.xml by tools/gen_mav_cmd_table.py; the file header names the commit).
struct MavCommandInfo {
    int value;
    const char* name;      // without the MAV_CMD_ prefix
    bool hasLocation;      // x, y, z (params 5..7) are a latitude, longitude and altitude
    bool isDestination;    // the vehicle flies to that location (a waypoint, not a region of interest)
};
// The definition of a command, or nullptr when common.xml does not define it.
const MavCommandInfo* mavCommandInfo(int command);

// "NAV_WAYPOINT (16)", or "command 31999 (not in MAVLink common.xml)" for one the definitions do not know.
std::string commandName(int command);
bool isKnownCommand(int command);
// "relative to home (3)", or "frame 7".
std::string frameName(int frame);
bool isKnownFrame(int frame);
// Commands whose x, y, z are a location (common.xml's hasLocation): shown with their position.
bool commandHasPosition(int command);
// Commands the vehicle flies to (hasLocation and isDestination): the points of the flown path.
bool commandIsDestination(int command);

// What a plan cannot represent about one item that has been read (the same notes for .waypoints and .plan):
// commands without a position, loiters and splines flown as points, items at 0, 0, unknown commands, frames
// without a geographic position. Row 0 (home) gets none. Each note is a full sentence.
std::vector<std::string> itemNotes(const MissionItem& item);

// Why an item's position cannot be used, or empty: latitude within +-90, longitude within +-180, altitude
// within +-100 km, all finite (an unset, NaN, altitude is allowed only when allowUnsetAltitude). Checked for
// row 0 (home) and for every command with a location, before anything converts the position.
std::string positionProblem(const MissionItem& item, bool allowUnsetAltitude = false);

// Notes on a mission as a whole: row 0 that is not a home row (no ground station flies it as written), items
// more than kFarFromHomeM from home. Each note names the item's seq and line when known.
constexpr double kFarFromHomeM = 50000.0;
std::vector<std::string> missionNotes(const std::vector<MissionItem>& items);

} // namespace fp
