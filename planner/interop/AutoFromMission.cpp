#include "interop/AutoFromMission.h"

#include "interop/FrameHeight.h"
#include "io/TextFormat.h"

#include <cmath>

namespace fp {

namespace {
// MAVLink numbers the navigation commands below 100 (MAV_CMD_NAV_LAST is 95); DO and CONDITION commands above.
bool isNavigationCommand(int command) { return command < 100; }
} // namespace

AutoFromMission autoFromMissionItems(const Workspace& ws, const std::vector<MissionItem>& items, const std::string& file) {
    AutoFromMission r;
    auto where = [&](const MissionItem& it) { return file + (it.line ? ":" + std::to_string(it.line) : "") + ": "; };
    const MissionItem* home = nullptr;
    for (const auto& it : items)
        if (it.seq == 0 && (it.latDeg != 0 || it.lonDeg != 0)) home = &it;
    if (!home)
        for (const auto& it : items)
            if (commandIsDestination(it.command) && (it.latDeg != 0 || it.lonDeg != 0)) {
                home = &it;
                break;
            }
    if (!home) {
        r.error = file + ": no home position (row 0) and no positioned command: the drone's take-off spot is unknown";
        return r;
    }
    if (const std::string bad = positionProblem(*home, true); !bad.empty()) {
        r.error = where(*home) + "home " + bad;
        return r;
    }
    const Eigen::Vector2d homeEn = ws.frame.toLocal({home->latDeg, home->lonDeg});
    const double homeGround = ws.terrain->heightM(homeEn.x(), homeEn.y());
    r.homeGroundM = {homeEn.x(), homeEn.y(), homeGround};

    for (const auto& it : items) {
        if (it.seq == 0) continue;  // AP_Mission keeps home in row 0; it is not a command
        AutoCommand c;
        c.command = it.command;
        c.row = it.seq;
        if (!isNavigationCommand(it.command)) {
            if (it.command == mav::DoChangeSpeed) {
                c.kind = AutoCommand::Kind::ChangeSpeed;
                c.speedType = int(it.param1);
                c.speedMps = it.param2;
            } else {
                c.kind = AutoCommand::Kind::DoOther;
            }
            r.mission.push_back(c);
            continue;
        }
        switch (it.command) {
        case mav::NavTakeoff: c.kind = AutoCommand::Kind::Takeoff; break;
        case mav::NavWaypoint: c.kind = AutoCommand::Kind::Waypoint; break;
        case mav::NavLand: c.kind = AutoCommand::Kind::Land; break;
        case mav::NavDelay: c.kind = AutoCommand::Kind::Delay; break;
        default: c.kind = AutoCommand::Kind::Other; break;
        }
        if (c.kind == AutoCommand::Kind::Delay) {
            // AP_Mission: param1 the seconds (> 0), else params 2-4 the hour, minute and second (UTC) to wait for.
            c.delayS = it.param1 > 0 ? it.param1 : 0.0;
            c.utcHour = int(it.param2);
            c.utcMinute = int(it.param3);
            c.utcSecond = int(it.param4);
            r.mission.push_back(c);
            continue;
        }
        if (c.kind == AutoCommand::Kind::Other) {
            r.notes.push_back(where(it) + commandName(it.command) + " is not flown by the model: a simulated flight stops there");
            r.mission.push_back(c);
            continue;
        }
        if (c.kind == AutoCommand::Kind::Waypoint) c.holdS = it.param1 > 0 && it.param1 < 65536 ? std::floor(it.param1) : 0.0;  // AP_Mission stores p1 as a whole number
        c.hasPosition = !(it.latDeg == 0 && it.lonDeg == 0);
        c.hasAltitude = it.altM != 0;
        Eigen::Vector2d en = homeEn;
        if (c.hasPosition) {
            if (const std::string bad = positionProblem(it); !bad.empty()) {
                r.error = where(it) + commandName(it.command) + " " + bad;
                return r;
            }
            en = ws.frame.toLocal({it.latDeg, it.lonDeg});
        }
        const std::optional<double> height = localHeightInFrameM(ws, it.frame, en, it.altM, homeGround);
        if (!height) {
            r.error = where(it) + commandName(it.command) + " in frame " + frameName(it.frame) + ", which has no geographic height";
            return r;
        }
        double z = *height;
        if (c.kind == AutoCommand::Kind::Land) z = ws.terrain->heightM(en.x(), en.y());  // it lands on the ground there
        if (c.kind == AutoCommand::Kind::Takeoff && !c.hasAltitude)
            r.notes.push_back(where(it) + "TAKEOFF with altitude 0: ArduCopter climbs only a little; the model does not climb");
        c.positionM = {en.x(), en.y(), z};
        r.mission.push_back(c);
    }
    r.ok = true;
    return r;
}

} // namespace fp
