#pragma once

#include <QImage>

#include <memory>

namespace Qt3DCore { class QEntity; }

namespace fp {

struct Workspace;
struct PlanResult;
struct FormationPath;

// The 3D scene of a mission and its plan (the paper's H. 4 and H. 5), as a tree of Qt3D entities under root: the
// terrain as a mesh textured with the tile, the obstacles as cylinders of their radius and height, the workspace
// box as edges, the centroid's and each drone's path as lines, and the formation's triangle at each waypoint.
// Qt3D's y is up: a local point (east, north, up) is (east, up, -north). Geometry is batched into few entities
// (every entity costs the frame; on a software renderer the GUI thread waits for it): "terrain", "obstacles
// inspected" and "obstacles other" (the cylinders merged, in the workspace's order, kCylinderVertices each),
// "box", "paths" (centroid first, then each drone, a segment a leg), "triangles" (a triangle a waypoint). The
// names let the tree be checked without rendering it (no window offscreen).
constexpr int kCylinderSlices = 24;
constexpr int kCylinderVertices = 2 * (kCylinderSlices + 1) + 1 + (kCylinderSlices + 1);  // side, top's centre and rim

struct SceneContent {
    int obstacles = 0, paths = 0, triangles = 0;
    bool terrain = false, textured = false;
    QImage texture;  // what the terrain is textured with: the tile, opaque (the plain ground where it has no pixels)
};

SceneContent buildScene(Qt3DCore::QEntity* root, const Workspace& ws, const PlanResult* plan, const QImage& tile);
// The two halves, for a view that rebuilds the plan's entities without re-uploading the terrain.
SceneContent buildMissionScene(Qt3DCore::QEntity* root, const Workspace& ws, const QImage& tile);
SceneContent buildPlanScene(Qt3DCore::QEntity* root, const Workspace& ws, const PlanResult& plan);
// The paths and triangles of any formation path (a plan's, or the best so far while planning).
SceneContent buildPathScene(Qt3DCore::QEntity* root, const Workspace& ws, const FormationPath& path);

} // namespace fp
