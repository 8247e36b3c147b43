#pragma once

#include "optim/Optimizer.h"

namespace fp {

// The bookkeeping every optimiser shares: best so far (feasibility first), the evaluation count against the
// budget, the cooperative stop, and one progress report per iteration.
class RunTracker {
public:
    RunTracker(const Problem& problem, const RunControl& control) : problem_(problem), control_(control) {}

    // Evaluates a batch (in parallel where the control has a pool), counts it and keeps the best. bounds: what
    // each point is kept only if it beats (evaluateBatch), each one evaluated before and offered to consider().
    void evaluate(const std::vector<std::vector<double>>& points, std::vector<Fitness>& out,
                  const std::vector<Fitness>* bounds = nullptr);
    // Whether the next batch of n evaluations may start: false once cancelled (result().cancelled is set) or
    // when it would exceed the evaluation budget.
    bool mayContinue(size_t nextBatch);
    // Offers a point already evaluated (for algorithms that keep their own archive).
    void consider(const std::vector<double>& x, const Fitness& c);
    // Ends an iteration: records and reports it.
    void endIteration(int iteration, double meanFitness);

    const Fitness& best() const { return result_.best; }
    const std::vector<double>& bestX() const { return result_.bestX; }
    long evaluations() const { return result_.evaluations; }
    OptimizerResult finish();

private:
    const Problem& problem_;
    const RunControl& control_;
    OptimizerResult result_;
    bool haveBest_ = false;
    bool bestChanged_ = false;  // since the last endIteration
};

class Random;

// The first points are the given start points (clamped into the bounds); the rest uniform in the box (Eq. 20).
std::vector<std::vector<double>> initialPopulation(const std::vector<double>& lower, const std::vector<double>& upper,
                                                   const std::vector<std::vector<double>>& startPoints, size_t count, Random& rng);

// NaN when a cost was abandoned (RunControl::stopHopelessEvaluations).
double meanFitness(const std::vector<Fitness>& costs);

// Swarm bookkeeping shared by the PSO family: each particle keeps its best position so far (feasibility first).
void keepPersonalBests(const std::vector<std::vector<double>>& x, const std::vector<Fitness>& cost,
                       std::vector<std::vector<double>>& best, std::vector<Fitness>& bestCost);

} // namespace fp
