#include "geometry/NearestSurfaceGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

NearestSurfaceGrid::NearestSurfaceGrid(const std::vector<ObstacleIndex::Circle>& circles, const Eigen::Vector2d& lo,
                                       const Eigen::Vector2d& hi, double cellM)
    : circles_(circles), lo_(lo) {
    if (circles_.empty() || !(hi.x() > lo.x()) || !(hi.y() > lo.y()) || !(cellM > 0)) return;
    const Eigen::Vector2d size = hi - lo;
    while (std::ceil(size.x() / cellM) * std::ceil(size.y() / cellM) > double(1 << 20)) cellM *= 2;
    cols_ = std::max(1, int(std::ceil(size.x() / cellM)));
    rows_ = std::max(1, int(std::ceil(size.y() / cellM)));
    invCellM_ = 1.0 / cellM;
    // Circles bucketed by centre (cells of 2 cellM over the circles' own extent), to gather those near a cell.
    Eigen::Vector2d bLo = circles_.front().center, bHi = bLo;
    double maxR = 0.0;
    for (const auto& c : circles_) {
        bLo = bLo.cwiseMin(c.center);
        bHi = bHi.cwiseMax(c.center);
        maxR = std::max(maxR, c.radiusM);
    }
    double bucketM = 2.0 * cellM;
    while (std::ceil((bHi.x() - bLo.x()) / bucketM + 1) * std::ceil((bHi.y() - bLo.y()) / bucketM + 1) > double(1 << 20)) bucketM *= 2;
    const int bCols = int((bHi.x() - bLo.x()) / bucketM) + 1, bRows = int((bHi.y() - bLo.y()) / bucketM) + 1;
    std::vector<int> bStart(size_t(bCols) * size_t(bRows) + 1, 0), bItems(circles_.size());
    auto bucketOf = [&](const Eigen::Vector2d& p) {
        const int x = std::clamp(int((p.x() - bLo.x()) / bucketM), 0, bCols - 1);
        const int y = std::clamp(int((p.y() - bLo.y()) / bucketM), 0, bRows - 1);
        return size_t(y) * size_t(bCols) + size_t(x);
    };
    for (const auto& c : circles_) ++bStart[bucketOf(c.center) + 1];
    for (size_t b = 0; b + 1 < bStart.size(); ++b) bStart[b + 1] += bStart[b];
    {
        std::vector<int> fill(bStart.begin(), bStart.end() - 1);
        for (int id = 0; id < int(circles_.size()); ++id) bItems[size_t(fill[bucketOf(circles_[size_t(id)].center)]++)] = id;
    }
    // A hair of slack on every bound, so rounding in a query never meets a circle the list left out.
    const double slackM = 1e-6;
    const double half = 0.5 * cellM * std::sqrt(2.0);
    const double everywhereM = (bHi - bLo).norm() + (hi - lo).norm() + maxR;
    std::vector<int> gathered;
    cellStart_.assign(size_t(cols_) * size_t(rows_) + 1, 0);
    for (int cy = 0; cy < rows_; ++cy)
        for (int cx = 0; cx < cols_; ++cx) {
            const double x0 = lo.x() + cx * cellM - slackM, x1 = lo.x() + (cx + 1) * cellM + slackM;
            const double y0 = lo.y() + cy * cellM - slackM, y1 = lo.y() + (cy + 1) * cellM + slackM;
            const Eigen::Vector2d q(0.5 * (x0 + x1), 0.5 * (y0 + y1));
            // Gather the circles centred within a square about the cell, grown until it holds every circle that
            // can be nearest somewhere in the cell: with U the least over the gathered circles of their greatest
            // edge distance to the cell, such a circle's centre is within U + its radius + the half-diagonal.
            double squareM = half + maxR + cellM, upper = 0.0;
            for (;;) {
                const double boxM = squareM + slackM;
                const int bx0 = std::max(0, int(std::floor((q.x() - boxM - bLo.x()) / bucketM)));
                const int bx1 = std::min(bCols - 1, int(std::floor((q.x() + boxM - bLo.x()) / bucketM)));
                const int by0 = std::max(0, int(std::floor((q.y() - boxM - bLo.y()) / bucketM)));
                const int by1 = std::min(bRows - 1, int(std::floor((q.y() + boxM - bLo.y()) / bucketM)));
                gathered.clear();
                upper = std::numeric_limits<double>::infinity();
                for (int by = by0; by <= by1; ++by)
                    for (int bx = bx0; bx <= bx1; ++bx) {
                        const size_t b = size_t(by) * size_t(bCols) + size_t(bx);
                        for (int k = bStart[b]; k < bStart[b + 1]; ++k) {
                            const int id = bItems[size_t(k)];
                            const auto& c = circles_[size_t(id)];
                            gathered.push_back(id);
                            const double fx = std::max(std::abs(c.center.x() - x0), std::abs(c.center.x() - x1));
                            const double fy = std::max(std::abs(c.center.y() - y0), std::abs(c.center.y() - y1));
                            upper = std::min(upper, std::sqrt(fx * fx + fy * fy) - c.radiusM);
                        }
                    }
                const double needM = gathered.empty() ? 2.0 * squareM : upper + maxR + half + 2.0 * slackM;
                if (needM <= squareM || squareM > everywhereM) break;
                squareM = std::min(needM, 2.0 * everywhereM);
            }
            // Keep those whose least edge distance to the cell is not above U, in ascending id.
            const size_t first = cellItems_.size();
            for (int id : gathered) {
                const auto& c = circles_[size_t(id)];
                const double nx = std::max({x0 - c.center.x(), 0.0, c.center.x() - x1});
                const double ny = std::max({y0 - c.center.y(), 0.0, c.center.y() - y1});
                if (std::sqrt(nx * nx + ny * ny) - c.radiusM <= upper + slackM) cellItems_.push_back(id);
            }
            std::sort(cellItems_.begin() + std::ptrdiff_t(first), cellItems_.end());
            cellStart_[size_t(cy) * size_t(cols_) + size_t(cx) + 1] = int(cellItems_.size());
        }
}

} // namespace fp
