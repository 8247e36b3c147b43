#include "plan/RouteSeeder.h"

#include "plan/RouteLowerBound.h"

#include "formation/Formation.h"
#include "geometry/ObstacleIndex.h"
#include "geometry/SegmentCircle.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <limits>
#include <memory>
#include <cstdint>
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

Blockers makeBlockers(const Workspace& ws, double clearanceM, const std::vector<Eigen::Vector2d>& standing) {
    Blockers b;
    const double cruise = ws.cruiseHeightAboveGroundM();
    std::vector<ObstacleIndex::Circle> circles;
    circles.reserve(ws.obstacles.size());
    b.centers.reserve(ws.obstacles.size());
    b.radii.reserve(ws.obstacles.size());
    b.radii2.reserve(ws.obstacles.size());
    for (const auto& o : ws.obstacles) {
        const double ground = ws.terrain->heightM(o.centerM.x(), o.centerM.y());
        // Overflyable when its top plus the safe radius and margin stays 0.1 m under cruise height.
        if (o.topM + ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.1 <= ground + cruise) continue;
        double r = o.radiusM + clearanceM;
        // Take-off and landing may stand nearer than the full clearance (validation only asks for the safe
        // radius): shrink such an obstacle just enough that the route can leave and arrive.
        for (const Eigen::Vector2d& p : standing) r = std::min(r, (p - o.centerM).norm() - 1e-3);
        if (r <= 0) continue;
        b.centers.push_back(o.centerM);
        b.radii.push_back(r);
        b.radii2.push_back(r * r);
        circles.push_back({o.centerM, r});
    }
    b.index = ObstacleIndex(std::move(circles), 0.0);
    return b;
}

// What the route must keep clear, in one of two models.
// Disc: the centroid keeps the clearance (formation radius + safe radius + margins) from every obstacle, so any
// heading and any turn is clear. Footprint: each drone, at its offset turned to the leg's heading, keeps its safe
// radius (+ margins) along the leg, and the formation turns on the spot at each corner (each drone's arc sampled
// every 5 degrees as chords, which stay within 1 cm of the arc for offsets up to 4 m).
struct Corridor {
    const Workspace* ws = nullptr;
    bool footprint = false;
    Blockers blockers;              // disc: grown by the clearance; footprint: by a drone's safe radius + margins
    std::vector<Eigen::Vector2d> offsets;

    Eigen::Vector2d at(const Eigen::Vector2d& p, size_t drone, double headingRad) const {
        return p + rotateOffset({offsets[drone].x(), offsets[drone].y(), 0.0}, ws->turnWithHeading ? headingRad : 0.0).head<2>();
    }
    bool pointClear(const Eigen::Vector2d& p, double headingRad) const {
        if (!footprint) return blockers.clear(p, p);
        for (size_t i = 0; i < offsets.size(); ++i)
            if (!blockers.clear(at(p, i, headingRad), at(p, i, headingRad))) return false;
        return true;
    }
    // A grid node is usable when the formation fits there at some heading (16 tried).
    bool nodeClear(const Eigen::Vector2d& p) const {
        if (!footprint || !ws->turnWithHeading) return pointClear(p, 0.0);
        for (int k = 0; k < 16; ++k)
            if (pointClear(p, k * M_PI / 8)) return true;
        return false;
    }
    bool legClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
        if (!footprint) return blockers.clear(a, b);
        const double h = (b - a).squaredNorm() > 0 ? bearingRad(a, b) : 0.0;
        for (size_t i = 0; i < offsets.size(); ++i)
            if (!blockers.clear(at(a, i, h), at(b, i, h))) return false;
        return true;
    }
    bool turnClear(const Eigen::Vector2d& p, double fromRad, double toRad) const {
        if (!footprint || !ws->turnWithHeading) return true;
        const double turn = std::remainder(toRad - fromRad, 2 * M_PI);
        const int steps = std::max(1, int(std::ceil(std::abs(turn) / (5.0 * M_PI / 180.0))));
        for (size_t i = 0; i < offsets.size(); ++i)
            for (int k = 0; k < steps; ++k)
                if (!blockers.clear(at(p, i, fromRad + turn * k / steps), at(p, i, fromRad + turn * (k + 1) / steps))) return false;
        return true;
    }
};

double discClearanceM(const Workspace& ws) {
    return ws.formationRadiusM + ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.05;
}

Corridor makeCorridor(const Workspace& ws, bool footprint) {
    Corridor c;
    c.ws = &ws;
    c.footprint = footprint;
    std::vector<Eigen::Vector2d> standing{ws.takeoffM, ws.landingM};
    if (footprint) {
        for (size_t i = 0; i < ws.drones.size(); ++i) {
            c.offsets.push_back(ws.drones[i].offsetM.head<2>());
            standing.push_back(droneGroundSpot(ws, i, true));
            standing.push_back(droneGroundSpot(ws, i, false));
        }
        c.blockers = makeBlockers(ws, ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.05, standing);
    } else {
        c.blockers = makeBlockers(ws, discClearanceM(ws), standing);
    }
    return c;
}

// Theta* asks the same sight line many times: every node beside t that is expanded with the same parent asks
// whether that parent sees t (on a straight track all of them share one parent far back, and those are the long
// lines). The answers, keyed by (from, to), in an open-addressing table; the search reads them instead of
// walking the line again, so it takes every decision as before.
class SightMemo {
public:
    SightMemo() : keys_(1024, 0), clear_(1024, 0) {}
    template <class Test>
    bool clear(int from, int to, Test&& test) {
        const uint64_t key = ((uint64_t(uint32_t(from)) << 32) | uint32_t(to)) + 1;  // 0: an empty slot
        size_t i = slot(key);
        for (; keys_[i]; i = (i + 1) & (keys_.size() - 1))
            if (keys_[i] == key) return clear_[i] != 0;
        const bool c = test();
        keys_[i] = key;
        clear_[i] = c ? 1 : 0;
        if (2 * ++used_ > keys_.size()) grow();
        return c;
    }

private:
    size_t slot(uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & (keys_.size() - 1); }
    void grow() {
        std::vector<uint64_t> keys(2 * keys_.size(), 0);
        std::vector<unsigned char> clear(keys.size(), 0);
        keys.swap(keys_);
        clear.swap(clear_);
        for (size_t j = 0; j < keys.size(); ++j) {
            if (!keys[j]) continue;
            size_t i = slot(keys[j]);
            while (keys_[i]) i = (i + 1) & (keys_.size() - 1);
            keys_[i] = keys[j];
            clear_[i] = clear[j];
        }
    }
    std::vector<uint64_t> keys_;
    std::vector<unsigned char> clear_;
    size_t used_ = 0;
};

// One Theta* pass on a grid of spacing cellM over [lo, hi]. Grid nodes are classified (inside a grown obstacle
// or not) when first reached; every edge is an exact line-of-sight test.
struct Pass {
    bool found = false, cancelled = false, gaveUp = false;
    std::vector<Eigen::Vector2d> polyline;
};

Pass thetaStar(const Workspace& ws, const Corridor& corridor, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, const Eigen::Vector2d& lo,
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
    // A*'s estimate. Where the bound at take-off (RouteLowerBound.h) is within 12.5 % of the straight line, the
    // straight line is a good estimate and stays (open scenes keep their routes: 0.98-1.10 on the generated
    // farms, hill and dense orchards and the sample). Where the straight line falls further short (a block of
    // tracks: 1.16-1.20 on the 2,000-20,000-tree blocks), 1.05 x the larger of the two (weighted A*: a route
    // at most 5 % over the best the grid allows, for far fewer nodes opened where many tracks are nearly as
    // short as the best). The footprint model keeps the straight line.
    constexpr double mazeRatio = 1.125, weight = 1.05;
    // Disc model: the even rows' nodes classified at once, and the bound (RouteLowerBound.h).
    std::unique_ptr<RouteLowerBound> bound;
    if (!corridor.footprint)
        bound = std::make_unique<RouteLowerBound>(corridor.blockers.centers, corridor.blockers.radii2, lo, cellM, cols, rows, start,
                                                  goal, mazeRatio);
    // 0 not yet known, 1 free, 2 inside a grown obstacle.
    std::vector<unsigned char> ownState;
    if (!bound) ownState.assign(size_t(cells), 0);
    std::vector<unsigned char>& state = bound ? bound->nodeStates() : ownState;
    auto blocked = [&](int id) {
        unsigned char& s = state[size_t(id)];
        if (!s) s = corridor.nodeClear(pos(id)) ? 1 : 2;
        return s == 2;
    };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> g(size_t(cells + 2), inf);
    std::vector<int> parent(size_t(cells + 2), -1);
    std::vector<char> closed(size_t(cells + 2), 0);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    auto straight = [&](int id) { return (pos(id) - goal).norm(); };
    auto boundAt = [&](int id) {
        if (id == startId)
            return bound->atNode(std::clamp(int(std::floor((start.x() - lo.x()) / cellM)), 0, cols - 1),
                                 std::clamp(int(std::floor((start.y() - lo.y()) / cellM)), 0, rows - 1));
        return bound->atNode(id % cols, id / cols);
    };
    const bool maze = bound && bound->maze();
    auto h = [&](int id) {
        if (!maze || id == goalId) return straight(id);
        return weight * std::max(straight(id), boundAt(id));
    };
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
    SightMemo sights;
    RouteProgress progress;
    progress.maxExpansions = control.maxExpansions;
    progress.cellM = cellM;
    progress.bestRemainingM = straight(startId);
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
        progress.bestRemainingM = std::min(progress.bestRemainingM, straight(s));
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
        // The heading the formation arrives at a node with (footprint model only).
        auto headingInto = [&](int id) {
            const int p = parent[size_t(id)];
            return p == id ? ws.takeoffHeadingRad : bearingRad(pos(p), pos(id));
        };
        auto sees = [&](int from, int to) {
            if (!corridor.footprint) return corridor.legClear(pos(from), pos(to));
            const double h = bearingRad(pos(from), pos(to));
            return corridor.legClear(pos(from), pos(to)) && corridor.turnClear(pos(from), headingInto(from), h) &&
                   (to != goalId || corridor.turnClear(pos(to), h, ws.landingHeadingRad));
        };
        // from is closed (s, or the parent of a closed node), so its heading in, and the answer, never change.
        auto reachable = [&](int from, int to) { return sights.clear(from, to, [&] { return sees(from, to); }); };
        for (int t : next) {
            if (closed[size_t(t)]) continue;
            const int ps = parent[size_t(s)];
            // Theta*: connect to the grandparent directly where it can see the new node.
            if (reachable(ps, t)) {
                const double cand = g[size_t(ps)] + (pos(ps) - pos(t)).norm();
                if (cand < g[size_t(t)]) { g[size_t(t)] = cand; parent[size_t(t)] = ps; open.push({cand + h(t), t}); }
            } else if (reachable(s, t)) {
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

std::string metresText(double m, int decimals) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << m;
    return s.str();
}

} // namespace

RouteResult findRoute(const Workspace& ws, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const RouteControl& control) {
    RouteResult out;
    out.clearanceM = discClearanceM(ws);
    const Eigen::Vector2d start = ws.takeoffM, goal = ws.landingM;
    const Corridor disc = makeCorridor(ws, false);
    if (disc.legClear(start, goal)) {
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
    double firstCellM = std::max(finest, std::min(std::max(size.x(), size.y()) / 400.0, 0.5 * out.clearanceM));
    while (nodes(firstCellM) > double(control.maxNodes)) firstCellM *= 2;
    // First the formation's disc: a route that keeps it clear is clear at any heading and through any turn. Where
    // there is none, the formation's real footprint turned along each leg (a column of drones fits a gap its disc
    // does not). In each model, a corridor narrower than the grid's spacing can slip between the nodes: where a
    // pass finds nothing, try again on a grid twice as fine, as long as the node and work bounds allow.
    Pass pass;
    Corridor footprint;
    const Corridor* used = &disc;
    for (int model = 0; model < 2 && !pass.found && !pass.cancelled && !pass.gaveUp; ++model) {
        if (model == 1) {
            footprint = makeCorridor(ws, true);
            used = &footprint;
        }
        for (double cellM = firstCellM;;) {
            out.cellM = cellM;
            pass = thetaStar(ws, *used, start, goal, lo, hi, cellM, control, out.expansions);
            if (pass.found || pass.cancelled || pass.gaveUp) break;
            const double finer = std::max(finest, 0.5 * cellM);
            if (finer >= cellM || nodes(finer) > double(control.maxNodes)) break;
            cellM = finer;
        }
    }
    out.cancelled = pass.cancelled;
    out.gaveUp = pass.gaveUp;
    if (!pass.found) {
        const std::string width = metresText(2 * out.clearanceM, 1);
        if (pass.cancelled)
            out.reason = "the route search was cancelled after " + std::to_string(out.expansions) + " grid nodes";
        else if (pass.gaveUp)
            out.reason = "the route search gave up after " + std::to_string(out.expansions) +
                         " grid nodes (its work bound) without finding a corridor for the formation between take-off and landing";
        else
            out.reason = "no corridor at least " + width +
                         " m wide (the formation plus its safe radius) joins take-off and landing between the obstacles, nor one for the formation's own footprint turned along its legs (searched down to a " +
                         metresText(out.cellM, 2) + " m grid)";
        return out;
    }
    out.footprint = used->footprint;
    if (out.footprint) out.clearanceM = ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.05;
    out.polyline = std::move(pass.polyline);
    // String-pull once more: Theta* leaves a few corners a longer sight line can cut. A shortcut i -> j must keep
    // the leg clear and (footprint) the turns at both its ends.
    const std::vector<Eigen::Vector2d>& p = out.polyline;
    auto headingAfter = [&](size_t j) { return j + 1 < p.size() ? bearingRad(p[j], p[j + 1]) : ws.landingHeadingRad; };
    std::vector<Eigen::Vector2d> pulled{p.front()};
    double headingIn = ws.takeoffHeadingRad;
    for (size_t i = 0; i + 1 < p.size();) {
        size_t j = p.size() - 1;
        auto shortcutClear = [&](size_t to) {
            const double h = bearingRad(p[i], p[to]);
            return used->legClear(p[i], p[to]) && used->turnClear(p[i], headingIn, h) && used->turnClear(p[to], h, headingAfter(to));
        };
        while (j > i + 1 && !shortcutClear(j)) --j;
        headingIn = bearingRad(p[i], p[j]);
        pulled.push_back(p[j]);
        i = j;
    }
    out.polyline = pulled;
    for (size_t i = 1; i < out.polyline.size(); ++i) out.lengthM += (out.polyline[i] - out.polyline[i - 1]).norm();
    out.found = true;
    return out;
}

namespace {

// Removes corners of pts, cheapest first, until n are left: drop a corner (shortcut) or replace two neighbouring
// corners by the point where the legs before and after them meet, whichever clear step lengthens the route
// least. The second is how a route wrapping round a grown obstacle loses a corner: that point lies outside the
// bend, away from the obstacle. With onlyClear it stops where no clear step is left; otherwise it then drops the
// cheapest corner anyway (the optimiser has to repair it).
void reduceCorners(std::vector<Eigen::Vector2d>& pts, const Corridor& corridor, int n, bool onlyClear) {
    auto clear = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return corridor.legClear(a, b); };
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
            if (loss < bestLoss && clear(pts[i - 1], pts[i + 1])) { bestLoss = loss; bestAt = i; bestIsMerge = false; }
        }
        for (size_t i = 1; i + 2 < pts.size(); ++i) {
            const Eigen::Vector2d d1 = pts[i] - pts[i - 1], d2 = pts[i + 2] - pts[i + 1];
            const double cross = d1.x() * d2.y() - d1.y() * d2.x();
            if (std::abs(cross) < 1e-12) continue;
            const Eigen::Vector2d w = pts[i + 1] - pts[i - 1];
            const double t = (w.x() * d2.y() - w.y() * d2.x()) / cross;
            if (t < 1.0) continue;  // the legs meet behind the corner, not beyond it
            const Eigen::Vector2d x = pts[i - 1] + t * d1;
            // Almost parallel legs meet far away (4e16 m on the 20,000-tree block): never a shorter route.
            if (!((x - pts[i - 1]).norm() <= 2.0 * (w.norm() + d1.norm() + d2.norm()))) continue;
            const double loss = (x - pts[i - 1]).norm() + (pts[i + 2] - x).norm() -
                                ((pts[i] - pts[i - 1]).norm() + (pts[i + 1] - pts[i]).norm() + (pts[i + 2] - pts[i + 1]).norm());
            if (loss < bestLoss && clear(pts[i - 1], x) && clear(x, pts[i + 2])) {
                bestLoss = loss; bestAt = i; bestIsMerge = true; bestPoint = x;
            }
        }
        if (bestAt == 0) {
            if (onlyClear) return;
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
}

} // namespace

int routeCornersNeeded(const Workspace& ws, const RouteResult& route) {
    if (!route.found || route.polyline.size() < 3) return 0;
    std::vector<Eigen::Vector2d> pts = route.polyline;
    reduceCorners(pts, makeCorridor(ws, route.footprint), 0, true);
    return int(pts.size()) - 2;
}

std::vector<Eigen::Vector3d> routeToWaypoints(const Workspace& ws, const RouteResult& route, int n) {
    std::vector<Eigen::Vector2d> pts = route.polyline;
    if (pts.size() < 2) pts = {ws.takeoffM, ws.landingM};
    reduceCorners(pts, makeCorridor(ws, route.footprint), n, false);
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
