#include "plan/RouteLowerBound.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <queue>

namespace fp {

namespace {
// floor and ceil to int without the library call (the baseline x86-64 has no rounding instruction); |v| < 2^31.
int floorInt(double v) { const int i = int(v); return i - (v < double(i) ? 1 : 0); }
int ceilInt(double v) { const int i = int(v); return i + (v > double(i) ? 1 : 0); }
} // namespace

RouteLowerBound::RouteLowerBound(const std::vector<Eigen::Vector2d>& centers, const std::vector<double>& radii2,
                                 const Eigen::Vector2d& lo, double cellM, int cols, int rows, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal, double mazeRatio) {
    // Nodes inside a grown obstacle, a row at a time: the node's position and the comparison are the search's
    // (lo + (ix * cellM, iy * cellM); squared distance below the squared radius) at the two nodes each end of
    // the row's span; the nodes between, a whole grid cell or more inside the disc, are marked without it.
    // Only the even rows: they are enough to tell which coarse cells hold a free node (below), and the odd
    // rows' nodes are left to the search to classify when it reaches them (0: not yet known), as before.
    state_.assign(size_t(cols) * size_t(rows), 0);
    for (int y = 0; y < rows; y += 2) std::memset(state_.data() + size_t(y) * size_t(cols), 1, size_t(cols));
    for (size_t i = 0; i < centers.size(); ++i) {
        const Eigen::Vector2d& c = centers[i];
        const double r = std::sqrt(radii2[i]);
        const int y0 = std::max(0, floorInt((c.y() - r - lo.y()) / cellM)), y1 = std::min(rows - 1, ceilInt((c.y() + r - lo.y()) / cellM));
        for (int y = y0 + (y0 & 1); y <= y1; y += 2) {
            const double dy = lo.y() + y * cellM - c.y();
            const double rest = radii2[i] - dy * dy;
            if (rest <= 0) continue;
            const double half = std::sqrt(rest);
            const int x0 = std::max(0, floorInt((c.x() - half - lo.x()) / cellM));
            const int x1 = std::min(cols - 1, ceilInt((c.x() + half - lo.x()) / cellM));
            unsigned char* row = state_.data() + size_t(y) * size_t(cols);
            auto test = [&](int x) {
                const double dx = lo.x() + x * cellM - c.x();
                if (dx * dx + dy * dy < radii2[i]) row[x] = 2;
            };
            if (x1 - x0 < 4) {
                for (int x = x0; x <= x1; ++x) test(x);
                continue;
            }
            test(x0);
            test(x0 + 1);
            std::memset(row + x0 + 2, 2, size_t(x1 - x0 - 3));
            test(x1 - 1);
            test(x1);
        }
    }
    // Open coarse cells: cell (cx, cy) holds nodes cx*k .. cx*k + k each way (edges shared with its neighbours).
    ccols_ = (cols - 2) / k + 1;
    crows_ = (rows - 2) / k + 1;
    open_.assign(size_t(ccols_) * size_t(crows_), 0);
    std::vector<unsigned char> rowOpen(static_cast<size_t>(ccols_));
    for (int y = 0; y < rows; y += 2) {
        // Which coarse columns hold a free node of this row.
        std::fill(rowOpen.begin(), rowOpen.end(), 0);
        const unsigned char* row = state_.data() + size_t(y) * size_t(cols);
        for (int cx = 0; cx < ccols_; ++cx) {
            const int end = std::min(cols - 1, cx * k + k);
            for (int x = cx * k; x <= end; ++x)
                if (row[x] == 1) { rowOpen[size_t(cx)] = 1; break; }
        }
        const int cy0 = std::min(y / k, crows_ - 1);
        for (int cy = (y % k == 0 && y > 0) ? y / k - 1 : cy0; cy <= cy0; ++cy) {
            unsigned char* out = open_.data() + size_t(cy) * size_t(ccols_);
            for (int cx = 0; cx < ccols_; ++cx) out[cx] |= rowOpen[size_t(cx)];
        }
    }
    const double coarseM = k * cellM;
    const int gx = std::clamp(int(std::floor((goal.x() - lo.x()) / coarseM)), 0, ccols_ - 1);
    const int gy = std::clamp(int(std::floor((goal.y() - lo.y()) / coarseM)), 0, crows_ - 1);
    open_[size_t(gy) * size_t(ccols_) + size_t(gx)] = 1;
    // Dijkstra on a copy of the open cells padded by two closed ones each side (no bounds tests), distances in
    // float and the queue's entries one integer each (a non-negative float's bits order as the float does).
    const int pw = ccols_ + 4, ph = crows_ + 4;
    std::vector<unsigned char> padded(size_t(pw) * size_t(ph), 0);
    for (int y = 0; y < crows_; ++y)
        std::copy_n(open_.data() + size_t(y) * size_t(ccols_), ccols_, padded.data() + size_t(y + 2) * size_t(pw) + 2);
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> dist(padded.size(), inf);
    struct Move { int offset, mid1, mid2; float lengthM; };  // mids: the cells a knight's move passes (0: none)
    std::vector<Move> moves;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            if (!((std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx || dy)) || std::abs(dx) + std::abs(dy) == 3)) continue;
            Move m{dy * pw + dx, 0, 0, float(coarseM * std::hypot(double(dx), double(dy)))};
            if (std::abs(dx) == 2) { m.mid1 = dx / 2; m.mid2 = dy * pw + dx / 2; }
            if (std::abs(dy) == 2) { m.mid1 = (dy / 2) * pw; m.mid2 = (dy / 2) * pw + dx; }
            moves.push_back(m);
        }
    auto entry = [](float d, int id) {
        uint32_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        return (uint64_t(bits) << 32) | uint32_t(id);
    };
    const int goalCell = (gy + 2) * pw + gx + 2;
    // From the goal's cell over the open ones. With target >= 0: A* towards it (the straight line between cell
    // centres is a consistent estimate for the 16 moves), returning its distance, or stopping early (beyond set)
    // once the cells it takes are estimated at more than stopAbove: a consistent estimate makes the taken f
    // never decrease, and the target is taken at f = its distance, so that distance is over stopAbove too.
    // Otherwise every cell's distance.
    bool beyond = false;
    auto search = [&](int target, double stopAbove) {
        std::fill(dist.begin(), dist.end(), inf);
        const int tx = target % pw, ty = target / pw;
        auto estimate = [&](int id) {
            // Whole cell steps: dx^2 + dy^2 is exact, so its square root is the correctly rounded distance (what
            // std::hypot computes, at a tenth of the cost; the A* calls this twice a cell).
            if (target < 0) return 0.0f;
            const double dx = double(id % pw - tx), dy = double(id / pw - ty);
            return float(coarseM * std::sqrt(dx * dx + dy * dy)) * 0.999f;
        };
        std::priority_queue<uint64_t, std::vector<uint64_t>, std::greater<uint64_t>> queue;
        dist[size_t(goalCell)] = 0.0f;
        queue.push(entry(estimate(goalCell), goalCell));
        while (!queue.empty()) {
            const uint64_t e = queue.top();
            queue.pop();
            const int id = int(uint32_t(e));
            if (id == target) return dist[size_t(id)];
            const uint32_t bits = uint32_t(e >> 32);
            float f;
            std::memcpy(&f, &bits, sizeof f);
            const float d = dist[size_t(id)];
            if (f > d + estimate(id)) continue;  // a stale entry
            if (double(f) > stopAbove) {
                beyond = true;
                return inf;
            }
            for (const Move& m : moves) {
                const int n = id + m.offset;
                if (!padded[size_t(n)]) continue;
                if (m.mid1 && !(padded[size_t(id + m.mid1)] && padded[size_t(id + m.mid2)])) continue;
                const float nd = d + m.lengthM;
                if (nd < dist[size_t(n)]) { dist[size_t(n)] = nd; queue.push(entry(nd + estimate(n), n)); }
            }
        }
        return inf;
    };
    // The 16-move metric exceeds the straight line by at most 2.75 % (between a rook's, a knight's and a
    // bishop's move: 1.02749); a node and the goal each lie within half a coarse diagonal of their cell's centre.
    // float sums: taken 1e-4 short so that rounding cannot lift the bound.
    constexpr double excess = 1.0275;
    slackM_ = coarseM * std::sqrt(2.0);
    auto toBound = [&](float d) { return d == inf ? 0.0 : double(d) * (1.0 - 1e-4) / excess; };
    // First only the take-off's cell: is the straight line far short there? Only then the whole field.
    const int sx = std::min(std::clamp(int(std::floor((start.x() - lo.x()) / cellM)), 0, cols - 1) / k, ccols_ - 1);
    const int sy = std::min(std::clamp(int(std::floor((start.y() - lo.y()) / cellM)), 0, rows - 1) / k, crows_ - 1);
    // In a maze the A* can stop well short of the start: once what it takes is estimated past the distance that
    // makes a maze (with a millionth to spare for the float sums), the start's distance is past it too. On the
    // 20,000-tree block that is most of the A*'s work; elsewhere it reaches the start as before, so every decision
    // and every bound is the same as a search run to the end would give.
    const double straightM = (start - goal).norm();
    const double mazeDistance = (mazeRatio * straightM + slackM_) * excess / (1.0 - 1e-4) * (1.0 + 1e-6);
    const int startCell = (sy + 2) * pw + sx + 2;
    const float toStart = search(startCell, mazeDistance);
    if (!beyond) {
        const double atStart = toBound(toStart) - slackM_;
        startRatio_ = atStart / std::max(1e-9, straightM);
        maze_ = atStart > mazeRatio * straightM;
        if (!maze_) return;
    } else {
        maze_ = true;
    }
    search(-1, std::numeric_limits<double>::infinity());
    if (beyond) startRatio_ = (toBound(dist[size_t(startCell)]) - slackM_) / std::max(1e-9, straightM);
    dist_.assign(open_.size(), 0.0);
    for (int y = 0; y < crows_; ++y)
        for (int x = 0; x < ccols_; ++x)
            dist_[size_t(y) * size_t(ccols_) + size_t(x)] = toBound(dist[size_t(y + 2) * size_t(pw) + size_t(x + 2)]);
}

} // namespace fp
