#pragma once

#include "geometry/NearestSurfaceGrid.h"
#include "geometry/ObstacleIndex.h"
#include "mission/Workspace.h"

#include <Eigen/Core>
#include <vector>

namespace fp {

// Eq. 13 for one distance d to the nearest inspection target: 0 inside [min, max], linear outside.
double inspectionDeviationM(double distanceM, const BandM& band);

// How far a point is beside a target's cylinder (0 over its disc) and above its top (0 below it).
struct CylinderOffsetM {
    double sideM, aboveM;
};
CylinderOffsetM cylinderOffsetM(const Eigen::Vector3d& p, const Obstacle& target);
// The same from the point's plan-view edge distance, (p - centre).norm() - radius, and its height.
CylinderOffsetM cylinderOffsetM(double edgeDistanceM, double heightM, const Obstacle& target);
// Distance from a point to a target's solid cylinder surface: sideways beside it, slant above its top.
double distanceToCylinderM(const CylinderOffsetM& offset);
inline double distanceToCylinderM(const Eigen::Vector3d& p, const Obstacle& target) { return distanceToCylinderM(cylinderOffsetM(p, target)); }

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
    // Squared distances certainly inside the band (a hair in from its edges): a slant distance whose square is
    // between them is in the band however hypot rounds, so its deviation is 0 without the call.
    double insideFromM2_ = 0.0, insideToM2_ = -1.0;
    std::vector<int> targets_;  // obstacle ids flagged for inspection
    ObstacleIndex index_;       // over the targets only, cells sized to hold about one target each (so a sparse
                                // farm's nearest-target search looks at a few cells, not hundreds of empty rings)
    NearestSurfaceGrid grid_;   // over the workspace: each cell's few possible nearest targets (the index beyond it)
};

} // namespace fp
