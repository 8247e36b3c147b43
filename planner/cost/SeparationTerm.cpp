#include "cost/SeparationTerm.h"

#include <algorithm>
#include <cmath>

namespace fp {

SeparationTerm::SeparationTerm(const Workspace& ws) : marginM_(ws.flight.separationMarginM) {
    for (size_t a = 0; a < ws.drones.size(); ++a)
        for (size_t b = a + 1; b < ws.drones.size(); ++b) touchingM_.push_back(ws.drones[a].safeRadiusM + ws.drones[b].safeRadiusM);
}

double SeparationTerm::leastDistanceSquared(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1) {
    const Eigen::Vector3d e = d1 - d0;
    const double ee = e.squaredNorm();
    const double s = ee > 1e-18 ? std::clamp(-d0.dot(e) / ee, 0.0, 1.0) : 0.0;
    return (d0 + s * e).squaredNorm();
}

double SeparationTerm::leastDistance(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1) {
    return std::sqrt(leastDistanceSquared(d0, d1));
}

SeparationResult SeparationTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& drones) const {
    SeparationResult r;
    const size_t n = drones.size();
    if (n < 2) return r;
    const size_t waypoints = drones[0].size();
    size_t pair = 0;
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b, ++pair) {
            const double touching = touchingM_[pair], required = touching + marginM_;
            for (size_t j = 0; j + 1 < waypoints; ++j) {
                const double d2 = leastDistanceSquared(drones[a][j] - drones[b][j], drones[a][j + 1] - drones[b][j + 1]);
                // Apart by a hair over the required separation (squared): sqrt(d2) >= required for certain, so
                // neither sum moves; the square root only where it may.
                if (d2 >= required * required * (1.0 + 1e-12)) continue;
                const double d = std::sqrt(d2);
                if (d < required) r.deficitM += required - d;
                if (d < touching) {
                    r.overlaps = true;
                    r.violationM += touching - d;
                }
            }
        }
    return r;
}

} // namespace fp
