#include "cost/InspectionTerm.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

double inspectionDeviationM(double d, const BandM& band) {
    if (d < band.minM) return band.minM - d;
    if (d > band.maxM) return d - band.maxM;
    return 0.0;
}

CylinderOffsetM cylinderOffsetM(double edgeDistanceM, double heightM, const Obstacle& t) {
    return {std::max(0.0, edgeDistanceM), std::max(0.0, heightM - t.topM)};
}

CylinderOffsetM cylinderOffsetM(const Eigen::Vector3d& p, const Obstacle& t) {
    return cylinderOffsetM((p.head<2>() - t.centerM).norm() - t.radiusM, p.z(), t);
}

double distanceToCylinderM(const CylinderOffsetM& o) {
    // hypot(x, 0) is |x| exactly (C99 F.9.4.3): beside the crown or over it, no library call.
    if (o.aboveM == 0.0) return o.sideM;
    if (o.sideM == 0.0) return o.aboveM;
    return std::hypot(o.sideM, o.aboveM);
}

InspectionTerm::InspectionTerm(const Workspace& ws) : ws_(ws) {
    // side^2 + above^2 is within 2 ulp of the true square, hypot within 1 ulp of the true distance: 1e-12 in from
    // each edge is far more than both. No such range when the band is empty or not finite.
    const BandM& band = ws.inspectionBandM;
    if (std::isfinite(band.minM) && std::isfinite(band.maxM) && band.maxM > std::max(0.0, band.minM)) {
        const double from = std::max(0.0, band.minM);
        insideFromM2_ = from * from * (1.0 + 1e-12) + 1e-300;
        insideToM2_ = band.maxM * band.maxM * (1.0 - 1e-12);
    }
    std::vector<ObstacleIndex::Circle> circles;
    for (size_t k = 0; k < ws.obstacles.size(); ++k)
        if (ws.obstacles[k].inspect) {
            targets_.push_back(int(k));
            circles.push_back({ws.obstacles[k].centerM, ws.obstacles[k].radiusM});
        }
    if (circles.empty()) return;
    Eigen::Vector2d lo = circles.front().center, hi = lo;
    double meanR = 0.0;
    for (const auto& c : circles) {
        lo = lo.cwiseMin(c.center);
        hi = hi.cwiseMax(c.center);
        meanR += c.radiusM / double(circles.size());
    }
    const double areaPerTargetM2 = (hi - lo).prod() / double(circles.size());
    const double cellM = std::max({0.5, 2.0 * meanR, std::sqrt(areaPerTargetM2)});
    // Over the workspace, where every cruise waypoint is: cells of about two per target, so each keeps a few
    // candidates, and at least 4,096 cells, so a scene of a few dozen trees keeps few a cell too (on the sample
    // 6,300 -> 3,800 instructions an evaluation with 1,024 cells, 4,400 -> 4,100 in the study with 4,096; building
    // the grids cost a study of the sample 5.1 M instructions instead of 1.1 M, a plan of the 600-tree farm 12.7 M
    // instead of 6.3 M: a few milliseconds).
    const Eigen::Vector2d boxSize = ws.boxMaxM - ws.boxMinM;
    const double gridM = std::max(0.25, std::min(0.7 * std::sqrt(boxSize.prod() / double(circles.size())), std::sqrt(boxSize.prod() / 4096.0)));
    grid_ = NearestSurfaceGrid(circles, ws.boxMinM, ws.boxMaxM, gridM);
    index_ = ObstacleIndex(std::move(circles), 0.0, cellM);
}

double InspectionTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    if (targets_.empty()) return 0.0;
    double sum = 0.0;
    for (const auto& p : paths)
        for (size_t j = 1; j + 1 < p.size(); ++j) {
            // The nearest target's edge distance comes with it: (p - centre).norm() - radius, the same value
            // cylinderOffsetM would compute again.
            double edgeM = 0.0;
            int id = grid_.nearest(p[j].head<2>(), &edgeM);
            if (id < 0) id = index_.nearestSurface(p[j].head<2>(), &edgeM);
            if (id < 0) continue;
            const CylinderOffsetM o = cylinderOffsetM(edgeM, p[j].z(), ws_.obstacles[size_t(targets_[size_t(id)])]);
            // Above and beside the crown, and certainly in the band: the reference adds a deviation of +0 there
            // (x + 0 is x, the sum starting at +0), so the slant distance is not needed. Most converged
            // waypoints are; hypot was a tenth of this term's time.
            if (o.aboveM != 0.0 && o.sideM != 0.0) {
                const double d2 = o.sideM * o.sideM + o.aboveM * o.aboveM;
                if (d2 >= insideFromM2_ && d2 <= insideToM2_) continue;
            }
            sum += inspectionDeviationM(distanceToCylinderM(o), ws_.inspectionBandM);
        }
    return sum;
}

double InspectionTerm::evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    if (targets_.empty()) return 0.0;
    double sum = 0.0;
    for (const auto& p : paths)
        for (size_t j = 1; j + 1 < p.size(); ++j) {
            int best = -1;
            double bestD = std::numeric_limits<double>::infinity();
            for (int t : targets_) {
                const Obstacle& o = ws_.obstacles[size_t(t)];
                const double d = (p[j].head<2>() - o.centerM).norm() - o.radiusM;
                if (d < bestD) { bestD = d; best = t; }
            }
            sum += inspectionDeviationM(distanceToCylinderM(p[j], ws_.obstacles[size_t(best)]), ws_.inspectionBandM);
        }
    return sum;
}

} // namespace fp
