// formation-planner-cli plan: one plan, its waypoint files and its report.
#include "Commands.h"

#include "io/FolderTransaction.h"
#include "io/TextFormat.h"
#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "interop/ParamFile.h"
#include "plan/FlightReport.h"
#include "plan/PlanFolder.h"
#include "plan/Planner.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace fp::cli {

namespace {
// What the optimiser's cost judged its best path: clear of the obstacles and the ground or not, and, where the
// band is a constraint, inside it at the cost's samples or not (the soft band is only a term of the cost). Not
// the verdict, which after the run audits every leg and flies the plan (issue 30: progress said "ready" beside a
// verdict of NOT ready). One width, so the columns stay put.
const char* costJudgement(const fp::Fitness& c, bool bandIsConstraint) {
    if (!c.collisionFree) return "(UNSAFE)            ";
    if (!bandIsConstraint) return "(clear)             ";
    if (c.bandViolationM > 0) return "(clear, out of band)";
    return "(clear, in band)    ";
}
} // namespace

int runPlan(const Args& a) {
    if (a.positional.size() != 1) return usage("plan takes one mission or scene file");
    if (!a.has("out")) return usage("plan needs --out DIR");
    std::string err;
    fp::PlanOptions opt;
    auto integer = [&](const char* name, long long lo, long long hi) -> std::optional<long long> {
        if (!a.has(name)) return std::nullopt;
        return parseInteger(name, *a.get(name), lo, hi, &err);
    };
    if (a.has("seed") && !(opt.seed = integer("seed", 0, static_cast<long long>(kMaxSeed)))) return usage(err);
    if (a.has("particles")) { auto v = integer("particles", 2, 100000); if (!v) return usage(err); opt.particles = int(*v); }
    if (a.has("iterations")) { auto v = integer("iterations", 1, 1000000); if (!v) return usage(err); opt.iterations = int(*v); }
    if (a.has("waypoints")) { auto v = integer("waypoints", 1, 200); if (!v) return usage(err); opt.waypoints = int(*v); }
    if (a.has("threads")) { auto v = integer("threads", 0, 1024); if (!v) return usage(err); opt.threads = int(*v); }
    if (a.has("algorithm")) opt.algorithm = *a.get("algorithm");
    if (a.has("no-route-seed")) opt.seedRoute = false;
    fp::WaypointsOptions wopt;
    std::optional<double> cruiseSpeed;
    if (a.has("speed")) {
        char* end = nullptr;
        const std::string s = *a.get("speed");
        const double v = fp::parseDecimal(s.c_str(), &end);
        if (s.empty() || *end || !(v >= 0.2 && v <= 20)) return usage("--speed takes the centroid's cruise speed in metres per second, 0.2 to 20 (WPNAV_SPEED's range), not \"" + s + "\"");
        cruiseSpeed = v;
    }
    if (a.has("altitude-frame")) {
        const std::string f = *a.get("altitude-frame");
        if (f == "relative") wopt.frame = fp::AltitudeFrame::RelativeToHome;
        else if (f == "absolute") wopt.frame = fp::AltitudeFrame::Absolute;
        else if (f == "terrain") wopt.frame = fp::AltitudeFrame::AboveTerrain;
        else return usage("--altitude-frame is relative, absolute or terrain, not \"" + f + "\"");
    }
    const bool quiet = a.has("quiet");
    const bool allowOutOfBand = a.has("allow-out-of-band");

    auto mission = load(a.positional[0]);
    if (!mission) return kExitBadInput;
    if (cruiseSpeed) {
        mission->flight.cruiseSpeedMps = *cruiseSpeed;
        if (mission->flight.vehicle.wpnavSpeedMps < *cruiseSpeed) mission->flight.vehicle.wpnavSpeedMps = *cruiseSpeed;
    }
    opt.flight.frame = wopt.frame;
    opt.flight.requireStartTime = true;  // files a person can start by hand
    if (a.has("start-utc")) {
        int second = 0;
        if (!fp::parseUtcTimeOfDay(*a.get("start-utc"), second))
            return usage("--start-utc takes the UTC time of day the formation leaves its take-off spots, HH:MM:SS, not \"" + *a.get("start-utc") + "\"");
        opt.flight.startSecondOfDay = second;
    }
    if (a.has("vehicle-params")) {
        const std::string path = *a.get("vehicle-params");
        const fp::ParamFileRead file = fp::readParamFile(path);
        fp::Diagnostics d = file.diagnostics;
        if (!fp::applyParamFile(file, path, mission->flight.vehicle, d)) {
            std::cerr << d.toString();
            return kExitBadInput;
        }
        for (const auto& w : d.items)
            if (!w.isError()) std::cerr << w.toString() << "\n";
    }
    const std::filesystem::path outDir = *a.get("out");
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        std::cerr << outDir.string() << ": cannot create the output folder: " << ec.message() << "\n";
        return kExitIo;
    }
    const bool terminal = ::isatty(2);
    const int lastIteration = opt.iterations.value_or(mission->optimizer.iterations);
    if (!quiet) {
        std::fprintf(stderr, "the optimiser's best path by its cost (the verdict, after the run, judges the plan as flown):\n");
        const bool bandIsConstraint = mission->weights.altitudeBandIsConstraint;
        opt.onIteration = [terminal, lastIteration, bandIsConstraint](const fp::IterationReport& r) {
            // On a terminal one line rewritten in place; in a log every tenth iteration. The best under the cost it
            // is ranked by: J when the path is clear and in band, else its metres outside the band or in collision.
            if (!terminal && r.iteration % 10 != 0 && r.iteration != lastIteration) return;
            std::fprintf(stderr, "%siteration %4d  evaluations %7ld  best %10.3f %s  mean %12.3f%s", terminal ? "\r" : "",
                         r.iteration, r.evaluations, r.best.rankedValue(), costJudgement(r.best, bandIsConstraint), r.meanFitness, terminal ? "" : "\n");
        };
    }
    if (wopt.frame == fp::AltitudeFrame::Absolute) {
        // Refused before planning: absolute altitudes need the site's stated height above sea level.
        fp::Diagnostics ignored;  // an invalid mission is reported by planMission below
        if (auto ws = fp::buildWorkspace(*mission, ignored)) {
            const std::string problem = fp::absoluteFrameProblem(*ws);
            if (!problem.empty()) {
                std::cerr << a.positional[0] << ": --altitude-frame absolute: " << problem << "\n";
                return kExitBadInput;
            }
            if (!quiet) std::cerr << "absolute altitudes from " << ws->absoluteAltitudeBasis << "\n";
        }
    }
    fp::PlanResult result = fp::planMission(*mission, opt);
    if (!quiet && terminal) std::fprintf(stderr, "\n");
    if (result.status == fp::PlanStatus::Invalid) {
        std::cerr << result.message;
        if (!result.message.empty() && result.message.back() != '\n') std::cerr << "\n";
        return result.threadsRefused ? kExitThreads : kExitBadInput;
    }

    // Written: a plan ready to fly; a collision-free one that is not only when the operator asks for it.
    const bool notReady = result.status == fp::PlanStatus::NotReady;
    const bool writeFiles = result.status == fp::PlanStatus::ReadyToFly || (notReady && allowOutOfBand);
    // The whole output is composed first (the app's export composes the same), then put in the folder as one
    // change (io/FolderTransaction.h): the folder holds this plan's files or the earlier plan's, never some of
    // each, whatever stops the program.
    const fp::PlanFolderFiles folder = fp::planFolderFiles(*mission, result, writeFiles);
    if (!folder.ok) {
        std::cerr << "formation-planner-cli: " << folder.error << "; nothing was written to " << outDir.string() << ".\n";
        return kExitInternal;
    }
    const fp::FolderChange& change = folder.change;
    const std::vector<std::string>& files = folder.missionFiles;
    const fp::FolderCommit commit = fp::commitFolder(outDir.string(), change);
    std::cerr << result.message << "\n";
    if (!commit.recovered.empty()) std::cerr << commit.recovered << "\n";
    if (!commit.ok) {
        std::cerr << commit.error << "\n";
        return kExitIo;
    }
    if (!commit.whole)
        std::cerr << outDir.string() << ": the files were replaced one by one, not as one change, because " << commit.notWholeReason
                  << " (a journal in the folder rolls a crash meanwhile back to the earlier plan; a folder of its own is swapped in one step)\n";
    for (const auto& f : commit.removed)
        std::cerr << (outDir / f).string() << ": removed, it was from an earlier plan"
                  << (writeFiles ? "" : notReady ? " and this one is not ready to fly" : " and this one is not safe") << "\n";
    if (writeFiles) {
        for (const auto& f : files) std::cerr << "wrote " << (outDir / f).string() << "\n";
        // The .plan files' geofence holds what the autopilot can: said when obstacles were left out of it.
        if (!folder.fence.note.empty()) std::cerr << folder.fence.note << "\n";
        if (notReady) std::cerr << "WARNING: written on --allow-out-of-band; this plan is NOT ready to fly as it is.\n";
        return notReady ? kExitNotReady : kExitOk;
    }
    std::cerr << "NO waypoint files were written" << (notReady ? " (--allow-out-of-band writes them anyway)" : "") << ". See "
              << (outDir / "report.json").string() << ".\n";
    return notReady ? kExitNotReady : kExitUnsafe;
}

} // namespace fp::cli
