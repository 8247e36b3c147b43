#include "plan/Planner.h"

#include "mission/Validation.h"
#include "optim/ThreadPool.h"
#include "plan/StackedWaypoints.h"
#include "plan/StartPoints.h"
#include "plan/Untangle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace fp {

namespace {

// The verdict on r's path and what the operator is told (status and message); shared by a planned path and one
// edited by hand. fly: schedule and fly the path with the flight model; a cancelled plan is not flown, since the
// operator who pressed Cancel is waiting, and on a half-optimised path the schedule's fit can take tens of seconds.
void judgeAndDescribe(PlanResult& r, const RouteResult* route, bool fly) {
    r.verdict = judgePlan(*r.workspace, r.audit, r.cost, route);
    // The formation as it is flown (the schedule, drone-to-drone separation, the heading rate) is part of the verdict.
    if (fly) {
        FlightCheck flight = checkFlight(*r.workspace, r.path, r.flightOptions, r.audit.safe);
        for (auto& f : flight.findings) r.verdict.add(std::move(f));
        r.schedule = std::move(flight.schedule);
    } else {
        r.schedule = {};
        Finding f;
        f.severity = FindingSeverity::Requirement;
        f.kind = "flight_not_checked";
        f.message = "the path was not flown as ArduCopter flies it (the plan was cancelled first): Plan again, or open Export, which flies it";
        r.verdict.add(std::move(f));
    }
    std::ostringstream msg;
    msg << std::fixed << std::setprecision(2);
    // Notes (the route search's failure among them) are said at every level: they explain an odd path.
    std::string routeNote;
    for (const auto& f : r.verdict.findings)
        if (f.severity == FindingSeverity::Note && (f.kind == "route_search" || f.kind == "slow_cruise")) routeNote += " Note: " + f.message + ".";
    r.status = r.verdict.level;
    switch (r.verdict.level) {
    case PlanStatus::ReadyToFly:
        msg << "Ready to fly: centroid path " << r.audit.centroidLengthM << " m, ";
        if (r.audit.hasClearance()) msg << "least clearance " << std::setprecision(3) << r.audit.minClearanceM << " m, ";
        else msg << "no obstacle in the mission, ";
        msg << "heights " << std::setprecision(2) << r.audit.minHeightAboveTerrainM << " .. "
            << r.audit.maxHeightAboveTerrainM << " m above the ground; flown as ArduCopter flies it, formation within "
            << r.schedule.metrics.maxFormationErrorM << " m, cruise " << std::setprecision(1) << r.schedule.cruiseS << " s ("
            << std::setprecision(2) << r.schedule.cruiseFactor << " x). Switch each drone to AUTO at least "
            << std::setprecision(0) << std::ceil(r.schedule.takeoffNeedS + kSwitchOnMarginS) << " s before the start." << routeNote;
        break;
    case PlanStatus::NotReady:
        msg << "Collision-free but NOT ready to fly: " << r.verdict.describe(FindingSeverity::Requirement) << "." << routeNote;
        if (!r.audit.heightsInBand)
            msg << (r.workspace->heightsFollowTerrain
                        ? " Widen the altitude band, raise the waypoint count, or clear a corridor round the obstacles the path climbs over."
                        : " Let each drone's height follow its own ground (formation.heights_follow_terrain), widen the band or raise the waypoint count.");
        break;
    case PlanStatus::Unsafe:
        if (r.editedByHand)  // the operator's path, not the optimiser's: say what the edit did, not that no path exists
            msg << "The edited path is NOT safe: " << r.verdict.describe(FindingSeverity::Safety, 1) << "." << routeNote
                << " Move the waypoint clear, undo the edit, or plan again.";
        else
            msg << "No safe path found: in the best path found, " << r.verdict.describe(FindingSeverity::Safety, 1) << "." << routeNote
                << " Check that a corridor wide enough for the formation exists between take-off and landing, or lower obstacles, move take-off/landing, or narrow the formation.";
        break;
    case PlanStatus::Cancelled:
    case PlanStatus::Invalid:  // not a verdict's level
        break;
    }
    if (r.optimizer.cancelled) {
        r.status = PlanStatus::Cancelled;
        msg.str("");
        msg << "Cancelled after " << r.optimizer.iterations << " iterations; the best path so far is "
            << (r.verdict.level == PlanStatus::ReadyToFly ? "ready to fly"
                : r.verdict.level == PlanStatus::NotReady ? (fly ? "collision-free but not ready to fly"
                                                                   : "collision-free, not yet flown as ArduCopter flies it (Plan again, or open Export, which flies it)")
                                                             : "NOT safe")
            << "." << routeNote;
    }
    r.message = msg.str();
}

} // namespace

// What a re-judged plan keeps of the plan it came from: everything but what judging makes again (cost, audit,
// verdict, schedule, flight). The schedule's flown tracks are most of a plan's memory (three drones at 400 Hz: tens
// of MB on a 20,000-tree block); copying them only to replace them doubled each edit's peak.
static PlanResult withoutJudgement(const PlanResult& base) {
    PlanResult r;
    r.editedByHand = base.editedByHand;
    r.threadsRefused = base.threadsRefused;
    r.workspace = base.workspace;
    r.path = base.path;
    r.flightOptions = base.flightOptions;
    r.route = base.route;
    r.optimizer = base.optimizer;
    r.algorithm = base.algorithm;
    r.seed = base.seed;
    r.particles = base.particles;
    r.iterations = base.iterations;
    r.waypoints = base.waypoints;
    r.evaluations = base.evaluations;
    r.wallTimeS = base.wallTimeS;
    return r;
}

PlanResult reviewEditedPath(const PlanResult& base, const std::vector<Eigen::Vector3d>& centroid) {
    if (!base.workspace || centroid.size() < 2) return base;
    PlanResult r = withoutJudgement(base);
    r.path.centroid = centroid;
    // Scored, audited and judged exactly as a planned path is: the drones' paths follow from the centroid's.
    const PathProblem problem(r.workspace, int(centroid.size()) - 2);
    r.cost = problem.evaluatePath(r.path);
    r.audit = auditPlan(*r.workspace, r.path);
    r.optimizer.cancelled = false;
    r.waypoints = int(centroid.size()) - 2;
    r.editedByHand = true;
    judgeAndDescribe(r, nullptr, true);
    r.message = "Edited by hand. " + r.message;
    return r;
}

PlanResult reviewSavedPlan(const Mission& m, const FlightCheckOptions& flight, const std::string& why) {
    PlanResult r;
    r.flightOptions = flight;
    r.algorithm = m.optimizer.algorithm;
    r.seed = m.seed;
    Diagnostics diags;
    validateMission(m, m.sourcePath, diags);
    if (!diags.hasErrors()) r.workspace = buildWorkspace(m, diags);
    if (!r.workspace || diags.hasErrors()) {
        r.workspace.reset();
        r.message = diags.toString();
        return r;
    }
    if (!m.plan || m.plan->centroid.size() < 2 || m.plan->heightsM.size() != m.plan->centroid.size()) {
        r.message = "the mission has no plan saved with it";
        return r;
    }
    for (size_t i = 0; i < m.plan->centroid.size(); ++i) {
        const Eigen::Vector2d en = r.workspace->frame.toLocal(m.plan->centroid[i]);
        r.path.centroid.push_back({en.x(), en.y(), m.plan->heightsM[i]});
    }
    const PathProblem problem(r.workspace, int(r.path.centroid.size()) - 2);
    r.cost = problem.evaluatePath(r.path);
    r.audit = auditPlan(*r.workspace, r.path);
    r.waypoints = int(r.path.centroid.size()) - 2;
    r.editedByHand = m.plan->editedByHand;
    judgeAndDescribe(r, nullptr, true);
    r.message = (r.editedByHand ? "Edited by hand. " : "") +
                (why.empty() ? std::string("Saved with the mission and judged again on opening. ") : why) + r.message;
    return r;
}

SavedPlan savedPlanOf(const PlanResult& plan) {
    SavedPlan s;
    s.editedByHand = plan.editedByHand;
    if (!plan.workspace) return s;
    for (const Eigen::Vector3d& p : plan.path.centroid) {
        s.centroid.push_back(plan.workspace->frame.toGeo(p.head<2>()));
        s.heightsM.push_back(p.z());
    }
    return s;
}

PlanResult rescheduleFlight(const PlanResult& base, const FlightCheckOptions& options) {
    if (!base.workspace || base.status == PlanStatus::Invalid) return base;
    PlanResult r = withoutJudgement(base);
    r.cost = base.cost;
    r.audit = base.audit;
    r.flightOptions = options;
    const bool cancelled = r.optimizer.cancelled;
    judgeAndDescribe(r, r.editedByHand || r.route.found || r.route.reason.empty() ? nullptr : &r.route, true);
    if (r.editedByHand) r.message = "Edited by hand. " + r.message;  // as reviewEditedPath says it
    r.optimizer.cancelled = cancelled;
    return r;
}

int bandWaypointsFor(const Workspace& ws, const RouteResult& route) {
    const double legM = longestLegInBandM(ws);
    const double lengthM = route.found ? route.lengthM : (ws.landingM - ws.takeoffM).norm();
    return legM > 0 ? std::min(kMaxFreeWaypoints, int(std::ceil(lengthM / legM)) - 1) : 0;
}

int freeWaypointsFor(const Workspace& ws, int missionWaypoints, const RouteResult& route) {
    // At least one free waypoint per corner the route cannot do without, so that the swarm's start follows it.
    return std::max(missionWaypoints, std::min(kMaxFreeWaypoints, std::max(bandWaypointsFor(ws, route), routeCornersNeeded(ws, route))));
}

PlanResult planMission(const Mission& missionIn, const PlanOptions& opt) {
    const auto started = std::chrono::steady_clock::now();
    PlanResult r;
    Mission m = missionIn;
    if (opt.algorithm) m.optimizer.algorithm = *opt.algorithm;
    if (opt.seed) m.seed = *opt.seed;
    if (opt.particles) m.optimizer.particles = *opt.particles;
    if (opt.iterations) m.optimizer.iterations = *opt.iterations;
    if (opt.waypoints) m.waypoints = *opt.waypoints;
    if (opt.threads) m.optimizer.threads = *opt.threads;
    if (opt.seedRoute) m.seedRoute = *opt.seedRoute;
    r.algorithm = m.optimizer.algorithm;
    r.seed = m.seed;
    r.flightOptions = opt.flight;
    r.particles = m.optimizer.particles;
    r.iterations = m.optimizer.iterations;
    r.waypoints = m.waypoints;

    Diagnostics diags;
    validateMission(m, m.sourcePath, diags);
    if (diags.hasErrors()) {
        r.message = diags.toString();
        return r;
    }
    r.workspace = buildWorkspace(m, diags);
    if (!r.workspace) {
        r.message = diags.toString();
        return r;
    }
    std::string error;
    auto optimizer = makeOptimizer(m.optimizer.algorithm, m.optimizer.particles, m.optimizer.iterations, m.optimizer.paramsJson, &error);
    if (!optimizer) {
        r.message = (m.sourcePath.empty() ? std::string("<mission>") : m.sourcePath) + ": /optimizer: " + error;
        return r;
    }
    auto problemPtr = std::make_unique<PathProblem>(r.workspace, m.waypoints);
    std::vector<std::vector<double>> starts;
    if (m.seedRoute) {
        RouteControl routeControl;
        routeControl.shouldStop = opt.shouldStop;
        routeControl.onProgress = opt.onRouteProgress;
        starts = routeStartPoints(*problemPtr, m.optimizer.particles, m.seed, r.route, routeControl);
    }
    // Enough waypoints that no leg of the route is longer than the ground lets a straight leg stay in the band.
    if (const int n = freeWaypointsFor(*r.workspace, m.waypoints, r.route); n != m.waypoints) {
        problemPtr = std::make_unique<PathProblem>(r.workspace, n);
        if (m.seedRoute) starts = startPointsOnRoute(*problemPtr, r.route, m.optimizer.particles, m.seed);
    }
    const PathProblem& problem = *problemPtr;
    r.waypoints = problem.freeWaypoints();
    // "Plan from here": the operator's edited path is one of the swarm's start points (the first). Where the plan
    // needs more waypoints than the edit has, the edit is resampled keeping its corners, at cruise height (as a route would be).
    if (opt.startCentroid && opt.startCentroid->size() >= 2) {
        std::vector<Eigen::Vector3d> free;
        if (int(opt.startCentroid->size()) == problem.freeWaypoints() + 2) {
            free.assign(opt.startCentroid->begin() + 1, opt.startCentroid->end() - 1);
        } else {
            RouteResult edited;
            edited.found = true;
            for (const auto& p : *opt.startCentroid) edited.polyline.emplace_back(p.x(), p.y());
            free = routeToWaypoints(*r.workspace, edited, problem.freeWaypoints());
        }
        if (starts.empty()) starts.push_back(problem.encode(free));
        else starts.front() = problem.encode(free);
    }

    std::unique_ptr<ThreadPool> pool;
    try {
        pool = std::make_unique<ThreadPool>(m.optimizer.threads);
    } catch (const ThreadStartError& e) {
        r.threadsRefused = true;
        r.message = (m.sourcePath.empty() ? std::string("<mission>") : m.sourcePath) + ": /optimizer/threads: " + e.what() +
                    ". Fix: ask for fewer threads (optimizer.threads or --threads; 0 uses one per core).";
        return r;
    }
    RunControl control;
    control.pool = pool.get();
    control.shouldStop = opt.shouldStop;
    control.onIteration = opt.onIteration;
    if (opt.onBestPath)
        control.onBest = [&](const IterationReport& report, const std::vector<double>& x) {
            BestPathReport b;
            b.report = report;
            b.workspace = r.workspace;
            problem.decode(x.data(), b.path);
            opt.onBestPath(b);
        };
    r.optimizer = optimizer->run(problem, starts, m.seed, control);
    r.evaluations = r.optimizer.evaluations;

    problem.decode(r.optimizer.bestX.data(), r.path);
    r.cost = problem.cost().evaluate(r.path);
    spreadStackedWaypoints(problem, r.path, r.cost);
    mergeStackedWaypoints(problem, r.path, r.cost, bandWaypointsFor(*r.workspace, r.route));
    untanglePath(problem, r.path, r.cost);
    r.waypoints = int(r.path.centroid.size()) - 2;  // fewer where stacked waypoints were merged
    r.audit = auditPlan(*r.workspace, r.path);

    judgeAndDescribe(r, m.seedRoute ? &r.route : nullptr, !r.optimizer.cancelled);
    r.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}

} // namespace fp
