#include "plan/Planner.h"

#include "mission/Validation.h"
#include "optim/ThreadPool.h"
#include "plan/StartPoints.h"

#include <chrono>
#include <iomanip>
#include <sstream>

namespace fp {

const char* toString(PlanStatus s) {
    switch (s) {
    case PlanStatus::ReadyToFly: return "ready_to_fly";
    case PlanStatus::NotReady: return "not_ready";
    case PlanStatus::Unsafe: return "unsafe";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::Invalid: return "invalid";
    }
    return "?";
}

const char* headline(PlanStatus s) {
    switch (s) {
    case PlanStatus::ReadyToFly: return headline(VerdictLevel::ReadyToFly);
    case PlanStatus::NotReady: return headline(VerdictLevel::NotReady);
    case PlanStatus::Unsafe: return headline(VerdictLevel::Unsafe);
    case PlanStatus::Cancelled: return "Cancelled";
    case PlanStatus::Invalid: return "Invalid mission";
    }
    return "?";
}

namespace {

// Waypoints stacked on each other (legs of a few centimetres) are not flyable: an autopilot's acceptance
// radius swallows them. Move each such waypoint to the middle of the longest leg, which keeps the path's
// shape, and keep the change only if the path stays as good (re-scored: what is scored is what is flown).
void spreadStackedWaypoints(const PathProblem& problem, FormationPath& path, CostBreakdown& cost) {
    const double minLegM = 0.5;
    for (int pass = 0; pass < problem.freeWaypoints(); ++pass) {
        auto& c = path.centroid;
        size_t stacked = 0;
        for (size_t j = 1; j + 1 < c.size() && !stacked; ++j)
            if ((c[j] - c[j - 1]).norm() < minLegM || (c[j + 1] - c[j]).norm() < minLegM) stacked = j;
        if (!stacked) return;
        FormationPath trial = path;
        trial.centroid.erase(trial.centroid.begin() + long(stacked));
        size_t longest = 1;
        for (size_t j = 1; j < trial.centroid.size(); ++j)
            if ((trial.centroid[j] - trial.centroid[j - 1]).norm() > (trial.centroid[longest] - trial.centroid[longest - 1]).norm())
                longest = j;
        trial.centroid.insert(trial.centroid.begin() + long(longest), 0.5 * (trial.centroid[longest] + trial.centroid[longest - 1]));
        const CostBreakdown trialCost = problem.evaluatePath(trial);
        if (!trialCost.feasible && cost.feasible) return;
        if (trialCost.total > cost.total + 0.05) return;
        path = std::move(trial);
        cost = trialCost;
    }
}

} // namespace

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
    PathProblem problem(r.workspace, m.waypoints);

    std::vector<std::vector<double>> starts;
    if (m.seedRoute) {
        RouteControl routeControl;
        routeControl.shouldStop = opt.shouldStop;
        routeControl.onProgress = opt.onRouteProgress;
        starts = routeStartPoints(problem, m.optimizer.particles, m.seed, r.route, routeControl);
    }

    ThreadPool pool(m.optimizer.threads);
    RunControl control;
    control.pool = &pool;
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
    r.audit = auditPlan(*r.workspace, r.path);

    r.verdict = judgePlan(*r.workspace, r.audit, r.cost, m.seedRoute ? &r.route : nullptr);
    FlightCheck flight = checkFlight(*r.workspace, r.path);
    for (auto& f : flight.findings) r.verdict.add(std::move(f));
    r.schedule = std::move(flight.schedule);
    r.flight = std::move(flight.metrics);
    std::ostringstream msg;
    msg << std::fixed << std::setprecision(2);
    // Notes (the route search's failure among them) are said at every level: they explain an odd path.
    std::string routeNote;
    for (const auto& f : r.verdict.findings)
        if (f.severity == FindingSeverity::Note) routeNote += " Note: " + f.message + ".";
    switch (r.verdict.level) {
    case VerdictLevel::ReadyToFly:
        r.status = PlanStatus::ReadyToFly;
        msg << "Ready to fly: centroid path " << r.audit.centroidLengthM << " m, least clearance " << std::setprecision(3)
            << r.audit.minClearanceM << " m, heights " << std::setprecision(2) << r.audit.minHeightAboveTerrainM << " .. "
            << r.audit.maxHeightAboveTerrainM << " m above the ground." << routeNote;
        break;
    case VerdictLevel::NotReady:
        r.status = PlanStatus::NotReady;
        msg << "Collision-free but NOT ready to fly: " << r.verdict.describe(FindingSeverity::Requirement) << "." << routeNote;
        if (!r.audit.heightsInBand)
            msg << " Widen the altitude band, raise the waypoint count, or let the heights follow the terrain"
                   " (formation.heights_follow_terrain).";
        break;
    case VerdictLevel::Unsafe:
        r.status = PlanStatus::Unsafe;
        msg << "No safe path found: in the best path found, " << r.verdict.describe(FindingSeverity::Safety, 1) << "." << routeNote
            << " Check that a corridor wide enough for the formation exists between take-off and landing, or lower obstacles, move take-off/landing, or narrow the formation.";
        break;
    }
    if (r.optimizer.cancelled) {
        r.status = PlanStatus::Cancelled;
        msg.str("");
        msg << "Cancelled after " << r.optimizer.iterations << " iterations; the best path so far is "
            << (r.verdict.level == VerdictLevel::ReadyToFly ? "ready to fly"
                : r.verdict.level == VerdictLevel::NotReady ? "collision-free but not ready to fly"
                                                             : "NOT safe")
            << "." << routeNote;
    }
    r.message = msg.str();
    r.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}

} // namespace fp
