#include "plan/PlanFolder.h"

#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/ParamFile.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "plan/FlightReport.h"
#include "plan/PlanReport.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fp {

namespace {
std::atomic<long long> exportFencesChosen_{0};
} // namespace

long long exportFencesChosen() { return exportFencesChosen_.load(std::memory_order_relaxed); }

ExportFence exportFence(const PlanResult& result, const FenceCapacity& capacity) {
    ExportFence f;
    f.capacity = capacity;
    if (!result.workspace) return f;
    const Workspace& ws = *result.workspace;
    const auto paths = fencePaths(ws, result.path, result.schedule.flights);
    // Both from one ranking, as deep as the larger needs (plan.kml's); none when the fence keeps every obstacle.
    const size_t fenceLimit = fenceCircleLimit(capacity, kBoxFenceVertices);
    const size_t kmlLimit = std::max(kKmlObstacleLimit, fenceLimit);
    const FenceRanking ranking = ws.obstacles.size() > fenceLimit ? rankFenceCircles(ws, paths, kmlLimit + 1)
                                                                  : FenceRanking{ws.obstacles.size(), 0, false, {}};
    f.fence = selectFenceCircles(ranking, fenceLimit);
    f.kml = selectFenceCircles(ranking, kmlLimit);
    exportFencesChosen_.fetch_add(1, std::memory_order_relaxed);
    if (!f.fence.all()) {
        f.note = "Geofence: " + fenceLeftOutNote(f.fence) + ". " + fenceStoreName(capacity) + " holds the box and the " + std::to_string(f.fence.kept.size()) +
                 " circles nearest the drones' paths";
        if (std::isfinite(f.fence.nearestLeftOutM) && f.fence.nearestLeftOutM > 0)
            f.note += formatText(": a drone flying this plan does not reach a left-out one without leaving its path by more than %.2f m",
                                 f.fence.nearestLeftOutM);
        else if (std::isfinite(f.fence.nearestLeftOutM))
            f.note += "; a drone's path enters " + obstacleName(ws, f.fence.nearestLeftOut) + ", which is left out: the plan is not safe as it is";
        f.note += ".";
    }
    return f;
}

PlanFolderFiles planFolderFiles(const Mission& mission, const PlanResult& result, bool writeMissions, const ExportFence* fence) {
    PlanFolderFiles out;
    if (!result.workspace) {
        out.error = "there is no plan to write";
        return out;
    }
    // Validation keeps every figure finite; a figure that is not means a bug, and nothing is written from it.
    if (const std::string bad = firstNonFiniteOutput(result); !bad.empty()) {
        out.error = "internal error: the plan's " + bad + " is not a finite number";
        return out;
    }
    const Workspace& ws = *result.workspace;
    if (writeMissions) out.fence = fence ? *fence : exportFence(result);
    for (size_t i = 0; i < ws.drones.size(); ++i) {
        const std::string name = waypointsFileName(ws.drones[i].name);
        const std::string planName = waypointsFileName(ws.drones[i].name, ".plan");
        if (!writeMissions || i >= result.schedule.items.size()) {
            // Files from an earlier run beside a report that withholds them could be flown by mistake.
            out.change.remove.push_back(name);
            out.change.remove.push_back(planName);
            continue;
        }
        const auto& items = result.schedule.items[i];
        for (const auto& it : items)
            if (!std::isfinite(it.latDeg) || !std::isfinite(it.lonDeg) || !std::isfinite(it.altM) || !std::isfinite(it.param2)) {
                out.error = "internal error: " + name + " row " + std::to_string(it.seq) + " has a figure that is not a finite number";
                out.change = {};
                out.missionFiles.clear();
                return out;
            }
        PlanExportOptions popt;
        popt.cruiseSpeedMps = result.schedule.cruiseSpeedMps;
        popt.exclusionCircles = out.fence.fence.kept;
        out.change.write.emplace_back(name, formatWaypoints(items));
        out.change.write.emplace_back(planName, qgcPlanText(ws, items, i, popt));
        out.missionFiles.push_back(name);
    }
    if (writeMissions && !out.missionFiles.empty()) {
        KmlOptions kopt;
        kopt.drawn = out.fence.kml;
        kopt.fence = out.fence.fence.kept;
        kopt.fenceNote = out.fence.note;
        out.change.write.emplace_back("plan.kml", kmlText(ws, result.path, mission.name, kopt));
        out.change.write.emplace_back("vehicle.param",
                                      paramFileText(ws.flight.vehicle, "The ArduCopter parameters the plan \"" + mission.name +
                                                                           "\" was made for: load them into each drone (Mission Planner: Config > "
                                                                           "Full Parameter List > Load from file) or plan with the drones' own "
                                                                           "(the app's Mission > Vehicle parameters, the command line's "
                                                                           "--vehicle-params).\nStart " +
                                                                           (result.schedule.startGiven ? utcTimeOfDay(result.schedule.startS) + " UTC" : std::string("not given")) + "."));
    } else {
        out.change.remove.push_back("plan.kml");
        out.change.remove.push_back("vehicle.param");
    }
    // `simulate`'s outputs describe the files it flew: a new plan in the folder makes them another plan's (once an
    // unsafe plan removed the waypoints and simulation.json still said "ok": true beside its report).
    out.change.remove.push_back("simulation.json");
    out.change.remove.push_back("simulation.csv");
    out.change.write.emplace_back("report.json", planReportJson(mission, result, out.missionFiles, writeMissions && !out.missionFiles.empty() ? &out.fence : nullptr));
    out.change.write.emplace_back("convergence.csv", convergenceCsv(result));
    out.ok = true;
    return out;
}

} // namespace fp
