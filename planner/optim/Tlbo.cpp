#include "optim/Tlbo.h"

#include "base/Random.h"
#include "optim/RunTracker.h"

#include <algorithm>
#include <stdexcept>

namespace fp {

std::optional<std::string> TlboParams::validate() const {
    if (population < 3) return "population must be >= 3 (got " + std::to_string(population) + ")";
    if (iterations < 1) return "iterations must be >= 1 (got " + std::to_string(iterations) + ")";
    return std::nullopt;
}

Tlbo::Tlbo(TlboParams params) : p_(params) {
    if (auto bad = p_.validate()) throw std::invalid_argument("TLBO: " + *bad);
}

OptimizerResult Tlbo::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                          const RunControl& control) const {
    const size_t dim = problem.dimension(), np = size_t(p_.population);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);
    std::vector<std::vector<double>> x = initialPopulation(lo, hi, startPoints, np, rng), trial = x;
    RunTracker run(problem, control);
    std::vector<Fitness> cost, trialCost;
    run.evaluate(x, cost);
    run.endIteration(0, meanFitness(cost));
    auto accept = [&] {
        for (size_t i = 0; i < np; ++i)
            if (betterThan(trialCost[i], cost[i])) {
                x[i] = trial[i];
                cost[i] = trialCost[i];
            }
    };
    for (int t = 1; t <= p_.iterations && run.mayContinue(2 * np); ++t) {
        // Teacher phase.
        std::vector<double> mean(dim, 0.0);
        for (const auto& xi : x)
            for (size_t k = 0; k < dim; ++k) mean[k] += xi[k] / double(np);
        size_t teacher = 0;
        for (size_t i = 1; i < np; ++i)
            if (betterThan(cost[i], cost[teacher])) teacher = i;
        const std::vector<double> best = x[teacher];
        for (size_t i = 0; i < np; ++i) {
            const double teachingFactor = 1.0 + double(rng.below(2));
            for (size_t k = 0; k < dim; ++k)
                trial[i][k] = std::clamp(x[i][k] + rng.uniform() * (best[k] - teachingFactor * mean[k]), lo[k], hi[k]);
        }
        run.evaluate(trial, trialCost, &cost);
        accept();
        // Learner phase.
        for (size_t i = 0; i < np; ++i) {
            size_t j = size_t(rng.below(int(np - 1)));
            if (j >= i) ++j;
            const bool iBetter = betterThan(cost[i], cost[j]);
            for (size_t k = 0; k < dim; ++k) {
                const double step = iBetter ? x[i][k] - x[j][k] : x[j][k] - x[i][k];
                trial[i][k] = std::clamp(x[i][k] + rng.uniform() * step, lo[k], hi[k]);
            }
        }
        run.evaluate(trial, trialCost, &cost);
        accept();
        run.endIteration(t, meanFitness(cost));
    }
    return run.finish();
}

} // namespace fp
