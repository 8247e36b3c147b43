#include "cost/SafetyTerm.h"

#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cstdint>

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

SafetyTerm::SafetyTerm(const Workspace& ws) : ws_(ws) {
    std::vector<ObstacleIndex::Circle> circles;
    circles.reserve(ws.obstacles.size());
    for (const auto& o : ws.obstacles) circles.push_back({o.centerM, o.radiusM});
    index_ = ObstacleIndex(std::move(circles), ws.largestSafeRadiusM + ws.weights.safetyMarginM);
    const Eigen::Index n = Eigen::Index(ws.obstacles.size());
    centerE_.resize(n);
    centerN_.resize(n);
    reach2_.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const Obstacle& o = ws.obstacles[size_t(k)];
        const double reach = o.radiusM + ws.largestSafeRadiusM + ws.weights.safetyMarginM;
        centerE_[k] = o.centerM.x();
        centerN_[k] = o.centerM.y();
        // A hair over the exact reach, so the reject never drops a circle the exact test would keep.
        reach2_[k] = reach * reach * (1.0 + 1e-9) + 1e-12;
    }
}

SafetyResult SafetyTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& paths, std::vector<int>& near) const {
    // Per-thread: the leg each obstacle was last collected for (a thread evaluates one path at a time).
    thread_local std::vector<std::uint32_t> seenOnLeg;
    thread_local std::uint32_t leg = 0;
    thread_local Eigen::ArrayXd t, d2;
    const size_t n = size_t(reach2_.size());
    if (seenOnLeg.size() < n) seenOnLeg.resize(n, 0);
    // Cost of a walk per cell crossed against a sweep per obstacle (measured on the orchard and the farm: a cell
    // with its few ids costs about as much as eight obstacles swept as arrays).
    const double sweepCellsM = index_.cellM() * double(n) / (8.0 * (1.0 + index_.filedPerCell()));
    SafetyResult out;
    const double margin = ws_.weights.safetyMarginM;
    for (size_t i = 0; i < paths.size(); ++i) {
        const double safeR = ws_.drones[i].safeRadiusM;
        const auto& p = paths[i];
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            if (++leg == 0) {  // wrapped: forget every stamp
                std::fill(seenOnLeg.begin(), seenOnLeg.end(), 0);
                leg = 1;
            }
            const Eigen::Vector2d a = p[j].head<2>(), ab = p[j + 1].head<2>() - a;
            const double len2 = ab.squaredNorm();
            near.clear();
            if (std::abs(ab.x()) + std::abs(ab.y()) > sweepCellsM) {
                const double inv = len2 > 0 ? 1.0 / len2 : 0.0;
                t = (((centerE_ - a.x()) * ab.x() + (centerN_ - a.y()) * ab.y()) * inv).max(0.0).min(1.0);
                d2 = (t * ab.x() - (centerE_ - a.x())).square() + (t * ab.y() - (centerN_ - a.y())).square();
                for (size_t k = 0; k < n; ++k)
                    if (d2[Eigen::Index(k)] < reach2_[Eigen::Index(k)]) near.push_back(int(k));
            } else {
                index_.anyOnSegment(a, p[j + 1].head<2>(), [&](int k) {
                    if (seenOnLeg[size_t(k)] == leg) return false;
                    seenOnLeg[size_t(k)] = leg;
                    const Eigen::Vector2d ac(centerE_[k] - a.x(), centerN_[k] - a.y());
                    const double tk = len2 > 0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
                    if ((tk * ab - ac).squaredNorm() < reach2_[k]) near.push_back(k);
                    return false;
                });
                std::sort(near.begin(), near.end());
            }
            for (int k : near) {
                const Obstacle& o = ws_.obstacles[size_t(k)];
                const double c = legObstacleCost(p[j], p[j + 1], o, safeR + margin, safeR + margin);
                if (c <= 0.0) continue;
                out.cost += o.danger * c;
                if (const auto hit = legPenetration(p[j], p[j + 1], o, safeR)) {
                    out.penetrates = true;
                    out.violationM += hit->insideLengthM + (o.radiusM + safeR - hit->closestDistanceM);
                }
            }
        }
    }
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
