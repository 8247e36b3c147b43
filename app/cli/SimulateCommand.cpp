// formation-planner-cli simulate: flies a formation's missions (a plan's output folder, or one .waypoints/.plan
// file per drone and the mission) with the flight model of ArduCopter's waypoint navigation and says how the
// formation holds: flight times, formation error, least separation, arrival spread; JSON and a CSV time series.
#include "Commands.h"

#include "export/WaypointsWriter.h"
#include "flight/FlightMetrics.h"
#include "interop/FlightFromMission.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "io/TextFormat.h"
#include "mission/JsonFields.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fp::cli {

namespace {

bool readText(const std::string& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    return true;
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Limits {
    double maxFormationErrorM = 0.3;
    double maxArrivalSpreadS = 0.25;
};

} // namespace

int runSimulate(const Args& a) {
    namespace fs = std::filesystem;
    if (a.positional.empty()) return usage("simulate takes a plan's output folder, or the drones' .waypoints/.plan files and --mission");
    std::vector<std::string> files;
    std::string missionPath = a.get("mission").value_or("");
    fs::path outDir = a.get("out").value_or("");
    std::error_code ec;
    if (a.positional.size() == 1 && fs::is_directory(a.positional[0], ec)) {
        const fs::path dir = a.positional[0];
        const std::string reportPath = (dir / "report.json").string();
        std::string text;
        if (!readText(reportPath, text)) {
            std::cerr << reportPath << ": cannot be read. Fix: give the folder `formation-planner-cli plan --out` wrote, or the files and --mission.\n";
            return kExitBadInput;
        }
        Diagnostics d;
        auto report = parseJsonText(text, reportPath, d);
        if (!report || !report->is_object()) {
            std::cerr << d.toString();
            return kExitBadInput;
        }
        if (missionPath.empty() && report->contains("source") && (*report)["source"].is_string()) missionPath = (*report)["source"];
        if (report->contains("drones") && (*report)["drones"].is_array())
            for (const auto& dr : (*report)["drones"])
                if (dr.is_object() && dr.contains("file") && dr["file"].is_string()) files.push_back((dir / dr["file"].get<std::string>()).string());
        if (files.empty()) {
            std::cerr << reportPath << ": lists no waypoint files (the plan was not written: see its \"message\"). Nothing to fly.\n";
            return kExitBadInput;
        }
        if (outDir.empty()) outDir = dir;
    } else {
        files = a.positional;
        if (missionPath.empty()) return usage("simulate on files needs --mission MISSION (the offsets and safe radii, the terrain)");
        if (outDir.empty()) outDir = fs::path(files.front()).parent_path();
        if (outDir.empty()) outDir = ".";
    }
    auto mission = load(missionPath);
    if (!mission) {
        std::cerr << "simulate: the mission " << missionPath << " could not be read. Fix: give it with --mission.\n";
        return kExitBadInput;
    }

    // ArduCopter's parameters: the mission's, overridden by the options (each defaults to ArduCopter's own).
    FlightSpec spec = mission->flight;
    double wpnavSpeed = 10.0;  // WPNAV_SPEED: the speed of legs no DO_CHANGE_SPEED has set
    Limits limits;
    double stepS = 0.05;
    struct Opt { const char* name; double* value; double lo, hi; };
    const Opt opts[] = {{"wpnav-speed", &wpnavSpeed, 0.2, 20}, {"speed-up", &spec.climbSpeedMps, 0.1, 10},
                        {"speed-dn", &spec.descentSpeedMps, 0.1, 5}, {"accel", &spec.accelMps2, 0.5, 5},
                        {"accel-z", &spec.accelZMps2, 0.5, 5}, {"land-speed", &spec.landSpeedMps, 0.3, 2},
                        {"radius", &spec.waypointRadiusM, 0.05, 10}, {"step", &stepS, 0.001, 1},
                        {"max-formation-error", &limits.maxFormationErrorM, 0, 100}, {"max-arrival-spread", &limits.maxArrivalSpreadS, 0, 100}};
    for (const Opt& o : opts) {
        if (!a.has(o.name)) continue;
        const std::string s = *a.get(o.name);
        char* end = nullptr;
        const double v = fp::parseDecimal(s.c_str(), &end);
        if (s.empty() || *end || !(v >= o.lo && v <= o.hi)) {
            std::ostringstream m;
            m << "--" << o.name << " takes a number from " << o.lo << " to " << o.hi << ", not \"" << s << "\"";
            return usage(m.str());
        }
        *o.value = v;
    }
    spec.maxSpeedMps = std::max(spec.maxSpeedMps, wpnavSpeed);

    Diagnostics d;
    auto ws = buildWorkspace(*mission, d);
    if (!ws) {
        std::cerr << d.toString();
        return kExitBadInput;
    }
    // Each file is matched to the mission's drone of its name (UAV1.waypoints is UAV1), else taken in order.
    std::vector<DroneSpec> drones;
    std::vector<DroneTrajectory> flights;
    for (size_t f = 0; f < files.size(); ++f) {
        std::string text;
        if (!readText(files[f], text)) {
            std::cerr << files[f] << ": cannot be opened. Fix: check the path.\n";
            return kExitBadInput;
        }
        const bool isPlan = fs::path(files[f]).extension() == ".plan";
        std::vector<MissionItem> items;
        Diagnostics fd;
        if (isPlan) {
            PlanRead r = readQgcPlanText(text, files[f]);
            items = r.items;
            fd = r.diagnostics;
        } else {
            WaypointsRead r = readWaypointsText(text, files[f]);
            items = r.items;
            fd = r.diagnostics;
        }
        if (fd.hasErrors()) {
            std::cerr << fd.toString();
            return kExitBadInput;
        }
        const std::string stem = fs::path(files[f]).stem().string();
        size_t match = f;
        for (size_t i = 0; i < ws->drones.size(); ++i)
            if (waypointsFileName(ws->drones[i].name, "") == stem) match = i;
        if (match >= ws->drones.size()) {
            std::cerr << files[f] << ": the mission has only " << ws->drones.size() << " drones and none is named \"" << stem
                      << "\". Fix: name the files after the mission's drones, or give as many files as it has drones.\n";
            return kExitBadInput;
        }
        FlightFromMission m = flightFromMissionItems(*ws, items, files[f], wpnavSpeed);
        for (const auto& n : m.notes) std::cerr << n << "\n";
        if (!m.ok) {
            std::cerr << m.error << "\n";
            return kExitBadInput;
        }
        m.plan.name = ws->drones[match].name;
        drones.push_back(ws->drones[match]);
        flights.push_back(flyDrone(m.plan, spec));
    }
    MeasureOptions mo;
    mo.stepS = stepS;
    mo.separationMarginM = spec.separationMarginM;
    mo.keepSeries = true;
    const FlightMetrics fm = measureFlight(flights, drones, mo);

    // The verdict: which of the limits the flight breaks.
    std::vector<std::string> broken;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    if (fm.worstSeparationDeficitM > 0) {
        s << fm.separationPair << " come " << fm.minSeparationM << " m apart at " << fm.minSeparationAtS << " s (least allowed "
          << fm.separationRequiredM << " m: their safe radii plus " << spec.separationMarginM << " m)";
        broken.push_back(s.str());
        s.str("");
    }
    if (fm.maxFormationErrorM > limits.maxFormationErrorM) {
        s << "the formation is out by " << fm.maxFormationErrorM << " m (" << fm.formationErrorPair << ") at " << fm.maxFormationErrorAtS
          << " s, more than " << limits.maxFormationErrorM << " m";
        broken.push_back(s.str());
        s.str("");
    }
    if (fm.maxArrivalSpreadS > limits.maxArrivalSpreadS) {
        s << "the drones pass waypoint " << fm.worstArrivalWaypoint << " " << fm.maxArrivalSpreadS << " s apart, more than "
          << limits.maxArrivalSpreadS << " s";
        broken.push_back(s.str());
        s.str("");
    }
    if (fm.arrivalSpreadS.empty() && flights.size() > 1)
        broken.push_back("the drones' missions have different numbers of waypoints: they cannot pass them together");

    nlohmann::ordered_json j;
    j["mission"] = missionPath;
    j["files"] = files;
    j["model"] = {{"wpnav_speed_mps", wpnavSpeed}, {"speed_up_mps", spec.climbSpeedMps}, {"speed_dn_mps", spec.descentSpeedMps},
                  {"accel_mps2", spec.accelMps2}, {"accel_z_mps2", spec.accelZMps2}, {"land_speed_mps", spec.landSpeedMps},
                  {"land_alt_low_m", spec.landAltLowM}, {"waypoint_radius_m", spec.waypointRadiusM}, {"step_s", stepS}};
    nlohmann::ordered_json perDrone = nlohmann::ordered_json::array();
    for (size_t i = 0; i < flights.size(); ++i) {
        nlohmann::ordered_json w = nlohmann::ordered_json::array();
        for (double t : flights[i].waypointTimesS) w.push_back(round3(t));
        nlohmann::ordered_json v = nlohmann::ordered_json::array();
        for (double x : flights[i].legPeakMps) v.push_back(round3(x));
        perDrone.push_back({{"name", flights[i].name}, {"flight_time_s", round3(flights[i].touchdownS)},
                            {"takeoff_done_s", round3(flights[i].takeoffDoneS)}, {"landing_start_s", round3(flights[i].landingStartS)},
                            {"waypoint_times_s", w}, {"leg_peak_ground_speed_mps", v}});
    }
    j["drones"] = perDrone;
    nlohmann::ordered_json spread = nlohmann::ordered_json::array();
    for (double x : fm.arrivalSpreadS) spread.push_back(round3(x));
    j["formation"] = {{"mission_time_s", round3(fm.missionTimeS)},
                      {"all_airborne_s", {round3(fm.allAirborneFromS), round3(fm.allAirborneToS)}},
                      {"max_formation_error_m", round3(fm.maxFormationErrorM)},
                      {"max_formation_error_at_s", round3(fm.maxFormationErrorAtS)},
                      {"max_formation_error_pair", fm.formationErrorPair},
                      {"min_separation_m", round3(fm.minSeparationM)},
                      {"min_separation_at_s", round3(fm.minSeparationAtS)},
                      {"min_separation_pair", fm.separationPair},
                      {"min_separation_allowed_m", round3(fm.separationRequiredM)},
                      {"nominal_distance_of_that_pair_m", round3(fm.separationNominalM)},
                      {"arrival_spread_s", spread},
                      {"max_arrival_spread_s", round3(fm.maxArrivalSpreadS)},
                      {"worst_arrival_waypoint", fm.worstArrivalWaypoint}};
    j["limits"] = {{"max_formation_error_m", limits.maxFormationErrorM}, {"max_arrival_spread_s", limits.maxArrivalSpreadS},
                   {"separation_margin_m", spec.separationMarginM}};
    j["limits_broken"] = broken;
    j["ok"] = broken.empty();

    std::string csv = "time_s";
    for (const auto& f : flights) csv += "," + f.name + "_east_m," + f.name + "_north_m," + f.name + "_up_m";
    csv += ",formation_error_m,least_separation_m\n";
    for (const auto& row : fm.series) {
        csv += fp::formatText("%.3f", row.timeS);
        for (const auto& p : row.positionsM) csv += fp::formatText(",%.4f,%.4f,%.4f", p.x(), p.y(), p.z());
        csv += fp::formatText(",%.4f,%.4f\n", row.formationErrorM, row.leastSeparationM);
    }
    fs::create_directories(outDir, ec);
    if (!writeOrSay((outDir / "simulation.json").string(), j.dump(1) + "\n") || !writeOrSay((outDir / "simulation.csv").string(), csv))
        return kExitIo;

    for (size_t i = 0; i < flights.size(); ++i)
        std::printf("%-8s flight %6.1f s (take-off done %5.1f s, landing from %6.1f s)\n", flights[i].name.c_str(), flights[i].touchdownS,
                    flights[i].takeoffDoneS, flights[i].landingStartS);
    std::printf("formation: %.1f s; largest formation error %.3f m (%s, at %.1f s); least separation %.3f m (%s, at %.1f s, "
                "allowed %.2f m); arrivals within %.3f s (worst: waypoint %d)\n",
                fm.missionTimeS, fm.maxFormationErrorM, fm.formationErrorPair.c_str(), fm.maxFormationErrorAtS, fm.minSeparationM,
                fm.separationPair.c_str(), fm.minSeparationAtS, fm.separationRequiredM, fm.maxArrivalSpreadS, fm.worstArrivalWaypoint);
    std::cerr << "wrote " << (outDir / "simulation.json").string() << " and " << (outDir / "simulation.csv").string() << "\n";
    if (!broken.empty()) {
        for (const auto& b : broken) std::cerr << "LIMIT BROKEN: " << b << "\n";
        return kExitUnsafe;
    }
    std::cerr << "Every limit holds in the model's flight (docs/planner.md says where the model is optimistic).\n";
    return kExitOk;
}

} // namespace fp::cli
