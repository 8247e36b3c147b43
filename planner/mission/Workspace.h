#pragma once

#include "geo/LocalFrame.h"
#include "base/Diagnostic.h"
#include "mission/Mission.h"
#include "terrain/Terrain.h"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace fp {

// A vertical cylinder in the local frame. topM is absolute (terrain datum): ground at the centre plus height.
struct Obstacle {
    // As every message, the map and the table name it: the mission's name, else "obstacle N" by its 1-based row
    // (buildWorkspace gives it; obstacleName covers a workspace built by hand).
    std::string name;
    Eigen::Vector2d centerM;
    double radiusM = 0.0;
    double heightM = 0.0;
    double topM = 0.0;
    double danger = 1.0;
    bool inspect = false;
};

// The mission compiled into the planner's local east/north/up frame (origin: the box's south-west corner).
// Immutable once built; one instance is shared by every evaluation thread.
struct Workspace {
    LocalFrame frame;
    Eigen::Vector2d boxMinM{0, 0};
    Eigen::Vector2d boxMaxM{0, 0};
    double maxHeightM = 30.0;
    std::shared_ptr<const Terrain> terrain;
    double datumAmslM = 0.0;          // the terrain datum's height above mean sea level
    // What absolute altitudes rest on, in words ("the DEM's vertical datum, egm96"), or empty when nothing in
    // the mission states the site's height above sea level: then no absolute (frame 0) export (absoluteFrameProblem).
    std::string absoluteAltitudeBasis;
    std::vector<Obstacle> obstacles;
    Eigen::Vector2d takeoffM{0, 0};
    Eigen::Vector2d landingM{0, 0};
    double takeoffHeadingRad = 0.0;   // compass: clockwise from north
    double landingHeadingRad = 0.0;
    std::vector<DroneSpec> drones;
    bool turnWithHeading = true;
    BandM altitudeBandM;
    BandM inspectionBandM;
    CostWeights weights;
    FlightSpec flight;
    double formationRadiusM = 0.0;    // largest horizontal offset: the formation's circumradius about the centroid
    double largestSafeRadiusM = 0.0;
    // Each drone's height follows its own ground: its up-offset is an offset of height above terrain, so the
    // formation is rigid in plan view only (mission: formation.heights_follow_terrain).
    bool heightsFollowTerrain = false;
    // The ground's largest bend over the box (second difference of heights over terrainCurvatureSpacingM, 1/m):
    // how far a straight leg can stray from the ground's shape (docs/planner.md). 0 on flat or planar ground.
    double terrainCurvaturePerM = 0.0;
    double terrainCurvatureSpacingM = 1.0;

    double cruiseHeightAboveGroundM() const { return 0.5 * (altitudeBandM.minM + altitudeBandM.maxM); }
};

// Obstacle k's name as messages give it (Obstacle::name).
std::string obstacleName(const Workspace& ws, size_t k);

// Builds the terrain and the local frame. Fails (diagnostics) only where the terrain cannot be made.
std::shared_ptr<const Workspace> buildWorkspace(const Mission& mission, Diagnostics& diags);
// The DEM kind is resampled over the box (and a margin) in the local frame.
std::shared_ptr<const Terrain> buildTerrain(const TerrainSpec& spec, const std::string& file, const LocalFrame& frame,
                                            const Eigen::Vector2d& boxMinM, const Eigen::Vector2d& boxMaxM, Diagnostics& diags);

// World offset of a body-frame [right, forward, up] offset at a compass heading.
inline Eigen::Vector3d rotateOffset(const Eigen::Vector3d& offsetM, double headingRad) {
    const double s = std::sin(headingRad), c = std::cos(headingRad);
    return {offsetM.y() * s + offsetM.x() * c, offsetM.y() * c - offsetM.x() * s, offsetM.z()};
}

// Compass bearing from a to b.
inline double bearingRad(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(b.x() - a.x(), b.y() - a.y());
}

} // namespace fp
