#include "interop/FenceSelection.h"

#include "geometry/SegmentCircle.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace fp {

size_t fenceCircleLimit(const FenceCapacity& capacity, int polygonVertices) {
    const int spare = capacity.storageBytes - fenceBytes(polygonVertices, 0);
    if (spare < 0 || polygonVertices > capacity.maxItems()) return 0;
    const size_t byBytes = size_t(spare / kFenceCircleBytes);
    const size_t byItems = size_t(capacity.maxItems() - polygonVertices);
    return std::min(byBytes, byItems);
}

std::string fenceStoreName(const FenceCapacity& capacity) {
    std::string s = "ArduCopter's " + std::to_string(capacity.storageBytes) + "-byte fence store";
    if (capacity.storageBytes == 304) s += " (a board with 8 to 15 KB of storage)";
    else if (capacity.storageBytes == 560) s += " (a board with 16 KB of storage or more)";
    return s;
}

std::vector<std::vector<Eigen::Vector2d>> fencePaths(const Workspace& ws, const FormationPath& path, const std::vector<FlownTrack>& flights) {
    std::vector<std::vector<Eigen::Vector2d>> paths;
    for (size_t i = 0; i < path.drones.size() && i < ws.drones.size(); ++i) {
        std::vector<Eigen::Vector2d> p;
        p.push_back(droneGroundSpot(ws, i, true));
        for (const auto& w : path.drones[i]) p.push_back(w.head<2>());
        p.push_back(droneGroundSpot(ws, i, false));
        paths.push_back(std::move(p));
    }
    for (const FlownTrack& t : flights) {
        std::vector<Eigen::Vector2d> p;
        p.reserve(t.positionsM.size());
        for (const auto& x : t.positionsM) {
            const Eigen::Vector2d q = x.head<2>();
            if (p.empty() || (q - p.back()).squaredNorm() > 1e-8) p.push_back(q);  // a hover adds nothing
        }
        if (!p.empty()) paths.push_back(std::move(p));
    }
    return paths;
}

namespace {

// The paths' segments under a tree of bounding boxes over runs of consecutive segments (a path's neighbouring
// segments lie together), for the distance from a point to the nearest segment, pruned by a bound: a flown track
// holds tens of thousands of 10 ms samples, a block tens of thousands of trees.
class SegmentTree {
public:
    explicit SegmentTree(const std::vector<std::vector<Eigen::Vector2d>>& paths) {
        for (const auto& p : paths) {
            if (p.size() == 1) segments_.push_back({p[0], p[0]});
            for (size_t k = 1; k < p.size(); ++k) segments_.push_back({p[k - 1], p[k]});
        }
        if (!segments_.empty()) build(0, segments_.size());
    }
    bool empty() const { return segments_.empty(); }

    // The distance from p to the nearest segment if it is less than bound; else infinity.
    double nearest(const Eigen::Vector2d& p, double bound) const {
        const double inf = std::numeric_limits<double>::infinity();
        if (nodes_.empty()) return inf;
        double best = bound;
        // Depth first, the nearer child first; a box no nearer than the best so far is skipped whole.
        std::vector<size_t> stack{0};
        while (!stack.empty()) {
            const Node& n = nodes_[stack.back()];
            stack.pop_back();
            if (boxDistance(n, p) >= best) continue;
            if (n.left == 0) {
                for (size_t k = n.begin; k < n.end; ++k) best = std::min(best, pointSegmentDistance(p, segments_[k].first, segments_[k].second));
                continue;
            }
            const double dl = boxDistance(nodes_[n.left], p), dr = boxDistance(nodes_[n.right], p);
            if (dl < dr) {
                stack.push_back(n.right);
                stack.push_back(n.left);
            } else {
                stack.push_back(n.left);
                stack.push_back(n.right);
            }
        }
        return best < bound ? best : inf;
    }

private:
    struct Node {
        Eigen::Vector2d lo{0, 0}, hi{0, 0};
        size_t begin = 0, end = 0;
        size_t left = 0, right = 0;  // 0: a leaf (the root is node 0 and is no one's child)
    };
    static constexpr size_t kLeaf = 8;

    static double boxDistance(const Node& n, const Eigen::Vector2d& p) {
        const Eigen::Vector2d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(Eigen::Vector2d::Zero());
        return d.norm();
    }

    size_t build(size_t begin, size_t end) {
        const size_t at = nodes_.size();
        nodes_.push_back({});
        Node n;
        n.begin = begin;
        n.end = end;
        n.lo = segments_[begin].first.cwiseMin(segments_[begin].second);
        n.hi = segments_[begin].first.cwiseMax(segments_[begin].second);
        for (size_t k = begin + 1; k < end; ++k) {
            n.lo = n.lo.cwiseMin(segments_[k].first).cwiseMin(segments_[k].second);
            n.hi = n.hi.cwiseMax(segments_[k].first).cwiseMax(segments_[k].second);
        }
        if (end - begin > kLeaf) {
            const size_t mid = begin + (end - begin) / 2;
            n.left = build(begin, mid);
            n.right = build(mid, end);
        }
        nodes_[at] = n;
        return at;
    }

    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments_;
    std::vector<Node> nodes_;
};

} // namespace

FenceRanking rankFenceCircles(const Workspace& ws, const std::vector<std::vector<Eigen::Vector2d>>& paths, size_t depth) {
    FenceRanking r;
    r.obstacles = ws.obstacles.size();
    r.depth = depth;
    const SegmentTree tree(paths);
    if (tree.empty()) {
        r.noPath = true;
        return r;
    }
    // The `depth` nearest by (edge distance, index): a max-heap whose top is the farthest of them, so an obstacle
    // farther than that needs no exact distance.
    using Entry = std::pair<double, size_t>;
    std::priority_queue<Entry> nearest;
    const double inf = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < r.obstacles && depth > 0; ++k) {
        const Obstacle& o = ws.obstacles[k];
        const double worst = nearest.size() < depth ? inf : nearest.top().first;
        // The segment search is bounded by the centre distance that could still beat the worst kept.
        const double d = tree.nearest(o.centerM, worst + o.radiusM) - o.radiusM;
        const Entry e{d, k};
        if (nearest.size() < depth) nearest.push(e);
        else if (e < nearest.top()) {
            nearest.pop();
            nearest.push(e);
        }
    }
    r.nearest.reserve(nearest.size());
    while (!nearest.empty()) {
        r.nearest.push_back(nearest.top());
        nearest.pop();
    }
    std::reverse(r.nearest.begin(), r.nearest.end());
    return r;
}

FenceSelection selectFenceCircles(const FenceRanking& ranking, size_t limit) {
    FenceSelection s;
    s.limit = limit;
    s.obstacles = ranking.obstacles;
    const size_t n = ranking.obstacles;
    if (n <= limit) {
        for (size_t k = 0; k < n; ++k) s.kept.push_back(k);
        return s;
    }
    s.leftOut = n - limit;
    if (ranking.noPath) {
        for (size_t k = 0; k < limit; ++k) s.kept.push_back(k);
        s.nearestLeftOut = limit;
        return s;
    }
    // The limit + 1 nearest: the kept ones and the nearest left out. (A ranking too shallow is a caller's bug: it
    // keeps what it has.)
    std::vector<std::pair<double, size_t>> order(ranking.nearest.begin(), ranking.nearest.begin() + std::min(ranking.nearest.size(), limit + 1));
    if (order.size() == limit + 1) {
        s.nearestLeftOutM = std::max(0.0, order.back().first);
        s.nearestLeftOut = order.back().second;
        order.pop_back();
    }
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    for (const auto& [d, k] : order) {
        s.kept.push_back(k);
        s.keptDistanceM.push_back(std::max(0.0, d));
    }
    return s;
}

FenceSelection selectFenceCircles(const Workspace& ws, const std::vector<std::vector<Eigen::Vector2d>>& paths, size_t limit) {
    if (ws.obstacles.size() <= limit) return selectFenceCircles(FenceRanking{ws.obstacles.size(), 0, false, {}}, limit);
    return selectFenceCircles(rankFenceCircles(ws, paths, limit + 1), limit);
}

std::string fenceLeftOutNote(const FenceSelection& s, const std::string& what) {
    if (s.all()) return {};
    std::string note = std::to_string(s.leftOut) + " of " + std::to_string(s.obstacles) + " " + what + " left out";
    if (std::isfinite(s.nearestLeftOutM))
        note += "; the nearest is " + formatText("%.2f", s.nearestLeftOutM) + " m from any drone's path";
    return note;
}

} // namespace fp
