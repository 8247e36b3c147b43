#include "optim/RunTracker.h"

#include "base/Random.h"

#include <algorithm>

namespace fp {

void RunTracker::evaluate(const std::vector<std::vector<double>>& points, std::vector<Fitness>& out,
                          const std::vector<Fitness>* bounds) {
    evaluateBatch(problem_, points, out, control_, bounds);
    result_.evaluations += long(points.size());
    for (size_t i = 0; i < points.size(); ++i) consider(points[i], out[i]);
}

bool RunTracker::mayContinue(size_t nextBatch) {
    if (control_.shouldStop && control_.shouldStop()) {
        result_.cancelled = true;
        return false;
    }
    return control_.maxEvaluations <= 0 || result_.evaluations + long(nextBatch) <= control_.maxEvaluations;
}

void RunTracker::consider(const std::vector<double>& x, const Fitness& c) {
    if (!haveBest_ || betterThan(c, result_.best)) {
        result_.best = c;
        result_.bestX = x;
        haveBest_ = true;
        bestChanged_ = true;
    }
}

void RunTracker::endIteration(int iteration, double mean) {
    IterationReport r;
    r.iteration = iteration;
    r.evaluations = result_.evaluations;
    r.best = result_.best;
    r.meanFitness = mean;
    result_.iterations = iteration;
    result_.history.push_back(r);
    if (control_.onIteration) control_.onIteration(r);
    if (bestChanged_ && haveBest_ && control_.onBest) control_.onBest(r, result_.bestX);
    bestChanged_ = false;
}

OptimizerResult RunTracker::finish() { return std::move(result_); }

std::vector<std::vector<double>> initialPopulation(const std::vector<double>& lo, const std::vector<double>& hi,
                                                   const std::vector<std::vector<double>>& starts, size_t count, Random& rng) {
    std::vector<std::vector<double>> x(count, std::vector<double>(lo.size()));
    for (size_t i = 0; i < count; ++i)
        for (size_t k = 0; k < lo.size(); ++k)
            x[i][k] = i < starts.size() ? std::clamp(starts[i][k], lo[k], hi[k]) : lo[k] + rng.uniform() * (hi[k] - lo[k]);
    return x;
}

void keepPersonalBests(const std::vector<std::vector<double>>& x, const std::vector<Fitness>& cost,
                       std::vector<std::vector<double>>& best, std::vector<Fitness>& bestCost) {
    for (size_t i = 0; i < x.size(); ++i)
        if (betterThan(cost[i], bestCost[i])) {
            best[i] = x[i];
            bestCost[i] = cost[i];
        }
}

double meanFitness(const std::vector<Fitness>& costs) {
    double sum = 0.0;
    for (const auto& c : costs) sum += c.fitness();
    return costs.empty() ? 0.0 : sum / double(costs.size());
}

} // namespace fp
