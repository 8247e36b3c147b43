#pragma once

#include "geometry/ObstacleIndex.h"
#include "geometry/SegmentCircle.h"
#include "mission/Workspace.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace fp {

// Eqs. 8-10 before p_safe, on one straight leg against one obstacle cylinder:
//   R = radius + inflationM; d = distance from the centre to the leg's horizontal projection;
//   0 when d >= R, or when the leg is above top + clearAboveM all the way across the circle;
//   else with l the length of the projection inside the circle: R l when d <= l, R l / d when d > l.
double legObstacleCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obstacle& obstacle, double inflationM,
                       double clearAboveM);

// How the leg enters the cylinder grown by safeRadiusM (sideways and on top), if it does.
std::optional<SegmentCircleHit> legPenetration(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obstacle& obstacle,
                                               double safeRadiusM);
inline bool legPenetrates(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obstacle& obstacle, double safeRadiusM) {
    return legPenetration(a, b, obstacle, safeRadiusM).has_value();
}

struct SafetyResult {
    double cost = 0.0;          // sum over drones, legs and obstacles of s_k times the leg cost (unweighted)
    double violationM = 0.0;    // total length of legs inside a true safety cylinder
    bool penetrates = false;
};

// Every drone's legs against every obstacle near them. Scored with the safety margin (so optima keep a few
// centimetres off the cylinder); feasibility uses the true safe radius.
class SafetyTerm {
public:
    SafetyTerm(const Workspace& ws);
    // Each leg meets the obstacles it can reach, in ascending id so the sum is the reference's, bit for bit: either
    // those filed in the index cells it crosses, each once (a per-thread stamp instead of sorting the cells'
    // lists), or, where the legs cross so many cells that a sweep is cheaper, those one sweep of all obstacles
    // (structure of arrays, two at a time) finds near the drones' mean leg, shared by every drone's leg j.
    // Those whose grown circle the leg's projection cannot reach are rejected on squared distances first.
    SafetyResult evaluate(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, std::vector<int>& scratch) const;
    // The scalar reference: every candidate of candidatesOnSegment through legObstacleCost and legPenetration.
    SafetyResult evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, std::vector<int>& scratch) const;
    const ObstacleIndex& index() const { return index_; }

private:
    // Appends, in ascending id, every obstacle whose reach grown by growM the segment a .. a + ab may come within.
    void sweep(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double growM, std::vector<int>& near) const;
    const Workspace& ws_;
    ObstacleIndex index_;
    // Structure of arrays: the obstacles' centres and reach (radius + largest safe radius + margin, a hair over)
    // and its square, for the reject test, which runs over all of them at once when the legs would cross more
    // index cells than that costs.
    std::vector<double> centerE_, centerN_, reach_, reach2_;
};

} // namespace fp
