#include "plan/PlanReport.h"
#include "plan/FlightReport.h"
#include "plan/PlanFolder.h"
#include "io/TextFormat.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>

namespace fp {

namespace {
nlohmann::ordered_json costJson(const Fitness& c) {
    nlohmann::ordered_json j = {{"total", c.total}};
    for (const FitnessTerm& t : c.terms) j[t.name] = t.value;
    j["feasible"] = c.feasible;
    j["collision_free"] = c.collisionFree;
    j["violation"] = c.violation;
    j["band_violation_m"] = c.bandViolationM;
    j["ranked_by"] = toString(c.rankedBy());
    j["ranked_value"] = c.rankedValue();
    j["fitness"] = c.fitness();
    return j;
}
} // namespace

std::string planReportJson(const Mission& m, const PlanResult& r, const std::vector<std::string>& files, const ExportFence* fence) {
    nlohmann::ordered_json j;
    j["mission"] = m.name;
    j["source"] = m.sourcePath;
    j["status"] = toString(r.status);
    // "safe": collision-free by the audit (levels 1 and 2); "ready_to_fly": the first level only.
    j["safe"] = r.workspace && r.verdict.level != PlanStatus::Unsafe && r.status != PlanStatus::Invalid;
    j["ready_to_fly"] = r.workspace && r.verdict.level == PlanStatus::ReadyToFly && r.status != PlanStatus::Invalid;
    j["message"] = r.message;
    nlohmann::ordered_json findings = nlohmann::ordered_json::array();
    for (const auto& f : r.verdict.findings) {
        nlohmann::ordered_json o = {{"severity", toString(f.severity)}, {"kind", f.kind}};
        if (!f.drone.empty()) o["drone"] = f.drone;
        if (f.leg >= 0) o["leg"] = f.leg;
        o["amount_m"] = f.amountM;
        o["message"] = f.message;
        findings.push_back(o);
    }
    j["verdict"] = {{"level", toString(r.verdict.level)}, {"headline", headline(r.verdict.level)}, {"findings", findings}};
    j["algorithm"] = r.algorithm;
    j["seed"] = r.seed;
    j["particles"] = r.particles;
    j["iterations"] = r.iterations;
    j["iterations_run"] = r.optimizer.iterations;
    j["waypoints"] = r.waypoints;
    j["cost"] = costJson(r.cost);
    const AuditResult& a = r.audit;
    j["centroid_length_m"] = a.centroidLengthM;
    j["centroid_horizontal_length_m"] = a.centroidHorizontalLengthM;
    if (m.reference && m.reference->formationDiscM > 0) {
        j["reference"] = {{"straight_m", m.reference->straightM},
                          {"uav_disc_m", m.reference->uavDiscM},
                          {"formation_disc_m", m.reference->formationDiscM},
                          {"centroid_over_formation_disc", a.centroidLengthM / m.reference->formationDiscM}};
    }
    if (a.hasClearance()) j["min_clearance_m"] = a.minClearanceM;  // absent when the mission has no obstacle
    j["closest"] = a.closestObstacle;
    j["height_above_terrain_m"] = {{"min", a.minHeightAboveTerrainM}, {"max", a.maxHeightAboveTerrainM}, {"in_band", a.heightsInBand}};
    j["formation_max_error_m"] = a.maxFormationErrorM;
    j["shortest_leg_m"] = a.shortestLegM;
    j["heading_turn_deg"] = {{"formation", a.headingTurn.formationDeg}, {"path", a.headingTurn.pathDeg}};
    j["problems"] = a.problems;
    j["route_seed"] = {{"found", r.route.found}, {"length_m", r.route.lengthM}, {"clearance_m", r.route.clearanceM}, {"reason", r.route.reason},
                       {"grid_m", r.route.cellM}, {"expansions", r.route.expansions}, {"gave_up", r.route.gaveUp}, {"cancelled", r.route.cancelled}};
    j["evaluations"] = r.evaluations;
    j["wall_time_s"] = r.wallTimeS;
    // The best under the cost it is ranked by (never rising while that cost stays), and which cost that is.
    nlohmann::ordered_json curve = nlohmann::ordered_json::array(), rankedBy = nlohmann::ordered_json::array();
    for (const auto& it : r.optimizer.history) {
        curve.push_back(it.best.rankedValue());
        rankedBy.push_back(toString(it.best.rankedBy()));
    }
    j["best_cost_per_iteration"] = curve;
    j["best_ranked_by_per_iteration"] = rankedBy;
    nlohmann::ordered_json drones = nlohmann::ordered_json::array();
    if (r.workspace)
        for (size_t i = 0; i < r.workspace->drones.size(); ++i) {
            nlohmann::ordered_json d = {{"name", r.workspace->drones[i].name}};
            if (i < files.size()) d["file"] = files[i];
            if (i < r.schedule.droneLegSpeedsMps.size()) {
                nlohmann::ordered_json speeds = nlohmann::ordered_json::array();
                for (double v : r.schedule.droneLegSpeedsMps[i]) speeds.push_back(round3(v));
                d["leg_speeds_mps"] = speeds;
            }
            drones.push_back(d);
        }
    j["drones"] = drones;
    if (fence && r.workspace) {
        // What every drone's .plan holds as its geofence, against ArduCopter's fence store (docs/interop.md).
        const FenceSelection& f = fence->fence;
        nlohmann::ordered_json g = {{"store_bytes", fence->capacity.storageBytes},
                                    {"store_items", fence->capacity.maxItems()},
                                    {"polygon_vertices", kBoxFenceVertices},
                                    {"exclusion_circles", f.kept.size()},
                                    {"bytes", fenceBytes(kBoxFenceVertices, f.kept.size())},
                                    {"items", kBoxFenceVertices + int(f.kept.size())},
                                    {"obstacles", f.obstacles},
                                    {"left_out", f.leftOut}};
        if (!f.all() && std::isfinite(f.nearestLeftOutM)) {
            g["nearest_left_out_m"] = round3(f.nearestLeftOutM);
            g["nearest_left_out"] = obstacleName(*r.workspace, f.nearestLeftOut);
        }
        g["kml_obstacles"] = fence->kml.kept.size();
        g["note"] = fence->note;
        j["geofence"] = g;
    }
    if (r.workspace && !r.schedule.flights.empty()) {
        j["schedule"] = flightScheduleJson(r.schedule);
        j["flight"] = flightMetricsJson(r.schedule.metrics, r.schedule.startS);
    }
    return j.dump(1) + "\n";
}

namespace {
std::string firstNonFiniteCost(const Fitness& c, const std::string& where) {
    for (const FitnessTerm& t : c.terms)
        if (!std::isfinite(t.value)) return where + "." + t.name;
    for (auto [v, k] : {std::pair{c.total, "total"}, {c.violation, "violation"}, {c.bandViolationM, "band_violation_m"}, {c.fitness(), "fitness"}})
        if (!std::isfinite(v)) return where + "." + k;
    return {};
}
} // namespace

std::string firstNonFiniteOutput(const PlanResult& r) {
    if (auto w = firstNonFiniteCost(r.cost, "cost"); !w.empty()) return w;
    for (const auto& it : r.optimizer.history) {
        if (auto w = firstNonFiniteCost(it.best, "iteration " + std::to_string(it.iteration) + " best"); !w.empty()) return w;
        if (!std::isfinite(it.meanFitness)) return "iteration " + std::to_string(it.iteration) + " mean";
    }
    const AuditResult& a = r.audit;
    for (auto [v, k] : {std::pair{a.centroidLengthM, "centroid length"}, {a.centroidHorizontalLengthM, "centroid horizontal length"},
                        {a.minClearanceM, "least clearance"}, {a.minHeightAboveTerrainM, "least height above terrain"},
                        {a.maxHeightAboveTerrainM, "greatest height above terrain"}, {a.maxFormationErrorM, "formation error"},
                        {a.shortestLegM, "shortest leg"}, {r.route.lengthM, "route length"}, {r.route.clearanceM, "route clearance"}})
        if (!std::isfinite(v)) return k;
    for (size_t i = 0; i < r.path.drones.size(); ++i)
        for (size_t j = 0; j < r.path.drones[i].size(); ++j)
            if (!r.path.drones[i][j].allFinite()) return "drone " + std::to_string(i + 1) + " waypoint " + std::to_string(j);
    return {};
}

std::string convergenceCsv(const PlanResult& r) {
    // best: the best so far under ranked_by (cost: J; band_violation_m, collision_m: metres), never rising while
    // ranked_by stays. mean_fitness: the swarm's mean of J plus the penalties (Fitness::fitness).
    // One column per term of the plan's cost, named and ordered as the cost names them.
    const FitnessTerms& names = r.cost.terms.size() || r.optimizer.history.empty() ? r.cost.terms : r.optimizer.history.front().best.terms;
    std::string s = "iteration,evaluations,ranked_by,best,best_total";
    for (const FitnessTerm& t : names) s += std::string(",") + t.name;
    s += ",feasible,collision_m,band_violation_m,mean_fitness\n";
    for (const auto& it : r.optimizer.history) {
        s += formatText("%d,%ld,%s,%.6f,%.6f", it.iteration, it.evaluations, toString(it.best.rankedBy()), it.best.rankedValue(), it.best.total);
        for (const FitnessTerm& t : names) s += formatText(",%.6f", it.best.terms.value(t.name));
        s += formatText(",%d,%.6f,%.6f,%.6f\n", it.best.feasible ? 1 : 0, it.best.violation, it.best.bandViolationM, it.meanFitness);
    }
    return s;
}

} // namespace fp
