#pragma once

#include "plan/PathCodec.h"

namespace fp {

// Stacked waypoints: a centroid leg shorter than kStackedLegM (../shared/paper/NOTES.md saw converged plans stack free waypoints on
// each other, legs under 5 cm). An autopilot's acceptance radius will not fly such a leg, and its direction is
// noise that once spun the formation round (issue 30). Both passes re-score the path (what is scored is what is
// flown) and leave cost as the path's.

// Moves each stacked free waypoint to the middle of the longest leg, which keeps the waypoint count (the density
// the ground needs) and the path's shape; a move is kept only if the path stays as good. Returns the moves kept.
int spreadStackedWaypoints(const PathProblem& problem, FormationPath& path, Fitness& cost);

// Merges what is still stacked, whatever it costs (the autopilot would fly it merged anyway): two free waypoints
// become the better (feasibility first) of either one alone and their midpoint; a free waypoint stacked on the
// take-off or the landing is dropped. The path then has fewer waypoints, but never fewer free ones than
// minFreeWaypoints (the density the ground needs, Planner.h bandWaypointsFor): below that the longest leg is split
// (splitLongestLegs). Not the mission's own count: a new waypoint mid-leg, far from every tree, costs J_mission
// what the merged one near a tree did not. Returns the merges.
int mergeStackedWaypoints(const PathProblem& problem, FormationPath& path, Fitness& cost, int minFreeWaypoints = 0);

// Splits the longest leg (plan view) until the centroid path c has count points; a new point's height above the
// ground is the mean of its leg's ends' (a midpoint of absolute heights would cut into a hill).
void splitLongestLegs(const Workspace& ws, std::vector<Eigen::Vector3d>& c, size_t count);

} // namespace fp
