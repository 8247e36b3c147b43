#include "mission/Validation.h"

#include "mission/DroneFileName.h"
#include "mission/Limits.h"
#include "io/TextFormat.h"
#include "mission/Workspace.h"
#include "optim/Optimizer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <iomanip>
#include <sstream>

namespace fp {

namespace {

// Fixed decimals for the figures a mission has; past a billion, six significant digits: 1e308 in fixed notation
// is 309 digits, and two of them once made a 778-character message.
std::string fmt(double v, int prec = 2) {
    return std::abs(v) < 1e9 ? formatText("%.*f", prec, v) : formatText("%.6g", v);
}

using namespace limits;  // the ranges, shared with the app's controls (mission/Limits.h)

// The file name a drone's waypoints get, folded to lower case: two drones whose files differ only in case
// overwrite each other on a FAT-formatted card or a case-insensitive disk.
std::string fileKey(const std::string& droneName) {
    std::string s = droneFileStem(droneName);
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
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
    range(s.cruiseSpeedMps, kMinCruiseSpeedMps, s.vehicle.wpnavSpeedMps, "cruise_speed_mps", "the centroid's speed (at most WPNAV_SPEED)", "use e.g. 2.");
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        const double v = s.vehicle.*info.member;
        if (!(v >= info.minSi && v <= info.maxSi)) {
            std::ostringstream m;
            m << info.name << " is " << v / info.fileToSi << "; ArduCopter takes " << info.minSi / info.fileToSi << " to " << info.maxSi / info.fileToSi
              << " (" << info.meaning << ").";
            err(std::string("/flight/vehicle_params/") + info.name, m.str(), "give the drones' own value from their parameter list.");
        }
    }
    range(s.maxHeadingChangeDeg, kMinHeadingChangeDeg, kMaxHeadingChangeDeg, "max_heading_change_deg", "the heading change per waypoint", "use the default, 25.");
    range(s.separationMarginM, 0.0, kMaxSeparationMarginM, "separation_margin_m", "the separation margin", "use e.g. 0.2.");
    if (s.enduranceS) range(*s.enduranceS, kMinEnduranceS, kMaxEnduranceS, "endurance_s", "a drone's endurance in seconds", "use e.g. 900 (15 minutes).");
    range(s.batteryReservePct, 0.0, kMaxBatteryReservePct, "battery_reserve_pct", "the battery reserve in percent", "use e.g. 20.");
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

    // lo <= v <= hi (lo < v when openLow): false, with the error, when not.
    bool range(double v, double lo, double hi, const std::string& field, const char* unit, bool openLow = false) {
        if ((openLow ? v > lo : v >= lo) && v <= hi) return true;
        const std::string u = *unit ? std::string(" ") + unit : "";
        err(field, shortQuote(fmtNumber(v)) + u + " is outside what a multi-copter mission can use (" + (openLow ? "above " : "") +
                       fmtNumber(lo) + " .. " + fmtNumber(hi) + u + ").",
            "give a value in that range (docs/mission-format.md lists each field's range).");
        return false;
    }
    static std::string fmtNumber(double v) {
        std::ostringstream s;
        s << std::setprecision(6) << v;
        return s.str();
    }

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

    bool onEarth(const GeoPoint& g) const { return std::abs(g.latDeg) <= 90.0 && std::abs(g.lonDeg) <= 180.0; }
    bool placesOk() const {
        if (!onEarth(m.workspaceSw) || !onEarth(m.workspaceNe) || !onEarth(m.takeoff) || !onEarth(m.landing)) return false;
        for (const auto& o : m.obstacles)
            if (!onEarth(o.center)) return false;
        return true;
    }

    bool inBox(const GeoPoint& g) const {
        return g.latDeg >= m.workspaceSw.latDeg && g.latDeg <= m.workspaceNe.latDeg && g.lonDeg >= m.workspaceSw.lonDeg &&
               g.lonDeg <= m.workspaceNe.lonDeg;
    }

    // An obstacle as the messages quote it: "its name", else obstacle N by its 1-based row (obstacleName), as the
    // table numbers it; withWord: obstacle "its name".
    static std::string quoted(const ObstacleSpec& o, size_t k, bool withWord = false) {
        return o.name.empty() ? obstacleName(o, k) : (withWord ? "obstacle \"" : "\"") + shortQuote(o.name) + "\"";
    }

    // An obstacle wholly outside the box is a mistake in its position (a dropped digit moves it thousands of
    // kilometres), not an obstacle of this mission: Plan waits until it is corrected or deleted. One that reaches
    // into the box from outside (a tree on its edge) still counts, with a warning.

    void outsideTheBox(const ObstacleSpec& o, size_t k, const std::string& p) {
        const double mPerDeg = 111320.0, pi = 3.14159265358979;
        const double beyondNorthDeg = o.center.latDeg > m.workspaceNe.latDeg   ? o.center.latDeg - m.workspaceNe.latDeg
                                      : o.center.latDeg < m.workspaceSw.latDeg ? o.center.latDeg - m.workspaceSw.latDeg
                                                                               : 0.0;
        const double beyondEastDeg = o.center.lonDeg > m.workspaceNe.lonDeg   ? o.center.lonDeg - m.workspaceNe.lonDeg
                                     : o.center.lonDeg < m.workspaceSw.lonDeg ? o.center.lonDeg - m.workspaceSw.lonDeg
                                                                              : 0.0;
        const double northM = beyondNorthDeg * mPerDeg, eastM = beyondEastDeg * mPerDeg * std::cos(o.center.latDeg * pi / 180.0);
        const double gapM = std::hypot(northM, eastM) - o.radiusM;
        const std::string name = quoted(o, k);
        if (gapM <= 0) {
            d.warning(file, p, name + "'s centre is outside the workspace box, but it reaches into it; it counts.", "");
            return;
        }
        std::string way = std::abs(northM) > 0.4 * std::abs(eastM) ? (northM > 0 ? "north" : "south") : "";
        if (std::abs(eastM) > 0.4 * std::abs(northM)) way += std::string(way.empty() ? "" : "-") + (eastM > 0 ? "east" : "west");
        const std::string distance = gapM >= 1000.0 ? fmt(gapM / 1000.0, 1) + " km" : fmt(gapM, 1) + " m";
        err(p, name + " is " + distance + " " + way + " of the workspace box, wholly outside it: is its position mistyped?",
            "correct its latitude and longitude, or delete it.");
    }

    void run() {
        latLon(m.workspaceSw, "/workspace/sw");
        latLon(m.workspaceNe, "/workspace/ne");
        latLon(m.takeoff, "/takeoff");
        latLon(m.landing, "/landing");
        const bool boxOk = m.workspaceSw.latDeg < m.workspaceNe.latDeg && m.workspaceSw.lonDeg < m.workspaceNe.lonDeg;
        const bool boxUnset = isUnsetPlace(m.workspaceSw) && isUnsetPlace(m.workspaceNe);
        if (boxUnset)
            err("/workspace", "the workspace box is not set.", "give its south-west and north-east corners (sw, ne).");
        else if (!boxOk)
            err("/workspace", "the box is empty or inverted: sw must be south-west of ne.", "swap the corners or correct them.");
        bool boxSizeOk = false;  // the box's size is fatal to everything built in its local frame (the terrain first)
        if (boxOk && std::abs(m.workspaceSw.latDeg) <= 90 && std::abs(m.workspaceNe.latDeg) <= 90) {
            // Metres on the sphere: enough to tell a field from a continent.
            const double mPerDeg = 111320.0, pi = 3.14159265358979;
            const double northM = (m.workspaceNe.latDeg - m.workspaceSw.latDeg) * mPerDeg;
            const double eastM = (m.workspaceNe.lonDeg - m.workspaceSw.lonDeg) * mPerDeg *
                                 std::cos(0.5 * (m.workspaceNe.latDeg + m.workspaceSw.latDeg) * pi / 180.0);
            if (northM > kMaxBoxSideM || eastM > kMaxBoxSideM)
                err("/workspace", "the box is " + fmt(eastM / 1000.0, 1) + " km east-west by " + fmt(northM / 1000.0, 1) +
                                      " km north-south; the planner's flat local frame and a multi-copter's range stop at " +
                                      fmt(kMaxBoxSideM / 1000.0, 0) + " km a side.",
                    "draw the box around the area to fly (are the corners in degrees, in [lat, lon] order?).");
            else if (northM < 1.0 || eastM < 1.0)
                err("/workspace", "the box is " + fmt(eastM) + " m east-west by " + fmt(northM) + " m north-south: too small to fly in.",
                    "make each side at least a few metres.");
            else
                boxSizeOk = true;
        }
        range(m.maxHeightM, 0, kMaxHeightM, "/workspace/max_height_m", "m", true);
        for (auto [v, k] : {std::pair{m.takeoffHeadingDeg, "/takeoff_heading_deg"}, {m.landingHeadingDeg, "/landing_heading_deg"}})
            if (v) range(*v, -kMaxGroundHeadingDeg, kMaxGroundHeadingDeg, k, "degrees");
        if (m.maxHeightM <= m.altitudeBandM.maxM)
            err("/workspace/max_height_m", "the box is " + fmt(m.maxHeightM) + " m high, not above the altitude band's top (" +
                                              fmt(m.altitudeBandM.maxM) + " m).", "raise the box height or lower the band.");
        if (boxOk && !inBox(m.takeoff))
            err("/takeoff", "take-off is outside the workspace box.", "move it inside the box or enlarge the box.");
        if (boxOk && !inBox(m.landing))
            err("/landing", "landing is outside the workspace box.", "move it inside the box or enlarge the box.");
        // Without a box, a place not given yet is still said (a new mission lists all it lacks, not only the box).
        if (!boxOk && isUnsetPlace(m.takeoff)) err("/takeoff", "the take-off is not set.", "give its [lat, lon].");
        if (!boxOk && isUnsetPlace(m.landing)) err("/landing", "the landing is not set.", "give its [lat, lon].");
        band(m.altitudeBandM, "altitude_above_terrain_m", true);
        band(m.inspectionBandM, "inspection_distance_m", false);
        for (auto [b, k] : {std::pair{&m.altitudeBandM, "/altitude_above_terrain_m"}, {&m.inspectionBandM, "/inspection_distance_m"}}) {
            if (b->minM >= 0) range(b->minM, 0, kMaxHeightM, std::string(k) + "/min", "m");  // below 0 band() said why
            if (b->maxM >= 0) range(b->maxM, 0, kMaxHeightM, std::string(k) + "/max", "m");
        }
        if (m.waypoints < kMinWaypoints) err("/waypoints", "needs at least 1 free waypoint, got " + std::to_string(m.waypoints) + ".", "use e.g. 10.");
        if (m.waypoints > kMaxWaypoints)
            err("/waypoints", std::to_string(m.waypoints) + " free waypoints is more than an autopilot mission should carry.",
                "use " + std::to_string(kMaxWaypoints) + " or fewer.");
        if (m.optimizer.particles < kMinParticles) err("/optimizer/particles", "a swarm needs at least 2 particles.", "use e.g. 100.");
        else range(m.optimizer.particles, kMinParticles, kMaxParticles, "/optimizer/particles", "particles");
        if (m.optimizer.iterations < kMinIterations) err("/optimizer/iterations", "needs at least 1 iteration.", "use e.g. 100.");
        else range(m.optimizer.iterations, kMinIterations, kMaxIterations, "/optimizer/iterations", "iterations");
        if (m.optimizer.threads > kMaxThreads) range(m.optimizer.threads, 0, kMaxThreads, "/optimizer/threads", "threads");
        if (m.optimizer.particles >= 2 && m.optimizer.iterations >= 1 && m.optimizer.particles <= kMaxParticles &&
            m.optimizer.iterations <= kMaxIterations) {
            std::string why;
            if (!makeOptimizer(m.optimizer.algorithm, m.optimizer.particles, m.optimizer.iterations, m.optimizer.paramsJson, &why))
                err(why.rfind("unknown algorithm", 0) == 0 ? "/optimizer/algorithm" : "/optimizer/params", why + ".",
                    "see docs/planner.md for the algorithms and their parameters.");
        }
        validateFlight(m.flight, [this](const std::string& f, const std::string& msg, const std::string& fix) { err(f, msg, fix); });
        if (m.optimizer.threads < 0) err("/optimizer/threads", "thread count must be >= 0.", "use 0 for all cores.");
        const CostWeights& w = m.weights;
        for (auto [v, k] : {std::pair{w.range, "range"}, {w.safe, "safe"}, {w.alt, "alt"}, {w.mission, "mission"}, {w.turn, "turn"},
                            {w.unsafePenalty, "unsafe_penalty"}, {w.safetyMarginM, "safety_margin_m"}})
            if (v < 0) err(std::string("/cost_weights/") + k, "must be >= 0, got " + fmt(v) + ".", "use a non-negative value.");
            else range(v, 0, std::string(k) == "unsafe_penalty" ? kMaxPenalty : std::string(k) == "safety_margin_m" ? kMaxSafeRadiusM : kMaxWeight,
                       std::string("/cost_weights/") + k, std::string(k) == "safety_margin_m" ? "m" : "");
        terrainRanges();
        if (m.reference)
            // 0 is "not given" (a scene may give one of the three); the report divides by formation_disc_m.
            for (auto [v, k] : {std::pair{m.reference->straightM, "straight_m"}, {m.reference->uavDiscM, "uav_disc_m"},
                                {m.reference->formationDiscM, "formation_disc_m"}})
                if (v != 0.0) range(v, kMinReferenceM, kMaxReferenceM, std::string("/reference/") + k, "m");

        for (size_t i = 0; i < m.obstacles.size(); ++i) {
            const auto& o = m.obstacles[i];
            const std::string p = "/obstacles/" + std::to_string(i);
            latLon(o.center, p);
            if (o.radiusM <= 0) err(p + "/radius_m", "radius must be > 0, got " + fmt(o.radiusM) + " m.", "give the obstacle's radius in metres.");
            else range(o.radiusM, 0, kMaxObstacleRadiusM, p + "/radius_m", "m", true);
            if (o.heightM <= 0) err(p + "/height_m", "height must be > 0, got " + fmt(o.heightM) + " m.", "give its height above ground in metres.");
            else range(o.heightM, 0, kMaxObstacleHeightM, p + "/height_m", "m", true);
            if (o.danger <= 0) err(p + "/danger", "danger level must be > 0, got " + fmt(o.danger) + ".", "use 1 for an ordinary obstacle, more for worse.");
            else range(o.danger, 0, kMaxDanger, p + "/danger", "", true);
            if (boxOk && boxSizeOk && onEarth(o.center) && !inBox(o.center)) outsideTheBox(o, i, p);
        }

        if (m.drones.empty()) {
            err(m.fromScene ? "/formation_offsets_m" : "/formation/drones", "the formation has no drones.", "add at least one drone.");
            return;
        }
        std::map<std::string, size_t> byFile;
        for (size_t i = 0; i < m.drones.size(); ++i) {
            const DroneSpec& dr = m.drones[i];
            if (dr.safeRadiusM <= 0)
                err(dronePath(i, "safe_radius_m"), "safe radius must be > 0, got " + fmt(dr.safeRadiusM) + " m.", "use e.g. 0.5.");
            else range(dr.safeRadiusM, 0, kMaxSafeRadiusM, dronePath(i, "safe_radius_m"), "m", true);
            for (int c = 0; c < 3; ++c)
                range(dr.offsetM[c], -kMaxOffsetM, kMaxOffsetM, dronePath(i, "offset_m") + "/" + std::to_string(c), "m");
            // Each drone's files are named after it: two names that give one file name would overwrite each other.
            const auto [it, fresh] = byFile.emplace(fileKey(dr.name), i);
            if (!fresh)
                err(dronePath(i, "name"), "drones \"" + shortQuote(m.drones[it->second].name) + "\" and \"" + shortQuote(dr.name) +
                                              "\" would both be written to " + droneFileStem(m.drones[it->second].name) + ".waypoints" +
                                              " (file names keep letters, digits, - and _, and a card may ignore case).",
                    "give the drones names that differ in their letters or digits, e.g. UAV1, UAV2.");
        }
        for (size_t i = 0; i < m.drones.size(); ++i)
            for (size_t j = i + 1; j < m.drones.size(); ++j) {
                const double gap = (m.drones[i].offsetM - m.drones[j].offsetM).norm();
                const double need = m.drones[i].safeRadiusM + m.drones[j].safeRadiusM;
                if (gap < need)
                    err(dronePath(j, "offset_m"), shortQuote(m.drones[i].name) + " and " + shortQuote(m.drones[j].name) + " are " + fmt(gap) +
                                                      " m apart, closer than their safe radii allow (" + fmt(need) + " m): they collide.",
                        "move their offsets at least " + fmt(need) + " m apart.");
            }
        // Where the formation stands at take-off and landing needs only the box and the places to be readable;
        // it is checked whatever else is wrong, so every problem shows at once (not one stage after another). A box
        // of the wrong size is fatal to it: its local frame (and a DEM resampled into it) means nothing.
        if (boxOk && boxSizeOk && placesOk()) geometry();
    }

    void terrainRanges() {
        const TerrainSpec& t = m.terrain;
        range(t.datumAmslM, kMinGroundM, kMaxGroundM, "/terrain/datum_amsl_m", "m");
        range(t.geoidUndulationM, -kMaxGeoidUndulationM, kMaxGeoidUndulationM, "/terrain/geoid_undulation_m", "m");
        switch (t.kind) {
        case TerrainSpec::Kind::Flat: range(t.flatElevationM, kMinGroundM, kMaxGroundM, "/terrain/elevation_m", "m"); break;
        case TerrainSpec::Kind::SlopeHill: {
            const SlopeHillParams& s = t.slopeHill;
            range(s.baseM, kMinGroundM, kMaxGroundM, "/terrain/base_m", "m");
            range(s.slopeEast, -10, 10, "/terrain/slope_east", "m per m");
            range(s.slopeNorth, -10, 10, "/terrain/slope_north", "m per m");
            range(s.hillM, -kMaxGroundM, kMaxGroundM, "/terrain/hill_m", "m");
            range(s.hillEastM, -10 * kMaxBoxSideM, 10 * kMaxBoxSideM, "/terrain/hill_e", "m");
            range(s.hillNorthM, -10 * kMaxBoxSideM, 10 * kMaxBoxSideM, "/terrain/hill_n", "m");
            if (s.hillSigmaM <= 0) err("/terrain/hill_sigma_m", "the hill's width must be > 0.", "give sigma in metres, e.g. 10.");
            else range(s.hillSigmaM, 0, 10 * kMaxBoxSideM, "/terrain/hill_sigma_m", "m", true);
            break;
        }
        case TerrainSpec::Kind::Grid: {
            const HeightGrid& g = t.grid;
            range(g.originEastM, -10 * kMaxBoxSideM, 10 * kMaxBoxSideM, "/terrain/origin_east_m", "m");
            range(g.originNorthM, -10 * kMaxBoxSideM, 10 * kMaxBoxSideM, "/terrain/origin_north_m", "m");
            range(g.spacingM, 0.01, 10 * kMaxBoxSideM, "/terrain/spacing_m", "m");
            for (size_t i = 0; i < g.heightsM.size(); ++i)
                if (!range(g.heightsM[i], kMinGroundM, kMaxGroundM, "/terrain/heights_m/" + std::to_string(i), "m")) break;
            break;
        }
        case TerrainSpec::Kind::Dem: break;  // the DEM's heights are checked when it is read
        }
    }

    static bool usableRadius(double r) { return r > 0 && r <= kMaxObstacleRadiusM; }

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
            if (!inBox(isTakeoff ? m.takeoff : m.landing)) continue;  // said already; its drones' spots would repeat it
            for (size_t k = 0; k < ws->obstacles.size(); ++k) {
                const Obstacle& o = ws->obstacles[k];
                if (!usableRadius(o.radiusM)) continue;  // its radius was refused already: nothing more to say from it
                const double dist = (s.centroid - o.centerM).norm();
                if (dist < o.radiusM)
                    err(s.field, std::string(isTakeoff ? "take-off" : "landing") + " is inside " + quoted(m.obstacles[k], k, true) +
                                     " (" + fmt(dist) + " m from its centre, radius " + fmt(o.radiusM) + " m).",
                        "move it at least " + fmt(o.radiusM + ws->formationRadiusM + ws->largestSafeRadiusM) + " m from the obstacle's centre.");
            }
            for (size_t i = 0; i < ws->drones.size(); ++i) {
                const auto& dr = ws->drones[i];
                const Eigen::Vector3d off = rotateOffset(dr.offsetM, ws->turnWithHeading ? s.heading : 0.0);
                const Eigen::Vector2d spot = s.centroid + off.head<2>();
                if (spot.x() < ws->boxMinM.x() || spot.y() < ws->boxMinM.y() || spot.x() > ws->boxMaxM.x() || spot.y() > ws->boxMaxM.y()) {
                    // Say which way and how far: the formation's shape is fixed, its place is not.
                    std::string move;
                    auto add = [&](double by, const char* dir) {
                        if (by > 0) move += (move.empty() ? "" : " and ") + fmt(by) + " m " + dir;
                    };
                    add(ws->boxMinM.x() - spot.x(), "east");
                    add(spot.x() - ws->boxMaxM.x(), "west");
                    add(ws->boxMinM.y() - spot.y(), "north");
                    add(spot.y() - ws->boxMaxM.y(), "south");
                    const std::string what = isTakeoff ? "take-off" : "landing";
                    err(s.field, dr.name + "'s " + what + " spot (" + fmt(spot.x()) + " m E, " + fmt(spot.y()) +
                                     " m N) is outside the workspace box.",
                        "move the " + what + " at least " + move + ", or set " + (isTakeoff ? "takeoff_heading_deg" : "landing_heading_deg") +
                            " so every drone stands inside the box.");
                }
                for (size_t k = 0; k < ws->obstacles.size(); ++k) {
                    const Obstacle& o = ws->obstacles[k];
                    if (!usableRadius(o.radiusM)) continue;
                    const double clearance = (spot - o.centerM).norm() - o.radiusM - dr.safeRadiusM;
                    if (clearance < 0)
                        err(s.field, dr.name + "'s " + (isTakeoff ? "take-off" : "landing") + " spot is inside " +
                                         quoted(m.obstacles[k], k, true) + " (short of its safe radius by " + fmt(-clearance) + " m).",
                            "move the " + std::string(isTakeoff ? "take-off" : "landing") + " so every drone stands clear.");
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
