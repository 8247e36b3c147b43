#include "cost/TurnTerm.h"

#include <cmath>

namespace fp {

double pathTurnDeg(const std::vector<Eigen::Vector3d>& w) {
    double sumRad = 0.0;
    Eigen::Vector2d before = Eigen::Vector2d::Zero();  // the last leg with a heading; zero: none yet
    for (size_t j = 1; j < w.size(); ++j) {
        const Eigen::Vector2d leg = (w[j] - w[j - 1]).head<2>();
        if (!(leg.norm() >= kTurnLegMinM)) continue;  // NaN legs too: no heading
        if (before.squaredNorm() > 0) {
            const double cross = before.x() * leg.y() - before.y() * leg.x();
            sumRad += std::atan2(std::abs(cross), before.dot(leg));
        }
        before = leg;
    }
    return sumRad * 180.0 / M_PI;
}

} // namespace fp
