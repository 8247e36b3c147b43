#pragma once

#include "flight/FlownTrack.h"
#include "formation/Formation.h"

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace fp {

// What an autopilot's fence store holds (docs/interop.md "The geofence an autopilot can hold"). ArduCopter keeps
// its fence in the StorageFence area of its parameter storage (ArduPilot libraries/StorageManager/
// StorageManager.cpp, the Copter layout): 48 + 256 bytes on a board with 8 KB to 15 KB of storage (most boards
// that keep their parameters in flash: HAL_STORAGE_SIZE 15360), 48 + 256 + 256 on one with 16 KB or more (FRAM
// boards such as the Pixhawk 1 and the Cube). AC_PolyFence_loader::fence_storage_space_required counts 4 bytes of
// header, per polygon 1 type byte, 1 count byte and 8 bytes a vertex, per circle 1 + 8 + 4 (type, latitude and
// longitude, radius); write_fence refuses a fence that needs more ("Fence exceeds storage size"), and the upload
// is refused at its MISSION_COUNT past max_items(), the storage over 8. The conservative common case is the
// default: 304 bytes.
struct FenceCapacity {
    int storageBytes = 304;
    int maxItems() const { return storageBytes / 8; }  // AC_PolyFence_loader::max_items()
};

// The store in words: "ArduCopter's 304-byte fence store (a board with 8 to 15 KB of storage)".
std::string fenceStoreName(const FenceCapacity& capacity);

inline constexpr int kFenceHeaderBytes = 4;    // format() writes the magic number and three zero bytes
inline constexpr int kFenceEndBytes = 1;       // write_eos_to_storage's END_OF_STORAGE marker after the last fence
inline constexpr int kFenceCircleBytes = 13;   // type, latitude and longitude (int32 each), radius (float)
inline int fencePolygonBytes(int vertices) { return 2 + 8 * vertices; }  // type, vertex count, the vertices
// The bytes a fence of one inclusion polygon and `circles` exclusion circles takes in ArduCopter's store.
inline int fenceBytes(int polygonVertices, size_t circles) {
    return kFenceHeaderBytes + fencePolygonBytes(polygonVertices) + kFenceCircleBytes * int(circles) + kFenceEndBytes;
}
// The most exclusion circles that fit beside one inclusion polygon of polygonVertices vertices: by the store's
// bytes and by its item count (each vertex and each circle one item). 0 when the polygon alone does not fit.
size_t fenceCircleLimit(const FenceCapacity& capacity, int polygonVertices);

// The box's four corners: the inclusion polygon every export carries.
inline constexpr int kBoxFenceVertices = 4;
// plan.kml draws at most this many obstacles (the same selection, nearest first): it is for viewing, and on the
// 20,000-tree block that is every tree within 14.8 m of a drone's path in 1.4 MB of KML, where every tree was
// 28 MB (docs/interop.md).
inline constexpr size_t kKmlObstacleLimit = 1000;

// Which obstacles an export writes as exclusion circles.
struct FenceSelection {
    std::vector<size_t> kept;        // indices into ws.obstacles, in the obstacles' order
    std::vector<double> keptDistanceM;  // per kept obstacle: from the nearest path to its edge (0 where a path enters it); empty when all fit
    size_t limit = 0;                // the most this selection could keep
    size_t obstacles = 0;            // how many the workspace has
    size_t leftOut = 0;              // obstacles not kept
    // The least distance from any drone's path to the edge of a left-out obstacle: a drone flying the plan does
    // not reach one without leaving its path by more than this. NaN when none is left out.
    double nearestLeftOutM = std::numeric_limits<double>::quiet_NaN();
    size_t nearestLeftOut = 0;       // that obstacle's index (when one is left out)
    bool all() const { return leftOut == 0; }
};

// The plan-view polylines the drones fly, in the workspace's metres: each drone's planned path (its take-off spot,
// its waypoints, its landing spot) and each flown track given (the flight model's samples).
std::vector<std::vector<Eigen::Vector2d>> fencePaths(const Workspace& ws, const FormationPath& path, const std::vector<FlownTrack>& flights);

// The obstacles nearest to any of the paths, nearest first, at most `depth` of them: the distance from the path to
// the circle's edge (a path inside a circle makes it nearer still), ties to the earlier obstacle. One ranking
// serves every selection of fewer than `depth` (an export's .plan fence and plan.kml's obstacles), so the
// obstacles are measured and the paths' segment tree built once, not once per selection.
struct FenceRanking {
    size_t obstacles = 0;  // how many the workspace has
    size_t depth = 0;      // as asked
    bool noPath = false;   // no path at all: nothing to measure from, nothing ranked
    std::vector<std::pair<double, size_t>> nearest;  // (edge distance m, obstacle index), min(depth, obstacles) of them, nearest first
};
FenceRanking rankFenceCircles(const Workspace& ws, const std::vector<std::vector<Eigen::Vector2d>>& paths, size_t depth);

// Every obstacle when there are at most `limit`; else the `limit` whose edges are nearest to any of the paths
// (the ranking's first), with how many were left out and how far the nearest of them is. No path at all keeps the
// first `limit` and cannot say how far the rest are (nearestLeftOutM stays NaN). The ranking must be deeper than
// `limit` unless the workspace has at most `limit` obstacles.
FenceSelection selectFenceCircles(const FenceRanking& ranking, size_t limit);
// The same from the paths, for one selection.
FenceSelection selectFenceCircles(const Workspace& ws, const std::vector<std::vector<Eigen::Vector2d>>& paths, size_t limit);

// The sentence an export says when circles were left out ("19,980 exclusion circles left out: the fence holds 20
// beside the box; the nearest left out is 3.2 m from any drone's path."), empty when every obstacle is kept.
// what: "exclusion circles" (.plan) or "obstacles" (KML).
std::string fenceLeftOutNote(const FenceSelection& s, const std::string& what = "exclusion circles");

} // namespace fp
