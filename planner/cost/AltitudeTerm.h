#pragma once

#include "mission/Mission.h"
#include "mission/Workspace.h"
#include "terrain/AnalyticTerrain.h"
#include "terrain/GridTerrain.h"
#include "terrain/Terrain.h"

#include <Eigen/Core>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#define FP_ALTITUDE_AVX2 1
#endif

namespace fp {

// Eq. 11 for one height h above terrain: 0 inside [min, max], linear outside; at or under the ground a large
// finite penalty plus the depth (../shared/paper/NOTES.md), so that two crashing paths still compare.
inline constexpr double kGroundContactPenaltyM = 100.0;
double altitudeDeviationM(double heightAboveTerrainM, const BandM& band);

struct AltitudeResult {
    double cost = 0.0;        // sum of deviations over samples (unweighted)
    double outOfBandM = 0.0;  // how far outside the (narrowed) band, summed over samples above the ground: 0 when in band
    bool touchesGround = false;
    double groundDepthM = 0.0;
};

// Samples every drone's legs (not only its waypoints: the ground can rise between them): at least samplesPerLeg
// points inside each leg plus its end point, and more on a long leg so that samples are at most maxSpacingM apart
// (from the terrain's curvature: docs/planner.md). Take-off W_0 and landing W_n+1 are at cruise height.
class AltitudeTerm {
public:
    // curvaturePerM (the ground's largest bend, Workspace::terrainCurvaturePerM): the band constraint is checked
    // on the band narrowed by how far the ground can stray between two samples (k s^2 / 8), so a leg in band at
    // its samples is in band between them too. J_alt itself uses the band as it is.
    AltitudeTerm(const Terrain& terrain, BandM band, int samplesPerLeg = 3, double maxSpacingM = 0.0, double curvaturePerM = 0.0)
        : terrain_(terrain), grid_(asGridTerrain(terrain)), hill_(asSlopeHillTerrain(terrain)), band_(band), samplesPerLeg_(samplesPerLeg),
          maxSpacingM_(maxSpacingM), curvaturePerM_(curvaturePerM) {}
    // On a grid (a DEM) two samples at a time (GridTerrain::heightAt2), or four with AVX2; on the analytic
    // slope+hill four at a time with AVX2; summed in the reference's order, so the reference's sums bit for bit.
    AltitudeResult evaluate(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
    // The scalar reference: one sample at a time through Terrain::heightM.
    AltitudeResult evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;

private:
    // A leg's sample count and step, and the band narrowed by how far the ground can stray between its samples.
    struct LegSamples {
        int count;  // samples in (0, 1]: inside + 1
        double step, strayM;
        BandM narrowed;
    };
    LegSamples legSamples(const Eigen::Vector3d& d) const;
    // The same from the leg's plan-view length, inside sample count and step, once those are known.
    LegSamples legSamplesOf(double planM, int inside, double step) const;
    // One sample's height above the ground added to the sums (the reference's expressions).
    void add(double h, const LegSamples& leg, AltitudeResult& out) const;
#ifdef __SSE2__
    AltitudeResult evaluateGrid(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
#endif
#ifdef FP_ALTITUDE_AVX2
    // The same four samples at a time (costUsesAvx2()), on a grid or on the analytic slope+hill.
    template <class Heights4>
    AltitudeResult evaluateAvx2(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, Heights4&& heights4) const;
    AltitudeResult evaluateGridAvx2(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
    AltitudeResult evaluateHillAvx2(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths) const;
#endif
    // The loop over the samples, with the height lookup inlined where the terrain is a grid (a DEM).
    template <class Height>
    AltitudeResult evaluateWith(const std::vector<std::vector<Eigen::Vector3d>>& dronePaths, Height&& height) const;
    const Terrain& terrain_;
    const GridTerrain* grid_;  // the same terrain when it is a grid, else null
    const SlopeHillTerrain* hill_;  // the same terrain when it is the analytic slope+hill, else null
    BandM band_;
    int samplesPerLeg_;
    double maxSpacingM_;  // 0: samplesPerLeg_ whatever the leg's length
    double curvaturePerM_;
};

// The longest straight leg over which the ground strays from the leg's line by at most a quarter of the band's
// width: curvature * L^2 / 8 <= width / 4. 0 (no limit) on flat or planar ground.
double longestLegInBandM(const Workspace& ws);
// The altitude term's sample spacing: half that leg, so a leg's samples are never further apart than that.
double altitudeSampleSpacingM(const Workspace& ws);

} // namespace fp
