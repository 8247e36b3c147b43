#include "interop/FlightFromMission.h"

#include "interop/MissionImport.h"

namespace fp {

FlightFromMission flightFromMissionItems(const Workspace& ws, const std::vector<MissionItem>& items, const std::string& file,
                                         double defaultSpeedMps) {
    FlightFromMission r;
    auto where = [&](const MissionItem& it) { return file + (it.line ? ":" + std::to_string(it.line) : "") + ": "; };
    // Home: row 0, as missionItemsToPath takes it.
    std::vector<MissionItem> homeOnly;
    for (const auto& it : items)
        if (it.seq == 0) homeOnly.push_back(it);
    bool haveTakeoff = false, haveLand = false;
    double speed = defaultSpeedMps;
    Eigen::Vector3d last(0, 0, 0);
    bool haveLast = false;
    auto place = [&](const MissionItem& it, Eigen::Vector3d& out) {
        std::vector<MissionItem> two = homeOnly;
        MissionItem copy = it;
        if (it.latDeg == 0 && it.lonDeg == 0 && haveLast) {
            // ArduPilot flies an item at 0, 0 where the vehicle is.
            const GeoPoint g = ws.frame.toGeo(last.head<2>());
            copy.latDeg = g.latDeg;
            copy.lonDeg = g.lonDeg;
        }
        two.push_back(copy);
        const ImportedPath p = missionItemsToPath(ws, two);
        if (p.points.empty()) {
            r.error = where(it) + commandName(it.command) + " has no position the model can place" +
                      (p.notes.empty() ? std::string() : " (" + p.notes.front() + ")");
            return false;
        }
        out = p.points.back();
        return true;
    };
    for (const auto& it : items) {
        if (it.seq == 0) {
            const Eigen::Vector2d home = ws.frame.toLocal({it.latDeg, it.lonDeg});
            r.plan.groundM = {home.x(), home.y(), ws.terrain->heightM(home.x(), home.y())};
            last = r.plan.groundM;
            haveLast = true;
            continue;
        }
        switch (it.command) {
        case mav::NavTakeoff: {
            Eigen::Vector3d p;
            if (!place(it, p)) return r;
            if (!haveLast) {
                r.plan.groundM = {p.x(), p.y(), ws.terrain->heightM(p.x(), p.y())};
            }
            // Copter's TAKEOFF climbs where it stands; the item's latitude and longitude are not flown to.
            r.plan.takeoffHeightM = p.z();
            last = {r.plan.groundM.x(), r.plan.groundM.y(), p.z()};
            haveLast = haveTakeoff = true;
            break;
        }
        case mav::DoChangeSpeed:
            // p1: 0 airspeed, 1 ground speed (a copter flies both as its horizontal speed), 2 climb, 3 descent;
            // p2 below WPNAV_WP_SPEED_MIN (0.2 m/s, -1 for "no change") leaves the speed as it was.
            if (it.param1 == 2 || it.param1 == 3)
                r.notes.push_back(where(it) + "DO_CHANGE_SPEED of the climb or descent rate is not modelled");
            else if (it.param2 >= 0.2)
                speed = it.param2;
            break;
        case mav::NavWaypoint: {
            Eigen::Vector3d p;
            if (!place(it, p)) return r;
            if (!haveTakeoff) {
                r.error = where(it) + "a waypoint before TAKEOFF: the model starts every flight on the ground";
                return r;
            }
            if (it.param1 > 0) r.notes.push_back(where(it) + "the hold time (p1) at this waypoint is not modelled");
            r.plan.waypointsM.push_back(p);
            r.plan.legSpeedMps.push_back(speed);
            last = p;
            break;
        }
        case mav::NavLand: {
            Eigen::Vector3d p;
            if (!place(it, p)) return r;
            r.plan.landM = {p.x(), p.y(), ws.terrain->heightM(p.x(), p.y())};
            haveLand = true;
            break;
        }
        default:
            r.notes.push_back(where(it) + commandName(it.command) + " is not flown by the model (it is skipped)");
            break;
        }
        if (haveLand) break;
    }
    if (!haveTakeoff) {
        r.error = file + ": no NAV_TAKEOFF: the model starts every flight on the ground with a take-off";
        return r;
    }
    if (!haveLand) {
        r.error = file + ": no NAV_LAND: the model ends every flight with a landing";
        return r;
    }
    r.ok = true;
    return r;
}

} // namespace fp
