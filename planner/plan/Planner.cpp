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
    case PlanStatus::Safe: return "safe";
    case PlanStatus::Unsafe: return "unsafe";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::Invalid: return "invalid";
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

bool checkFlight(const Workspace& ws, const FormationPath& path, FlightSchedule& schedule, FlightMetrics& flight,
                 std::vector<std::string>& problems) {
    schedule = scheduleFlight(ws, path);
    MeasureOptions mo;
    mo.separationMarginM = ws.flight.separationMarginM;
    flight = measureFlight(schedule.flights, ws.drones, mo);
    std::ostringstream s;
    s << std::fixed << std::setprecision(2);
    bool apart = true;
    if (flight.worstSeparationDeficitM > 0) {
        const bool touching = flight.minSeparationM < flight.separationRequiredM - ws.flight.separationMarginM;
        apart = !touching;
        s << flight.separationPair << " pass " << flight.minSeparationM << " m apart at " << std::setprecision(1)
          << flight.minSeparationAtS << " s into the flight" << std::setprecision(2) << " (they must keep " << flight.separationRequiredM
          << " m: their safe radii plus " << ws.flight.separationMarginM << " m)";
        problems.push_back(s.str());
    }
    for (const auto& p : schedule.problems) problems.push_back(p);
    return apart;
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
    if (m.seedRoute) starts = routeStartPoints(problem, m.optimizer.particles, m.seed, r.route);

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
    const bool apart = checkFlight(*r.workspace, r.path, r.schedule, r.flight, r.audit.problems);

    const bool safe = r.cost.feasible && r.audit.safe && apart;
    std::ostringstream msg;
    if (r.optimizer.cancelled) {
        r.status = PlanStatus::Cancelled;
        msg << "Cancelled after " << r.optimizer.iterations << " iterations; the best path so far is " << (safe ? "safe" : "NOT safe") << ".";
    } else if (safe) {
        r.status = PlanStatus::Safe;
        msg << std::fixed << std::setprecision(2) << "Safe plan: centroid path " << r.audit.centroidLengthM << " m, least clearance "
            << std::setprecision(3) << r.audit.minClearanceM << " m.";
    } else {
        r.status = PlanStatus::Unsafe;
        msg << "No safe path found: the best path found still ";
        msg << (r.audit.problems.empty() ? "breaks a constraint" : r.audit.problems.front()) << ".";
        if (m.seedRoute && !r.route.found) msg << " The route search found " << r.route.reason << ".";
        msg << " Check that a corridor wide enough for the formation exists between take-off and landing, or lower obstacles, move take-off/landing, or narrow the formation.";
    }
    r.message = msg.str();
    r.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return r;
}

} // namespace fp
