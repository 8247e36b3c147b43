#include "mission/Validation.h"

#include "mission/Workspace.h"
#include "optim/Optimizer.h"

#include <cmath>
#include <sstream>

namespace fp {

namespace {

std::string fmt(double v, int prec = 2) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(prec);
    s << v;
    return s.str();
}

// ArduCopter's own parameter ranges (AC_WPNav.cpp, ArduCopter/Parameters.cpp), so a mission never asks an
// autopilot for what it would refuse or silently clamp.
template <class Err>
void validateFlight(const FlightSpec& s, Err err) {
    auto range = [&](double v, double lo, double hi, const char* key, const char* what, const char* fix) {
        if (!(v >= lo && v <= hi)) {
            std::ostringstream m;
            m << key << " is " << v << "; " << what << " must be " << lo << " to " << hi << ".";
            err(std::string("/flight/") + key, m.str(), fix);
        }
    };
    range(s.maxSpeedMps, 0.2, 20.0, "max_speed_mps", "WPNAV_SPEED", "give the drones' horizontal speed limit, e.g. 10.");
    range(s.cruiseSpeedMps, 0.2, s.maxSpeedMps, "cruise_speed_mps", "the centroid's speed (at most max_speed_mps)", "use e.g. 5.");
    range(s.climbSpeedMps, 0.1, 10.0, "climb_speed_mps", "WPNAV_SPEED_UP", "use ArduCopter's default, 2.5.");
    range(s.descentSpeedMps, 0.1, 5.0, "descent_speed_mps", "WPNAV_SPEED_DN", "use ArduCopter's default, 1.5.");
    range(s.accelMps2, 0.5, 5.0, "accel_mps2", "WPNAV_ACCEL", "use ArduCopter's default, 2.5.");
    range(s.accelZMps2, 0.5, 5.0, "accel_z_mps2", "WPNAV_ACCEL_Z", "use ArduCopter's default, 1.");
    range(s.landSpeedMps, 0.3, 2.0, "land_speed_mps", "LAND_SPEED", "use ArduCopter's default, 0.5.");
    range(s.waypointRadiusM, 0.05, 10.0, "waypoint_radius_m", "WPNAV_RADIUS", "use ArduCopter's default, 2.");
    range(s.maxHeadingChangeDeg, 1.0, 180.0, "max_heading_change_deg", "the heading change per waypoint", "use the default, 25.");
    range(s.separationMarginM, 0.0, 10.0, "separation_margin_m", "the separation margin", "use e.g. 0.2.");
}

struct Checker {
    const Mission& m;
    const std::string& file;
    Diagnostics& d;

    std::string dronePath(size_t i, const char* field) const {
        if (m.fromScene) return std::string(field[0] == 's' ? "/uav_safe_radius_m" : "/formation_offsets_m/" + std::to_string(i));
        return "/formation/drones/" + std::to_string(i) + "/" + field;
    }
    void err(const std::string& field, const std::string& msg, const std::string& fix) { d.error(file, field, msg, fix); }

    void band(const BandM& b, const char* key, bool positiveMin) {
        const std::string p = std::string("/") + key;
        if (b.minM >= b.maxM)
            err(p, "the band is " + std::string(b.minM == b.maxM ? "empty" : "inverted") + " (min " + fmt(b.minM) + " m, max " +
                       fmt(b.maxM) + " m).", "make min smaller than max.");
        if (positiveMin ? b.minM <= 0 : b.minM < 0)
            err(p + "/min", "the lower edge " + fmt(b.minM) + " m must be " + (positiveMin ? "above the ground (> 0)." : ">= 0."),
                positiveMin ? "fly at least a few metres above terrain, e.g. 4." : "use 0 or more.");
    }

    void latLon(const GeoPoint& g, const std::string& p) {
        if (std::abs(g.latDeg) > 90.0 || std::abs(g.lonDeg) > 180.0)
            err(p, "latitude " + fmt(g.latDeg, 6) + ", longitude " + fmt(g.lonDeg, 6) + " is not a place on Earth.",
                "latitude must be within +-90 and longitude within +-180 degrees (is the order [lat, lon]?).");
    }

    bool inBox(const GeoPoint& g) const {
        return g.latDeg >= m.workspaceSw.latDeg && g.latDeg <= m.workspaceNe.latDeg && g.lonDeg >= m.workspaceSw.lonDeg &&
               g.lonDeg <= m.workspaceNe.lonDeg;
    }

    void run() {
        latLon(m.workspaceSw, "/workspace/sw");
        latLon(m.workspaceNe, "/workspace/ne");
        latLon(m.takeoff, "/takeoff");
        latLon(m.landing, "/landing");
        const bool boxOk = m.workspaceSw.latDeg < m.workspaceNe.latDeg && m.workspaceSw.lonDeg < m.workspaceNe.lonDeg;
        if (!boxOk)
            err("/workspace", "the box is empty or inverted: sw must be south-west of ne.", "swap the corners or correct them.");
        if (m.maxHeightM <= m.altitudeBandM.maxM)
            err("/workspace/max_height_m", "the box is " + fmt(m.maxHeightM) + " m high, not above the altitude band's top (" +
                                              fmt(m.altitudeBandM.maxM) + " m).", "raise max_height_m or lower the band.");
        if (boxOk && !inBox(m.takeoff))
            err("/takeoff", "take-off is outside the workspace box.", "move it inside the box or enlarge the box.");
        if (boxOk && !inBox(m.landing))
            err("/landing", "landing is outside the workspace box.", "move it inside the box or enlarge the box.");
        band(m.altitudeBandM, "altitude_above_terrain_m", true);
        band(m.inspectionBandM, "inspection_distance_m", false);
        if (m.waypoints < 1) err("/waypoints", "needs at least 1 free waypoint, got " + std::to_string(m.waypoints) + ".", "use e.g. 10.");
        if (m.waypoints > 200) err("/waypoints", std::to_string(m.waypoints) + " free waypoints is more than an autopilot mission should carry.", "use 200 or fewer.");
        if (m.optimizer.particles < 2) err("/optimizer/particles", "a swarm needs at least 2 particles.", "use e.g. 100.");
        if (m.optimizer.iterations < 1) err("/optimizer/iterations", "needs at least 1 iteration.", "use e.g. 100.");
        if (m.optimizer.particles >= 2 && m.optimizer.iterations >= 1) {
            std::string why;
            if (!makeOptimizer(m.optimizer.algorithm, m.optimizer.particles, m.optimizer.iterations, m.optimizer.paramsJson, &why))
                err(why.rfind("unknown algorithm", 0) == 0 ? "/optimizer/algorithm" : "/optimizer/params", why + ".",
                    "see docs/planner.md for the algorithms and their parameters.");
        }
        validateFlight(m.flight, [this](const std::string& f, const std::string& msg, const std::string& fix) { err(f, msg, fix); });
        if (m.optimizer.threads < 0) err("/optimizer/threads", "thread count must be >= 0.", "use 0 for all cores.");
        const CostWeights& w = m.weights;
        for (auto [v, k] : {std::pair{w.range, "range"}, {w.safe, "safe"}, {w.alt, "alt"}, {w.mission, "mission"},
                            {w.unsafePenalty, "unsafe_penalty"}, {w.safetyMarginM, "safety_margin_m"}})
            if (v < 0) err(std::string("/cost_weights/") + k, "must be >= 0, got " + fmt(v) + ".", "use a non-negative value.");
        if (m.terrain.kind == TerrainSpec::Kind::SlopeHill && m.terrain.slopeHill.hillSigmaM <= 0)
            err("/terrain/hill_sigma_m", "the hill's width must be > 0.", "give sigma in metres, e.g. 10.");

        for (size_t i = 0; i < m.obstacles.size(); ++i) {
            const auto& o = m.obstacles[i];
            const std::string p = "/obstacles/" + std::to_string(i);
            latLon(o.center, p);
            if (o.radiusM <= 0) err(p + "/radius_m", "radius must be > 0, got " + fmt(o.radiusM) + " m.", "give the obstacle's radius in metres.");
            if (o.heightM <= 0) err(p + "/height_m", "height must be > 0, got " + fmt(o.heightM) + " m.", "give its height above ground in metres.");
            if (o.danger <= 0) err(p + "/danger", "danger level must be > 0, got " + fmt(o.danger) + ".", "use 1 for an ordinary obstacle, more for worse.");
            if (boxOk && !inBox(o.center)) d.warning(file, p, "\"" + o.name + "\" is outside the workspace box; it still counts.", "");
        }

        if (m.drones.empty()) {
            err(m.fromScene ? "/formation_offsets_m" : "/formation/drones", "the formation has no drones.", "add at least one drone.");
            return;
        }
        for (size_t i = 0; i < m.drones.size(); ++i)
            if (m.drones[i].safeRadiusM <= 0)
                err(dronePath(i, "safe_radius_m"), "safe radius must be > 0, got " + fmt(m.drones[i].safeRadiusM) + " m.", "use e.g. 0.5.");
        for (size_t i = 0; i < m.drones.size(); ++i)
            for (size_t j = i + 1; j < m.drones.size(); ++j) {
                const double gap = (m.drones[i].offsetM - m.drones[j].offsetM).norm();
                const double need = m.drones[i].safeRadiusM + m.drones[j].safeRadiusM;
                if (gap < need)
                    err(dronePath(j, "offset_m"), m.drones[i].name + " and " + m.drones[j].name + " are " + fmt(gap) +
                                                      " m apart, closer than their safe radii allow (" + fmt(need) + " m): they collide.",
                        "move their offsets at least " + fmt(need) + " m apart.");
            }
        if (d.hasErrors()) return;
        geometry();
    }

    // Checks that need the local frame: where the centroid and each drone stand at take-off and landing.
    void geometry() {
        Diagnostics scratch;
        auto ws = buildWorkspace(m, scratch);
        if (!ws) {
            for (auto& item : scratch.items) d.items.push_back(item);
            return;
        }
        struct Spot { const char* field; Eigen::Vector2d centroid; double heading; };
        for (const Spot& s : {Spot{"/takeoff", ws->takeoffM, ws->takeoffHeadingRad}, Spot{"/landing", ws->landingM, ws->landingHeadingRad}}) {
            const bool isTakeoff = s.field[1] == 't';
            for (size_t k = 0; k < ws->obstacles.size(); ++k) {
                const Obstacle& o = ws->obstacles[k];
                const double dist = (s.centroid - o.centerM).norm();
                if (dist < o.radiusM)
                    err(s.field, std::string(isTakeoff ? "take-off" : "landing") + " is inside obstacle \"" + m.obstacles[k].name +
                                     "\" (" + fmt(dist) + " m from its centre, radius " + fmt(o.radiusM) + " m).",
                        "move it at least " + fmt(o.radiusM + ws->formationRadiusM + ws->largestSafeRadiusM) + " m from the obstacle's centre.");
            }
            for (size_t i = 0; i < ws->drones.size(); ++i) {
                const auto& dr = ws->drones[i];
                const Eigen::Vector3d off = rotateOffset(dr.offsetM, ws->turnWithHeading ? s.heading : 0.0);
                const Eigen::Vector2d spot = s.centroid + off.head<2>();
                if (spot.x() < ws->boxMinM.x() || spot.y() < ws->boxMinM.y() || spot.x() > ws->boxMaxM.x() || spot.y() > ws->boxMaxM.y())
                    err(s.field, dr.name + "'s " + (isTakeoff ? "take-off" : "landing") + " spot (" + fmt(spot.x()) + " m E, " +
                                     fmt(spot.y()) + " m N) is outside the workspace box.",
                        "move the " + std::string(isTakeoff ? "take-off" : "landing") + " further inside the box.");
                for (size_t k = 0; k < ws->obstacles.size(); ++k) {
                    const Obstacle& o = ws->obstacles[k];
                    const double clearance = (spot - o.centerM).norm() - o.radiusM - dr.safeRadiusM;
                    if (clearance < 0)
                        err(s.field, dr.name + "'s " + (isTakeoff ? "take-off" : "landing") + " spot is inside obstacle \"" +
                                         m.obstacles[k].name + "\" (short of its safe radius by " + fmt(-clearance) + " m).",
                            "move the " + std::string(isTakeoff ? "take-off" : "landing") + " or set " +
                                (isTakeoff ? "takeoff_heading_deg" : "landing_heading_deg") + " so every drone stands clear.");
                }
            }
        }
    }
};

} // namespace

void validateMission(const Mission& mission, const std::string& file, Diagnostics& diags) {
    Checker{mission, file, diags}.run();
}

} // namespace fp
