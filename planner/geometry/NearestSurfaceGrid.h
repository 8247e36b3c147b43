#pragma once

#include "geometry/ObstacleIndex.h"

#include <Eigen/Core>
#include <vector>

namespace fp {

// The nearest circle edge to a point, answered from a list per grid cell: each cell of a region keeps every
// circle that is, or ties with, the nearest for some point of the cell (a circle whose least distance to the
// cell exceeds the least over all circles of their greatest distance to it can never be), in ascending id. A
// query looks at its cell's few circles only. Same answer as ObstacleIndex::nearestSurface and as a plain loop
// over all circles in id order (the lowest id on a tie). Immutable after construction.
class NearestSurfaceGrid {
public:
    NearestSurfaceGrid() = default;
    // The region lo .. hi is split into cells of about cellM (larger if there would be more than about 2^20).
    NearestSurfaceGrid(const std::vector<ObstacleIndex::Circle>& circles, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                       double cellM);

    // The id of the circle whose edge is nearest to p, or -1 when p is outside the region (or there are no
    // circles): the caller then asks the index. edgeDistanceM, if given, gets that edge's distance,
    // (p - centre).norm() - radius (< 0 inside), as the caller would compute it.
    int nearest(const Eigen::Vector2d& p, double* edgeDistanceM = nullptr) const {
        const double fx = (p.x() - lo_.x()) * invCellM_, fy = (p.y() - lo_.y()) * invCellM_;
        if (!(fx >= 0 && fy >= 0 && fx < double(cols_) && fy < double(rows_))) return -1;
        const size_t c = size_t(int(fy)) * size_t(cols_) + size_t(int(fx));
        int best = -1;
        double bestD = 0.0;
        for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
            const int id = cellItems_[size_t(k)];
            const ObstacleIndex::Circle& ci = circles_[size_t(id)];
            const double d = (p - ci.center).norm() - ci.radiusM;
            if (best < 0 || d < bestD) {
                bestD = d;
                best = id;
            }
        }
        if (edgeDistanceM) *edgeDistanceM = bestD;
        return best;
    }
    size_t cellCount() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }
    size_t storedIds() const { return cellItems_.size(); }

private:
    std::vector<ObstacleIndex::Circle> circles_;
    Eigen::Vector2d lo_{0, 0};
    double invCellM_ = 1.0;
    int cols_ = 0, rows_ = 0;
    std::vector<int> cellStart_;  // CSR: cellStart_[c] .. cellStart_[c + 1] index into cellItems_
    std::vector<int> cellItems_;
};

} // namespace fp
