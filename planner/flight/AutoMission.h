#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fp {

// A drone's mission as the flight model runs it: the commands of a .waypoints or .plan file that ArduCopter's
// AUTO mode acts on, their positions in the local frame (metres east, north, and height in the terrain's datum).
// interop/AutoFromMission.h makes one from a file's rows; the export makes its own rows and runs them through
// the same conversion, so what the model flies is what the file says.
struct AutoCommand {
    enum class Kind {
        Takeoff,      // MAV_CMD_NAV_TAKEOFF (22): climb where the drone stands to positionM's height
        Waypoint,     // MAV_CMD_NAV_WAYPOINT (16), holdS = p1 (whole seconds, as AP_Mission stores it)
        ChangeSpeed,  // MAV_CMD_DO_CHANGE_SPEED (178): speedType 0/1 horizontal, 2 climb, 3 descent; speedMps < 0: unchanged
        Delay,        // MAV_CMD_NAV_DELAY (93): delayS > 0 seconds, else until utcSecondOfDay (param 2-4: hour, minute, second)
        Land,         // MAV_CMD_NAV_LAND (21): fly to positionM's horizontal position (if hasPosition), then descend
        DoOther,      // another DO or CONDITION command: no effect on the flight the model knows of (noted)
        Other,        // another navigation command: the model does not fly it (AutoFlight notes it and stops there)
    };
    Kind kind = Kind::Other;
    Eigen::Vector3d positionM{0, 0, 0};
    bool hasPosition = true;  // false: latitude and longitude 0, 0 (ArduPilot uses the present position)
    bool hasAltitude = true;  // false: altitude 0 (ArduPilot keeps the present altitude)
    double holdS = 0.0;
    int speedType = 1;
    double speedMps = -1.0;
    double delayS = 0.0;
    int utcHour = -1, utcMinute = -1, utcSecond = -1;
    int command = 0;          // the MAVLink command number
    int row = -1;             // where it came from (file row, 0-based mission index), for messages
};

using AutoMission = std::vector<AutoCommand>;

// NAV_DELAY's param1 that means "until the time of day in params 2-4" (any value <= 0 does, in AP_Mission).
inline constexpr double kDelayUntilUtc = -1.0;

} // namespace fp
