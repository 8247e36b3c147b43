#pragma once

#include "mission/Workspace.h"

#include <Eigen/Core>
#include <vector>

namespace fp {

// The formation's centroid path W_0 .. W_{n+1} (absolute heights) and, from it and the offsets, each drone's
// path (Section 2.2: T_n = T_F + R(heading) dT_n). Rotation is about the vertical only, so the triangle's sides
// are exactly preserved at every waypoint; between waypoints each drone flies its own straight leg.
struct FormationPath {
    std::vector<Eigen::Vector3d> centroid;
    std::vector<double> headingRad;                    // per centroid waypoint, compass
    std::vector<std::vector<Eigen::Vector3d>> drones;  // [drone][waypoint]
};

// A centroid leg shorter than this is stacked: an autopilot's acceptance radius will not fly it, and the planner
// spreads or merges it (plan/StackedWaypoints.h).
inline constexpr double kStackedLegM = 0.5;
// The scale at which the formation's heading follows its path: kHeadingSpanRadii times the formation's radius (its
// largest offset from the centroid, plan view), at least kStackedLegM. Turns of the path over a shorter stretch
// than this (a jog, a leg that doubles back, an optimiser's wiggle) are not the formation's to follow.
double headingSpanM(const Workspace& ws);

// Heading at each waypoint: take-off and landing headings at the ends; in between the direction of the chord
// between the points headingSpanM before and after it along the path (plan view): where both legs are at least
// that long, the bisector of the incoming and outgoing legs, so the formation turns half before and half after a
// corner. A waypoint keeps the heading before it where that direction is within kHeadingHoldRad of it. Each step
// the short way round, at most the mission's max_heading_change_deg from one waypoint to the next. Fixed north-up
// when the mission says the offsets do not turn.
void computeHeadings(const Workspace& ws, const std::vector<Eigen::Vector3d>& centroid, std::vector<double>& headingRad);

// Limits the change between consecutive headings to maxStepRad, keeping the first and last: the formation
// turns over several waypoints where the route turns more (docs/planner.md "Heading rate"). False when the two
// ends are further apart than the waypoints allow; the change is then spread evenly and exceeds the step.
bool limitHeadingChange(std::vector<double>& headingRad, double maxStepRad);
// The same with a step per leg (leg j from waypoint j to j + 1).
bool limitHeadingChange(std::vector<double>& headingRad, const std::vector<double>& maxStepPerLegRad);

// The scale at which the formation's heading follows the path's direction, in the formation's radii (4: twice its width).
inline constexpr double kHeadingSpanRadii = 4.0;
// The formation keeps its heading at a waypoint where the path's direction there is within this of it.
inline constexpr double kHeadingHoldRad = 30.0 * M_PI / 180.0;

// A leg of length L turns the formation by at most this x L / (its largest offset from the centroid, plan view).
inline constexpr double kHeadingTurnPerLegFraction = 0.75;

// Fills headings and drone paths from path.centroid, reusing the vectors' storage. With ws.heightsFollowTerrain
// each drone's waypoint is as high above its own ground as the centroid is above its ground, plus its up-offset.
// centroidGroundM: the terrain's height under each centroid waypoint when the caller has it (ws.terrain's, at
// exactly those points), else null and they are looked up here.
void buildFormationPath(const Workspace& ws, FormationPath& path, const double* centroidGroundM = nullptr);

// Where drone i stands on the ground at take-off or landing.
Eigen::Vector2d droneGroundSpot(const Workspace& ws, size_t drone, bool takeoff);

} // namespace fp
