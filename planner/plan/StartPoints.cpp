#include "plan/StartPoints.h"

#include "optim/Random.h"

namespace fp {

std::vector<std::vector<double>> routeStartPoints(const PathProblem& problem, int population, std::uint64_t seed,
                                                  RouteResult& route) {
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    const int n = problem.freeWaypoints();
    route = findRoute(problem.workspace(), {lo[0], lo[size_t(n)]}, {hi[0], hi[size_t(n)]});
    return startPointsOnRoute(problem, population, seed, route);
}

std::vector<std::vector<double>> startPointsOnRoute(const PathProblem& problem, int population, std::uint64_t seed,
                                                    const RouteResult& route) {
    const int n = problem.freeWaypoints();
    std::vector<std::vector<double>> starts;
    if (!route.found) return starts;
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

} // namespace fp
