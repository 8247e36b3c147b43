#pragma once

#include "terrain/AnalyticTerrain.h"

// The terrain formula of the paper's orchard scene (../shared/scenes/orchard.json, which the sample mission and
// its DEM reproduce), written out once so the tests that check against it cannot drift apart.
inline fp::SlopeHillParams orchardSceneTerrain() {
    fp::SlopeHillParams p;
    p.slopeEast = 0.015;
    p.hillM = 1.2;
    p.hillEastM = 45;
    p.hillNorthM = 20;
    p.hillSigmaM = 10;
    return p;
}
