#include "geometry/ObstacleIndex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fp {

ObstacleIndex::ObstacleIndex(std::vector<Circle> circles, double paddingM, double cellM)
    : circles_(std::move(circles)), paddingM_(paddingM) {
    if (circles_.empty()) return;
    Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    Eigen::Vector2d hi = -lo;
    double meanR = 0.0;
    for (const auto& c : circles_) {
        const double r = c.radiusM + paddingM_;
        lo = lo.cwiseMin(c.center - Eigen::Vector2d(r, r));
        hi = hi.cwiseMax(c.center + Eigen::Vector2d(r, r));
        meanR += r;
    }
    meanR /= double(circles_.size());
    // Cells about two padded radii wide keep each circle in few cells and each cell nearly empty.
    cellM_ = cellM > 0 ? cellM : std::max(0.5, 2.0 * meanR);
    origin_ = lo;
    cols_ = std::max(1, int(std::ceil((hi.x() - lo.x()) / cellM_)));
    rows_ = std::max(1, int(std::ceil((hi.y() - lo.y()) / cellM_)));
    // Keep the grid bounded for pathological inputs (a few huge obstacles far apart).
    while (double(cols_) * rows_ > 4e6) {
        cellM_ *= 2;
        cols_ = std::max(1, int(std::ceil((hi.x() - lo.x()) / cellM_)));
        rows_ = std::max(1, int(std::ceil((hi.y() - lo.y()) / cellM_)));
    }
    // CSR in two passes (count, then place), each cell's ids ascending: the route search builds one of these
    // per search, over every obstacle of the block.
    const int n = int(circles_.size());
    std::vector<std::array<int, 4>> spans(static_cast<size_t>(n));  // x0, x1, y0, y1
    for (int id = 0; id < n; ++id) {
        const auto& c = circles_[size_t(id)];
        const double r = c.radiusM + paddingM_;
        spans[size_t(id)] = {std::clamp(int((c.center.x() - r - lo.x()) / cellM_), 0, cols_ - 1),
                             std::clamp(int((c.center.x() + r - lo.x()) / cellM_), 0, cols_ - 1),
                             std::clamp(int((c.center.y() - r - lo.y()) / cellM_), 0, rows_ - 1),
                             std::clamp(int((c.center.y() + r - lo.y()) / cellM_), 0, rows_ - 1)};
    }
    cellStart_.assign(size_t(cols_) * rows_ + 1, 0);
    for (const auto& s : spans)
        for (int y = s[2]; y <= s[3]; ++y)
            for (int x = s[0]; x <= s[1]; ++x) ++cellStart_[size_t(cellIndex(x, y)) + 1];
    for (size_t i = 1; i < cellStart_.size(); ++i) cellStart_[i] += cellStart_[i - 1];
    cellItems_.resize(size_t(cellStart_.back()));
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int id = 0; id < n; ++id) {
        const auto& s = spans[size_t(id)];
        for (int y = s[2]; y <= s[3]; ++y)
            for (int x = s[0]; x <= s[1]; ++x) cellItems_[size_t(fill[size_t(cellIndex(x, y))]++)] = id;
    }
}

void ObstacleIndex::candidatesOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::vector<int>& out) const {
    out.clear();
    walkCells(a, b, [&](int c) {
        out.insert(out.end(), cellItems_.begin() + cellStart_[size_t(c)], cellItems_.begin() + cellStart_[size_t(c) + 1]);
        return false;
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

int ObstacleIndex::nearestSurface(const Eigen::Vector2d& p, double* distanceM) const {
    if (circles_.empty()) return -1;
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    auto consider = [&](int id) {
        const auto& c = circles_[size_t(id)];
        const double dd = (p - c.center).norm() - c.radiusM;
        if (dd < bestD || (dd == bestD && id < best)) { bestD = dd; best = id; }
    };
    const int px = int(std::floor((p.x() - origin_.x()) / cellM_));
    const int py = int(std::floor((p.y() - origin_.y()) / cellM_));
    const int maxRing = std::max(cols_, rows_) + std::abs(px) + std::abs(py) + 1;
    const double fx = (p.x() - origin_.x()) / cellM_ - px, fy = (p.y() - origin_.y()) / cellM_ - py;
    for (int ring = 0; ring <= maxRing; ++ring) {
        // A circle not met in rings 0 .. ring-1 lies wholly outside the square they cover, so its edge is at
        // least p's distance to that square's boundary: once that exceeds the best found, nothing unseen can win.
        const double ringDistance =
            ring == 0 ? -1.0 : std::min(std::min(fx + ring - 1, ring - fx), std::min(fy + ring - 1, ring - fy)) * cellM_;
        if (best >= 0 && ringDistance > bestD) break;
        for (int y = py - ring; y <= py + ring; ++y) {
            if (y < 0 || y >= rows_) continue;
            const bool edgeRow = (y == py - ring || y == py + ring);
            for (int x = px - ring; x <= px + ring; x += (edgeRow ? 1 : 2 * ring)) {
                if (x >= 0 && x < cols_) {
                    const int c = cellIndex(x, y);
                    for (int k = cellStart_[size_t(c)]; k < cellStart_[size_t(c) + 1]; ++k) consider(cellItems_[size_t(k)]);
                }
                if (ring == 0) break;
            }
        }
    }
    if (distanceM) *distanceM = bestD;
    return best;
}

} // namespace fp
