#pragma once

#include "formation/Formation.h"
#include "formation/HeadingTurn.h"

#include <string>
#include <vector>

namespace fp {

// One drone's leg entering an obstacle's safety cylinder (sideways, or under its top plus the safe radius).
struct AuditPenetration {
    size_t drone = 0;
    int leg = 0;          // from the drone's waypoint leg to leg + 1 (0: the climb-out from take-off)
    size_t obstacle = 0;
    double depthM = 0.0;  // how far inside
};

// One drone's leg leaving the altitude band somewhere along it.
struct AuditBandExcursion {
    size_t drone = 0;
    int leg = 0;
    double minHeightM = 0.0;  // height above the ground under the drone, least and most along the leg
    double maxHeightM = 0.0;
    double belowM = 0.0;      // how far under the band's bottom at worst (0: never)
    double aboveM = 0.0;      // how far over the band's top at worst (0: never)
};

// An independent check of a finished plan, as flown: straight legs between each drone's own waypoints,
// sampled densely. It does not reuse the cost function's shortcuts (sample counts, margins), so a bug there
// cannot certify its own output.
struct AuditResult {
    bool safe = true;               // clearances >= 0 and no ground contact
    bool heightsInBand = true;      // every sample of every leg inside the altitude band (1 cm tolerance)
    int legs = 0;                   // legs audited over all drones; a path without legs is not safe
    int nonFiniteLegs = 0;          // legs with a NaN or infinite end (from a ground-station file): not safe
    bool touchesGround = false;
    double minClearanceM = 1e9;     // least distance beyond the safe radius to an obstacle a leg flies beside (or over)
    std::string closestObstacle;    // "drone / obstacle's name" (obstacleName); empty when there is no obstacle (minClearanceM then means nothing)
    bool hasClearance() const { return !closestObstacle.empty(); }
    double minHeightAboveTerrainM = 1e9;
    double maxHeightAboveTerrainM = -1e9;
    double maxFormationErrorM = 0.0;  // largest change of any inter-drone distance at any waypoint (plan view when
                                      // heights follow the terrain: the formation is rigid in plan view then)
    double centroidLengthM = 0.0;
    double centroidHorizontalLengthM = 0.0;
    double shortestLegM = 1e9;        // shortest centroid leg between free waypoints
    HeadingTurn headingTurn;          // how far the formation turns, from the drones' positions, against its path
    double sampleSpacingM = 0.25;     // what the legs were sampled at
    std::vector<AuditPenetration> penetrations;
    std::vector<AuditBandExcursion> bandExcursions;
    std::vector<std::string> problems;  // the same, as sentences
};

// Terrain samples per leg at most (a 25 km leg at 0.25 m); a longer leg is sampled more sparsely.
constexpr long kMaxAuditSamplesPerLeg = 100000;
// The band tolerance: a sample this close outside the band still counts as in it (rounding of exported heights).
inline constexpr double kBandToleranceM = 0.01;

// One drone's straight leg a -> b against every obstacle's safety cylinder (radius plus the drone's safe radius,
// up to the top plus the safe radius): the least clearance, negative inside, and which obstacle (-1: none).
struct LegClearance {
    double clearanceM = 1e9;
    int obstacle = -1;
};
LegClearance legClearance(const Workspace& ws, size_t drone, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

AuditResult auditPlan(const Workspace& ws, const FormationPath& path, double sampleSpacingM = 0.25);

} // namespace fp
