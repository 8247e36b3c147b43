#include "cost/SafetyTerm.h"

#include "cost/SafetyPairs.h"
#include "cost/VectorWidth.h"
#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FP_SWEEP_AVX2 1
#endif

namespace fp {

namespace {
// Lowest height of the leg over the part of it inside the circle (heights vary linearly along a leg).
double lowestOver(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t0, double t1) {
    return std::min(a.z() + t0 * (b.z() - a.z()), a.z() + t1 * (b.z() - a.z()));
}
} // namespace

double legObstacleCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obstacle& o, double inflationM,
                       double clearAboveM) {
    const double r = o.radiusM + inflationM;
    const SegmentCircleHit hit = segmentCircle(a.head<2>(), b.head<2>(), o.centerM, r);
    if (!hit.intersects) return 0.0;                                              // Eq. 8
    if (lowestOver(a, b, hit.tEnter, hit.tExit) >= o.topM + clearAboveM) return 0.0;  // over the top
    const double d = hit.closestDistanceM, l = hit.insideLengthM;
    return d <= l ? r * l : r * l / d;                                            // Eq. 9
}

std::optional<SegmentCircleHit> legPenetration(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obstacle& o,
                                               double safeRadiusM) {
    const SegmentCircleHit hit = segmentCircle(a.head<2>(), b.head<2>(), o.centerM, o.radiusM + safeRadiusM);
    if (hit.intersects && lowestOver(a, b, hit.tEnter, hit.tExit) < o.topM + safeRadiusM) return hit;
    return std::nullopt;
}

SafetyTerm::SafetyTerm(const Workspace& ws, SafetySearch search) : ws_(ws), search_(search) {
    std::vector<ObstacleIndex::Circle> circles;
    circles.reserve(ws.obstacles.size());
    for (const auto& o : ws.obstacles) circles.push_back({o.centerM, o.radiusM});
    // The formation's spread about the drones' mean offset (plan view; a rotation keeps it), with slack for the
    // rounding of the positions it bounds; the coarse cells are padded a micrometre more than any leg that walks
    // them is spread (evaluate checks), so the rounding of the walk and of the reach test cannot lose an obstacle.
    Eigen::Vector2d meanOffset(0, 0);
    for (const auto& d : ws.drones) meanOffset += d.offsetM.head<2>() / double(ws.drones.size());
    for (const auto& d : ws.drones) rhoMaxM_ = std::max(rhoMaxM_, (d.offsetM.head<2>() - meanOffset).norm());
    rhoMaxM_ = rhoMaxM_ * (1.0 + 1e-6) + 1e-6;
    coarse_ = ObstacleIndex(circles, ws.largestSafeRadiusM + ws.weights.safetyMarginM + rhoMaxM_ + 1e-6);
    index_ = ObstacleIndex(std::move(circles), ws.largestSafeRadiusM + ws.weights.safetyMarginM);
    const Eigen::Index n = Eigen::Index(ws.obstacles.size());
    centerE_.resize(size_t(n));
    centerN_.resize(size_t(n));
    reach_.resize(size_t(n));
    reach2_.resize(size_t(n));
    for (Eigen::Index k = 0; k < n; ++k) {
        const Obstacle& o = ws.obstacles[size_t(k)];
        const double reach = o.radiusM + ws.largestSafeRadiusM + ws.weights.safetyMarginM;
        centerE_[size_t(k)] = o.centerM.x();
        centerN_[size_t(k)] = o.centerM.y();
        // A hair over the exact reach, so the reject never drops a circle the exact test would keep.
        reach_[size_t(k)] = reach * (1.0 + 1e-9) + 1e-9;
        reach2_[size_t(k)] = reach * reach * (1.0 + 1e-9) + 1e-12;
        maxReachM_ = std::max(maxReachM_, reach_[size_t(k)]);
        maxAbsCoordM_ = std::max({maxAbsCoordM_, std::abs(o.centerM.x()), std::abs(o.centerM.y())});
    }
    byEast_ = sortedAlong(0);
    byNorth_ = sortedAlong(1);
}

SafetyTerm::SweepOrder SafetyTerm::sortedAlong(int axis) const {
    SweepOrder o;
    const std::vector<double>& key = axis == 0 ? centerE_ : centerN_;
    const int n = int(key.size());
    o.id.resize(size_t(n));
    for (int k = 0; k < n; ++k) o.id[size_t(k)] = k;
    std::sort(o.id.begin(), o.id.end(), [&](int p, int q) { return key[size_t(p)] < key[size_t(q)] || (key[size_t(p)] == key[size_t(q)] && p < q); });
    for (const int k : o.id) {
        o.e.push_back(centerE_[size_t(k)]);
        o.n.push_back(centerN_[size_t(k)]);
        o.reach.push_back(reach_[size_t(k)]);
    }
    // About one obstacle a bucket, at most 4,096 buckets. bucketOf is monotonic in the coordinate, so the sorted
    // positions' buckets never decrease.
    if (n > 0) {
        const std::vector<double>& sorted = axis == 0 ? o.e : o.n;
        const int buckets = std::clamp(n, 1, 4096);
        const double spanM = sorted.back() - sorted.front();
        o.origin = sorted.front();
        o.bucketsPerM = spanM > 0 ? double(buckets) / spanM : 0.0;
        o.bucketFirst.assign(size_t(buckets) + 1, n);
        for (int k = n; k-- > 0;) o.bucketFirst[size_t(o.bucketOf(sorted[size_t(k)]))] = k;
        for (int b = buckets; b-- > 0;) o.bucketFirst[size_t(b)] = std::min(o.bucketFirst[size_t(b)], o.bucketFirst[size_t(b) + 1]);
    }
    return o;
}

int SafetyTerm::SweepOrder::bucketOf(double coordM) const {
    const double f = (coordM - origin) * bucketsPerM;
    const int last = int(bucketFirst.size()) - 2;
    if (!(f > 0)) return 0;
    if (f >= double(last)) return last;
    return int(f);
}

void SafetyTerm::SweepOrder::slice(double lo, double hi, double slackM, int& from, int& to) const {
    from = 0;
    to = int(id.size());
    if (!id.empty() && std::isfinite(lo - slackM) && std::isfinite(hi + slackM)) {
        from = bucketFirst[size_t(bucketOf(lo - slackM))];
        to = bucketFirst[size_t(bucketOf(hi + slackM)) + 1];
    }
}

namespace {

// One drone's leg and what every obstacle's test on it shares (computed once a leg, the same values).
struct Leg {
    Eigen::Vector3d a3, b3;
    Eigen::Vector2d a, ab;
    double len2, len;
    Leg(const Eigen::Vector3d& from, const Eigen::Vector3d& to)
        : a3(from), b3(to), a(from.head<2>()), ab(to.head<2>() - from.head<2>()), len2(ab.squaredNorm()), len(std::sqrt(len2)) {}
};

// legObstacleCost and, where it is positive, legPenetration in one pass: the two share everything up to the
// radius (the same expressions in the same order as segmentCircle, so the sums are the reference's bit for bit).
inline void addLegObstacle(const Leg& leg, const Obstacle& o, double safeR, double margin, SafetyResult& out) {
    const Eigen::Vector2d& a = leg.a;
    const Eigen::Vector2d& ab = leg.ab;
    const Eigen::Vector2d ac = o.centerM - a;
    const double len2 = leg.len2;
    const double tClosest = len2 > 0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double closest2 = (a + tClosest * ab - o.centerM).squaredNorm();
    const double inflation = safeR + margin;
    const double r = o.radiusM + inflation;
    // Outside the grown circle, or a point leg (no length inside): the reference's cost is 0. Many candidates
    // (those near the drones' mean leg grown by their spread) are outside, so squares first: a hair over r^2 means sqrt(closest2) >= r for certain (the square root
    // is correctly rounded and r a double); nearer, the exact comparison decides, as in segmentCircle.
    if (len2 <= 0 || closest2 >= r * r * (1.0 + 1e-12)) return;
    const double closest = std::sqrt(closest2);  // what Eigen's norm() of the same vector is
    if (closest >= r) return;
    const double len = leg.len;
    const double tMid = ac.dot(ab) / len2;
    const double perp2 = std::max(0.0, ac.squaredNorm() - tMid * tMid * len2);
    const double halfChord = std::sqrt(std::max(0.0, r * r - perp2)) / len;
    const double tEnter = std::clamp(tMid - halfChord, 0.0, 1.0), tExit = std::clamp(tMid + halfChord, 0.0, 1.0);
    const double l = (tExit - tEnter) * len;
    if (lowestOver(leg.a3, leg.b3, tEnter, tExit) >= o.topM + inflation) return;
    const double c = closest <= l ? r * l : r * l / closest;
    if (c <= 0.0) return;
    out.cost += o.danger * c;
    const double rs = o.radiusM + safeR;
    if (closest >= rs) return;
    const double halfChordS = std::sqrt(std::max(0.0, rs * rs - perp2)) / len;
    const double sEnter = std::clamp(tMid - halfChordS, 0.0, 1.0), sExit = std::clamp(tMid + halfChordS, 0.0, 1.0);
    if (lowestOver(leg.a3, leg.b3, sEnter, sExit) < o.topM + safeR) {
        out.penetrates = true;
        out.violationM += (sExit - sEnter) * len + (o.radiusM + safeR - closest);
    }
}

} // namespace

namespace {

#ifdef FP_SWEEP_AVX2
// The sweep's SSE2 loop four obstacles at a time: the same operations lane by lane (AVX2 has no fused multiply-add
// unless asked for), so the same obstacles in the same order. Returns where it stopped.
__attribute__((target("avx2"))) int sweepAvx2(const double* cE, const double* cN, const double* reach, int n, double ax0,
                                              double ay0, double bx0, double by0, double inv, double grow, std::vector<int>& near) {
    const __m256d ax = _mm256_set1_pd(ax0), ay = _mm256_set1_pd(ay0), bx = _mm256_set1_pd(bx0), by = _mm256_set1_pd(by0);
    const __m256d vinv = _mm256_set1_pd(inv), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), vgrow = _mm256_set1_pd(grow);
    int k = 0;
    for (; k + 4 <= n; k += 4) {
        const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(cE + k), ax), dy = _mm256_sub_pd(_mm256_loadu_pd(cN + k), ay);
        __m256d t = _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(dx, bx), _mm256_mul_pd(dy, by)), vinv);
        t = _mm256_min_pd(_mm256_max_pd(t, zero), one);
        const __m256d ex = _mm256_sub_pd(_mm256_mul_pd(t, bx), dx), ey = _mm256_sub_pd(_mm256_mul_pd(t, by), dy);
        const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey));
        const __m256d rr = _mm256_add_pd(_mm256_loadu_pd(reach + k), vgrow);
        int m = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(rr, rr), _CMP_LT_OQ));
        while (m) {
            near.push_back(k + __builtin_ctz(unsigned(m)));
            m &= m - 1;
        }
    }
    return k;
}
#endif

} // namespace

namespace {
// The sweep's reject for the obstacle at k of the arrays (centre cE, cN, reach), scalar.
inline bool reaches(const double* cE, const double* cN, const double* reach, int k, const Eigen::Vector2d& a, const Eigen::Vector2d& ab,
                    double inv, double grow) {
    const double dx = cE[k] - a.x(), dy = cN[k] - a.y();
    const double t = std::clamp((dx * ab.x() + dy * ab.y()) * inv, 0.0, 1.0);
    const double ex = t * ab.x() - dx, ey = t * ab.y() - dy, rr = reach[k] + grow;
    return ex * ex + ey * ey < rr * rr;
}
} // namespace

inline bool SafetyTerm::mayReach(int k, const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double inv, double grow) const {
    return reaches(centerE_.data(), centerN_.data(), reach_.data(), k, a, ab, inv, grow);
}

const SafetyTerm::SweepOrder& SafetyTerm::sweepSlice(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double grow, int& from,
                                                      int& to) const {
    // The reach test measures from a point a + t ab of the leg, whose east (north) is within the leg's east
    // (north) extent: an obstacle further from it along the axis than the largest reach grown by grow (and a
    // micrometre, and a billionth of the coordinates, for the rounding) cannot pass. A leg that is not finite
    // sweeps every obstacle.
    const double west = std::min(a.x(), a.x() + ab.x()), east = std::max(a.x(), a.x() + ab.x());
    const double slackE = maxReachM_ + grow + 1e-6 + 1e-9 * (std::abs(west) + std::abs(east) + maxAbsCoordM_);
    byEast_.slice(west, east, slackE, from, to);
    // The north order only where it can save more than its own slice costs to find (and the ids it gives, out of
    // the east order some missions' ids follow, cost the sort): on the sample (36 trees) finding it was 10 % of
    // an evaluation.
    if (to - from <= kNorthSliceLeast) return byEast_;
    const double south = std::min(a.y(), a.y() + ab.y()), north = std::max(a.y(), a.y() + ab.y());
    const double slackN = maxReachM_ + grow + 1e-6 + 1e-9 * (std::abs(south) + std::abs(north) + maxAbsCoordM_);
    int fromN = 0, toN = 0;
    byNorth_.slice(south, north, slackN, fromN, toN);
    if ((to - from) - (toN - fromN) <= kNorthSliceLeast) return byEast_;
    from = fromN;
    to = toN;
    return byNorth_;
}

void SafetyTerm::sweep(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double growM, std::vector<int>& near) const {
    const double grow = paddedGrowM(growM);
    int from = 0, to = 0;
    const SweepOrder& order = sweepSlice(a, ab, grow, from, to);
    sweep(order, from, to, a, ab, grow, near);
}

void SafetyTerm::sweep(const SweepOrder& order, int from, int to, const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double grow,
                       std::vector<int>& near) const {
    if (centerE_.empty()) return;
    const double len2 = ab.squaredNorm();
    const double inv = len2 > 0 ? 1.0 / len2 : 0.0;
    const size_t first = near.size();
    const double* cE = order.e.data() + from;
    const double* cN = order.n.data() + from;
    const double* reach = order.reach.data() + from;
    const int n = to - from;
    int k = 0;
#ifdef FP_SWEEP_AVX2
    if (costUsesAvx2()) k = sweepAvx2(cE, cN, reach, n, a.x(), a.y(), ab.x(), ab.y(), inv, grow, near);
#endif
#ifdef __SSE2__
    const __m128d ax = _mm_set1_pd(a.x()), ay = _mm_set1_pd(a.y()), bx = _mm_set1_pd(ab.x()), by = _mm_set1_pd(ab.y());
    const __m128d vinv = _mm_set1_pd(inv), zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), vgrow = _mm_set1_pd(grow);
    for (; k + 2 <= n; k += 2) {
        const __m128d dx = _mm_sub_pd(_mm_loadu_pd(cE + k), ax), dy = _mm_sub_pd(_mm_loadu_pd(cN + k), ay);
        __m128d t = _mm_mul_pd(_mm_add_pd(_mm_mul_pd(dx, bx), _mm_mul_pd(dy, by)), vinv);
        t = _mm_min_pd(_mm_max_pd(t, zero), one);
        const __m128d ex = _mm_sub_pd(_mm_mul_pd(t, bx), dx), ey = _mm_sub_pd(_mm_mul_pd(t, by), dy);
        const __m128d d2 = _mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey));
        const __m128d rr = _mm_add_pd(_mm_loadu_pd(reach + k), vgrow);
        const int m = _mm_movemask_pd(_mm_cmplt_pd(d2, _mm_mul_pd(rr, rr)));
        if (m) {
            if (m & 1) near.push_back(k);
            if (m & 2) near.push_back(k + 1);
        }
    }
#endif
    for (; k < n; ++k)
        if (reaches(cE, cN, reach, k, a, ab, inv, grow)) near.push_back(k);
    // Positions in the slice to ids, ascending (the exact tests add in id order).
    for (size_t q = first; q < near.size(); ++q) near[q] = order.id[size_t(from + near[q])];
    std::sort(near.begin() + std::ptrdiff_t(first), near.end());
}

namespace {
// Appends, in ascending id, the obstacles filed in index's cells along a .. b that mayReach(k) keeps, each once
// although filed in several cells (seen[k] == stamp once collected). One template for the fine index along a
// drone's leg and the coarse one along the drones' mean leg, each with its own reach test, so the compiler inlines
// the cell walk into each.
template <class MayReach>
inline void collectAlong(const ObstacleIndex& index, const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::vector<int>& near,
                         std::vector<std::uint32_t>& seen, std::uint32_t stamp, MayReach&& mayReach) {
    const size_t first = near.size();
    index.anyOnSegment(a, b, [&](int k) {
        if (seen[size_t(k)] == stamp) return false;
        seen[size_t(k)] = stamp;
        if (mayReach(k)) near.push_back(k);
        return false;
    });
    std::sort(near.begin() + std::ptrdiff_t(first), near.end());
}
} // namespace

void SafetyTerm::walkCoarse(const Eigen::Vector2d& a, const Eigen::Vector2d& ab, double growM, std::vector<int>& near,
                            std::vector<std::uint32_t>& seen, std::uint32_t stamp) const {
    const double len2 = ab.squaredNorm();
    const double inv = len2 > 0 ? 1.0 / len2 : 0.0;
    const double grow = paddedGrowM(growM);
    collectAlong(coarse_, a, a + ab, near, seen, stamp, [&](int k) { return mayReach(k, a, ab, inv, grow); });
}

SafetyResult SafetyTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& paths, std::vector<int>& near,
                                  const SafetyStop& stop) const {
    // Per-thread: the leg each obstacle was last collected for (a thread evaluates one path at a time), and the
    // legs' shared candidate lists.
    thread_local std::vector<std::uint32_t> seenOnLeg;
    thread_local std::uint32_t leg = 0;
    thread_local std::vector<int> shared, sharedStart;
    const size_t n = size_t(centerE_.size());
    if (seenOnLeg.size() < n) seenOnLeg.resize(n, 0);
    // A new stamp for each leg's collection of candidates.
    auto nextStamp = [&] {
        if (++leg == 0) {  // wrapped: forget every stamp
            std::fill(seenOnLeg.begin(), seenOnLeg.end(), 0);
            leg = 1;
        }
        return leg;
    };
    SafetyResult out;
    if (paths.empty()) return out;
    const double margin = ws_.weights.safetyMarginM;
    const size_t drones = paths.size(), legs = paths[0].size() > 0 ? paths[0].size() - 1 : 0;
    bool sameLegs = true;
    for (const auto& p : paths) sameLegs = sameLegs && p.size() == legs + 1;
    // The drones fly leg j together: every point of drone i's leg is within rho of the same fraction of the mean
    // leg (the mean of their ends), rho the largest distance of a drone's end from the mean's (plan view; by
    // convexity). So the obstacles within reach + rho of the mean leg, in ascending id, hold every obstacle any
    // drone's leg can reach; each drone then meets only those. They are found by one sweep of all n obstacles or
    // by one walk of the coarse index's cells along the mean leg; or each drone walks the fine index along its
    // own leg. Whichever costs least, counted in obstacles swept: a cell with its few ids costs about five (by
    // callgrind's instruction counts on the sample, the farm and the blocks). On the sample most legs sweep; on a
    // farm or a block a long leg walks the coarse cells (a tenth to a fifth of their evaluation saved).
    // A walk also costs about 30 obstacles swept before its first cell (the cell coordinates, steps and the sort):
    // on the sample, 36 trees, whose converged legs of 5-10 m walked the coarse cells, the sweep is cheaper
    // (candidate finding -14 % of its time, -3.6 % of the study's instructions; the farm's and the blocks'
    // plans the same within 0.01 %).
    constexpr double kWalkSetupCost = 30.0, kSweepSetupCost = 10.0;
    const double fineCostPerM = 5.0 * (1.0 + index_.filedPerCell()) / index_.cellM();
    const double coarseCostPerM = 5.0 * (1.0 + coarse_.filedPerCell()) / coarse_.cellM();
    // The four-lane kernel's arrays: every candidate list (the shared ones as found, a drone's own as its leg
    // comes), the legs, and the pairs the first pass keeps, for the second pass at the end. Only where the stop
    // can never hold (no bound: the full evaluation): against a bound most paths stop within a few legs, whose
    // pairs the scalar loop takes faster (a 30-run study of the sample 4.0-4.2 s -> 4.3-4.8 s with the kernel).
    thread_local CandidateArrays candidates;
    thread_local std::vector<size_t> sharedAt;
    thread_local std::vector<LegFields> legTable;
    thread_local KeptPairs kept;
    const bool kernel = costUsesAvx2() && !(stop.overViolationM < HUGE_VAL);
    if (kernel) {
        candidates.clear();
        sharedAt.resize(legs);
        legTable.clear();
        kept.clear();
    }
    auto flush = [&] {  // only the kernel's own pairs (another call's, left by an exception, were cleared above)
#ifdef FP_SAFETY_PAIRS_AVX2
        if (kernel) addKept4(kept, candidates, legTable, margin, out);
#endif
    };
    shared.clear();
    sharedStart.assign(legs + 1, 0);
    thread_local std::vector<char> swept;
    swept.assign(legs, 0);
    // Leg j's shared candidates, found as the first drone reaches it (legs in order, so the same lists in the
    // same places as finding them all first; a path stopped early never finds the rest).
    const bool sharing = sameLegs && drones > 1;
    auto collectShared = [&](size_t j) {
        Eigen::Vector2d ma(0, 0), mb(0, 0);
        for (const auto& p : paths) {
            ma += p[j].head<2>();
            mb += p[j + 1].head<2>();
        }
        ma /= double(drones);
        mb /= double(drones);
        double rho2 = 0.0;
        for (const auto& p : paths)
            rho2 = std::max({rho2, (p[j].head<2>() - ma).squaredNorm(), (p[j + 1].head<2>() - mb).squaredNorm()});
        const Eigen::Vector2d ab = mb - ma;
        const double manhattanM = std::abs(ab.x()) + std::abs(ab.y());
        const double rho = std::sqrt(rho2);
        const double fineCost = double(drones) * (kWalkSetupCost + manhattanM * fineCostPerM);
        const double coarseCost = rho <= rhoMaxM_ ? kWalkSetupCost + manhattanM * coarseCostPerM : HUGE_VAL;
        SafetySearch way = search_;
        // The sweep tests only its slice of the obstacles (and sorts what it keeps).
        const double grow = paddedGrowM(rho);
        int from = 0, to = 0;
        const SweepOrder& order = sweepSlice(ma, ab, grow, from, to);
        if (way == SafetySearch::Cheapest) {
            const double sweepCost = kSweepSetupCost + double(to - from);
            way = coarseCost < fineCost && coarseCost < sweepCost ? SafetySearch::CoarseIndex
                  : fineCost > sweepCost                         ? SafetySearch::Sweep
                                                                 : SafetySearch::FineIndex;
        }
        if (way == SafetySearch::CoarseIndex && !(rho <= rhoMaxM_)) way = SafetySearch::Sweep;
        if (way == SafetySearch::CoarseIndex) {
            swept[j] = 1;
            walkCoarse(ma, ab, rho, shared, seenOnLeg, nextStamp());
        } else if (way == SafetySearch::Sweep) {
            swept[j] = 1;
            sweep(order, from, to, ma, ab, grow, shared);
        }
        sharedStart[j + 1] = int(shared.size());
        if (kernel) {
            sharedAt[j] = candidates.size;
            candidates.append(shared.data() + sharedStart[j], size_t(sharedStart[j + 1] - sharedStart[j]), ws_.obstacles);
        }
    };
    for (size_t i = 0; i < drones; ++i) {
        const double safeR = ws_.drones[i].safeRadiusM;
        const auto& p = paths[i];
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            if (sharing && i == 0) collectShared(j);
            const int* ids;
            size_t count, from = 0;  // from: where the list is in candidates
            const bool sharedList = j < legs && swept[j];
            if (sharedList) {
                ids = shared.data() + sharedStart[j];
                count = size_t(sharedStart[j + 1] - sharedStart[j]);
                if (kernel) from = sharedAt[j];  // sharedAt is only kept for the kernel
            } else {
                nextStamp();
                const Eigen::Vector2d a = p[j].head<2>(), ab = p[j + 1].head<2>() - a;
                near.clear();
                if (search_ != SafetySearch::FineIndex && kWalkSetupCost + (std::abs(ab.x()) + std::abs(ab.y())) * fineCostPerM > double(n)) {
                    sweep(a, ab, 0.0, near);
                } else {
                    const double len2 = ab.squaredNorm();
                    collectAlong(index_, a, p[j + 1].head<2>(), near, seenOnLeg, leg, [&](int k) {
                        const Eigen::Vector2d ac(centerE_[size_t(k)] - a.x(), centerN_[size_t(k)] - a.y());
                        const double tk = len2 > 0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
                        return (tk * ab - ac).squaredNorm() < reach2_[size_t(k)];
                    });
                }
                ids = near.data();
                count = near.size();
            }
            if (count == 0) continue;
            const Leg legGeometry(p[j], p[j + 1]);
            if (kernel && legGeometry.len2 > 0) {
                if (!sharedList) {
                    from = candidates.size;
                    candidates.append(ids, count, ws_.obstacles);
                }
                legTable.push_back({legGeometry.a.x(), legGeometry.a.y(), legGeometry.ab.x(), legGeometry.ab.y(), legGeometry.len2, legGeometry.len,
                                    legGeometry.a3.z(), legGeometry.b3.z() - legGeometry.a3.z(), safeR});
#ifdef FP_SAFETY_PAIRS_AVX2
                keepReaching4(legTable.back(), int(legTable.size() - 1), candidates, from, count, margin, kept);
#endif
            } else {
                flush();  // the pairs before this leg's first, in order
                for (size_t q = 0; q < count; ++q) addLegObstacle(legGeometry, ws_.obstacles[size_t(ids[q])], safeR, margin, out);
            }
            if (out.penetrates && out.violationM > stop.overViolationM) {
                out.stoppedEarly = true;
                return out;
            }
        }
    }
    flush();
    return out;
}

SafetyResult SafetyTerm::evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& paths, std::vector<int>& near) const {
    SafetyResult out;
    const double margin = ws_.weights.safetyMarginM;
    for (size_t i = 0; i < paths.size(); ++i) {
        const double safeR = ws_.drones[i].safeRadiusM;
        const auto& p = paths[i];
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            index_.candidatesOnSegment(p[j].head<2>(), p[j + 1].head<2>(), near);
            for (int k : near) {
                const Obstacle& o = ws_.obstacles[size_t(k)];
                const double c = legObstacleCost(p[j], p[j + 1], o, safeR + margin, safeR + margin);
                if (c <= 0.0) continue;
                out.cost += o.danger * c;
                if (const auto hit = legPenetration(p[j], p[j + 1], o, safeR)) {
                    out.penetrates = true;
                    // Length inside, plus a little for a touch, so deeper cuts always rank worse.
                    out.violationM += hit->insideLengthM + (o.radiusM + safeR - hit->closestDistanceM);
                }
            }
        }
    }
    return out;
}

} // namespace fp
