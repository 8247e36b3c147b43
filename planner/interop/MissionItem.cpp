#include "interop/MissionItem.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace fp {

namespace {
// Sorted by value (the generator writes them in order).
const MavCommandInfo kCommands[] = {
#include "interop/MavCmdTable.inc"
};
} // namespace

const MavCommandInfo* mavCommandInfo(int command) {
    const auto it = std::lower_bound(std::begin(kCommands), std::end(kCommands), command,
                                     [](const MavCommandInfo& c, int v) { return c.value < v; });
    return it != std::end(kCommands) && it->value == command ? it : nullptr;
}

bool isDevelopmentCommand(int c) {
    const MavCommandInfo* info = mavCommandInfo(c);
    return info && std::string(info->dialect) == "development";
}

std::string commandName(int c) {
    if (const MavCommandInfo* info = mavCommandInfo(c))
        return std::string(info->name) + " (" + std::to_string(c) + (isDevelopmentCommand(c) ? ", development dialect)" : ")");
    return "command " + std::to_string(c) + " (not in MAVLink common.xml)";
}

bool isKnownCommand(int c) { return mavCommandInfo(c) != nullptr; }

std::string frameName(int f) {
    switch (f) {
    case mav::GlobalAbsolute: return "absolute, AMSL (0)";
    case mav::LocalNed: return "local NED (1)";
    case mav::Mission: return "mission (2)";
    case mav::GlobalRelativeAlt: return "relative to home (3)";
    case mav::GlobalInt: return "absolute, AMSL, int (5)";
    case mav::GlobalRelativeAltInt: return "relative to home, int (6)";
    case mav::GlobalTerrainAlt: return "above terrain (10)";
    case mav::GlobalTerrainAltInt: return "above terrain, int (11)";
    default: return "frame " + std::to_string(f);
    }
}

bool isKnownFrame(int f) {
    return f == mav::GlobalAbsolute || f == mav::LocalNed || f == mav::Mission || f == mav::GlobalRelativeAlt ||
           f == mav::GlobalInt || f == mav::GlobalRelativeAltInt || f == mav::GlobalTerrainAlt || f == mav::GlobalTerrainAltInt ||
           f == 4 || f == 7 || f == 8 || f == 9;  // the other MAV_FRAME values a file may carry
}

bool commandHasPosition(int c) {
    const MavCommandInfo* info = mavCommandInfo(c);
    return info && info->hasLocation;
}

bool commandIsDestination(int c) {
    const MavCommandInfo* info = mavCommandInfo(c);
    return info && info->hasLocation && info->isDestination;
}

namespace {
std::string noteNumber(double v, int precision) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}
} // namespace

std::vector<std::string> itemNotes(const MissionItem& it) {
    std::vector<std::string> notes;
    if (it.seq == 0) return notes;  // home: where the vehicle stands
    const std::string name = commandName(it.command);
    if (!isKnownCommand(it.command)) {
        notes.push_back(name + ": MAVLink's common definitions do not know it; kept as a mission item, not part of the flown path.");
        return notes;
    }
    if (!commandHasPosition(it.command)) {
        notes.push_back(name + " has no position: kept as a mission item, not part of the flown path.");
        return notes;
    }
    if (!commandIsDestination(it.command)) {
        notes.push_back(name + " has a location the vehicle does not fly to (a region of interest, fence or rally point): not part of the flown path.");
        return notes;
    }
    if (isDevelopmentCommand(it.command))
        notes.push_back(name + " is a command of MAVLink's development dialect (work in progress, not in common.xml): "
                        "ArduPilot may not fly it. In the ArduPilot source read (libraries/AP_Mission/AP_Mission.cpp, "
                        "ArduCopter/mode_auto.cpp) it has no case: AP_Mission refuses it on upload as unsupported and "
                        "Copter's AUTO mode skips it; check the firmware before flying this file.");
    if (it.command == mav::NavArcWaypoint)
        notes.push_back(name + " is flown as a point on the path: the arc of " + noteNumber(it.param1, 6) +
                        " degrees into it is drawn as a straight leg to its end point.");
    else if (it.command != mav::NavWaypoint && it.command != mav::NavTakeoff && it.command != mav::NavLand)
        notes.push_back(name + " is flown as a point on the path; its loiter, curve or descent is not represented.");
    if (it.latDeg == 0.0 && it.lonDeg == 0.0)
        notes.push_back(name + " at 0, 0: ArduPilot flies it where the vehicle is; the path uses the point before it.");
    if (it.frame == mav::LocalNed || it.frame == mav::Mission)
        notes.push_back("frame " + frameName(it.frame) + " carries no geographic position for the path.");
    return notes;
}

std::string positionProblem(const MissionItem& it, bool allowUnsetAltitude) {
    if (!std::isfinite(it.latDeg) || !std::isfinite(it.lonDeg) || std::abs(it.latDeg) > 90.0 || std::abs(it.lonDeg) > 180.0)
        return "latitude " + noteNumber(it.latDeg, 10) + ", longitude " + noteNumber(it.lonDeg, 10) + " is not on Earth";
    if (std::isnan(it.altM) && allowUnsetAltitude) return {};
    if (!std::isfinite(it.altM) || std::abs(it.altM) > 100000.0)
        return "altitude " + noteNumber(it.altM, 10) + " m is not a height a vehicle flies at";
    return {};
}

namespace {
// Great-circle distance on a sphere of the Earth's mean radius: enough to tell kilometres from metres.
double distanceM(double lat1, double lon1, double lat2, double lon2) {
    const double d2r = 3.14159265358979323846 / 180.0;
    const double a = std::sin((lat2 - lat1) * d2r / 2), b = std::sin((lon2 - lon1) * d2r / 2);
    const double h = a * a + std::cos(lat1 * d2r) * std::cos(lat2 * d2r) * b * b;
    return 2.0 * 6371008.8 * std::asin(std::min(1.0, std::sqrt(h)));
}
std::string where(const MissionItem& it) {
    return "item " + std::to_string(it.seq) + (it.line ? " (line " + std::to_string(it.line) + ")" : std::string());
}
} // namespace

std::vector<std::string> missionNotes(const std::vector<MissionItem>& items) {
    std::vector<std::string> notes;
    if (items.empty()) return notes;
    const MissionItem& first = items.front();
    if (first.seq == 0 && first.command != mav::NavWaypoint)
        notes.push_back("row 0 is " + commandName(first.command) +
                        ", not a home row: Mission Planner, QGroundControl and ArduPilot take row 0 as home and never fly it, "
                        "so no ground station flies this mission as written; put a home row (NAV_WAYPOINT 16, frame 0) first.");
    const bool haveHome = first.seq == 0 && (first.latDeg != 0.0 || first.lonDeg != 0.0) && positionProblem(first, true).empty();
    if (!haveHome) return notes;
    for (const MissionItem& it : items) {
        if (&it == &first || !commandHasPosition(it.command) || (it.latDeg == 0.0 && it.lonDeg == 0.0) || !positionProblem(it, true).empty())
            continue;
        const double d = distanceM(first.latDeg, first.lonDeg, it.latDeg, it.lonDeg);
        if (d > kFarFromHomeM) {
            notes.push_back(where(it) + " " + commandName(it.command) + " is " + std::to_string(long(std::lround(d / 1000.0))) + " km" +
                            " from home: no multicopter flies that far; check its latitude and longitude (swapped, or a sign lost?).");
        }
    }
    return notes;
}

} // namespace fp
