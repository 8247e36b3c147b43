#pragma once

#include <Eigen/Core>
#include <vector>

namespace fp {

// Legs shorter than this in plan view (a vertical step, stacked waypoints) have no heading of their own.
inline constexpr double kTurnLegMinM = 0.01;

// The turn term before its weight (cost_weights.turn; not in the paper): how much a path turns, in degrees. At
// each waypoint the plan-view heading change from the incoming leg to the outgoing one, the short way round
// (0 .. 180), summed over the path. A leg without a heading is passed over: the turn is measured between the legs
// either side of it. Each sharp corner is one the formation flies slowly or stops at (docs/planner.md "Flight
// schedule"), so an operator who wants a smoother path weights this.
double pathTurnDeg(const std::vector<Eigen::Vector3d>& waypoints);

} // namespace fp
