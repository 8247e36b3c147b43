#include "plan/SafetyAudit.h"

#include "cost/RangeTerm.h"
#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fp {

AuditResult auditPlan(const Workspace& ws, const FormationPath& path, double spacingM) {
    AuditResult r;
    r.centroidLengthM = pathLengthM(path.centroid);
    r.centroidHorizontalLengthM = horizontalPathLengthM(path.centroid);
    for (size_t j = 1; j + 2 < path.centroid.size(); ++j)
        r.shortestLegM = std::min(r.shortestLegM, (path.centroid[j + 1] - path.centroid[j]).norm());
    for (size_t i = 0; i < path.drones.size(); ++i) {
        const auto& p = path.drones[i];
        const double safeR = ws.drones[i].safeRadiusM;
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const Eigen::Vector3d a = p[j], b = p[j + 1];
            ++r.legs;
            if (!a.allFinite() || !b.allFinite()) {
                r.safe = false;
                r.problems.push_back(ws.drones[i].name + " leg " + std::to_string(j) + " has a position that is not a number");
                continue;
            }
            for (size_t k = 0; k < ws.obstacles.size(); ++k) {
                const Obstacle& o = ws.obstacles[k];
                const SegmentCircleHit hit = segmentCircle(a.head<2>(), b.head<2>(), o.centerM, o.radiusM + safeR);
                double clearance = hit.closestDistanceM - o.radiusM - safeR;  // sideways
                if (hit.intersects) {
                    // Within the footprint: what counts is the height over the top along that part.
                    const double zIn = std::min(a.z() + hit.tEnter * (b.z() - a.z()), a.z() + hit.tExit * (b.z() - a.z()));
                    clearance = zIn - o.topM - safeR;
                }
                if (clearance < r.minClearanceM) {
                    r.minClearanceM = clearance;
                    r.closestObstacle = ws.drones[i].name + " / obstacle " + std::to_string(k);
                }
                if (clearance < 0) {
                    r.safe = false;
                    std::ostringstream s;
                    s << ws.drones[i].name << " leg " << j << " enters obstacle " << k << "'s safety cylinder by " << -clearance << " m";
                    r.problems.push_back(s.str());
                }
            }
            // Height above terrain is linear along a leg between terrain samples, so the leg is sampled along the
            // ground; counted in doubles and capped, since a leg from a ground-station file can be any length.
            const double groundLen = (b - a).head<2>().norm();
            const long samples = long(std::clamp(std::ceil(groundLen / spacingM), 1.0, double(kMaxAuditSamplesPerLeg)));
            for (long s = 0; s <= samples; ++s) {
                const Eigen::Vector3d q = a + (double(s) / double(samples)) * (b - a);
                const double h = q.z() - ws.terrain->heightM(q.x(), q.y());
                r.minHeightAboveTerrainM = std::min(r.minHeightAboveTerrainM, h);
                r.maxHeightAboveTerrainM = std::max(r.maxHeightAboveTerrainM, h);
            }
        }
    }
    if (r.legs == 0) {
        r.safe = false;
        r.heightsInBand = false;
        r.minHeightAboveTerrainM = r.maxHeightAboveTerrainM = 0.0;
        r.problems.push_back("the path has no legs to fly");
        return r;
    }
    if (r.minHeightAboveTerrainM <= 0) {
        r.safe = false;
        r.problems.push_back("a leg touches the ground");
    }
    const double tol = 0.01;
    r.heightsInBand = r.minHeightAboveTerrainM >= ws.altitudeBandM.minM - tol && r.maxHeightAboveTerrainM <= ws.altitudeBandM.maxM + tol;
    if (!r.heightsInBand) {
        std::ostringstream s;
        s << "heights above terrain span " << r.minHeightAboveTerrainM << " .. " << r.maxHeightAboveTerrainM
          << " m, outside the band " << ws.altitudeBandM.minM << " .. " << ws.altitudeBandM.maxM << " m";
        r.problems.push_back(s.str());
    }
    for (size_t w = 0; w < path.centroid.size(); ++w)
        for (size_t i = 0; i < path.drones.size(); ++i)
            for (size_t k = i + 1; k < path.drones.size(); ++k) {
                const double nominal = (ws.drones[i].offsetM - ws.drones[k].offsetM).norm();
                const double actual = (path.drones[i][w] - path.drones[k][w]).norm();
                r.maxFormationErrorM = std::max(r.maxFormationErrorM, std::abs(actual - nominal));
            }
    return r;
}

} // namespace fp
