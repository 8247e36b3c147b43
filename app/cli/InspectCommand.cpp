// formation-planner-cli inspect: reads a ground station's mission (.waypoints, .txt, .plan) the way the planner
// would import it, and says what it holds and what it cannot represent.
#include "Commands.h"

#include "export/WaypointsWriter.h"
#include "interop/MissionImport.h"
#include "io/TextFormat.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "io/FolderTransaction.h"
#include "plan/SafetyAudit.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fp::cli {

int runInspect(const Args& a) {
    if (a.positional.size() != 1) return usage("inspect takes one .waypoints, .txt or .plan file");
    const std::string path = a.positional[0];
    // A file of a plan folder a kill left mid-change: the folder's earlier plan is put back first.
    const FolderRecovery back = recoverFolder(std::filesystem::path(path).parent_path().empty() ? "." : std::filesystem::path(path).parent_path().string());
    if (back.found) std::cerr << back.message << (back.ok ? ".\n" : "\n");
    if (!back.ok) return kExitBadInput;  // the folder may hold a mix: not an input to read
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::cerr << path << ": cannot be opened. Fix: check the path.\n";
        return kExitBadInput;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const bool isPlan = path.size() > 5 && path.substr(path.size() - 5) == ".plan";
    std::vector<MissionItem> items;
    Diagnostics diags;
    if (isPlan) {
        PlanRead r = readQgcPlanText(text, path);
        items = r.items;
        diags = r.diagnostics;
    } else {
        WaypointsRead r = readWaypointsText(text, path);
        items = r.items;
        diags = r.diagnostics;
    }
    std::cerr << diags.toString();
    if (diags.hasErrors()) return kExitBadInput;
    for (const auto& it : items) {
        std::printf("%3d  %-28s %-24s %13.8f %13.8f %10.3f\n", it.seq, commandName(it.command).c_str(), frameName(it.frame).c_str(),
                    it.latDeg, it.lonDeg, it.altM);
    }
    if (a.has("mission")) {
        auto mission = load(*a.get("mission"));
        if (!mission) return kExitBadInput;
        Diagnostics d;
        auto ws = buildWorkspace(*mission, d);
        if (!ws) {
            std::cerr << d.toString();
            return kExitBadInput;
        }
        const ImportedPath p = missionItemsToPath(*ws, items);
        for (const auto& n : p.notes) std::cerr << path << ": " << n << "\n";
        if (p.points.size() < 2) {
            std::cerr << path << ": the mission has fewer than two flown points; there is no path to audit.\n";
            return kExitBadInput;
        }
        // Which of the mission's drones flies this file: --drone, else the one whose file name it has (UAV2.plan),
        // else the one whose own take-off spot is home; its safe radius is the one audited.
        size_t drone = ws->drones.size();
        const std::string stem = std::filesystem::path(path).stem().string();
        if (a.has("drone")) {
            for (size_t i = 0; i < ws->drones.size(); ++i)
                if (ws->drones[i].name == *a.get("drone")) drone = i;
            if (drone == ws->drones.size()) {
                std::string names;
                for (const auto& dr : ws->drones) names += (names.empty() ? "" : ", ") + dr.name;
                return usage("--drone " + *a.get("drone") + " is not a drone of the mission (" + names + ")");
            }
        }
        for (size_t i = 0; i < ws->drones.size() && drone == ws->drones.size(); ++i)
            if (waypointsFileName(ws->drones[i].name, "") == stem) drone = i;
        if (drone == ws->drones.size() && !items.empty() && items.front().seq == 0 && positionProblem(items.front()).empty()) {
            const Eigen::Vector2d home = ws->frame.toLocal({items.front().latDeg, items.front().lonDeg});
            double best = 1.0;  // metres: only a drone whose take-off spot is where this mission's home is
            for (size_t i = 0; i < ws->drones.size(); ++i) {
                const double dist = (droneGroundSpot(*ws, i, true) - home).norm();
                if (dist < best) best = dist, drone = i;
            }
        }
        if (drone == ws->drones.size()) {
            drone = 0;
            std::cerr << path << ": neither --drone, the file name nor the home position names a drone of the mission; audited with "
                      << ws->drones.front().name << "'s safe radius.\n";
        }
        Workspace single = *ws;
        single.drones = {ws->drones[drone]};
        single.drones.front().offsetM.setZero();
        FormationPath fpth;
        fpth.centroid = p.points;
        fpth.drones = {p.points};
        fpth.headingRad.assign(p.points.size(), 0.0);
        AuditResult audit = auditPlan(single, fpth);
        if (audit.legs == 0) {
            std::printf("%s: %zu points, no leg to fly; NOT a flyable path\n", single.drones.front().name.c_str(), p.points.size());
            return kExitUnsafe;
        }
        // Each landing descends straight down: its spot must be clear of every obstacle by the safe radius.
        for (const Eigen::Vector2d& spot : p.landingsM)
            for (size_t k = 0; k < ws->obstacles.size(); ++k) {
                const double c = (spot - ws->obstacles[k].centerM).norm() - ws->obstacles[k].radiusM - single.drones.front().safeRadiusM;
                if (c < 0) {
                    audit.safe = false;
                    audit.problems.push_back("the landing descends inside " + obstacleName(*ws, k) + "'s safety cylinder");
                }
            }
        for (const auto& pr : audit.problems) std::cerr << path << ": " << single.drones.front().name << ": " << pr << "\n";
        const std::string clearance = audit.hasClearance() ? formatText("least clearance %.3f m (%s)", audit.minClearanceM, audit.closestObstacle.c_str())
                                                           : std::string("no obstacle in the mission");
        std::printf("%s: %zu points, %.2f m; %s; height above terrain %.2f .. %.2f m (band %.2f .. %.2f m%s); %s\n",
                    single.drones.front().name.c_str(), p.points.size(), audit.centroidLengthM, clearance.c_str(),
                    audit.minHeightAboveTerrainM, audit.maxHeightAboveTerrainM, ws->altitudeBandM.minM, ws->altitudeBandM.maxM,
                    audit.heightsInBand ? ", inside" : ", OUTSIDE",
                    !audit.safe ? "NOT clear" : audit.hasClearance() ? "clear of every obstacle" : "clear of the ground");
        if (!audit.safe) return kExitUnsafe;
    }
    return kExitOk;
}

} // namespace fp::cli
