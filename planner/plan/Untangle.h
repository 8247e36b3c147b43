#pragma once

#include "plan/PathCodec.h"

namespace fp {

// The final pass over the centroid path: takes out self-crossings (the loop between two legs that cross is cut at
// the crossing) and back-and-forth turns (a waypoint where the path doubles back by more than 150 degrees), and
// gives the freed waypoints to the longest legs, so the count, and the density the ground needs, stay. A change
// is kept only if the re-scored path is at least as good by feasibility first and the audit finds it no worse
// (what is scored is what is flown). Returns how many changes were kept.
int untanglePath(const PathProblem& problem, FormationPath& path, Fitness& cost);

// Whether the centroid path's plan view crosses itself, or doubles back at a waypoint (for tests and reports).
bool hasSelfCrossing(const std::vector<Eigen::Vector3d>& centroid);
bool hasBackAndForth(const std::vector<Eigen::Vector3d>& centroid, double cosLimit = -0.866);

} // namespace fp
