#pragma once

#include "base/Fitness.h"
#include "optim/Problem.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fp {

class ThreadPool;

struct IterationReport {
    int iteration = 0;           // 1-based
    long evaluations = 0;        // so far
    Fitness best;          // the best so far (never worse than the previous report's)
    double meanFitness = 0.0;    // the population this iteration
};

// The OMPL way: a cooperative termination condition polled between evaluations' batches, and a progress
// callback per iteration. Both are called on the optimiser's thread.
struct RunControl {
    std::function<bool()> shouldStop;                        // empty: never
    std::function<void(const IterationReport&)> onIteration; // empty: none
    // After an iteration that found a better best (and after the first), with that best's decision vector: for
    // a live preview of the path. Empty: none.
    std::function<void(const IterationReport&, const std::vector<double>& bestX)> onBest;
    ThreadPool* pool = nullptr;                              // empty: evaluate on the calling thread
    long maxEvaluations = 0;                                 // 0: no limit beyond the iteration count
    // Each evaluation against what the optimiser keeps it only if it beat (a particle's own best, a learner's
    // current cost, jDE's target, which a tie replaces; Problem::evaluateAgainst), so that a hopeless one may
    // stop early. The same bests, curves and results, but the population's meanFitness may be NaN (where a
    // current position's cost was abandoned): for studies, which record only the best.
    bool stopHopelessEvaluations = false;
};

struct OptimizerResult {
    std::vector<double> bestX;
    Fitness best;
    int iterations = 0;
    long evaluations = 0;
    bool cancelled = false;
    std::vector<IterationReport> history;
};

// An algorithm is a value: its parameters are fixed at construction (validated there), a run takes the problem,
// optional starting points (the rest of the population is drawn at random within the bounds) and a seed.
class Optimizer {
public:
    virtual ~Optimizer() = default;
    virtual std::string name() const = 0;
    virtual OptimizerResult run(const Problem& problem, const std::vector<std::vector<double>>& startPoints,
                                std::uint64_t seed, const RunControl& control) const = 0;
};

// Evaluates a batch of points, in parallel where control has a pool; results by index. With bounds (one a point)
// and control.stopHopelessEvaluations, point i through evaluateAgainst(bounds[i]).
void evaluateBatch(const Problem& problem, const std::vector<std::vector<double>>& points, std::vector<Fitness>& out,
                   const RunControl& control, const std::vector<Fitness>* bounds = nullptr);

// Builds an optimiser by name ("gepso", ...) from a JSON object of its parameters; on failure returns null and
// says which parameter is wrong and why.
std::unique_ptr<Optimizer> makeOptimizer(const std::string& algorithm, int populationSize, int iterations,
                                         const std::string& paramsJson, std::string* error);
std::vector<std::string> optimizerNames();

} // namespace fp
