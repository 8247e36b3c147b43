#include "plan/RouteSeeder.h"

#include "geometry/ObstacleIndex.h"
#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <limits>
#include <queue>

namespace fp {

namespace {

struct Blockers {
    std::vector<Eigen::Vector2d> centers;
    std::vector<double> radii;
    ObstacleIndex index;

    std::vector<double> radii2;

    // Exact: no grown obstacle comes nearer the segment than its radius. Stops at the first one that does.
    // Squared distances: this is the route search's inner loop.
    bool clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
        const Eigen::Vector2d ab = b - a;
        const double len2 = ab.squaredNorm();
        return !index.anyOnSegment(a, b, [&](int k) {
            const Eigen::Vector2d ac = centers[size_t(k)] - a;
            const double t = len2 > 0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
            return (t * ab - ac).squaredNorm() < radii2[size_t(k)];
        });
    }
};

Blockers makeBlockers(const Workspace& ws, double clearanceM) {
    Blockers b;
    const double cruise = ws.cruiseHeightAboveGroundM();
    std::vector<ObstacleIndex::Circle> circles;
    for (const auto& o : ws.obstacles) {
        const double ground = ws.terrain->heightM(o.centerM.x(), o.centerM.y());
        // Overflyable when its top plus the safe radius and margin stays 0.1 m under cruise height.
        if (o.topM + ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.1 <= ground + cruise) continue;
        double r = o.radiusM + clearanceM;
        // Take-off and landing may stand nearer than the full clearance (validation only asks for the safe
        // radius): shrink such an obstacle just enough that the route can leave and arrive.
        for (const Eigen::Vector2d& p : {ws.takeoffM, ws.landingM}) r = std::min(r, (p - o.centerM).norm() - 1e-3);
        if (r <= 0) continue;
        b.centers.push_back(o.centerM);
        b.radii.push_back(r);
        b.radii2.push_back(r * r);
        circles.push_back({o.centerM, r});
    }
    b.index = ObstacleIndex(std::move(circles), 0.0);
    return b;
}

// One Theta* pass on a grid of spacing cellM over [lo, hi]. Grid nodes are classified (inside a grown obstacle
// or not) when first reached; every edge is an exact line-of-sight test.
struct Pass {
    bool found = false, cancelled = false, gaveUp = false;
    std::vector<Eigen::Vector2d> polyline;
};

Pass thetaStar(const Blockers& blockers, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, const Eigen::Vector2d& lo,
               const Eigen::Vector2d& hi, double cellM, const RouteControl& control, long& expansions) {
    Pass out;
    const Eigen::Vector2d size = hi - lo;
    const int cols = std::max(2, int(std::ceil(size.x() / cellM)) + 1);
    const int rows = std::max(2, int(std::ceil(size.y() / cellM)) + 1);
    const int cells = cols * rows;
    // Node ids: grid cells 0 .. cells-1, then the exact start and goal points.
    const int startId = cells, goalId = cells + 1;
    auto pos = [&](int id) -> Eigen::Vector2d {
        if (id == startId) return start;
        if (id == goalId) return goal;
        return lo + Eigen::Vector2d((id % cols) * cellM, (id / cols) * cellM);
    };
    // 0 not yet known, 1 free, 2 inside a grown obstacle.
    std::vector<unsigned char> state(size_t(cells), 0);
    auto blocked = [&](int id) {
        unsigned char& s = state[size_t(id)];
        if (!s) s = blockers.clear(pos(id), pos(id)) ? 1 : 2;
        return s == 2;
    };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> g(size_t(cells + 2), inf);
    std::vector<int> parent(size_t(cells + 2), -1);
    std::vector<char> closed(size_t(cells + 2), 0);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    auto h = [&](int id) { return (pos(id) - goal).norm(); };
    g[size_t(startId)] = 0;
    parent[size_t(startId)] = startId;
    open.push({h(startId), startId});
    auto cellOf = [&](const Eigen::Vector2d& p, int& cx, int& cy) {
        cx = int(std::floor((p.x() - lo.x()) / cellM));
        cy = int(std::floor((p.y() - lo.y()) / cellM));
    };
    int gx, gy;
    cellOf(goal, gx, gy);
    std::vector<int> next;
    RouteProgress progress;
    progress.maxExpansions = control.maxExpansions;
    progress.cellM = cellM;
    progress.bestRemainingM = h(startId);
    while (!open.empty()) {
        const int s = open.top().second;
        open.pop();
        if (closed[size_t(s)]) continue;
        closed[size_t(s)] = 1;
        if (s == goalId) break;
        if (++expansions % control.pollEvery == 0) {
            if (control.shouldStop && control.shouldStop()) {
                out.cancelled = true;
                return out;
            }
            if (control.onProgress) {
                progress.expansions = expansions;
                control.onProgress(progress);
            }
        }
        if (expansions >= control.maxExpansions) {
            out.gaveUp = true;
            return out;
        }
        progress.bestRemainingM = std::min(progress.bestRemainingM, h(s));
        next.clear();
        int cx, cy;
        if (s == startId) cellOf(start, cx, cy); else { cx = s % cols; cy = s / cols; }
        const int reach = s == startId ? 2 : 1;
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx) {
                const int x = cx + dx, y = cy + dy;
                if ((dx || dy || s == startId) && x >= 0 && y >= 0 && x < cols && y < rows && !blocked(y * cols + x))
                    next.push_back(y * cols + x);
            }
        if (s != startId && std::abs(cx - gx) <= 2 && std::abs(cy - gy) <= 2) next.push_back(goalId);
        for (int t : next) {
            if (closed[size_t(t)]) continue;
            const int ps = parent[size_t(s)];
            // Theta*: connect to the grandparent directly where it can see the new node.
            if (blockers.clear(pos(ps), pos(t))) {
                const double cand = g[size_t(ps)] + (pos(ps) - pos(t)).norm();
                if (cand < g[size_t(t)]) { g[size_t(t)] = cand; parent[size_t(t)] = ps; open.push({cand + h(t), t}); }
            } else if (blockers.clear(pos(s), pos(t))) {
                const double cand = g[size_t(s)] + (pos(s) - pos(t)).norm();
                if (cand < g[size_t(t)]) { g[size_t(t)] = cand; parent[size_t(t)] = s; open.push({cand + h(t), t}); }
            }
        }
    }
    if (!closed[size_t(goalId)]) return out;
    for (int id = goalId; id != startId; id = parent[size_t(id)]) out.polyline.push_back(pos(id));
    out.polyline.push_back(start);
    std::reverse(out.polyline.begin(), out.polyline.end());
    out.found = true;
    return out;
}

std::string metres(double m, int decimals) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << m;
    return s.str();
}

} // namespace

RouteResult findRoute(const Workspace& ws, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const RouteControl& control) {
    RouteResult out;
    out.clearanceM = ws.formationRadiusM + ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.05;
    const Blockers blockers = makeBlockers(ws, out.clearanceM);
    const Eigen::Vector2d start = ws.takeoffM, goal = ws.landingM;
    if (blockers.clear(start, goal)) {
        out.found = true;
        out.polyline = {start, goal};
        out.lengthM = (goal - start).norm();
        return out;
    }
    // The grid: fine enough that a corridor a little wider than the formation holds nodes (half the clearance),
    // never finer than 0.25 m nor (on a small box) than 1/400 of its longer side, and never over maxNodes.
    const Eigen::Vector2d size = hi - lo;
    auto nodes = [&](double cellM) { return (std::ceil(size.x() / cellM) + 1) * (std::ceil(size.y() / cellM) + 1); };
    const double finest = 0.25;
    double cellM = std::max(finest, std::min(std::max(size.x(), size.y()) / 400.0, 0.5 * out.clearanceM));
    while (nodes(cellM) > double(control.maxNodes)) cellM *= 2;
    // A corridor narrower than the grid's spacing can slip between its nodes: where a pass finds nothing, try
    // again on a grid twice as fine, as long as the node and work bounds allow.
    Pass pass;
    for (;;) {
        out.cellM = cellM;
        pass = thetaStar(blockers, start, goal, lo, hi, cellM, control, out.expansions);
        if (pass.found || pass.cancelled || pass.gaveUp) break;
        const double finer = std::max(finest, 0.5 * cellM);
        if (finer >= cellM || nodes(finer) > double(control.maxNodes)) break;
        cellM = finer;
    }
    out.cancelled = pass.cancelled;
    out.gaveUp = pass.gaveUp;
    if (!pass.found) {
        const std::string width = metres(2 * out.clearanceM, 1);
        if (pass.cancelled)
            out.reason = "the route search was cancelled after " + std::to_string(out.expansions) + " grid nodes";
        else if (pass.gaveUp)
            out.reason = "the route search gave up after " + std::to_string(out.expansions) +
                         " grid nodes (its work bound) without finding a corridor at least " + width +
                         " m wide (the formation plus its safe radius) between take-off and landing";
        else
            out.reason = "no corridor at least " + width + " m wide (the formation plus its safe radius) joins take-off and landing between the obstacles (searched on a " +
                         metres(cellM, 2) + " m grid)";
        return out;
    }
    out.polyline = std::move(pass.polyline);
    // String-pull once more: Theta* leaves a few corners a longer sight line can cut.
    std::vector<Eigen::Vector2d> pulled{out.polyline.front()};
    for (size_t i = 0; i + 1 < out.polyline.size();) {
        size_t j = out.polyline.size() - 1;
        while (j > i + 1 && !blockers.clear(out.polyline[i], out.polyline[j])) --j;
        pulled.push_back(out.polyline[j]);
        i = j;
    }
    out.polyline = pulled;
    for (size_t i = 1; i < out.polyline.size(); ++i) out.lengthM += (out.polyline[i] - out.polyline[i - 1]).norm();
    out.found = true;
    return out;
}

std::vector<Eigen::Vector3d> routeToWaypoints(const Workspace& ws, const RouteResult& route, int n) {
    std::vector<Eigen::Vector2d> pts = route.polyline;
    if (pts.size() < 2) pts = {ws.takeoffM, ws.landingM};
    const Blockers blockers = makeBlockers(ws, route.clearanceM);
    // Too many corners. Two kinds of step, the cheaper clear one first: drop a corner (shortcut), or replace two
    // neighbouring corners by the point where the legs before and after them meet. The second is how a route
    // wrapping round a grown obstacle loses a corner: that point lies outside the bend, away from the obstacle.
    // What dropping corner i adds to the route's length.
    auto dropLoss = [&](size_t i) {
        return (pts[i] - pts[i - 1]).norm() + (pts[i + 1] - pts[i]).norm() - (pts[i + 1] - pts[i - 1]).norm();
    };
    while (int(pts.size()) - 2 > n) {
        double bestLoss = std::numeric_limits<double>::infinity();
        size_t bestAt = 0;
        bool bestIsMerge = false;
        Eigen::Vector2d bestPoint;
        for (size_t i = 1; i + 1 < pts.size(); ++i) {
            const double loss = dropLoss(i);
            if (loss < bestLoss && blockers.clear(pts[i - 1], pts[i + 1])) { bestLoss = loss; bestAt = i; bestIsMerge = false; }
        }
        for (size_t i = 1; i + 2 < pts.size(); ++i) {
            const Eigen::Vector2d d1 = pts[i] - pts[i - 1], d2 = pts[i + 2] - pts[i + 1];
            const double cross = d1.x() * d2.y() - d1.y() * d2.x();
            if (std::abs(cross) < 1e-12) continue;
            const Eigen::Vector2d w = pts[i + 1] - pts[i - 1];
            const double t = (w.x() * d2.y() - w.y() * d2.x()) / cross;
            if (t < 1.0) continue;  // the legs meet behind the corner, not beyond it
            const Eigen::Vector2d x = pts[i - 1] + t * d1;
            const double loss = (x - pts[i - 1]).norm() + (pts[i + 2] - x).norm() -
                                ((pts[i] - pts[i - 1]).norm() + (pts[i + 1] - pts[i]).norm() + (pts[i + 2] - pts[i + 1]).norm());
            if (loss < bestLoss && blockers.clear(pts[i - 1], x) && blockers.clear(x, pts[i + 2])) {
                bestLoss = loss; bestAt = i; bestIsMerge = true; bestPoint = x;
            }
        }
        if (bestAt == 0) {
            // Nothing clear is left: drop the cheapest corner anyway; the optimiser has to repair it.
            for (size_t i = 1; i + 1 < pts.size(); ++i) {
                const double loss = dropLoss(i);
                if (loss < bestLoss) { bestLoss = loss; bestAt = i; }
            }
        }
        if (bestIsMerge) {
            pts[bestAt] = bestPoint;
            pts.erase(pts.begin() + long(bestAt) + 1);
        } else {
            pts.erase(pts.begin() + long(bestAt));
        }
    }
    // Too few: split the longest leg, which leaves the route's shape as it is.
    while (int(pts.size()) - 2 < n) {
        size_t longest = 1;
        for (size_t i = 1; i < pts.size(); ++i)
            if ((pts[i] - pts[i - 1]).norm() > (pts[longest] - pts[longest - 1]).norm()) longest = i;
        pts.insert(pts.begin() + long(longest), 0.5 * (pts[longest] + pts[longest - 1]));
    }
    std::vector<Eigen::Vector3d> out;
    for (size_t i = 1; i + 1 < pts.size(); ++i)
        out.push_back({pts[i].x(), pts[i].y(), ws.terrain->heightM(pts[i].x(), pts[i].y()) + ws.cruiseHeightAboveGroundM()});
    return out;
}

} // namespace fp
