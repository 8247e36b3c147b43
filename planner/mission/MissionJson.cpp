#include "mission/MissionJson.h"

#include "io/AtomicFile.h"
#include "mission/JsonFields.h"
#include "mission/Validation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fp {

using nlohmann::json;

std::string obstacleName(const ObstacleSpec& o, size_t index) {
    return o.name.empty() ? "obstacle " + std::to_string(index + 1) : o.name;
}

std::vector<DroneSpec> paperTriangle(double safeRadiusM) {
    return {{"UAV1", {0, 2, 0}, safeRadiusM}, {"UAV2", {-2, -1, 0}, safeRadiusM}, {"UAV3", {2, -1, 0}, safeRadiusM}};
}

namespace {

void readWorkspace(JsonFields& f, const json& root, Mission& m) {
    const json* ws = f.object(root, "", "workspace", true);
    if (!ws) return;
    m.workspaceSw = f.latLonArray(*ws, "/workspace", "sw", true);
    m.workspaceNe = f.latLonArray(*ws, "/workspace", "ne", true);
    m.maxHeightM = f.number(*ws, "/workspace", "max_height_m", m.maxHeightM, false, "give the box's height in metres, e.g. 30.");
    f.warnUnknown(*ws, "/workspace", {"sw", "ne", "max_height_m"});
}

void readBand(JsonFields& f, const json& root, const char* key, BandM& band) {
    const json* b = f.object(root, "", key, false);
    if (!b) return;
    const std::string p = std::string("/") + key;
    band.minM = f.number(*b, p, "min", band.minM, true, "give the band's lower edge in metres.");
    band.maxM = f.number(*b, p, "max", band.maxM, true, "give the band's upper edge in metres.");
    f.warnUnknown(*b, p, {"min", "max"});
}

void readObstacles(JsonFields& f, const json& root, Mission& m) {
    const json* arr = f.array(root, "", "obstacles", false);
    if (!arr) return;
    for (size_t i = 0; i < arr->size(); ++i) {
        const json& o = (*arr)[i];
        const std::string p = JsonFields::child("/obstacles", i);
        if (!o.is_object()) {
            f.error(p, "expected an obstacle object, found " + std::string(o.type_name()) + ".",
                    "write {\"lat\": .., \"lon\": .., \"radius_m\": .., \"height_m\": ..}.");
            continue;
        }
        ObstacleSpec ob;
        ob.name = f.string(o, p, "name", "", false);
        ob.kind = f.string(o, p, "kind", "tree", false);
        ob.center.latDeg = f.number(o, p, "lat", 0.0, true, "give the centre's latitude in degrees.");
        ob.center.lonDeg = f.number(o, p, "lon", 0.0, true, "give the centre's longitude in degrees.");
        ob.radiusM = f.number(o, p, "radius_m", ob.radiusM, true, "give the radius in metres.");
        ob.heightM = f.number(o, p, "height_m", ob.heightM, true, "give the height above ground in metres.");
        ob.danger = f.number(o, p, "danger", ob.danger, false, "give a danger level > 0 (1 is ordinary).");
        ob.inspect = f.boolean(o, p, "inspect", ob.kind == "tree");
        if (ob.name.empty()) ob.name = ob.kind + " " + std::to_string(i + 1);
        f.warnUnknown(o, p, {"name", "kind", "lat", "lon", "radius_m", "height_m", "danger", "inspect"});
        m.obstacles.push_back(ob);
    }
}

void readTerrain(JsonFields& f, const json& root, Mission& m) {
    const json* t = f.object(root, "", "terrain", false);
    if (!t) return;
    const std::string p = "/terrain";
    const std::string kind = f.string(*t, p, "kind", "flat", true);
    TerrainSpec& ts = m.terrain;
    ts.datumAmslM = f.number(*t, p, "datum_amsl_m", 0.0, false, "give the terrain datum's height above mean sea level in metres.");
    ts.verticalDatum = f.string(*t, p, "vertical_datum", "amsl", false);
    ts.datumStated = t->contains("datum_amsl_m") || t->contains("vertical_datum");
    ts.geoidUndulationM = f.number(*t, p, "geoid_undulation_m", 0.0, false, "give the geoid's height above the WGS 84 ellipsoid at the site, in metres.");
    if (ts.verticalDatum != "amsl" && ts.verticalDatum != "egm96" && ts.verticalDatum != "ellipsoid")
        f.error(p + "/vertical_datum", "unknown vertical datum \"" + shortQuote(ts.verticalDatum) + "\".", "use amsl, egm96 (SRTM) or ellipsoid.");
    if (ts.verticalDatum == "ellipsoid" && !t->contains("geoid_undulation_m"))
        f.error(p + "/geoid_undulation_m", "ellipsoidal heights need the geoid undulation to give altitudes above sea level.",
                "add \"geoid_undulation_m\": N, the EGM96 geoid height at the site (e.g. from GeographicLib's GeoidEval).");
    if (kind == "flat") {
        ts.kind = TerrainSpec::Kind::Flat;
        ts.flatElevationM = f.number(*t, p, "elevation_m", 0.0, false, "give the ground height in metres.");
        f.warnUnknown(*t, p, {"kind", "elevation_m", "datum_amsl_m", "vertical_datum", "geoid_undulation_m"});
    } else if (kind == "slope+hill") {
        ts.kind = TerrainSpec::Kind::SlopeHill;
        SlopeHillParams& s = ts.slopeHill;
        const std::string fix = "give a number (see the terrain formula in docs/mission-format.md).";
        s.baseM = f.number(*t, p, "base_m", 0.0, false, fix);
        s.slopeEast = f.number(*t, p, "slope_east", 0.0, false, fix);
        s.slopeNorth = f.number(*t, p, "slope_north", 0.0, false, fix);
        s.hillM = f.number(*t, p, "hill_m", 0.0, false, fix);
        s.hillEastM = f.number(*t, p, "hill_e", 0.0, false, fix);
        s.hillNorthM = f.number(*t, p, "hill_n", 0.0, false, fix);
        s.hillSigmaM = f.number(*t, p, "hill_sigma_m", 1.0, false, fix);
        f.warnUnknown(*t, p, {"kind", "base_m", "slope_east", "slope_north", "hill_m", "hill_e", "hill_n", "hill_sigma_m", "datum_amsl_m", "vertical_datum", "geoid_undulation_m"});
    } else if (kind == "grid") {
        ts.kind = TerrainSpec::Kind::Grid;
        HeightGrid& g = ts.grid;
        g.originEastM = f.number(*t, p, "origin_east_m", 0.0, false, "give metres east of the workspace's SW corner.");
        g.originNorthM = f.number(*t, p, "origin_north_m", 0.0, false, "give metres north of the workspace's SW corner.");
        g.spacingM = f.number(*t, p, "spacing_m", 1.0, true, "give the grid spacing in metres.");
        g.cols = f.integer(*t, p, "cols", 0, true, "give the number of columns.");
        g.rows = f.integer(*t, p, "rows", 0, true, "give the number of rows.");
        if (const json* h = f.array(*t, p, "heights_m", true)) {
            for (size_t i = 0; i < h->size(); ++i) {
                if (!(*h)[i].is_number()) {
                    f.error(JsonFields::child(p + "/heights_m", i), "expected a height in metres.", "write a number.");
                    break;
                }
                g.heightsM.push_back((*h)[i].get<double>());
            }
        }
        f.warnUnknown(*t, p, {"kind", "origin_east_m", "origin_north_m", "spacing_m", "cols", "rows", "heights_m", "datum_amsl_m", "vertical_datum", "geoid_undulation_m"});
    } else if (kind == "dem") {
        ts.kind = TerrainSpec::Kind::Dem;
        ts.demFile = f.string(*t, p, "file", "", true);
        // SRTM tiles are heights above the EGM96 geoid unless the file says otherwise.
        const auto& dem = ts.demFile;
        const bool srtm = dem.size() > 4 && (dem.compare(dem.size() - 4, 4, ".hgt") == 0 || dem.find(".hgt.zip") != std::string::npos);
        if (srtm && !t->contains("vertical_datum")) ts.verticalDatum = "egm96";
        ts.datumStated = ts.datumStated || srtm;
        f.warnUnknown(*t, p, {"kind", "file", "datum_amsl_m", "vertical_datum", "geoid_undulation_m"});
    } else {
        f.error(p + "/kind", "unknown terrain kind \"" + shortQuote(kind) + "\".", "use one of flat, slope+hill, grid, dem.");
    }
}

void readOptimizer(JsonFields& f, const json& root, Mission& m) {
    const json* o = f.object(root, "", "optimizer", false);
    if (!o) return;
    const std::string p = "/optimizer";
    m.optimizer.algorithm = f.string(*o, p, "algorithm", m.optimizer.algorithm, false);
    m.optimizer.particles = f.integer(*o, p, "particles", m.optimizer.particles, false, "give the swarm size, e.g. 100.");
    m.optimizer.iterations = f.integer(*o, p, "iterations", m.optimizer.iterations, false, "give the iteration count, e.g. 100.");
    m.optimizer.threads = f.integer(*o, p, "threads", 0, false, "give a thread count, or 0 for all cores.");
    if (const json* params = f.object(*o, p, "params", false)) m.optimizer.paramsJson = params->dump();
    f.warnUnknown(*o, p, {"algorithm", "particles", "iterations", "threads", "params"});
}

void readFlight(JsonFields& f, const json& root, Mission& m) {
    const json* o = f.object(root, "", "flight", false);
    if (!o) return;
    const std::string p = "/flight";
    FlightSpec& s = m.flight;
    VehicleParams& v = s.vehicle;
    const std::string mps = "give metres per second > 0.";
    s.cruiseSpeedMps = f.number(*o, p, "cruise_speed_mps", s.cruiseSpeedMps, false, mps);
    s.maxHeadingChangeDeg = f.number(*o, p, "max_heading_change_deg", s.maxHeadingChangeDeg, false, "give degrees, 1 to 180.");
    s.separationMarginM = f.number(*o, p, "separation_margin_m", s.separationMarginM, false, "give metres >= 0.");
    s.enduranceS = f.optionalNumber(*o, p, "endurance_s", "give the seconds a drone flies on a charge, e.g. 900.");
    s.batteryReservePct = f.number(*o, p, "battery_reserve_pct", s.batteryReservePct, false, "give the percentage kept in reserve, e.g. 20.");
    // The earlier names of some autopilot parameters, in SI units (still read; written as vehicle_params).
    v.wpnavSpeedMps = f.number(*o, p, "max_speed_mps", v.wpnavSpeedMps, false, mps);
    v.wpnavSpeedUpMps = f.number(*o, p, "climb_speed_mps", v.wpnavSpeedUpMps, false, mps);
    v.wpnavSpeedDnMps = f.number(*o, p, "descent_speed_mps", v.wpnavSpeedDnMps, false, mps);
    v.wpnavAccelMps2 = f.number(*o, p, "accel_mps2", v.wpnavAccelMps2, false, "give metres per second squared > 0.");
    v.wpnavAccelZMps2 = f.number(*o, p, "accel_z_mps2", v.wpnavAccelZMps2, false, "give metres per second squared > 0.");
    v.landSpeedMps = f.number(*o, p, "land_speed_mps", v.landSpeedMps, false, mps);
    v.wpnavRadiusM = f.number(*o, p, "waypoint_radius_m", v.wpnavRadiusM, false, "give metres > 0.");
    // ArduPilot's own names and units, as a Mission Planner .param file has them (WPNAV_SPEED in cm/s, ...).
    // vehicle_params_file: the values came from an operator's .param file (so a parameter it lacks is named in the
    // verdict); without it they are the mission's own, the rest ArduCopter's defaults.
    const std::string paramsFile = f.string(*o, p, "vehicle_params_file", "", false);
    if (const json* params = f.object(*o, p, "vehicle_params", false)) {
        const std::string pp = p + "/vehicle_params";
        std::vector<const char*> known;
        for (const VehicleParamInfo& info : vehicleParamTable()) {
            known.push_back(info.name);
            if (!params->contains(info.name)) continue;
            const double fileValue = f.number(*params, pp, info.name, v.*info.member / info.fileToSi, false,
                                              std::string("give the parameter's value as ArduPilot stores it (") + info.meaning + ").");
            v.*info.member = fileValue * info.fileToSi;
            if (!paramsFile.empty()) v.fromFile.push_back(info.name);
        }
        f.warnUnknown(*params, pp, known);
        if (!v.fromFile.empty()) v.fromFileName = paramsFile;
    }
    f.warnUnknown(*o, p, {"cruise_speed_mps", "max_speed_mps", "climb_speed_mps", "descent_speed_mps", "accel_mps2", "accel_z_mps2",
                          "land_speed_mps", "waypoint_radius_m", "max_heading_change_deg", "separation_margin_m", "vehicle_params", "vehicle_params_file",
                          "endurance_s", "battery_reserve_pct"});
}

void readReference(JsonFields& f, const json& root, Mission& m) {
    const json* r = f.object(root, "", "reference", false);
    if (!r) return;
    ReferenceLengths ref;
    ref.straightM = f.number(*r, "/reference", "straight_m", 0.0, false, "give metres.");
    ref.uavDiscM = f.number(*r, "/reference", "uav_disc_m", 0.0, false, "give metres.");
    ref.formationDiscM = f.number(*r, "/reference", "formation_disc_m", 0.0, false, "give metres.");
    m.reference = ref;
}

// "plan": {"edited_by_hand": true, "centroid": [[lat, lon, height_m], ...]}: take-off to landing, at least two.
void readPlan(JsonFields& f, const json& root, Mission& m) {
    const json* o = f.object(root, "", "plan", false);
    if (!o) return;
    const std::string p = "/plan";
    SavedPlan plan;
    plan.editedByHand = f.boolean(*o, p, "edited_by_hand", false);
    const json* c = f.array(*o, p, "centroid", true);
    f.warnUnknown(*o, p, {"edited_by_hand", "centroid"});
    if (!c) return;
    for (size_t i = 0; i < c->size(); ++i) {
        const json& v = (*c)[i];
        const std::string at = p + "/centroid/" + std::to_string(i);
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number() ||
            !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>()) || !std::isfinite(v[2].get<double>())) {
            f.error(at, "expected [latitude, longitude, height_m], three finite numbers.", "write e.g. [12.2331, 109.1145, 4.5], or delete \"plan\" to plan again.");
            return;
        }
        const double lat = v[0].get<double>(), lon = v[1].get<double>();
        if (!(std::abs(lat) <= 90.0 && std::abs(lon) <= 180.0)) {
            f.error(at, "the latitude or longitude is out of range.", "give degrees within +-90 and +-180, or delete \"plan\" to plan again.");
            return;
        }
        plan.centroid.push_back({lat, lon});
        plan.heightsM.push_back(v[2].get<double>());
    }
    if (plan.centroid.size() < 2) {
        f.error(p + "/centroid", "a plan needs at least its take-off and landing points.", "delete \"plan\" to plan again.");
        return;
    }
    m.plan = std::move(plan);
}

void readImagery(JsonFields& f, const json& root, Mission& m) {
    const json* i = f.object(root, "", "imagery", false);
    if (!i) return;
    m.imageryFile = f.string(*i, "/imagery", "file", "", true);
    f.warnUnknown(*i, "/imagery", {"file"});
}

void readOwnFormation(JsonFields& f, const json& root, Mission& m) {
    const json* fm = f.object(root, "", "formation", true);
    if (!fm) return;
    m.turnWithHeading = f.boolean(*fm, "/formation", "turn_with_heading", true);
    m.heightsFollowTerrain = f.boolean(*fm, "/formation", "heights_follow_terrain", true);
    const json* drones = f.array(*fm, "/formation", "drones", true);
    f.warnUnknown(*fm, "/formation", {"turn_with_heading", "heights_follow_terrain", "drones"});
    if (!drones) return;
    for (size_t i = 0; i < drones->size(); ++i) {
        const json& d = (*drones)[i];
        const std::string p = JsonFields::child("/formation/drones", i);
        if (!d.is_object()) {
            f.error(p, "expected a drone object.", "write {\"name\": .., \"offset_m\": [r, f, u], \"safe_radius_m\": ..}.");
            continue;
        }
        DroneSpec ds;
        ds.name = f.string(d, p, "name", "UAV" + std::to_string(i + 1), false);
        if (auto it = d.find("offset_m"); it != d.end()) {
            double v[3];
            if (f.vector3(*it, p + "/offset_m", v)) ds.offsetM = {v[0], v[1], v[2]};
        } else {
            f.error(p + "/offset_m", "missing the drone's offset.", "add \"offset_m\": [right, forward, up] in metres.");
        }
        ds.safeRadiusM = f.number(d, p, "safe_radius_m", ds.safeRadiusM, false, "give the drone's safe radius in metres.");
        f.warnUnknown(d, p, {"name", "offset_m", "safe_radius_m"});
        m.drones.push_back(ds);
    }
}

void readSceneFormation(JsonFields& f, const json& root, Mission& m) {
    const double safe = f.number(root, "", "uav_safe_radius_m", 0.5, false, "give the drones' safe radius in metres.");
    m.turnWithHeading = true;
    const json* offs = f.array(root, "", "formation_offsets_m", true);
    if (!offs) return;
    for (size_t i = 0; i < offs->size(); ++i) {
        double v[3];
        if (f.vector3((*offs)[i], JsonFields::child("/formation_offsets_m", i), v))
            m.drones.push_back({"UAV" + std::to_string(i + 1), {v[0], v[1], v[2]}, safe});
    }
}

} // namespace

MissionLoad loadMissionText(const std::string& text, const std::string& fileLabel, const std::string& baseDir) {
    MissionLoad out;
    out.mission.sourcePath = fileLabel;
    out.mission.baseDir = baseDir;
    auto doc = parseJsonText(text, fileLabel, out.diagnostics);
    if (!doc) return out;
    const json& root = *doc;
    JsonFields f(fileLabel, out.diagnostics);
    if (!root.is_object()) {
        f.error("", std::string("expected a JSON object at the top, found ") + root.type_name() + ".",
                "start from maps/orchard.mission.json.");
        return out;
    }
    const std::string format = f.string(root, "", "format", "", true);
    Mission& m = out.mission;
    if (format == kSceneFormat) {
        m.fromScene = true;
    } else if (format != kMissionFormat) {
        // A missing or mistyped format was reported by string(); an empty or unknown one is reported here.
        if (!out.diagnostics.hasErrors())
            f.error("/format", format.empty() ? std::string("the format is empty.") : "unknown format \"" + shortQuote(format) + "\".",
                    std::string("use \"") + kMissionFormat + "\" (or \"" + kSceneFormat + "\" for a benchmark scene).");
        return out;
    }
    m.name = f.string(root, "", "name", "", false);
    m.description = f.string(root, "", "description", "", false);
    readWorkspace(f, root, m);
    m.takeoff = f.latLonArray(root, "", "takeoff", true);
    m.landing = f.latLonArray(root, "", "landing", true);
    readObstacles(f, root, m);
    readBand(f, root, "altitude_above_terrain_m", m.altitudeBandM);
    readBand(f, root, "inspection_distance_m", m.inspectionBandM);
    readTerrain(f, root, m);
    readOptimizer(f, root, m);
    readFlight(f, root, m);
    readReference(f, root, m);
    readImagery(f, root, m);
    if (!m.fromScene) readPlan(f, root, m);
    if (m.fromScene) {
        readSceneFormation(f, root, m);
        f.warnUnknown(root, "", {"format", "name", "description", "workspace", "takeoff", "landing", "formation_offsets_m",
                                 "offsets_frame", "uav_safe_radius_m", "altitude_above_terrain_m", "inspection_distance_m",
                                 "terrain", "optimizer", "flight", "obstacles", "reference"});
    } else {
        m.takeoffHeadingDeg = f.optionalNumber(root, "", "takeoff_heading_deg", "give degrees clockwise from north.");
        m.landingHeadingDeg = f.optionalNumber(root, "", "landing_heading_deg", "give degrees clockwise from north.");
        m.siteElevationAmslM = f.optionalNumber(root, "", "site_elevation_amsl_m", "give the ground's height above mean sea level at take-off, in metres.");
        if (m.siteElevationAmslM && !(*m.siteElevationAmslM > -500.0 && *m.siteElevationAmslM < 9000.0))
            f.error("/site_elevation_amsl_m", "is not a height of ground on Earth.", "give metres above mean sea level, between -500 and 9000.");
        else if (m.siteElevationAmslM && m.terrain.datumStated)
            f.error("/site_elevation_amsl_m", "the terrain already states its datum (terrain.datum_amsl_m, terrain.vertical_datum or an SRTM tile).",
                    "give one of the two: the site's elevation, or the terrain's datum.");
        readOwnFormation(f, root, m);
        if (const json* w = f.object(root, "", "cost_weights", false)) {
            const std::string p = "/cost_weights";
            const std::string fix = "give a weight >= 0.";
            m.weights.range = f.number(*w, p, "range", m.weights.range, false, fix);
            m.weights.safe = f.number(*w, p, "safe", m.weights.safe, false, fix);
            m.weights.alt = f.number(*w, p, "alt", m.weights.alt, false, fix);
            m.weights.mission = f.number(*w, p, "mission", m.weights.mission, false, fix);
            m.weights.turn = f.number(*w, p, "turn", m.weights.turn, false, "give a weight per degree of turn >= 0 (0: off).");
            m.weights.unsafePenalty = f.number(*w, p, "unsafe_penalty", m.weights.unsafePenalty, false, fix);
            m.weights.safetyMarginM = f.number(*w, p, "safety_margin_m", m.weights.safetyMarginM, false, "give metres >= 0.");
            const std::string band = f.string(*w, p, "altitude_band", "constraint", false);
            if (band == "constraint" || band == "soft") m.weights.altitudeBandIsConstraint = band == "constraint";
            else f.error(p + "/altitude_band", "unknown reading \"" + band + "\" of the altitude band.",
                         "use \"constraint\" (a plan outside the band loses to any inside it) or \"soft\" (the paper: a penalty only).");
            f.warnUnknown(*w, p, {"range", "safe", "alt", "mission", "turn", "unsafe_penalty", "safety_margin_m", "altitude_band"});
        }
        m.waypoints = f.integer(root, "", "waypoints", m.waypoints, false, "give the number of free waypoints, e.g. 10.");
        m.seedRoute = f.boolean(root, "", "seed_route", m.seedRoute);
        // 0 .. 2^53 - 1, as the CLI's --seed: the largest whole number every JSON reader holds exactly (a double).
        // An integer is compared as one, so 2^53 + 1 is not rounded to 2^53 and taken.
        const auto seedIt = root.is_object() ? root.find("seed") : root.end();
        if (seedIt == root.end() || !seedIt->is_number()) {
            f.number(root, "", "seed", 1.0, false, "give a whole number from 0 to " + std::to_string(kMaxSeed) + ".");  // names a wrong type
        } else {
            const json& v = *seedIt;
            const double asDouble = v.get<double>();
            const bool inRange = v.is_number_unsigned() ? v.get<std::uint64_t>() <= kMaxSeed
                                 : v.is_number_integer() ? false  // negative
                                                         : asDouble >= 0 && asDouble == std::floor(asDouble) && asDouble <= double(kMaxSeed);
            if (!inRange)
                f.error("/seed", "the seed " + shortQuote(v.dump()) + " is not a whole number from 0 to " + std::to_string(kMaxSeed) + " (2^53 - 1).",
                        "write e.g. 1.");
            else
                m.seed = v.is_number_unsigned() ? v.get<std::uint64_t>() : static_cast<std::uint64_t>(asDouble);
        }
        f.warnUnknown(root, "", {"format", "name", "description", "workspace", "takeoff", "landing", "takeoff_heading_deg",
                                 "landing_heading_deg", "site_elevation_amsl_m", "obstacles", "formation", "altitude_above_terrain_m",
                                 "inspection_distance_m", "terrain", "cost_weights", "optimizer", "flight", "waypoints", "seed_route",
                                 "seed", "reference", "imagery", "plan"});
    }
    auto resolve = [&](std::string& file) {
        if (!file.empty() && !baseDir.empty() && std::filesystem::path(file).is_relative() && file.rfind("/vsi", 0) != 0)
            file = (std::filesystem::path(baseDir) / file).string();
    };
    resolve(m.terrain.demFile);
    resolve(m.imageryFile);
    if (out.diagnostics.hasErrors()) return out;
    out.parsed = true;
    validateMission(m, fileLabel, out.diagnostics);
    out.ok = !out.diagnostics.hasErrors();
    return out;
}

MissionLoad loadMissionFile(const std::string& path) {
    // A DEM or imagery path is relative to the mission file's folder, so a mission and its maps travel together;
    // resolved before validation, which opens the DEM.
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        MissionLoad out;
        std::error_code ec;
        const bool exists = std::filesystem::exists(path, ec);
        out.diagnostics.error(path, "", exists ? "cannot be read." : "no such file.",
                              exists ? "check its permissions." : "check the path; the sample mission is maps/orchard.mission.json.");
        return out;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    MissionLoad out = loadMissionText(ss.str(), path, std::filesystem::path(path).parent_path().string());
    return out;
}

namespace {
// A map file's path as written into a mission saved in saveDir: relative when it lies beside or below it.
std::string relativeTo(const std::string& file, const std::string& saveDir) {
    if (file.empty() || saveDir.empty() || file.rfind("/vsi", 0) == 0) return file;
    std::error_code ec;
    const auto rel = std::filesystem::relative(std::filesystem::absolute(file, ec), std::filesystem::absolute(saveDir, ec), ec);
    if (ec || rel.empty() || rel.native().rfind("..", 0) == 0) return file;
    return rel.string();
}
} // namespace

std::string missionToJsonText(const Mission& m, const std::string& saveDir) {
    using nlohmann::ordered_json;
    ordered_json root;
    root["format"] = kMissionFormat;
    root["name"] = m.name;
    if (!m.description.empty()) root["description"] = m.description;
    root["workspace"] = {{"sw", {m.workspaceSw.latDeg, m.workspaceSw.lonDeg}},
                         {"ne", {m.workspaceNe.latDeg, m.workspaceNe.lonDeg}},
                         {"max_height_m", m.maxHeightM}};
    if (!m.imageryFile.empty()) root["imagery"] = {{"file", relativeTo(m.imageryFile, saveDir)}};
    root["takeoff"] = {m.takeoff.latDeg, m.takeoff.lonDeg};
    root["landing"] = {m.landing.latDeg, m.landing.lonDeg};
    if (m.takeoffHeadingDeg) root["takeoff_heading_deg"] = *m.takeoffHeadingDeg;
    if (m.landingHeadingDeg) root["landing_heading_deg"] = *m.landingHeadingDeg;
    if (m.siteElevationAmslM) root["site_elevation_amsl_m"] = *m.siteElevationAmslM;
    ordered_json drones = ordered_json::array();
    for (const auto& d : m.drones)
        drones.push_back({{"name", d.name}, {"offset_m", {d.offsetM.x(), d.offsetM.y(), d.offsetM.z()}}, {"safe_radius_m", d.safeRadiusM}});
    root["formation"] = {{"turn_with_heading", m.turnWithHeading}, {"heights_follow_terrain", m.heightsFollowTerrain}, {"drones", drones}};
    root["altitude_above_terrain_m"] = {{"min", m.altitudeBandM.minM}, {"max", m.altitudeBandM.maxM}};
    root["inspection_distance_m"] = {{"min", m.inspectionBandM.minM}, {"max", m.inspectionBandM.maxM}};
    ordered_json t;
    switch (m.terrain.kind) {
    case TerrainSpec::Kind::Flat: t = {{"kind", "flat"}, {"elevation_m", m.terrain.flatElevationM}}; break;
    case TerrainSpec::Kind::SlopeHill: {
        const auto& s = m.terrain.slopeHill;
        t = {{"kind", "slope+hill"}, {"base_m", s.baseM}, {"slope_east", s.slopeEast}, {"slope_north", s.slopeNorth},
             {"hill_m", s.hillM}, {"hill_e", s.hillEastM}, {"hill_n", s.hillNorthM}, {"hill_sigma_m", s.hillSigmaM}};
        break;
    }
    case TerrainSpec::Kind::Grid: {
        const auto& g = m.terrain.grid;
        t = {{"kind", "grid"}, {"origin_east_m", g.originEastM}, {"origin_north_m", g.originNorthM}, {"spacing_m", g.spacingM},
             {"cols", g.cols}, {"rows", g.rows}, {"heights_m", g.heightsM}};
        break;
    }
    case TerrainSpec::Kind::Dem: t = {{"kind", "dem"}, {"file", relativeTo(m.terrain.demFile, saveDir)}}; break;
    }
    if (m.terrain.datumAmslM != 0.0 || (m.terrain.datumStated && m.terrain.kind != TerrainSpec::Kind::Dem)) t["datum_amsl_m"] = m.terrain.datumAmslM;
    if (m.terrain.verticalDatum != "amsl" || (m.terrain.datumStated && m.terrain.kind == TerrainSpec::Kind::Dem)) t["vertical_datum"] = m.terrain.verticalDatum;
    if (m.terrain.verticalDatum == "ellipsoid") t["geoid_undulation_m"] = m.terrain.geoidUndulationM;
    root["terrain"] = t;
    root["cost_weights"] = {{"range", m.weights.range}, {"safe", m.weights.safe}, {"alt", m.weights.alt},
                            {"mission", m.weights.mission}, {"unsafe_penalty", m.weights.unsafePenalty},
                            {"safety_margin_m", m.weights.safetyMarginM},
                            {"altitude_band", m.weights.altitudeBandIsConstraint ? "constraint" : "soft"}};
    if (m.weights.turn != 0.0) root["cost_weights"]["turn"] = m.weights.turn;  // off: files stay as they were
    ordered_json opt = {{"algorithm", m.optimizer.algorithm}, {"particles", m.optimizer.particles},
                {"iterations", m.optimizer.iterations}, {"threads", m.optimizer.threads}};
    ordered_json params = ordered_json::parse(m.optimizer.paramsJson, nullptr, false);
    if (!params.is_discarded() && params.is_object() && !params.empty()) opt["params"] = params;
    root["optimizer"] = opt;
    const FlightSpec& fs = m.flight;
    ordered_json flight = {{"cruise_speed_mps", fs.cruiseSpeedMps}, {"max_heading_change_deg", fs.maxHeadingChangeDeg},
                           {"separation_margin_m", fs.separationMarginM}};
    if (fs.enduranceS) flight["endurance_s"] = *fs.enduranceS;
    if (fs.enduranceS || fs.batteryReservePct != FlightSpec{}.batteryReservePct) flight["battery_reserve_pct"] = fs.batteryReservePct;
    // The autopilot parameters that differ from ArduCopter's defaults, or that an operator's file gave.
    ordered_json vehicle = ordered_json::object();
    const VehicleParams defaults;
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        const bool given = std::find(fs.vehicle.fromFile.begin(), fs.vehicle.fromFile.end(), info.name) != fs.vehicle.fromFile.end();
        if (given || fs.vehicle.*info.member != defaults.*info.member) vehicle[info.name] = fs.vehicle.*info.member / info.fileToSi;
    }
    if (!vehicle.empty()) flight["vehicle_params"] = vehicle;
    if (!fs.vehicle.fromFile.empty()) flight["vehicle_params_file"] = fs.vehicle.fromFileName.empty() ? std::string("the vehicle's file") : fs.vehicle.fromFileName;
    root["flight"] = flight;
    root["waypoints"] = m.waypoints;
    root["seed_route"] = m.seedRoute;
    root["seed"] = m.seed;
    ordered_json obs = ordered_json::array();
    for (const auto& o : m.obstacles)
        obs.push_back({{"name", o.name}, {"kind", o.kind}, {"lat", o.center.latDeg}, {"lon", o.center.lonDeg},
                       {"radius_m", o.radiusM}, {"height_m", o.heightM}, {"danger", o.danger}, {"inspect", o.inspect}});
    root["obstacles"] = obs;
    if (m.reference)
        root["reference"] = {{"straight_m", m.reference->straightM}, {"uav_disc_m", m.reference->uavDiscM},
                             {"formation_disc_m", m.reference->formationDiscM}};
    if (m.plan) {
        ordered_json points = ordered_json::array();
        for (size_t i = 0; i < m.plan->centroid.size(); ++i)
            points.push_back({m.plan->centroid[i].latDeg, m.plan->centroid[i].lonDeg, i < m.plan->heightsM.size() ? m.plan->heightsM[i] : 0.0});
        root["plan"] = {{"edited_by_hand", m.plan->editedByHand}, {"centroid", points}};
    }
    return root.dump(1) + "\n";
}

bool saveMissionFile(const Mission& mission, const std::string& path, std::string* error) {
    return writeFileAtomically(path, missionToJsonText(mission, std::filesystem::path(path).parent_path().string()), error);
}

} // namespace fp
