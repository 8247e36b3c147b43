#pragma once

#include "plan/PathCodec.h"
#include "plan/RouteSeeder.h"

#include <cstdint>
#include <vector>

namespace fp {

// The route search over the problem's centroid bounds.
RouteResult findProblemRoute(const PathProblem& problem, const RouteControl& control = {});

// The swarm's start points when route seeding is on: the collision-free route itself, and a cloud around it
// (a fifth of the population, 0.5 m across and 0.1 m up and down); the optimiser draws the rest at random
// (Eq. 20) so the swarm still explores other corridors. Empty where no route was found. The route does not
// depend on the seed, so a study searches once and calls this per run.
std::vector<std::vector<double>> startPointsOnRoute(const PathProblem& problem, const RouteResult& route, int population,
                                                    std::uint64_t seed);

// Both: searches, then places the start points (route.found false and none where no route exists).
std::vector<std::vector<double>> routeStartPoints(const PathProblem& problem, int population, std::uint64_t seed,
                                                  RouteResult& route, const RouteControl& control = {});

} // namespace fp
