#include "cost/AltitudeTerm.h"

#include <algorithm>
#include <cmath>

namespace fp {

double altitudeDeviationM(double h, const BandM& band) {
    if (h > band.maxM) return h - band.maxM;
    if (h >= band.minM) return 0.0;
    if (h > 0.0) return band.minM - h;
    return kGroundContactPenaltyM + (band.minM - h);
}

double longestLegInBandM(const Workspace& ws) {
    if (ws.terrainCurvaturePerM <= 0) return 0.0;
    const double width = ws.altitudeBandM.maxM - ws.altitudeBandM.minM;
    return std::sqrt(8.0 * 0.25 * width / ws.terrainCurvaturePerM);
}

double altitudeSampleSpacingM(const Workspace& ws) { return 0.5 * longestLegInBandM(ws); }

AltitudeResult AltitudeTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    if (grid_) return evaluateWith(paths, [g = grid_](double e, double n) { return g->heightAt(e, n); });
    return evaluateWith(paths, [&t = terrain_](double e, double n) { return t.heightM(e, n); });
}

template <class Height>
AltitudeResult AltitudeTerm::evaluateWith(const std::vector<std::vector<Eigen::Vector3d>>& paths, Height&& height) const {
    AltitudeResult out;
    for (const auto& p : paths) {
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const Eigen::Vector3d& a = p[j];
            const Eigen::Vector3d d = p[j + 1] - a;
            int inside = samplesPerLeg_;
            if (maxSpacingM_ > 0) inside = std::max(inside, int(std::ceil(d.head<2>().norm() / maxSpacingM_)) - 1);
            const double step = 1.0 / double(inside + 1);
            const double strayM = curvaturePerM_ * std::pow(step * d.head<2>().norm(), 2) / 8.0;
            const BandM narrowed{band_.minM + strayM, std::max(band_.minM + strayM, band_.maxM - strayM)};
            for (int k = 1; k <= inside + 1; ++k) {
                const Eigen::Vector3d q = a + (k * step) * d;
                const double h = q.z() - height(q.x(), q.y());
                const double dev = altitudeDeviationM(h, band_);
                out.cost += dev;
                if (h <= 0.0) {
                    out.touchesGround = true;
                    out.groundDepthM += -h + 1e-3;
                } else {
                    out.outOfBandM += strayM > 0 ? altitudeDeviationM(h, narrowed) : dev;
                }
            }
        }
    }
    return out;
}

} // namespace fp
