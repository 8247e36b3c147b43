#include "plan/SafetyAudit.h"

#include "cost/RangeTerm.h"
#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace fp {

namespace {

double cylinderClearance(const Obstacle& o, double safeR, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const SegmentCircleHit hit = segmentCircle(a.head<2>(), b.head<2>(), o.centerM, o.radiusM + safeR);
    if (!hit.intersects) return hit.closestDistanceM - o.radiusM - safeR;  // sideways
    // Within the footprint: what counts is the height over the top along that part.
    const double zIn = std::min(a.z() + hit.tEnter * (b.z() - a.z()), a.z() + hit.tExit * (b.z() - a.z()));
    return zIn - o.topM - safeR;
}

} // namespace

LegClearance legClearance(const Workspace& ws, size_t drone, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    LegClearance r;
    const double safeR = drone < ws.drones.size() ? ws.drones[drone].safeRadiusM : 0.0;
    for (size_t k = 0; k < ws.obstacles.size(); ++k)
        if (const double c = cylinderClearance(ws.obstacles[k], safeR, a, b); c < r.clearanceM) {
            r.clearanceM = c;
            r.obstacle = int(k);
        }
    return r;
}

AuditResult auditPlan(const Workspace& ws, const FormationPath& path, double spacingM) {
    AuditResult r;
    // Between two samples s apart the ground departs from the straight line joining them by at most
    // k s^2 / 8 where it is smooth, plus k g s / 2 for a kink of a bilinear grid of spacing g between them (k the
    // measured curvature); keep that under half the band's tolerance, so a leg in band at every sample is in band
    // all along, within 1.5 cm (docs/planner.md).
    if (const double k = ws.terrainCurvaturePerM; k > 0) {
        const double g = ws.terrainCurvatureSpacingM, budget = 0.5 * kBandToleranceM;
        const double s = (-k * g / 2 + std::sqrt(k * k * g * g / 4 + k * budget / 2)) / (k / 4);
        spacingM = std::min(spacingM, std::max(s, 0.01));
    }
    r.sampleSpacingM = spacingM;
    r.centroidLengthM = pathLengthM(path.centroid);
    r.centroidHorizontalLengthM = horizontalPathLengthM(path.centroid);
    for (size_t j = 1; j + 2 < path.centroid.size(); ++j)
        r.shortestLegM = std::min(r.shortestLegM, (path.centroid[j + 1] - path.centroid[j]).norm());
    r.headingTurn = measureHeadingTurn(ws, path);
    const BandM band = ws.altitudeBandM;
    std::ostringstream s;
    s << std::fixed << std::setprecision(2);
    for (size_t i = 0; i < path.drones.size(); ++i) {
        const auto& p = path.drones[i];
        const double safeR = ws.drones[i].safeRadiusM;
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const Eigen::Vector3d a = p[j], b = p[j + 1];
            ++r.legs;
            if (!a.allFinite() || !b.allFinite()) {
                r.safe = false;
                ++r.nonFiniteLegs;
                r.problems.push_back(ws.drones[i].name + " leg " + std::to_string(j) + " has a position that is not a number");
                continue;
            }
            for (size_t k = 0; k < ws.obstacles.size(); ++k) {
                const double clearance = cylinderClearance(ws.obstacles[k], safeR, a, b);
                if (clearance < r.minClearanceM) {
                    r.minClearanceM = clearance;
                    r.closestObstacle = ws.drones[i].name + " / " + obstacleName(ws, k);
                }
                if (clearance < 0) {
                    r.safe = false;
                    r.penetrations.push_back({i, int(j), k, -clearance});
                    s.str("");
                    s << ws.drones[i].name << " leg " << j << " enters " << obstacleName(ws, k) << "'s safety cylinder by " << -clearance << " m";
                    r.problems.push_back(s.str());
                }
            }
            // Height above terrain is linear along a leg between terrain samples, so the leg is sampled along the
            // ground; counted in doubles and capped, since a leg from a ground-station file can be any length.
            const double groundLen = (b - a).head<2>().norm();
            const long samples = long(std::clamp(std::ceil(groundLen / spacingM), 1.0, double(kMaxAuditSamplesPerLeg)));
            AuditBandExcursion leg{i, int(j), 1e9, -1e9, 0.0, 0.0};
            for (long q = 0; q <= samples; ++q) {
                const Eigen::Vector3d x = a + (double(q) / double(samples)) * (b - a);
                const double h = x.z() - ws.terrain->heightM(x.x(), x.y());
                leg.minHeightM = std::min(leg.minHeightM, h);
                leg.maxHeightM = std::max(leg.maxHeightM, h);
            }
            r.minHeightAboveTerrainM = std::min(r.minHeightAboveTerrainM, leg.minHeightM);
            r.maxHeightAboveTerrainM = std::max(r.maxHeightAboveTerrainM, leg.maxHeightM);
            if (leg.minHeightM <= 0) r.touchesGround = true;
            leg.belowM = std::max(0.0, band.minM - leg.minHeightM);
            leg.aboveM = std::max(0.0, leg.maxHeightM - band.maxM);
            if (leg.belowM > kBandToleranceM || leg.aboveM > kBandToleranceM) r.bandExcursions.push_back(leg);
        }
    }
    if (r.legs == 0) {
        r.safe = false;
        r.heightsInBand = false;
        r.minHeightAboveTerrainM = r.maxHeightAboveTerrainM = 0.0;
        r.problems.push_back("the path has no legs to fly");
        return r;
    }
    if (r.touchesGround) {
        r.safe = false;
        r.problems.push_back("a leg touches the ground");
    }
    r.heightsInBand = r.bandExcursions.empty();
    if (!r.heightsInBand) {
        s.str("");
        s << "heights above terrain span " << r.minHeightAboveTerrainM << " .. " << r.maxHeightAboveTerrainM
          << " m, outside the band " << band.minM << " .. " << band.maxM << " m";
        r.problems.push_back(s.str());
    }
    for (size_t w = 0; w < path.centroid.size(); ++w)
        for (size_t i = 0; i < path.drones.size(); ++i)
            for (size_t k = i + 1; k < path.drones.size(); ++k) {
                Eigen::Vector3d nominal = ws.drones[i].offsetM - ws.drones[k].offsetM;
                Eigen::Vector3d actual = path.drones[i][w] - path.drones[k][w];
                if (ws.heightsFollowTerrain) nominal.z() = actual.z() = 0.0;
                r.maxFormationErrorM = std::max(r.maxFormationErrorM, std::abs(actual.norm() - nominal.norm()));
            }
    return r;
}

} // namespace fp
