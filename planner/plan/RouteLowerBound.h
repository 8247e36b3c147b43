#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace fp {

// The route search's grid classified (its even rows) against the grown obstacles, and a lower bound on the
// length still to fly from each of its nodes to the goal: A*'s estimate where the straight line is far too short
// (a block of orchard rows, where the route follows the tracks: with the straight line the search opened every
// track node whose f was below the route's length, 3 x as many on the 20,000-tree block as on the 2,000-tree one).
//
// Nodes: each grown obstacle marks the even rows' nodes inside it, by the route search's own comparison
// (squared distance below the squared radius), so a node's state is what the search's point test would say; the
// odd rows stay 0 (not yet known) for the search to classify when it reaches them.
// Field: a coarse cell of 4 x 4 grid cells is open when a node on one of its even rows (its edges included) is
// free; a Dijkstra from the goal's cell over the open cells with 16 moves (the 8 neighbours and the knight's
// moves, each only through open cells) gives a distance D per cell. A route through open cells from a node of
// cell c is at least D(c) / 1.0275 (the 16-move metric overestimates a straight line by at most 2.75 %) less
// one coarse diagonal (the node's and the goal's place in their cells). A line can in principle cut the corner
// of a cell without such a free node, so this bounds the routes the search finds, not every line through free
// space. Where the goal's cell reaches no open path the bound is 0, never "unreachable".
// The field is built only for a maze: an A* over the coarse cells first finds the bound at the start (or stops
// as soon as it knows the bound is past the maze's), and only where that exceeds mazeRatio x the straight line
// does the Dijkstra run (maze()).
//
// Work: the obstacles' discs on half the grid's rows, one pass over those rows, an A* and (maze) a Dijkstra over
// 1/16 of the grid's nodes.
class RouteLowerBound {
public:
    static constexpr int k = 4;  // grid cells per coarse cell, each way

    // The search grid: node (ix, iy) at lo + (ix, iy) * cellM, cols x rows nodes. Obstacles: centres and squared
    // (grown) radii. start, goal: the exact points. The field is built only where the bound at the start exceeds
    // mazeRatio x the straight line (found first by an A* over the coarse cells): maze().
    RouteLowerBound(const std::vector<Eigen::Vector2d>& centers, const std::vector<double>& radii2, const Eigen::Vector2d& lo,
                    double cellM, int cols, int rows, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double mazeRatio);

    // Whether the straight line from the start falls more than mazeRatio short of the bound; atNode only then.
    bool maze() const { return maze_; }
    // The bound at the start over the straight line (0 where the coarse cells see no way).
    double startRatio() const { return startRatio_; }
    // Per node, row by row: 1 free, 2 inside a grown obstacle (the route search's encoding).
    std::vector<unsigned char>& nodeStates() { return state_; }
    const std::vector<unsigned char>& nodeStates() const { return state_; }
    // At least 0 (maze() only).
    double atNode(int ix, int iy) const {
        const double d = dist_[size_t(std::min(iy / k, crows_ - 1)) * size_t(ccols_) + size_t(std::min(ix / k, ccols_ - 1))];
        return d > slackM_ ? d - slackM_ : 0.0;
    }
    int coarseCols() const { return ccols_; }
    int coarseRows() const { return crows_; }
    bool open(int cx, int cy) const { return open_[size_t(cy) * size_t(ccols_) + size_t(cx)] != 0; }

private:
    int ccols_ = 0, crows_ = 0;
    double slackM_ = 0.0, startRatio_ = 0.0;
    bool maze_ = false;
    std::vector<unsigned char> state_;
    std::vector<unsigned char> open_;
    std::vector<double> dist_;  // already divided by the metric's excess; 0 where the goal's cell has no way
};

} // namespace fp
