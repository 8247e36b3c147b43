#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fp {

// A uniform grid over circles (obstacle footprints grown by the largest radius a query will use), so that a
// leg or a point only meets the few obstacles near it: the cost of an evaluation stays nearly flat as a farm
// grows from tens to hundreds of obstacles.
class ObstacleIndex {
public:
    struct Circle {
        Eigen::Vector2d center;
        double radiusM;
    };

    ObstacleIndex() = default;
    // paddingM: how much a query may grow each radius (safe radius, margin) and still find it.
    ObstacleIndex(std::vector<Circle> circles, double paddingM, double cellM = 0.0);

    // Ids of every circle whose padded disc the segment may touch; each once, in ascending order.
    void candidatesOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::vector<int>& out) const;

    // Calls visit(id) for the circles filed in the cells the segment crosses, in the order the segment meets the
    // cells (an id may come more than once), until visit returns true; returns whether one did. For yes/no
    // queries (line of sight) that can stop at the first hit without collecting or sorting anything.
    template <class Visit>
    bool anyOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) const;

    // Id of the circle whose (unpadded) edge is nearest to p, -1 if there are none; distanceM < 0 inside.
    int nearestSurface(const Eigen::Vector2d& p, double* distanceM) const;

    size_t size() const { return circles_.size(); }
    // How many circles a cell holds on average (every cell of the grid, empty ones too).
    double filedPerCell() const { return cellStart_.empty() ? 0.0 : double(cellItems_.size()) / double(cellStart_.size() - 1); }
    double cellM() const { return cellM_; }

private:
    // Walks the cells the segment crosses (Amanatides and Woo); cell(c) returns true to stop.
    template <class CellFn>
    bool walkCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, CellFn&& cell) const;
    int cellIndex(int cx, int cy) const { return cy * cols_ + cx; }
    std::vector<Circle> circles_;
    double paddingM_ = 0.0;
    double cellM_ = 1.0;
    Eigen::Vector2d origin_{0, 0};
    int cols_ = 0, rows_ = 0;
    std::vector<int> cellStart_;  // CSR layout: cellStart_[c] .. cellStart_[c + 1] index into cellItems_
    std::vector<int> cellItems_;
};

template <class CellFn>
bool ObstacleIndex::walkCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, CellFn&& cell) const {
    if (circles_.empty()) return false;
    // Each circle is filed in every cell its padded disc overlaps, so these cells hold every circle the segment
    // can touch.
    Eigen::Vector2d pa = (a - origin_) / cellM_, pb = (b - origin_) / cellM_;
    if (!pa.allFinite() || !pb.allFinite()) return false;  // no segment: nothing on it
    const Eigen::Vector2d lo = pa.cwiseMin(pb), hi = pa.cwiseMax(pb);
    if (hi.x() < 0 || hi.y() < 0 || lo.x() >= cols_ || lo.y() >= rows_) return false;
    // An end far outside the grid (the meeting point of two almost parallel legs) would overflow the int cell
    // coordinates: clip the segment to the grid and a cell round it (Liang-Barsky). Segments near the grid, all
    // of the planner's own, are walked exactly as they are.
    const double farCells = 1e6;
    if (lo.cwiseAbs().maxCoeff() > farCells || hi.cwiseAbs().maxCoeff() > farCells) {
        const Eigen::Vector2d d = pb - pa;
        double t0 = 0, t1 = 1;
        auto clip = [&](double p, double q) {  // keeps the t where p * t <= q
            if (p == 0) return q >= 0;
            const double r = q / p;
            if (p < 0) t0 = std::max(t0, r);
            else t1 = std::min(t1, r);
            return t0 <= t1;
        };
        if (!clip(-d.x(), pa.x() + 1) || !clip(d.x(), cols_ + 1 - pa.x()) || !clip(-d.y(), pa.y() + 1) || !clip(d.y(), rows_ + 1 - pa.y()))
            return false;
        const Eigen::Vector2d from = pa + t0 * d, to = pa + t1 * d;
        pa = from;
        pb = to;
    }
    int cx = int(std::floor(pa.x())), cy = int(std::floor(pa.y()));
    const int ex = int(std::floor(pb.x())), ey = int(std::floor(pb.y()));
    const Eigen::Vector2d d = pb - pa;
    const int stepX = d.x() > 0 ? 1 : -1, stepY = d.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double tDeltaX = d.x() != 0 ? std::abs(1.0 / d.x()) : inf;
    const double tDeltaY = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
    double tMaxX = d.x() != 0 ? ((stepX > 0 ? (cx + 1 - pa.x()) : (pa.x() - cx)) * tDeltaX) : inf;
    double tMaxY = d.y() != 0 ? ((stepY > 0 ? (cy + 1 - pa.y()) : (pa.y() - cy)) * tDeltaY) : inf;
    const int maxSteps = std::abs(ex - cx) + std::abs(ey - cy) + 2;
    for (int step = 0; step < maxSteps; ++step) {
        if (cx >= 0 && cy >= 0 && cx < cols_ && cy < rows_ && cell(cellIndex(cx, cy))) return true;
        if (cx == ex && cy == ey) break;
        if (tMaxX < tMaxY) { tMaxX += tDeltaX; cx += stepX; } else { tMaxY += tDeltaY; cy += stepY; }
    }
    return false;
}

template <class Visit>
bool ObstacleIndex::anyOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) const {
    return walkCells(a, b, [&](int c) {
        for (int k = cellStart_[size_t(c)]; k < cellStart_[size_t(c) + 1]; ++k)
            if (visit(cellItems_[size_t(k)])) return true;
        return false;
    });
}

} // namespace fp
