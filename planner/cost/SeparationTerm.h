#pragma once

#include "mission/Workspace.h"

#include <Eigen/Core>
#include <vector>

namespace fp {

// Drones against each other. The schedule (plan/FlightSchedule.h) has every drone start and end each leg
// together, so on a leg two drones are at the same fraction of their own legs at the same moment: their
// separation is |d0 + s (d1 - d0)| for s in [0, 1], d0 and d1 their offsets at the leg's ends, and its least
// value is found exactly. Scored against the sum of their safe radii plus the mission's separation margin;
// closer than the safe radii alone is infeasible, as entering an obstacle's cylinder is.
struct SeparationResult {
    double deficitM = 0.0;    // summed over legs and pairs: how far inside the required separation
    double violationM = 0.0;  // summed: how far inside the safe radii alone
    bool overlaps = false;    // some pair's safe radii overlap on some leg
};

class SeparationTerm {
public:
    explicit SeparationTerm(const Workspace& ws);
    SeparationResult evaluate(const std::vector<std::vector<Eigen::Vector3d>>& drones) const;

    // The least of |d0 + s (d1 - d0)| over s in [0, 1], and its square (the square root of which it is, exactly).
    static double leastDistance(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1);
    static double leastDistanceSquared(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1);

private:
    std::vector<double> touchingM_;   // per pair (a < b, row by row): safe radii summed
    double marginM_ = 0.0;
};

} // namespace fp
