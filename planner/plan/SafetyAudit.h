#pragma once

#include "formation/Formation.h"

#include <string>
#include <vector>

namespace fp {

// An independent check of a finished plan, as flown: straight legs between each drone's own waypoints,
// sampled densely. It does not reuse the cost function's shortcuts (sample counts, margins), so a bug there
// cannot certify its own output.
struct AuditResult {
    bool safe = true;               // clearances >= 0 and no ground contact
    bool heightsInBand = true;      // every sample of every leg inside the altitude band (1 cm tolerance)
    int legs = 0;                   // legs audited over all drones; a path without legs is not safe
    double minClearanceM = 1e9;     // least distance beyond the safe radius to an obstacle a leg flies beside (or over)
    std::string closestObstacle;    // "drone / obstacle index"; empty when there is no obstacle (minClearanceM then means nothing)
    bool hasClearance() const { return !closestObstacle.empty(); }
    double minHeightAboveTerrainM = 1e9;
    double maxHeightAboveTerrainM = -1e9;
    double maxFormationErrorM = 0.0;  // largest change of any inter-drone distance at any waypoint
    double centroidLengthM = 0.0;
    double centroidHorizontalLengthM = 0.0;
    double shortestLegM = 1e9;        // shortest centroid leg between free waypoints
    std::vector<std::string> problems;
};

// Terrain samples per leg at most (a 25 km leg at 0.25 m); a longer leg is sampled more sparsely.
constexpr long kMaxAuditSamplesPerLeg = 100000;

AuditResult auditPlan(const Workspace& ws, const FormationPath& path, double sampleSpacingM = 0.25);

} // namespace fp
