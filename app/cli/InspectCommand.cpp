// formation-planner-cli inspect: reads a ground station's mission (.waypoints, .txt, .plan) the way the planner
// would import it, and says what it holds and what it cannot represent.
#include "Commands.h"

#include "interop/MissionImport.h"
#include "io/TextFormat.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "plan/SafetyAudit.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fp::cli {

int runInspect(const Args& a) {
    if (a.positional.size() != 1) return usage("inspect takes one .waypoints, .txt or .plan file");
    const std::string path = a.positional[0];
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
        // Audit it as one drone of the mission's first drone's safe radius flying these points.
        Workspace single = *ws;
        single.drones = {ws->drones.front()};
        single.drones.front().offsetM.setZero();
        FormationPath fpth;
        fpth.centroid = p.points;
        fpth.drones = {p.points};
        fpth.headingRad.assign(p.points.size(), 0.0);
        const AuditResult audit = auditPlan(single, fpth);
        if (audit.legs == 0) {
            std::printf("path: %zu points, no leg to fly; NOT a flyable path\n", p.points.size());
            return kExitUnsafe;
        }
        const std::string clearance = audit.hasClearance() ? formatText("least clearance %.3f m (%s)", audit.minClearanceM, audit.closestObstacle.c_str())
                                                           : std::string("no obstacle in the mission");
        std::printf("path: %zu points, %.2f m; %s; height above terrain %.2f .. %.2f m (%s the band %.2f .. %.2f m); %s\n", p.points.size(),
                    audit.centroidLengthM, clearance.c_str(), audit.minHeightAboveTerrainM, audit.maxHeightAboveTerrainM,
                    audit.heightsInBand ? "inside" : "OUTSIDE", single.altitudeBandM.minM, single.altitudeBandM.maxM,
                    !audit.safe ? "NOT clear" : audit.hasClearance() ? "clear of every obstacle" : "clear of the ground");
        for (const auto& problem : audit.problems) std::cerr << path << ": " << problem << "\n";
        if (!audit.safe) return kExitUnsafe;
    }
    return kExitOk;
}

} // namespace fp::cli
