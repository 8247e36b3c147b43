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
    if (opt.legSpeedsMps.empty() && opt.cruiseSpeedMps) changeSpeed(*opt.cruiseSpeedMps);
    for (size_t j = 1; j < p.size(); ++j) {
        // AP_Mission starts the DO commands between two NAV commands when the first completes, so this speed
        // is in force on the leg that ends at p[j].
        if (j - 1 < opt.legSpeedsMps.size()) changeSpeed(opt.legSpeedsMps[j - 1]);
        const double alt = altitude(p[j]);
        items.push_back(item(mav::NavWaypoint, frame, ws.frame.toGeo(p[j].head<2>()), alt));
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
