// formation-planner-cli simulate: flies a formation's missions (a plan's output folder, or one .waypoints/.plan
// file per drone and the mission) with the flight model of ArduCopter's AUTO mode (planner/flight/AutoFlight.h),
// each drone switched to AUTO by hand --start-skew seconds after the one before, and says how the formation
// holds: formation error, least separation, arrival spread, clearance of the flown track, heights; and the
// largest skew the files tolerate. JSON and a CSV time series.
#include "Commands.h"

#include "export/WaypointsWriter.h"
#include "flight/AutoFlight.h"
#include "flight/FlightMetrics.h"
#include "interop/AutoFromMission.h"
#include "interop/ParamFile.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "io/BoundedFile.h"
#include "io/FolderTransaction.h"
#include "io/Sha256.h"
#include "io/TextFormat.h"
#include "mission/JsonFields.h"
#include "plan/FlightCheck.h"
#include "plan/FlightReport.h"
#include "terrain/Terrain.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace fp::cli {

namespace {

constexpr size_t kMaxMissionFileBytes = 16u << 20;

struct Limits {
    double maxFormationErrorM = kFlightFormationToleranceM;
    double maxArrivalSpreadS = kArrivalSpreadToleranceS;
};

// One drone's file, read and converted for the model.
struct DroneMission {
    std::string file;
    size_t drone = 0;  // the mission's drone it flies
    AutoFromMission mission;
    bool startsAtTime = false;  // a NAV_DELAY to a time of day before the first leg
    int startSecondOfDay = 0;
};

// The start time a mission waits for: the first NAV_DELAY to a time of day, before any waypoint away from the slot.
bool startTimeOf(const AutoMission& m, int& secondOfDay) {
    int waypoints = 0;
    for (const auto& c : m) {
        if (c.kind == AutoCommand::Kind::Waypoint && ++waypoints > 1) return false;
        if (c.kind == AutoCommand::Kind::Delay && c.delayS <= 0 && c.utcHour >= 0 && c.utcMinute >= 0 && c.utcSecond >= 0) {
            secondOfDay = c.utcHour * 3600 + c.utcMinute * 60 + c.utcSecond;
            return true;
        }
    }
    return false;
}

std::vector<FlownTrack> flyAll(const Workspace& ws, const std::vector<DroneMission>& missions, const std::vector<double>& switchOnS, double dtS) {
    std::vector<FlownTrack> out;
    const Terrain* terrain = ws.terrain.get();
    for (size_t k = 0; k < missions.size(); ++k) {
        AutoStart st;
        st.switchOnS = switchOnS[k];
        st.dtS = dtS;
        FlownTrack t = flyAuto(missions[k].mission.mission, missions[k].mission.homeGroundM, ws.flight.vehicle, st,
                               [terrain](double x, double y) { return terrain->heightM(x, y); });
        t.name = ws.drones[missions[k].drone].name;
        out.push_back(std::move(t));
    }
    return out;
}

// What the flight breaks of the limits, as sentences.
std::vector<std::string> brokenLimits(const Workspace& ws, const FlightMetrics& fm, const Limits& limits, double startS, size_t drones) {
    std::vector<std::string> broken;
    auto at = [&](double t) { return utcTimeOfDay(t) + " UTC (" + formatText("%+.1f", t - startS) + " s)"; };
    if (fm.hasObstacles && fm.leastClearanceM < 0)
        broken.push_back(fm.clearanceDrone + " passes " + formatText("%.2f", -fm.leastClearanceM) + " m inside " +
                         obstacleName(ws, size_t(fm.clearanceObstacle)) + "'s safety cylinder at " + at(fm.leastClearanceAtS));
    if (fm.worstSeparationDeficitM > 0)
        broken.push_back(fm.separationPair + " come " + formatText("%.2f", fm.minSeparationM) + " m apart at " + at(fm.minSeparationAtS) +
                         " (least allowed " + formatText("%.2f", fm.separationRequiredM) + " m: their safe radii plus " +
                         formatText("%.2f", ws.flight.separationMarginM) + " m)");
    if (fm.maxFormationErrorM > limits.maxFormationErrorM)
        broken.push_back("the formation is out by " + formatText("%.2f", fm.maxFormationErrorM) + " m (" + fm.formationErrorPair + ") at " +
                         at(fm.maxFormationErrorAtS) + ", more than " + formatText("%.2f", limits.maxFormationErrorM) + " m");
    if (fm.maxArrivalSpreadS > limits.maxArrivalSpreadS)
        broken.push_back("the drones pass waypoint " + std::to_string(fm.worstArrivalWaypoint - 1) + " " + formatText("%.2f", fm.maxArrivalSpreadS) +
                         " s apart, more than " + formatText("%.2f", limits.maxArrivalSpreadS) + " s");
    if (fm.arrivalSpreadS.empty() && drones > 1)
        broken.push_back("the drones' missions have different numbers of waypoints: they cannot pass them together");
    const BandM band = ws.altitudeBandM;
    if (fm.cruiseEndS > fm.cruiseStartS && (fm.minHeightM < band.minM - 0.01 || fm.maxHeightM > band.maxM + 0.01))
        broken.push_back("heights above the ground over the cruise span " + formatText("%.2f .. %.2f", fm.minHeightM, fm.maxHeightM) +
                         " m, outside the band " + formatText("%.2f .. %.2f", band.minM, band.maxM) + " m");
    return broken;
}

} // namespace

int runSimulate(const Args& a) {
    namespace fs = std::filesystem;
    if (a.positional.empty()) return usage("simulate takes a plan's output folder, or the drones' .waypoints/.plan files and --mission");
    std::vector<std::string> files;
    std::string missionPath = a.get("mission").value_or("");
    fs::path outDir = a.get("out").value_or("");
    std::error_code ec;
    // A plan folder a kill left mid-change is rolled back to its earlier plan before anything is read.
    auto recovered = [](const fs::path& folder) {
        const FolderRecovery back = recoverFolder(folder.empty() ? "." : folder.string());
        if (back.found) std::cerr << back.message << (back.ok ? ".\n" : "\n");
        return back.ok;
    };
    if (a.positional.size() == 1 && fs::is_directory(a.positional[0], ec)) {
        const fs::path dir = a.positional[0];
        if (!recovered(dir)) return kExitBadInput;  // the folder may hold a mix: not an input to read
        const std::string reportPath = (dir / "report.json").string();
        std::string text, why;
        if (!readFileBounded(reportPath, kMaxMissionFileBytes, text, &why)) {
            std::cerr << reportPath << ": " << why << " Fix: give the folder `formation-planner-cli plan --out` or the app's export wrote, or the files and --mission.\n";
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
        for (const auto& f : files)
            if (!recovered(fs::path(f).parent_path())) return kExitBadInput;
        if (missionPath.empty()) return usage("simulate on files needs --mission MISSION (the offsets and safe radii, the terrain)");
        if (outDir.empty()) outDir = fs::path(files.front()).parent_path();
        if (outDir.empty()) outDir = ".";
    }
    auto mission = load(missionPath);
    if (!mission) {
        std::cerr << "simulate: the mission " << missionPath << " could not be read. Fix: give it with --mission.\n";
        return kExitBadInput;
    }

    // The vehicle's parameters: the mission's, an operator's .param file, then single overrides.
    VehicleParams& vp = mission->flight.vehicle;
    if (a.has("vehicle-params")) {
        const std::string path = *a.get("vehicle-params");
        const ParamFileRead file = readParamFile(path);
        Diagnostics d = file.diagnostics;
        if (!applyParamFile(file, path, vp, d)) {
            std::cerr << d.toString();
            return kExitBadInput;
        }
    }
    Limits limits;
    double stepS = 0.0025, skewS = 0.0, leadS = 60.0;
    struct Opt { const char* name; double* value; double lo, hi; };
    const Opt opts[] = {{"wpnav-speed", &vp.wpnavSpeedMps, 0.1, 20}, {"speed-up", &vp.wpnavSpeedUpMps, 0.1, 10},
                        {"speed-dn", &vp.wpnavSpeedDnMps, 0.1, 5}, {"accel", &vp.wpnavAccelMps2, 0.5, 5},
                        {"accel-z", &vp.wpnavAccelZMps2, 0.5, 5}, {"land-speed", &vp.landSpeedMps, 0.3, 2},
                        {"radius", &vp.wpnavRadiusM, 0.05, 10}, {"step", &stepS, 0.0005, 0.1},
                        {"start-skew", &skewS, 0, 3600}, {"lead", &leadS, 0, 86400},
                        {"max-formation-error", &limits.maxFormationErrorM, 0, 100}, {"max-arrival-spread", &limits.maxArrivalSpreadS, 0, 100}};
    for (const Opt& o : opts) {
        if (!a.has(o.name)) continue;
        const std::string s = *a.get(o.name);
        double v = 0;
        if (!parseDecimal(s, v) || !(v >= o.lo && v <= o.hi))
            return usage(std::string("--") + o.name + " takes a number from " + formatText("%g", o.lo) + " to " + formatText("%g", o.hi) + ", not \"" + s + "\"");
        *o.value = v;
    }

    Diagnostics d;
    auto ws = buildWorkspace(*mission, d);
    if (!ws) {
        std::cerr << d.toString();
        return kExitBadInput;
    }
    // Each file is one of the mission's drones, by its name (UAV1.waypoints is UAV1); one file per drone.
    std::vector<DroneMission> missions;
    std::vector<bool> taken(ws->drones.size(), false);
    std::vector<std::pair<fs::path, std::string>> readHashes;  // each file as it was read: simulate's outputs are of these
    for (size_t f = 0; f < files.size(); ++f) {
        std::string text, why;
        if (!readFileBounded(files[f], kMaxMissionFileBytes, text, &why)) {
            std::cerr << files[f] << ": " << why << " Fix: check the path.\n";
            return kExitBadInput;
        }
        readHashes.emplace_back(files[f], sha256Hex(text));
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
        size_t match = ws->drones.size();
        for (size_t i = 0; i < ws->drones.size(); ++i)
            if (waypointsFileName(ws->drones[i].name, "") == stem) match = i;
        if (match == ws->drones.size()) {
            std::cerr << files[f] << ": the mission's drones are ";
            for (size_t i = 0; i < ws->drones.size(); ++i) std::cerr << (i ? ", " : "") << ws->drones[i].name;
            std::cerr << "; none is \"" << stem << "\". Fix: give each drone's file under its name (UAV1.waypoints for UAV1).\n";
            return kExitBadInput;
        }
        if (taken[match]) {
            std::cerr << files[f] << ": a second file for " << ws->drones[match].name << ". Fix: give one file per drone.\n";
            return kExitBadInput;
        }
        taken[match] = true;
        DroneMission m;
        m.file = files[f];
        m.drone = match;
        m.mission = autoFromMissionItems(*ws, items, files[f]);
        for (const auto& n : m.mission.notes) std::cerr << n << "\n";
        if (!m.mission.ok) {
            std::cerr << m.mission.error << "\n";
            return kExitBadInput;
        }
        // A file of another mission: its positions outside this mission's box (a margin for the drones' offsets).
        const double margin = ws->formationRadiusM + 5.0;
        for (const auto& c : m.mission.mission)
            if ((c.kind == AutoCommand::Kind::Waypoint || c.kind == AutoCommand::Kind::Land) && c.hasPosition) {
                const Eigen::Vector2d p = c.positionM.head<2>();
                if ((p.array() < ws->boxMinM.array() - margin).any() || (p.array() > ws->boxMaxM.array() + margin).any()) {
                    std::cerr << files[f] << ": row " << c.row << " is " << formatText("%.0f", (p - 0.5 * (ws->boxMinM + ws->boxMaxM)).norm())
                              << " m from the middle of " << missionPath << "'s workspace, outside it: these are not this mission's files. "
                              << "Fix: give the mission the files were planned for.\n";
                    return kExitBadInput;
                }
            }
        m.startsAtTime = startTimeOf(m.mission.mission, m.startSecondOfDay);
        missions.push_back(std::move(m));
    }
    if (missions.size() != ws->drones.size()) {
        std::cerr << "simulate: " << missions.size() << " files for a formation of " << ws->drones.size()
                  << " drones. Fix: give one file per drone of the mission.\n";
        return kExitBadInput;
    }
    std::sort(missions.begin(), missions.end(), [](const DroneMission& x, const DroneMission& y) { return x.drone < y.drone; });

    // The shared clock: with a start time in every file, the first drone is switched on --lead seconds before it
    // (a day's seconds added so the clock is never negative); else the first drone is switched on at 0.
    bool timed = true;
    for (const auto& m : missions) timed = timed && m.startsAtTime && m.startSecondOfDay == missions.front().startSecondOfDay;
    const double startS = timed ? 86400.0 + missions.front().startSecondOfDay : 0.0;
    const double firstOnS = timed ? startS - leadS : 0.0;
    auto switchOnTimes = [&](double skew) {
        std::vector<double> on;
        for (size_t k = 0; k < missions.size(); ++k) on.push_back(firstOnS + double(k) * skew);
        return on;
    };
    const std::vector<FlownTrack> flights = flyAll(*ws, missions, switchOnTimes(skewS), stepS);
    MeasureOptions mo;
    mo.separationMarginM = ws->flight.separationMarginM;
    mo.keepSeries = true;
    const FlightMetrics fm = measureFlight(*ws, flights, mo);
    std::vector<std::string> broken = brokenLimits(*ws, fm, limits, startS, missions.size());
    for (const auto& f : flights)
        if (!f.completed) broken.push_back(f.name + "'s flight does not end in a landing" + (f.notes.empty() ? std::string() : ": " + f.notes.back()));
    for (const auto& f : flights)
        for (const auto& n : f.notes) std::cerr << f.name << ": " << n << "\n";

    // The largest skew the files tolerate: with a start time, each drone must be waiting at its slot by then; without
    // one, the largest skew at which the flight still keeps every limit (searched with the model).
    double tolerated = 0.0;
    std::string toleratedHow;
    if (timed) {
        tolerated = 1e9;
        for (size_t k = 1; k < flights.size(); ++k) {
            const FlownTrack& t = flights[k];
            const double needS = t.commandDoneS.size() > 1 && !std::isnan(t.commandDoneS[1]) ? t.commandDoneS[1] - t.startS : 0.0;
            tolerated = std::min(tolerated, (leadS - needS) / double(k));
        }
        if (flights.size() < 2) tolerated = leadS;
        tolerated = std::max(0.0, tolerated);
        toleratedHow = "every drone waits at its slot for the start " + utcTimeOfDay(startS) + " UTC when the first is switched on " +
                       formatText("%.0f", leadS) + " s before it";
    } else {
        double lo = 0.0, hi = 2.0;
        auto holds = [&](double skew) {
            const auto fl = flyAll(*ws, missions, switchOnTimes(skew), std::max(stepS, 0.01));
            return brokenLimits(*ws, measureFlight(*ws, fl, mo), limits, startS, missions.size()).empty();
        };
        if (holds(0.0)) {
            for (int k = 0; k < 12; ++k) {
                const double mid = 0.5 * (lo + hi);
                (holds(mid) ? lo : hi) = mid;
            }
            tolerated = lo;
        }
        toleratedHow = "the files have no common start time: the drones must be switched on this close together";
    }

    nlohmann::ordered_json j;
    j["mission"] = missionPath;
    j["files"] = files;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& info : vehicleParamTable()) params[info.name] = vp.*info.member / info.fileToSi;
    j["vehicle_params"] = params;
    j["step_s"] = stepS;
    j["start_utc"] = timed ? nlohmann::ordered_json(utcTimeOfDay(startS)) : nlohmann::ordered_json(nullptr);
    j["start_skew_s"] = skewS;
    j["lead_s"] = timed ? nlohmann::ordered_json(leadS) : nlohmann::ordered_json(nullptr);
    j["largest_skew_s"] = round3(tolerated);
    j["largest_skew_means"] = toleratedHow;
    j["flight"] = flightMetricsJson(fm, timed ? startS : firstOnS);
    j["limits"] = {{"max_formation_error_m", limits.maxFormationErrorM}, {"max_arrival_spread_s", limits.maxArrivalSpreadS},
                   {"separation_margin_m", ws->flight.separationMarginM}};
    j["limits_broken"] = broken;
    j["ok"] = broken.empty();

    std::string csv = "time_s";
    for (const auto& f : flights) csv += "," + f.name + "_east_m," + f.name + "_north_m," + f.name + "_up_m";
    csv += ",formation_error_m,least_separation_m\n";
    for (const auto& row : fm.series) {
        csv += formatText("%.3f", row.timeS - (timed ? startS : firstOnS));
        for (const auto& p : row.positionsM) csv += formatText(",%.4f,%.4f,%.4f", p.x(), p.y(), p.z());
        csv += formatText(",%.4f,%.4f\n", row.formationErrorM, row.leastSeparationM);
    }
    fs::create_directories(outDir, ec);
    if (fs::exists(outDir / kFolderManifest, ec)) {
        // A plan folder: the outputs join its files in its manifest, in one change, and only if the files flown are
        // still those there (a later plan into the folder removes them with the rest: never a simulation.json of
        // other files).
        FolderChange change;
        change.write = {{"simulation.json", j.dump(1) + "\n"}, {"simulation.csv", csv}};
        change.keepListed = true;
        for (const auto& [file, hash] : readHashes)
            if (fs::equivalent(fs::absolute(file, ec).parent_path(), outDir, ec)) change.expect.emplace_back(file.filename().string(), hash);
        const FolderCommit commit = commitFolder(outDir.string(), change);
        if (!commit.recovered.empty()) std::cerr << commit.recovered << "\n";
        if (!commit.ok) {
            std::cerr << commit.error << "\n";
            return kExitIo;
        }
    } else if (!writeOrSay((outDir / "simulation.json").string(), j.dump(1) + "\n") || !writeOrSay((outDir / "simulation.csv").string(), csv)) {
        return kExitIo;
    }

    for (size_t i = 0; i < flights.size(); ++i)
        std::printf("%-8s switched on %s, flight %6.1f s\n", flights[i].name.c_str(), formatText("%+.1f s", flights[i].startS - (timed ? startS : firstOnS)).c_str(),
                    fm.flightTimeS[i]);
    std::printf("%s", formatText("formation within %.3f m (%s); least separation %.3f m (%s); arrivals within %.3f s; least clearance %.3f m; "
                                 "largest skew the files tolerate %.2f s (%s)\n",
                                 fm.maxFormationErrorM, fm.formationErrorPair.c_str(), fm.minSeparationM, fm.separationPair.c_str(),
                                 fm.maxArrivalSpreadS, fm.leastClearanceM, tolerated, toleratedHow.c_str()).c_str());
    std::cerr << "wrote " << (outDir / "simulation.json").string() << " and " << (outDir / "simulation.csv").string() << "\n";
    if (!broken.empty()) {
        for (const auto& b : broken) std::cerr << "LIMIT BROKEN: " << b << "\n";
        return kExitUnsafe;
    }
    std::cerr << "Every limit holds in the model's flight (docs/planner.md says what the model leaves out and the margins for it).\n";
    return kExitOk;
}

} // namespace fp::cli
