#include "plan/StackedWaypoints.h"

#include <algorithm>
#include <utility>

namespace fp {

namespace {

bool stacked(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (b - a).norm() < kStackedLegM; }

double heightAboveGround(const Workspace& ws, const Eigen::Vector3d& p) { return p.z() - ws.terrain->heightM(p.x(), p.y()); }

} // namespace

void splitLongestLegs(const Workspace& ws, std::vector<Eigen::Vector3d>& c, size_t count) {
    while (c.size() >= 2 && c.size() < count) {
        size_t longest = 1;
        for (size_t j = 1; j < c.size(); ++j)
            if ((c[j] - c[j - 1]).head<2>().norm() > (c[longest] - c[longest - 1]).head<2>().norm()) longest = j;
        Eigen::Vector3d m = 0.5 * (c[longest] + c[longest - 1]);
        m.z() = ws.terrain->heightM(m.x(), m.y()) + 0.5 * (heightAboveGround(ws, c[longest]) + heightAboveGround(ws, c[longest - 1]));
        c.insert(c.begin() + long(longest), m);
    }
}

int spreadStackedWaypoints(const PathProblem& problem, FormationPath& path, Fitness& cost) {
    int kept = 0;
    for (int pass = 0; pass < problem.freeWaypoints(); ++pass) {
        auto& c = path.centroid;
        size_t found = 0;
        for (size_t j = 1; j + 1 < c.size() && !found; ++j)
            if (stacked(c[j - 1], c[j]) || stacked(c[j], c[j + 1])) found = j;
        if (!found) break;
        FormationPath trial = path;
        trial.centroid.erase(trial.centroid.begin() + long(found));
        size_t longest = 1;
        for (size_t j = 1; j < trial.centroid.size(); ++j)
            if ((trial.centroid[j] - trial.centroid[j - 1]).norm() > (trial.centroid[longest] - trial.centroid[longest - 1]).norm())
                longest = j;
        trial.centroid.insert(trial.centroid.begin() + long(longest), 0.5 * (trial.centroid[longest] + trial.centroid[longest - 1]));
        const Fitness trialCost = problem.evaluatePath(trial);
        if (!trialCost.feasible && cost.feasible) break;
        if (trialCost.total > cost.total + 0.05) break;
        path = std::move(trial);
        cost = trialCost;
        ++kept;
    }
    return kept;
}

int mergeStackedWaypoints(const PathProblem& problem, FormationPath& path, Fitness& cost, int minFreeWaypoints) {
    const Workspace& ws = problem.workspace();
    const size_t leastCount = size_t(std::max(0, minFreeWaypoints)) + 2, passes = path.centroid.size();
    int merged = 0;
    while (path.centroid.size() > 2 && size_t(merged) < passes) {
        const auto& c = path.centroid;
        const size_t last = c.size() - 1;
        size_t j = 0;
        while (j < last && !stacked(c[j], c[j + 1])) ++j;
        if (j == last) break;
        // Leg j (W_j to W_j+1) is stacked. Take-off and landing stay where the mission puts them.
        std::vector<std::vector<Eigen::Vector3d>> options;
        auto without = [&](size_t k) {
            std::vector<Eigen::Vector3d> o = c;
            o.erase(o.begin() + long(k));
            return o;
        };
        if (j > 0) options.push_back(without(j));
        if (j + 1 < last) options.push_back(without(j + 1));
        if (j > 0 && j + 1 < last) {
            std::vector<Eigen::Vector3d> mid = without(j + 1);
            mid[j] = 0.5 * (c[j] + c[j + 1]);
            options.push_back(std::move(mid));
        }
        if (options.empty()) break;  // take-off stacked on the landing: nothing free to merge
        FormationPath best;
        Fitness bestCost;
        for (size_t k = 0; k < options.size(); ++k) {
            FormationPath trial;
            trial.centroid = std::move(options[k]);
            splitLongestLegs(ws, trial.centroid, leastCount);
            const Fitness trialCost = problem.evaluatePath(trial);
            if (k == 0 || betterThan(trialCost, bestCost)) {
                best = std::move(trial);
                bestCost = trialCost;
            }
        }
        path = std::move(best);
        cost = bestCost;
        ++merged;
    }
    return merged;
}

} // namespace fp
