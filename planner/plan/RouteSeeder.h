#pragma once

#include "mission/Workspace.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace fp {

// A coarse collision-free 2D route for the formation's centroid, to start the swarm from (../shared/paper/NOTES.md: literal
// GEPSO at 100 x 100 rarely finds a safe corridor through an orchard on its own). Any-angle A* (Theta*) on a
// grid, with exact line-of-sight tests against each obstacle grown by the formation's radius, the safe radius
// and a margin; obstacles low enough to overfly at cruise height do not block. Kept clear that way, every
// drone is clear too, whichever way the formation turns (each drone stays within the radius of the centroid).
// Where no such route exists, the same search keeps each drone clear at its offset turned along the leg, turning
// on the spot at corners (the formation's real footprint: a column of drones passes a gap its disc cannot).
//
// Its work grows with the part of the grid it explores, not with the obstacle count: grid nodes are classified
// only when the search reaches them, and every query goes through a uniform-grid index of the obstacles
// (planner/geometry/ObstacleIndex.h). The grid is at most RouteControl::maxNodes nodes and the search expands at
// most maxExpansions of them; it polls shouldStop and reports progress as the optimisers do (OMPL's termination
// condition), so the app's Cancel stops it within a few milliseconds.
struct RouteProgress {
    long expansions = 0;         // grid nodes expanded so far
    long maxExpansions = 0;      // the bound on them
    double bestRemainingM = 0.0; // straight-line distance to landing from the nearest node reached so far
    double cellM = 0.0;          // the grid's spacing in this pass
};

struct RouteControl {
    std::function<bool()> shouldStop;                        // empty: never
    std::function<void(const RouteProgress&)> onProgress;    // empty: none; at most every pollEvery expansions
    long maxExpansions = 2'000'000;
    long maxNodes = 4'000'000;                               // the grid coarsens to stay within this
    int pollEvery = 1024;                                    // expansions between polls of shouldStop
};

struct RouteResult {
    bool found = false;
    bool cancelled = false;                 // shouldStop said so before a route was found
    bool gaveUp = false;                    // the work bound ran out before the search had explored everything
    std::vector<Eigen::Vector2d> polyline;  // take-off .. landing
    double lengthM = 0.0;
    bool footprint = false;                 // kept clear for the formation's own footprint turned along each leg
                                            // (its disc did not fit anywhere), not for its disc
    double clearanceM = 0.0;                // how far the route (disc) or each drone (footprint) keeps from every
                                            // blocking obstacle's edge
    double cellM = 0.0;                     // the grid spacing of the pass that decided
    long expansions = 0;                    // over every pass
    std::string reason;                     // why none was found
};

RouteResult findRoute(const Workspace& ws, const Eigen::Vector2d& boundsMin, const Eigen::Vector2d& boundsMax,
                      const RouteControl& control = {});

// The fewest corners the route keeps when every corner whose shortcut stays clear is removed: fewer free
// waypoints than this cannot follow it (0 when no route was found).
int routeCornersNeeded(const Workspace& ws, const RouteResult& route);

// n free waypoints on the route, keeping its shape: extra points split the longest legs; surplus corners are
// dropped where the shortcut stays clear. Heights are cruise height above the ground under each point.
std::vector<Eigen::Vector3d> routeToWaypoints(const Workspace& ws, const RouteResult& route, int n);

} // namespace fp
