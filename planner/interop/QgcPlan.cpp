#include "interop/QgcPlan.h"

#include "mission/JsonFields.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fp {

namespace {
// Degrees to 1e-9 (0.1 mm): enough, and the file reads 12.23315132 rather than 12.233151320000001.
double deg(double v) { return std::round(v * 1e9) / 1e9; }

// QGroundControl's AltitudeMode for a frame: relative 1, absolute 2, terrain frame 4.
int altitudeModeOf(int frame) {
    if (frame == mav::GlobalAbsolute) return 2;
    if (frame == mav::GlobalTerrainAlt) return 4;
    return 1;
}
} // namespace

std::string qgcPlanText(const Workspace& ws, const std::vector<MissionItem>& items, size_t drone, const PlanExportOptions& opt) {
    using nlohmann::ordered_json;
    ordered_json mission;
    mission["version"] = 2;
    mission["firmwareType"] = 3;   // MAV_AUTOPILOT_ARDUPILOTMEGA
    mission["vehicleType"] = 2;    // MAV_TYPE_QUADROTOR
    // Mission Planner reads a .plan into typed classes (ExtLibs/Utilities/MissionFile.cs, class Mission: int
    // cruiseSpeed, int hoverSpeed; Newtonsoft throws on 5.0 or 4.5 and nothing loads): whole metres per second
    // here. These two only feed QGroundControl's time estimates; the speed flown is the DO_CHANGE_SPEED item's,
    // which keeps a fractional cruise speed exactly.
    mission["cruiseSpeed"] = std::max(1L, std::lround(opt.cruiseSpeedMps));
    mission["hoverSpeed"] = std::max(1L, std::lround(opt.hoverSpeedMps));
    mission["globalPlanAltitudeMode"] = items.size() > 1 ? altitudeModeOf(items[1].frame) : 1;
    const MissionItem home = items.empty() ? MissionItem{} : items.front();
    mission["plannedHomePosition"] = {deg(home.latDeg), deg(home.lonDeg), home.altM};
    ordered_json list = ordered_json::array();
    for (size_t i = 1; i < items.size(); ++i) {
        const MissionItem& it = items[i];
        const bool positioned = commandHasPosition(it.command);
        ordered_json j;
        j["type"] = "SimpleItem";
        j["autoContinue"] = it.autoContinue;
        j["command"] = it.command;
        j["doJumpId"] = int(i);
        j["frame"] = it.frame;
        // Numbers only, no null: Mission Planner before its List<double?> params (MissionFile.cs at 403428d6 and
        // 699bcb9b: List<double>) throws on a null. ArduCopter does not read NAV_WAYPOINT's yaw (param 4), and the
        // .waypoints rows carry the same 0.
        j["params"] = {it.param1, it.param2, it.param3, it.param4, deg(it.latDeg), deg(it.lonDeg), it.altM};
        if (positioned) {
            j["Altitude"] = it.altM;
            j["AltitudeMode"] = altitudeModeOf(it.frame);
            j["AMSLAltAboveTerrain"] = nullptr;
        }
        list.push_back(j);
    }
    mission["items"] = list;

    ordered_json polygon = ordered_json::array();
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(ws.boxMinM.x(), ws.boxMinM.y()), Eigen::Vector2d(ws.boxMaxM.x(), ws.boxMinM.y()),
                                     Eigen::Vector2d(ws.boxMaxM.x(), ws.boxMaxM.y()), Eigen::Vector2d(ws.boxMinM.x(), ws.boxMaxM.y())}) {
        const GeoPoint g = ws.frame.toGeo(c);
        polygon.push_back({deg(g.latDeg), deg(g.lonDeg)});
    }
    ordered_json circles = ordered_json::array();
    // The obstacle itself, not grown by the safe radius: a plan keeps only centimetres beyond the grown circle,
    // and GPS noise on a fence that tight would trigger the autopilot's fence action.
    (void)drone;
    auto circle = [&](const Obstacle& o) {
        const GeoPoint g = ws.frame.toGeo(o.centerM);
        circles.push_back({{"circle", {{"center", {deg(g.latDeg), deg(g.lonDeg)}}, {"radius", o.radiusM}}}, {"inclusion", false}, {"version", 1}});
    };
    if (opt.exclusionCircles) {
        for (size_t k : *opt.exclusionCircles)
            if (k < ws.obstacles.size()) circle(ws.obstacles[k]);
    } else {
        for (const Obstacle& o : ws.obstacles) circle(o);
    }
    ordered_json plan;
    plan["fileType"] = "Plan";
    plan["geoFence"] = {{"circles", circles}, {"polygons", ordered_json::array({{{"inclusion", true}, {"polygon", polygon}, {"version", 1}}})},
                        {"version", 2}};
    plan["groundStation"] = "Formation Planner";
    plan["mission"] = mission;
    plan["rallyPoints"] = {{"points", ordered_json::array()}, {"version", 2}};
    plan["version"] = 1;
    return plan.dump(4) + "\n";
}

namespace {
using nlohmann::json;

// The JSON type a reader found, in words, for an error that names the field.
std::string typeInWords(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "true/false";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "a list";
    return "an object";
}

// A parameter as QGroundControl reads it (JsonHelper::possibleNaNJsonValue): a number, or null for NaN ("unset").
bool paramValue(const json& v, double& out) {
    if (v.is_null()) {
        out = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    if (!v.is_number()) return false;
    out = v.get<double>();
    return std::isfinite(out);
}

// QGroundControl's AltitudeMode (QGroundControlQmlGlobal::AltMode): 1 relative, 2 AMSL, 3 calculated above
// terrain (frame 0, the AMSL value QGroundControl computes from its terrain tiles), 4 terrain frame (10).
constexpr int kAltitudeModeCalcAboveTerrain = 3;
} // namespace

// Read the way QGroundControl reads a plan (PlanMasterController, MissionController::_loadJsonMissionFileV2,
// MissionItem::load with its V1 -> V2 -> V3 conversions, SimpleMissionItem::load's altitude keys; mavlink/
// qgroundcontrol at 00f162c0 / the commit named in tools/check_mission_files.py), but a field of the wrong type
// is an error naming the field, never an exception.
PlanRead readQgcPlanText(const std::string& text, const std::string& file) {
    PlanRead r;
    auto& d = r.diagnostics;
    auto doc = parseJsonText(text, file, d);
    if (!doc) return r;
    const json& root = *doc;
    const char* resave = "save the plan again from QGroundControl.";
    if (!root.is_object()) {
        d.error(file, "", "is " + typeInWords(root) + ", not a QGroundControl plan (an object with fileType \"Plan\").", "choose a .plan saved by QGroundControl.");
        return r;
    }
    const auto fileType = root.find("fileType");
    if (fileType == root.end() || !fileType->is_string() || fileType->get<std::string>() != "Plan") {
        d.error(file, "/fileType", fileType == root.end() ? "is missing: this is not a QGroundControl plan."
                                   : fileType->is_string() ? "is \"" + fileType->get<std::string>() + "\", not \"Plan\": this is not a QGroundControl plan."
                                                           : "is " + typeInWords(*fileType) + ", not the string \"Plan\".",
                "choose a .plan saved by QGroundControl.");
        return r;
    }
    const auto version = root.find("version");
    if (version != root.end() && !version->is_number()) {
        d.error(file, "/version", "is " + typeInWords(*version) + ", not a number.", "write \"version\": 1.");
        return r;
    }
    if (version == root.end() || version->get<double>() != 1.0)
        d.warning(file, "/version", "plan version " + (version == root.end() ? std::string("(missing)") : version->dump()) + " is read as version 1.");
    const auto mit = root.find("mission");
    if (mit == root.end() || !mit->is_object()) {
        d.error(file, "/mission", mit == root.end() ? "is missing: the plan has no mission." : "is " + typeInWords(*mit) + ", not an object.", resave);
        return r;
    }
    const json& mission = *mit;
    const auto itemsIt = mission.find("items");
    if (itemsIt == mission.end() || !itemsIt->is_array()) {
        d.error(file, "/mission/items", itemsIt == mission.end() ? "is missing: the plan has no mission items." : "is " + typeInWords(*itemsIt) + ", not a list.", resave);
        return r;
    }
    if (const auto mv = mission.find("version"); mv != mission.end() && !mv->is_number()) {
        d.error(file, "/mission/version", "is " + typeInWords(*mv) + ", not a number.", "write \"version\": 2.");
        return r;
    } else if (mv == mission.end() || mv->get<double>() != 2.0) {
        d.warning(file, "/mission/version", "mission version is not 2; read as 2.");
    }
    MissionItem home;
    home.current = true;
    home.command = mav::NavWaypoint;  // as row 0 of a QGC WPL file: home, absolute
    home.frame = mav::GlobalAbsolute;
    if (auto h = mission.find("plannedHomePosition"); h != mission.end()) {
        double v[3] = {0, 0, 0};
        const bool shaped = h->is_array() && h->size() == 3 && paramValue((*h)[0], v[0]) && paramValue((*h)[1], v[1]) && paramValue((*h)[2], v[2]);
        if (!shaped) {
            d.error(file, "/mission/plannedHomePosition", "must be [latitude, longitude, altitude] in numbers, not " + h->dump() + ".", resave);
            return r;
        }
        home.latDeg = v[0];
        home.lonDeg = v[1];
        home.altM = v[2];
        const std::string problem = positionProblem(home);
        if (!problem.empty()) {
            d.error(file, "/mission/plannedHomePosition", "the planned home's " + problem + ".",
                    "latitude within +-90, longitude within +-180 degrees, altitude within +-100 km.");
            return r;
        }
    } else {
        d.warning(file, "/mission/plannedHomePosition", "no planned home position; home is left at 0, 0.");
    }
    r.items.push_back(home);
    const json& items = *itemsIt;
    for (size_t i = 0; i < items.size(); ++i) {
        const std::string p = "/mission/items/" + std::to_string(i);
        const json& j = items[i];
        if (!j.is_object()) {
            d.error(file, p, "is " + typeInWords(j) + "; an item must be an object.", resave);
            continue;
        }
        const auto type = j.find("type");
        if (type == j.end() || !type->is_string()) {
            d.error(file, p + "/type", type == j.end() ? "is missing." : "is " + typeInWords(*type) + ", not a string.", "use \"SimpleItem\".");
            continue;
        }
        const std::string typeText = type->get<std::string>();
        if (typeText == "ComplexItem") {
            const auto cit = j.find("complexItemType");
            d.warning(file, p, "complex item \"" + (cit != j.end() && cit->is_string() ? cit->get<std::string>() : std::string("?")) +
                                   "\" (a survey or corridor pattern) is not represented; only simple items are read.");
            continue;
        }
        // "missionItem" is the V1 name QGroundControl converts to SimpleItem (MissionItem::_convertJsonV1ToV2).
        if (typeText != "SimpleItem" && typeText != "missionItem") {
            d.error(file, p + "/type", "unknown item type \"" + typeText + "\".", "use SimpleItem.");
            continue;
        }
        auto integerField = [&](const char* key, int& out) {
            const auto f = j.find(key);
            if (f == j.end()) {
                d.error(file, p + "/" + key, "is missing.", resave);
                return false;
            }
            if (!f->is_number_integer() || f->get<long long>() < 0 || f->get<long long>() > 65535) {
                d.error(file, p + "/" + key, "is " + (f->is_number() ? f->dump() : typeInWords(*f)) + ", not a whole number from 0 to 65535.", "correct the item.");
                return false;
            }
            out = int(f->get<long long>());
            return true;
        };
        MissionItem it;
        it.seq = int(r.items.size());
        if (!integerField("command", it.command) || !integerField("frame", it.frame)) continue;
        const auto ac = j.find("autoContinue");
        if (ac == j.end() || !ac->is_boolean()) {
            d.error(file, p + "/autoContinue", ac == j.end() ? "is missing (QGroundControl requires it)." : "is " + typeInWords(*ac) + ", not true or false.",
                    "write \"autoContinue\": true.");
            continue;
        }
        it.autoContinue = ac->get<bool>();
        // The three forms QGroundControl reads: V3 "params" of 7; V2 "params" of 4 plus "coordinate" [lat, lon,
        // alt]; V1 "param1".."param4" keys plus "coordinate".
        std::vector<json> params;
        const auto pit = j.find("params");
        const auto coord = j.find("coordinate");
        if (pit != j.end()) {
            if (!pit->is_array()) {
                d.error(file, p + "/params", "is " + typeInWords(*pit) + ", not a list.", "write 7 numbers or nulls.");
                continue;
            }
            params.assign(pit->begin(), pit->end());
        } else {
            bool ok = true;
            for (const char* key : {"param1", "param2", "param3", "param4"}) {
                const auto f = j.find(key);
                if (f == j.end()) {
                    ok = false;
                    break;
                }
                params.push_back(*f);
            }
            if (!ok) {
                d.error(file, p + "/params", "is missing (and there are no param1..param4 keys).", "write 7 numbers or nulls.");
                continue;
            }
        }
        if (coord != j.end()) {
            if (!coord->is_array() || coord->size() != 3) {
                d.error(file, p + "/coordinate", "must be [latitude, longitude, altitude], not " + coord->dump() + ".", resave);
                continue;
            }
            params.insert(params.end(), coord->begin(), coord->end());
        }
        if (params.size() != 7) {
            d.error(file, p + "/params", "has " + std::to_string(params.size()) + " values; an item has 7 (4 and a coordinate of 3 in older plans).",
                    resave);
            continue;
        }
        double v[7];
        bool ok = true;
        for (int k = 0; k < 7 && ok; ++k) {
            if (!paramValue(params[size_t(k)], v[k])) {
                d.error(file, p + "/params/" + std::to_string(k), "is " + params[size_t(k)].dump() + "; a parameter is a finite number or null.", "correct the item.");
                ok = false;
            }
        }
        if (!ok) continue;
        if (!isKnownFrame(it.frame)) {
            d.error(file, p + "/frame", "unknown coordinate frame " + std::to_string(it.frame) + ".", "use 0, 3 or 10.");
            continue;
        }
        // null ("unset") parameters 1..4 read as 0, as the vehicle's default; the position keeps NaN for unset.
        it.param1 = std::isnan(v[0]) ? 0.0 : v[0];
        it.param2 = std::isnan(v[1]) ? 0.0 : v[1];
        it.param3 = std::isnan(v[2]) ? 0.0 : v[2];
        it.param4 = std::isnan(v[3]) ? 0.0 : v[3];
        it.latDeg = v[4]; it.lonDeg = v[5]; it.altM = v[6];
        if (!commandHasPosition(it.command)) {
            // Parameters 5..7 are not a position: unset ones read as 0, as a QGC WPL row writes them.
            if (std::isnan(it.latDeg)) it.latDeg = 0;
            if (std::isnan(it.lonDeg)) it.lonDeg = 0;
            if (std::isnan(it.altM)) it.altM = 0;
        } else {
            // An unset (null) latitude or longitude is 0, as MAVSDK's importer uploads it (ArduPilot then flies
            // the item where the vehicle is; the notes say so).
            if (std::isnan(it.latDeg)) it.latDeg = 0;
            if (std::isnan(it.lonDeg)) it.lonDeg = 0;
            bool altitudeSaid = false;
            // SimpleMissionItem's altitude keys: all three or none, numbers or null.
            const auto mode = j.find("AltitudeMode"), alt = j.find("Altitude"), amslTerrain = j.find("AMSLAltAboveTerrain");
            if (mode != j.end() || alt != j.end() || amslTerrain != j.end()) {
                bool typed = true;
                for (const auto& [key, f] : {std::pair<const char*, json::const_iterator>{"AltitudeMode", mode}, {"Altitude", alt}, {"AMSLAltAboveTerrain", amslTerrain}})
                    if (typed && (f == j.end() || !(f->is_number() || f->is_null()))) {
                        d.error(file, p + "/" + key, f == j.end() ? "is missing; QGroundControl needs AltitudeMode, Altitude and AMSLAltAboveTerrain together."
                                                                  : "is " + typeInWords(*f) + ", not a number or null.", resave);
                        typed = false;
                    }
                if (!typed) continue;
                if (mode->is_number() && int(mode->get<double>()) == kAltitudeModeCalcAboveTerrain && std::isnan(it.altM)) {
                    if (alt->is_number() && std::isfinite(alt->get<double>())) {
                        // QGroundControl fills in the AMSL altitude from its terrain tiles when it uploads; this
                        // plan states only the height above terrain, so it is read as frame 10 over this mission's terrain.
                        it.frame = mav::GlobalTerrainAlt;
                        it.altM = alt->get<double>();
                        altitudeSaid = true;
                        d.warning(file, p, commandName(it.command) + " is \"calculated above terrain\" with no AMSL altitude saved: read as " +
                                               alt->dump() + " m above this mission's terrain; QGroundControl computes it from its own terrain data on upload.");
                    } else {
                        altitudeSaid = true;
                        d.warning(file, p, commandName(it.command) + " is \"calculated above terrain\" with a null Altitude and no AMSL altitude: "
                                               "it has no height; not part of the flown path.",
                                  "open the plan in QGroundControl with terrain data and save it again.");
                    }
                }
            }
            if (std::isnan(it.altM) && !altitudeSaid)
                d.warning(file, p + "/params/6", commandName(it.command) + " has no altitude (null): not part of the flown path.");
            const std::string problem = positionProblem(it, true);
            if (!problem.empty()) {
                d.error(file, p + "/params", problem + ".", "correct params 5 and 6 (latitude, longitude) and 7 (altitude).");
                continue;
            }
        }
        for (const std::string& note : itemNotes(it)) d.warning(file, p, note);
        r.items.push_back(it);
    }
    for (const std::string& note : missionNotes(r.items)) d.warning(file, "/mission", note);
    if (const auto fence = root.find("geoFence"); fence != root.end() && fence->is_object()) {
        const auto polys = fence->find("polygons"), circles = fence->find("circles");
        r.fencePolygons = polys != fence->end() && polys->is_array() ? int(polys->size()) : 0;
        r.fenceCircles = circles != fence->end() && circles->is_array() ? int(circles->size()) : 0;
    }
    r.ok = !d.hasErrors();
    return r;
}

} // namespace fp
