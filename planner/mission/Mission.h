#pragma once

#include "geo/GeoPoint.h"
#include "mission/FlightSpec.h"
#include "terrain/AnalyticTerrain.h"
#include "terrain/GridTerrain.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fp {

// The largest seed a mission or --seed takes: 2^53 - 1, the largest whole number a JSON reader keeps exact.
inline constexpr std::uint64_t kMaxSeed = (std::uint64_t(1) << 53) - 1;

// Everything a plan needs (the paper's "Init_file"), in the operator's units: WGS 84 degrees and metres.
// docs/mission-format.md documents the file form; Validation.h checks the semantics.

struct ObstacleSpec {
    std::string name;
    std::string kind = "tree";   // tree, pole, building, shed, ...: informative only
    GeoPoint center;
    double radiusM = 1.0;
    double heightM = 5.0;        // above the ground at its centre
    double danger = 1.0;         // s_k of Eq. 10
    bool inspect = false;        // a monitoring target of Eq. 14
};

struct DroneSpec {
    std::string name;
    Eigen::Vector3d offsetM{0, 0, 0};  // [right, forward, up] relative to the centroid and its heading
    double safeRadiusM = 0.5;          // keeps this far from every obstacle surface and from the other drones
};

struct BandM {
    double minM = 0.0;
    double maxM = 0.0;
};

struct TerrainSpec {
    enum class Kind { Flat, SlopeHill, Grid, Dem };
    Kind kind = Kind::Flat;
    double flatElevationM = 0.0;
    SlopeHillParams slopeHill;
    HeightGrid grid;
    std::string demFile;       // resolved against the mission file's folder
    double datumAmslM = 0.0;   // terrain datum height above mean sea level, for absolute (frame 0) altitudes
    // What the heights are above: "amsl" (mean sea level), "egm96" (the EGM96 geoid: SRTM's heights, equal
    // to AMSL for our purposes) or "ellipsoid" (WGS 84; then geoidUndulationM, the geoid's height above the
    // ellipsoid at the site, converts them: AMSL = h - N).
    std::string verticalDatum = "amsl";
    double geoidUndulationM = 0.0;
    // The file states what the heights are above: datum_amsl_m or vertical_datum given, or an SRTM tile (EGM96
    // by definition). Without it absolute (frame 0) altitudes would rest on a default of 0 m above sea level.
    bool datumStated = false;
    double amslOffsetM() const { return datumAmslM - (verticalDatum == "ellipsoid" ? geoidUndulationM : 0.0); }
};

// Weights of Eq. 6. The paper leaves p_safe, p_alt and p_mission open; these defaults make any violation
// cost more than any detour the workspace allows (../shared/paper/NOTES.md).
struct CostWeights {
    double range = 1.0;
    double safe = 100.0;
    double alt = 10.0;
    double mission = 1.0;
    double turn = 0.0;              // per degree the centroid's path turns (cost/TurnTerm.h; not the paper's): 0 leaves it out
    double unsafePenalty = 1000.0;  // added to the scalar fitness of an unsafe path, so curves show the jump
    double safetyMarginM = 0.05;    // scored clearance beyond the safe radius, so 8-decimal rounding cannot tip a leg over
    // The altitude band as a constraint in the feasibility-first comparison (a plan outside it loses to any plan
    // inside it, as a collision does), or the paper's soft reading: only the J_alt penalty (docs/results.md).
    bool altitudeBandIsConstraint = true;
};

struct OptimizerSpec {
    std::string algorithm = "gepso";
    int particles = 100;
    int iterations = 100;
    int threads = 0;             // 0: all cores
    std::string paramsJson = "{}";  // the algorithm's own parameters, validated by its params struct
};

struct ReferenceLengths {
    double straightM = 0.0;
    double uavDiscM = 0.0;
    double formationDiscM = 0.0;
};

// A plan kept with the mission ("plan" in the file): the formation centroid's waypoints, take-off and landing
// included, as the plan shown when the mission was saved had them (edited by hand or as planned). Opening the
// mission re-audits and re-flies it; the drones' paths follow from it and the formation's offsets.
struct SavedPlan {
    std::vector<GeoPoint> centroid;
    std::vector<double> heightsM;  // per point: metres above the terrain's datum (the planner's heights)
    bool editedByHand = false;
    bool operator==(const SavedPlan& o) const {
        if (editedByHand != o.editedByHand || heightsM != o.heightsM || centroid.size() != o.centroid.size()) return false;
        for (size_t i = 0; i < centroid.size(); ++i)
            if (centroid[i].latDeg != o.centroid[i].latDeg || centroid[i].lonDeg != o.centroid[i].lonDeg) return false;
        return true;
    }
    bool operator!=(const SavedPlan& o) const { return !(*this == o); }
};

struct Mission {
    std::string name;
    std::string description;
    GeoPoint workspaceSw;
    GeoPoint workspaceNe;
    double maxHeightM = 30.0;
    GeoPoint takeoff;
    GeoPoint landing;
    std::optional<double> takeoffHeadingDeg;  // formation heading on the ground; default: towards the landing
    // "site_elevation_amsl_m": the ground's height above mean sea level at the take-off point, as surveyed or
    // read from a chart. Gives absolute (frame 0) altitudes their datum when the terrain states none.
    std::optional<double> siteElevationAmslM;
    std::optional<double> landingHeadingDeg;
    std::vector<ObstacleSpec> obstacles;
    bool turnWithHeading = true;
    bool heightsFollowTerrain = true;  // each drone's height follows its own ground (up-offsets above terrain)
    std::vector<DroneSpec> drones;
    BandM altitudeBandM{4.0, 5.0};     // above terrain (Eq. 11)
    BandM inspectionBandM{0.5, 4.0};   // from the nearest inspection target's surface (Eq. 12)
    TerrainSpec terrain;
    CostWeights weights;
    OptimizerSpec optimizer;
    FlightSpec flight;                 // speeds, autopilot limits, heading rate, separation (docs/planner.md)
    int waypoints = 10;                // free waypoints n of Eq. 7
    bool seedRoute = true;             // start part of the swarm on a collision-free route (docs/planner.md)
    std::uint64_t seed = 1;            // 0 .. kMaxSeed
    std::optional<ReferenceLengths> reference;
    std::string imageryFile;           // the map tile shown under the mission (resolved like the DEM)
    std::optional<SavedPlan> plan;     // the plan saved with it, if any

    std::string sourcePath;   // where it was loaded from, for messages
    std::string baseDir;      // its folder: relative map paths were resolved against it
    bool fromScene = false;   // loaded from the benchmark scene format
};

// How an obstacle is named wherever the operator reads about it: its own name, else "obstacle N" by its 1-based
// row (row: its index in the mission + 1), as the Obstacles table numbers its rows.
std::string obstacleName(const ObstacleSpec& obstacle, size_t index);

// The paper's triangle: head 2 m forward, two drones 2 m aside and 1 m back.
std::vector<DroneSpec> paperTriangle(double safeRadiusM = 0.5);

} // namespace fp
