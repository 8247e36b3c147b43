#include "plan/StartPoints.h"

#include "base/Random.h"

namespace fp {

RouteResult findProblemRoute(const PathProblem& problem, const RouteControl& control) {
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    const size_t n = size_t(problem.freeWaypoints());
    return findRoute(problem.workspace(), {lo[0], lo[n]}, {hi[0], hi[n]}, control);
}

std::vector<std::vector<double>> startPointsOnRoute(const PathProblem& problem, const RouteResult& route, int population,
                                                    std::uint64_t seed) {
    std::vector<std::vector<double>> starts;
    if (!route.found) return starts;
    const int n = problem.freeWaypoints();
    const std::vector<double> x0 = problem.encode(routeToWaypoints(problem.workspace(), route, n));
    starts.push_back(x0);
    Random rng(seed ^ 0x5eedc0ffeeull);
    const int cloud = std::max(0, population / 5 - 1);
    for (int c = 0; c < cloud; ++c) {
        std::vector<double> x = x0;
        for (int j = 0; j < n; ++j) {
            x[size_t(j)] += 0.5 * rng.normal();
            x[size_t(n + j)] += 0.5 * rng.normal();
            x[size_t(2 * n + j)] += 0.1 * rng.normal();
        }
        starts.push_back(std::move(x));
    }
    return starts;
}

std::vector<std::vector<double>> routeStartPoints(const PathProblem& problem, int population, std::uint64_t seed,
                                                  RouteResult& route, const RouteControl& control) {
    route = findProblemRoute(problem, control);
    return startPointsOnRoute(problem, route, population, seed);
}

} // namespace fp
