#pragma once

#include "plan/PathCodec.h"
#include "plan/RouteSeeder.h"

#include <cstdint>
#include <vector>

namespace fp {

// The swarm's start points when route seeding is on: the collision-free route itself, and a cloud around it
// (a fifth of the population, 0.5 m across and 0.1 m up and down); the optimiser draws the rest at random
// (Eq. 20) so the swarm still explores other corridors. Empty, with route.found false, where no route exists.
std::vector<std::vector<double>> routeStartPoints(const PathProblem& problem, int population, std::uint64_t seed,
                                                  RouteResult& route);
// The same on a route already found (for another waypoint count).
std::vector<std::vector<double>> startPointsOnRoute(const PathProblem& problem, int population, std::uint64_t seed,
                                                    const RouteResult& route);

} // namespace fp
