#pragma once

#include "cost/PathCost.h"
#include "optim/Problem.h"

#include <memory>

namespace fp {

// The decision vector of Eq. 7: n free centroid waypoints laid out as the paper does, all east, all north, then
// all heights. Heights are encoded above the terrain under each waypoint (bounds 0 .. H_max), so the altitude
// band is a box in the search space; the cost still sees absolute heights along every leg.
// The centroid is kept inside the box shrunk by the formation's radius, so every drone stays in the geofence.
class PathProblem final : public Problem {
public:
    PathProblem(std::shared_ptr<const Workspace> ws, int freeWaypoints);

    size_t dimension() const override { return size_t(3 * n_); }
    void bounds(std::vector<double>& lower, std::vector<double>& upper) const override;
    Fitness evaluate(const double* x) const override;
    // PathCost::evaluateAgainst, the drones' paths built only once the range term leaves the path a chance.
    Fitness evaluateAgainst(const double* x, const Fitness& bound) const override;

    int freeWaypoints() const { return n_; }
    const Workspace& workspace() const { return *ws_; }
    std::shared_ptr<const Workspace> workspacePtr() const { return ws_; }
    const PathCost& cost() const { return cost_; }

    // x -> the full formation path (take-off, W_1..W_n, landing at cruise height, and the drones' paths).
    void decode(const double* x, FormationPath& out) const;
    // Free centroid waypoints (absolute heights) -> x.
    std::vector<double> encode(const std::vector<Eigen::Vector3d>& freeWaypoints) const;
    Fitness evaluatePath(FormationPath& path) const;  // builds drone paths from path.centroid, then scores
    Eigen::Vector3d takeoffAtCruise() const;
    Eigen::Vector3d landingAtCruise() const;

private:
    // decode's first half: the centroid's path, and the ground under its waypoints into ground (n + 2 heights).
    void decodeCentroid(const double* x, FormationPath& out, std::vector<double>& ground) const;
    std::shared_ptr<const Workspace> ws_;
    int n_;
    PathCost cost_;
    std::vector<double> lower_, upper_;
    double takeoffGroundM_, landingGroundM_;  // the terrain under take-off and landing (the workspace is const)
};

} // namespace fp
