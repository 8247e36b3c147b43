#pragma once

#include "geometry/ObstacleIndex.h"
#include "geometry/SegmentCircle.h"
#include "mission/Workspace.h"

#include <Eigen/Core>
#include <cmath>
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
    bool stoppedEarly = false;  // SafetyStop's condition met: the sums are partial (those of the legs so far)
};

// When SafetyTerm::evaluate may stop before the last leg (the cost's early stop, PathCost::evaluateAgainst): once
// a leg penetrates and violationM is over overViolationM. The default never stops.
struct SafetyStop {
    double overViolationM = HUGE_VAL;
};

// How SafetyTerm::evaluate finds each leg's obstacles: the cheapest way by its cost model, or one way always
// (tests: every way gives the reference's sums bit for bit).
enum class SafetySearch { Cheapest, FineIndex, Sweep, CoarseIndex };

// Every drone's legs against every obstacle near them. Scored with the safety margin (so optima keep a few
// centimetres off the cylinder); feasibility uses the true safe radius.
class SafetyTerm {
public:
    explicit SafetyTerm(const Workspace& ws, SafetySearch search = SafetySearch::Cheapest);
    // Each leg meets the obstacles it can reach, in ascending id so the sum is the reference's, bit for bit: either
    // those filed in the index cells it crosses, each once (a per-thread stamp instead of sorting the cells'
    // lists), or, where the legs cross so many cells that another way is cheaper, those near the drones' mean
    // leg, shared by every drone's leg j: from one sweep of all obstacles (structure of arrays, four at a time)
    // or one walk of a coarser index along the mean leg. Those whose grown circle the leg's projection cannot
    // reach are rejected on squared distances first.
    // With AVX2 and no stop (the full evaluation), the exact tests take four leg-obstacle pairs at a time
    // (cost/SafetyPairs.h: the first reject leg by leg, the rest over every pair it kept), summed in the scalar
    // loop's order.
    // With a stop, the drones' legs are taken (and the shared candidates found) one by one until it holds.
    SafetyResult evaluate(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, std::vector<int>& scratch,
                          const SafetyStop& stop = {}) const;
    // The scalar reference: every candidate of candidatesOnSegment through legObstacleCost and legPenetration.
    SafetyResult evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, std::vector<int>& scratch) const;
    const ObstacleIndex& index() const { return index_; }

private:
    // Appends, in ascending id, every obstacle whose reach grown by growM the segment a .. a + ab may come within.
    void sweep(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double growM, std::vector<int>& near) const;
    struct SweepOrder;
    // The same over the positions [from, to) of order that sweepSlice gave for grow = paddedGrowM(growM).
    void sweep(const SweepOrder& order, int from, int to, const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double grow,
               std::vector<int>& near) const;
    // growM a hair over, for the rounding of the reach test (the sweep's and the coarse walk's).
    static double paddedGrowM(double growM) { return growM * (1.0 + 1e-9) + 1e-9; }
    // The coarse walk's reject, one obstacle (the sweep's test, on the arrays in id order): may obstacle k's reach
    // grown by grow come within the segment a .. a + ab (inv = 1 / |ab|^2, or 0 for a point)?
    inline bool mayReach(int k, const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double inv, double grow) const;
    // Appends, in ascending id, the obstacles filed in coarse_'s cells along the mean leg a .. a + ab that its
    // grown reach may come within (a superset of what the sweep finds; the exact tests drop the rest).
    void walkCoarse(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double growM, std::vector<int>& near,
                    std::vector<std::uint32_t>& seen, std::uint32_t stamp) const;
    const Workspace& ws_;
    SafetySearch search_;
    ObstacleIndex index_;
    // The same obstacles filed with room for the formation's spread about its mean (rhoMaxM: every drone's plan
    // position is within it of the drones' mean, whatever the heading), so one walk of the mean leg's cells finds
    // what a sweep of all obstacles would: cheaper than the sweep on a long leg over many obstacles.
    ObstacleIndex coarse_;
    double rhoMaxM_ = 0.0;
    // Structure of arrays: the obstacles' centres and reach (radius + largest safe radius + margin, a hair over)
    // and its square, for the reject test, which runs over all of them at once when the legs would cross more
    // index cells than that costs.
    std::vector<double> centerE_, centerN_, reach_, reach2_;
    // The same arrays sorted along one axis (ties by id), with each position's id, for the sweep: only the slice
    // whose coordinate on that axis is within the largest reach of the leg's extent on it can pass. Buckets over
    // the axis's range give a slice holding it without a search: bucketFirst[b] is the first sorted position in
    // bucket b or after. One order by east and one by north: a sweep takes the smaller of its two slices.
    struct SweepOrder {
        std::vector<double> e, n, reach;
        std::vector<int> id, bucketFirst;
        double origin = 0.0, bucketsPerM = 0.0;
        int bucketOf(double coordM) const;
        // The sorted positions [from, to) whose axis coordinate is within slackM of lo .. hi.
        void slice(double lo, double hi, double slackM, int& from, int& to) const;
    };
    SweepOrder byEast_, byNorth_;
    static constexpr int kNorthSliceLeast = 64;
    double maxReachM_ = 0.0, maxAbsCoordM_ = 0.0;
    SweepOrder sortedAlong(int axis) const;
    // The order and its sorted positions [from, to) the sweep of a .. a + ab grown by grow (already padded) tests.
    const SweepOrder& sweepSlice(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double grow, int& from, int& to) const;
};

} // namespace fp
