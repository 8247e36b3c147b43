#pragma once

#include "mission/Mission.h"
#include "optim/Optimizer.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fp {

// The paper's comparison (its H. 9), rerunnable on any mission: every algorithm runs the same problem from the
// same start points with the same seeds (run r uses seed base + r), at equal iterations or at equal evaluations.
// Runs go in parallel over the cores, one run per thread, so the whole study reproduces exactly.
struct StudySpec {
    std::vector<std::string> algorithms{"gepso", "pso", "theta-pso", "tlbo"};
    int runs = 30;
    std::optional<int> particles;        // default: the mission's
    std::optional<int> iterations;       // default: the mission's (ignored when evaluations is set)
    std::optional<long> evaluations;     // equal-evaluation budget per run
    std::uint64_t baseSeed = 1;
    int threads = 0;                     // 0: all cores
    std::optional<bool> seedRoute;       // default: the mission's
    std::function<void(int done, int total)> onProgress;  // called from worker threads, serialised
    std::function<bool()> shouldStop;
};

struct StudyRun {
    std::uint64_t seed = 0;
    std::vector<double> bestFitness;   // per iteration, 0 .. last
    std::vector<long> evaluations;     // per iteration
    Fitness final;
    bool safe = false;                 // the optimiser's best is feasible and passes the independent audit
    bool inBand = false;               // ... and its heights stay in the altitude band along every leg
    double centroidLengthM = 0;
    double wallTimeS = 0;
};

struct AlgorithmStudy {
    std::string algorithm;
    std::vector<StudyRun> runs;
};

struct StudyResult {
    bool ok = false;
    std::string error;
    bool cancelled = false;
    std::string missionName;
    int particles = 0, iterations = 0;
    long evaluationBudget = 0;          // 0 when the budget is iterations
    bool seedRoute = false;
    std::vector<AlgorithmStudy> algorithms;
    double wallTimeS = 0;
};

StudyResult runStudy(const Mission& mission, const StudySpec& spec);

// An algorithm token of a study: a name, optionally with parameters, "gepso+inertia=constant+psi=0.8", so
// readings of one algorithm can be compared side by side. Numbers stay numbers; other values are strings.
bool parseAlgorithmToken(const std::string& token, std::string& name, std::string& paramsJson, std::string* error);

} // namespace fp
