#pragma once

#include "geometry/NearestSurfaceGrid.h"
#include "geometry/ObstacleIndex.h"
#include "mission/Workspace.h"

#include <Eigen/Core>
#include <vector>

namespace fp {

// Eq. 13 for one distance d to the nearest inspection target: 0 inside [min, max], linear outside.
double inspectionDeviationM(double distanceM, const BandM& band);

// Distance from a point to a target's solid cylinder surface: sideways beside it, slant above its top.
double distanceToCylinderM(const Eigen::Vector3d& p, const Obstacle& target);

// Eq. 14 before p_mission: over every drone and every cruise waypoint W_1 .. W_n (the paper's q = 1..Q; take-off
// and landing would only add a constant), the deviation from the band of the nearest inspection target.
class InspectionTerm {
public:
    explicit InspectionTerm(const Workspace& ws);
    double evaluate(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
    // The scalar reference: the nearest target by a plain loop over every target.
    double evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
    bool hasTargets() const { return !targets_.empty(); }

private:
    const Workspace& ws_;
    std::vector<int> targets_;  // obstacle ids flagged for inspection
    ObstacleIndex index_;       // over the targets only, cells sized to hold about one target each (so a sparse
                                // farm's nearest-target search looks at a few cells, not hundreds of empty rings)
    NearestSurfaceGrid grid_;   // over the workspace: each cell's few possible nearest targets (the index beyond it)
};

} // namespace fp
