#include "study/Study.h"

#include "io/TextFormat.h"
#include "mission/Validation.h"
#include "optim/ThreadPool.h"
#include "plan/Planner.h"
#include "plan/SafetyAudit.h"
#include "plan/StartPoints.h"
#include "cost/RangeTerm.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <chrono>
#include <mutex>

namespace fp {

bool parseAlgorithmToken(const std::string& token, std::string& name, std::string& paramsJson, std::string* error) {
    nlohmann::json params = nlohmann::json::object();
    size_t start = 0;
    bool first = true;
    for (;;) {
        const size_t plus = token.find('+', start);
        const std::string part = token.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
        if (first) {
            name = part;
            first = false;
        } else {
            const size_t eq = part.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == part.size()) {
                if (error) *error = "\"" + token + "\": parameters are key=value, joined by '+'";
                return false;
            }
            const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
            char* end = nullptr;
            const double number = parseDecimal(value.c_str(), &end);
            if (end && *end == '\0') params[key] = number;
            else params[key] = value;
        }
        if (plus == std::string::npos) break;
        start = plus + 1;
    }
    if (name.empty()) {
        if (error) *error = "\"" + token + "\": no algorithm name";
        return false;
    }
    paramsJson = params.dump();
    return true;
}

StudyResult runStudy(const Mission& missionIn, const StudySpec& spec) {
    const auto started = std::chrono::steady_clock::now();
    StudyResult out;
    Mission m = missionIn;
    if (spec.particles) m.optimizer.particles = *spec.particles;
    if (spec.iterations) m.optimizer.iterations = *spec.iterations;
    if (spec.seedRoute) m.seedRoute = *spec.seedRoute;
    out.missionName = m.name;
    out.particles = m.optimizer.particles;
    out.seedRoute = m.seedRoute;
    out.evaluationBudget = spec.evaluations.value_or(0);
    out.iterations = m.optimizer.iterations;
    if (spec.runs < 1) {
        out.error = "--runs must be at least 1";
        return out;
    }
    if (spec.algorithms.empty()) {
        out.error = "no algorithms to compare";
        return out;
    }
    Diagnostics diags;
    validateMission(m, m.sourcePath, diags);
    auto ws = diags.hasErrors() ? nullptr : buildWorkspace(m, diags);
    if (!ws) {
        out.error = diags.toString();
        return out;
    }
    // With an evaluation budget, each algorithm's iteration count is what the budget buys it (TLBO spends two
    // evaluations per learner per iteration), so schedules over the iterations (inertia, clamps) still run
    // their whole course; the budget itself is enforced exactly by the run control.
    auto iterationsFor = [&](const std::string& name) {
        if (!spec.evaluations) return out.iterations;
        const long perIteration = long(out.particles) * (name == "tlbo" ? 2 : 1);
        return int(std::max<long>(1, *spec.evaluations / perIteration));
    };
    std::vector<std::string> names(spec.algorithms.size()), params(spec.algorithms.size());
    for (size_t a = 0; a < spec.algorithms.size(); ++a) {
        std::string err;
        if (!parseAlgorithmToken(spec.algorithms[a], names[a], params[a], &err) ||
            !makeOptimizer(names[a], out.particles, iterationsFor(names[a]), params[a], &err)) {
            out.error = spec.algorithms[a] + ": " + err;
            return out;
        }
    }
    // The waypoint count the product would plan with (more over curved ground: docs/planner.md), so the study
    // measures the problem the product solves. The route does not depend on the seed: found once.
    auto problemPtr = std::make_unique<PathProblem>(ws, m.waypoints);
    RouteResult route;
    if (m.seedRoute) {
        RouteControl routeControl;
        routeControl.shouldStop = spec.shouldStop;
        route = findProblemRoute(*problemPtr, routeControl);
    }
    if (const int n = freeWaypointsFor(*ws, m.waypoints, route); n != m.waypoints) problemPtr = std::make_unique<PathProblem>(ws, n);
    const PathProblem& problem = *problemPtr;
    // Start points per seed, shared by every algorithm: the same seed starts every algorithm from the same place.
    std::vector<std::vector<std::vector<double>>> starts(size_t(spec.runs));
    if (m.seedRoute)
        for (int r = 0; r < spec.runs; ++r) starts[size_t(r)] = startPointsOnRoute(problem, route, out.particles, spec.baseSeed + std::uint64_t(r));

    out.algorithms.resize(spec.algorithms.size());
    for (size_t a = 0; a < spec.algorithms.size(); ++a) {
        out.algorithms[a].algorithm = spec.algorithms[a];
        out.algorithms[a].runs.resize(size_t(spec.runs));
    }
    const size_t total = spec.algorithms.size() * size_t(spec.runs);
    // Jobs are handed out longest first (by evaluations a run: TLBO's two a learner an iteration), so the threads
    // finish together instead of one running the last long runs alone; each run's result goes to its own slot, so
    // the order changes no result.
    std::vector<size_t> order(total);
    for (size_t i = 0; i < total; ++i) order[i] = i;
    auto runCost = [&](size_t job) {
        const size_t a = job / size_t(spec.runs);
        return long(iterationsFor(names[a])) * (names[a] == "tlbo" ? 2 : 1);
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return runCost(x) > runCost(y); });
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;
    ThreadPool pool(spec.threads);
    pool.parallelFor(total, [&](size_t slot) {
        const size_t job = order[slot];
        const size_t a = job / size_t(spec.runs), r = job % size_t(spec.runs);
        StudyRun& run = out.algorithms[a].runs[r];
        run.seed = spec.baseSeed + r;
        if (cancelled || (spec.shouldStop && spec.shouldStop())) {
            cancelled = true;
            return;
        }
        const auto t0 = std::chrono::steady_clock::now();
        std::string err;
        auto optimizer = makeOptimizer(names[a], out.particles, iterationsFor(names[a]), params[a], &err);
        RunControl control;
        control.maxEvaluations = out.evaluationBudget;
        control.stopHopelessEvaluations = true;  // a study records only the best (its curves are the best so far)
        control.shouldStop = [&] { return cancelled.load() || (spec.shouldStop && spec.shouldStop()); };
        const OptimizerResult res = optimizer->run(problem, starts[r], run.seed, control);
        if (res.cancelled) cancelled = true;
        for (const auto& h : res.history) {
            run.bestFitness.push_back(h.best.fitness());
            run.evaluations.push_back(h.evaluations);
        }
        run.final = res.best;
        FormationPath path;
        problem.decode(res.bestX.data(), path);
        const AuditResult audit = auditPlan(*ws, path);
        run.safe = res.best.collisionFree && audit.safe;
        run.inBand = run.safe && audit.heightsInBand;
        run.centroidLengthM = pathLengthM(path.centroid);
        run.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const int d = ++done;
        if (spec.onProgress) {
            std::lock_guard<std::mutex> lock(progressMutex);
            spec.onProgress(d, int(total));
        }
    });
    out.cancelled = cancelled;
    out.ok = !cancelled;
    if (cancelled) out.error = "cancelled";
    out.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
}

} // namespace fp
