#include "export/WaypointsWriter.h"

#include "interop/WaypointsFile.h"
#include "mission/DroneFileName.h"


namespace fp {

std::vector<MissionItem> droneMissionItems(const Workspace& ws, const FormationPath& path, size_t drone, const WaypointsOptions& opt) {
    const auto& p = path.drones[drone];
    const Eigen::Vector2d home = droneGroundSpot(ws, drone, true);
    const Eigen::Vector2d land = droneGroundSpot(ws, drone, false);
    const double homeGroundM = ws.terrain->heightM(home.x(), home.y());
    const double datum = ws.datumAmslM;  // terrain heights are above the mission's datum; AMSL adds the datum's height
    int frame = mav::GlobalRelativeAlt;
    auto altitude = [&](const Eigen::Vector3d& q) {
        switch (opt.frame) {
        case AltitudeFrame::RelativeToHome: frame = mav::GlobalRelativeAlt; return q.z() - homeGroundM;
        case AltitudeFrame::Absolute: frame = mav::GlobalAbsolute; return q.z() + datum;
        case AltitudeFrame::AboveTerrain: frame = mav::GlobalTerrainAlt; return q.z() - ws.terrain->heightM(q.x(), q.y());
        }
        return 0.0;
    };
    auto item = [](int command, int frame, const GeoPoint& g, double alt) {
        MissionItem it;
        it.command = command;
        it.frame = frame;
        it.latDeg = g.latDeg;
        it.lonDeg = g.lonDeg;
        it.altM = alt;
        return it;
    };
    std::vector<MissionItem> items;
    const GeoPoint homeGeo = ws.frame.toGeo(home);
    MissionItem homeRow = item(mav::NavWaypoint, mav::GlobalAbsolute, homeGeo, homeGroundM + datum);
    homeRow.current = true;
    items.push_back(homeRow);
    const double takeoffAlt = altitude({home.x(), home.y(), p.front().z()});
    items.push_back(item(mav::NavTakeoff, frame, homeGeo, takeoffAlt));
    auto changeSpeed = [&](double mps) {
        // p1 = 1: ground speed (what a copter flies), p2 = m/s, p3 = -1: throttle unchanged.
        MissionItem speed = item(mav::DoChangeSpeed, mav::GlobalRelativeAlt, {0, 0}, 0);
        speed.param1 = 1;
        speed.param2 = mps;
        speed.param3 = -1;
        items.push_back(speed);
    };
    auto delayUntil = [&](int hour, int minute, int second) {
        // p1 = -1: until the time of day in p2 .. p4 (UTC; -1 leaves a field free: AP_RTC::get_time_utc).
        MissionItem delay = item(mav::NavDelay, mav::GlobalRelativeAlt, {0, 0}, 0);
        delay.param1 = -1;
        delay.param2 = hour;
        delay.param3 = minute;
        delay.param4 = second;
        items.push_back(delay);
    };
    // The drone's slot: its take-off spot at the take-off height (the climb ends here on every release).
    items.push_back(item(mav::NavWaypoint, frame, homeGeo, takeoffAlt));
    if (opt.startSecondOfDay) {
        const int s = ((*opt.startSecondOfDay % 86400) + 86400) % 86400;
        delayUntil(s / 3600, (s / 60) % 60, s % 60);
    }
    if (opt.legSpeedsMps.empty() && opt.cruiseSpeedMps) changeSpeed(*opt.cruiseSpeedMps);
    for (size_t j = 1; j < p.size(); ++j) {
        // AP_Mission starts the DO commands between two NAV commands when the first completes: this speed is set
        // as the waypoint before is reached, for the leg that ends at p[j].
        if (j - 1 < opt.legSpeedsMps.size()) changeSpeed(opt.legSpeedsMps[j - 1]);
        const double alt = altitude(p[j]);
        items.push_back(item(mav::NavWaypoint, frame, ws.frame.toGeo(p[j].head<2>()), alt));
        for (const WaypointStop& stop : opt.stops)
            if (stop.pathPoint == int(j) && j + 1 < p.size()) {
                if (opt.startSecondOfDay) {
                    delayUntil(-1, -1, (((*opt.startSecondOfDay + stop.secondsAfterStart) % 60) + 60) % 60);
                } else {
                    MissionItem pause = item(mav::NavDelay, mav::GlobalRelativeAlt, {0, 0}, 0);
                    pause.param1 = 1;
                    pause.param2 = pause.param3 = pause.param4 = -1;
                    items.push_back(pause);
                }
                break;
            }
    }
    const double landAlt = altitude({land.x(), land.y(), ws.terrain->heightM(land.x(), land.y())});
    items.push_back(item(mav::NavLand, frame, ws.frame.toGeo(land), landAlt));
    for (size_t i = 0; i < items.size(); ++i) items[i].seq = int(i);
    return items;
}

std::string waypointsText(const Workspace& ws, const FormationPath& path, size_t drone, const WaypointsOptions& opt) {
    return formatWaypoints(droneMissionItems(ws, path, drone, opt));
}

std::string absoluteFrameProblem(const Workspace& ws) {
    if (!ws.absoluteAltitudeBasis.empty()) return {};
    return "absolute altitudes (frame 0) need the site's height above sea level, and this mission does not state it: its terrain "
           "heights would be taken as metres above sea level, so each drone would be sent to fly that far below or above "
           "where the plan puts it. Fix: add \"site_elevation_amsl_m\": the ground's height above sea level at take-off, "
           "or for a DEM its \"vertical_datum\" (amsl, egm96 or ellipsoid); or export relative to home (frame 3, the default).";
}

std::string waypointsFileName(const std::string& name, const std::string& extension) { return droneFileStem(name) + extension; }

} // namespace fp
