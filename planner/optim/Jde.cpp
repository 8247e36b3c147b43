#include "optim/Jde.h"

#include "io/TextFormat.h"
#include "optim/ParamsJson.h"
#include "base/Random.h"
#include "optim/RunTracker.h"

#include <cmath>
#include <stdexcept>

namespace fp {

std::optional<std::string> JdeParams::validate() const {
    if (population < 4) return "population must be >= 4 (got " + std::to_string(population) + ")";
    if (iterations < 1) return "iterations must be >= 1 (got " + std::to_string(iterations) + ")";
    const std::pair<const char*, double> unit[] = {{"tau1", tau1}, {"tau2", tau2}, {"initial_cr", initialCr}};
    for (const auto& [name, v] : unit)
        if (!(v >= 0 && v <= 1)) return std::string(name) + " must be in [0, 1] (got " + decimalText(v) + ")";
    if (!(fLower > 0 && fRange >= 0 && fLower + fRange <= 2)) return "f_lower must be > 0 and f_lower + f_range <= 2";
    if (!(initialF > 0 && initialF <= 2)) return "initial_f must be in (0, 2] (got " + decimalText(initialF) + ")";
    return std::nullopt;
}

std::optional<JdeParams> JdeParams::fromJson(const std::string& json, JdeParams p, std::string* error) {
    if (!readParams(json,
                    {{"tau1", &p.tau1}, {"tau2", &p.tau2}, {"f_lower", &p.fLower}, {"f_range", &p.fRange},
                     {"initial_f", &p.initialF}, {"initial_cr", &p.initialCr}},
                    {}, "jDE", error))
        return std::nullopt;
    if (auto bad = p.validate()) {
        if (error) *error = *bad;
        return std::nullopt;
    }
    return p;
}

Jde::Jde(JdeParams params) : p_(params) {
    if (auto bad = p_.validate()) throw std::invalid_argument("jDE: " + *bad);
}

OptimizerResult Jde::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                         const RunControl& control) const {
    const size_t dim = problem.dimension(), np = size_t(p_.population);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);
    std::vector<std::vector<double>> x = initialPopulation(lo, hi, startPoints, np, rng), trial = x;
    std::vector<double> F(np, p_.initialF), CR(np, p_.initialCr), trialF(np), trialCr(np);
    RunTracker run(problem, control);
    std::vector<Fitness> cost, trialCost;
    run.evaluate(x, cost);
    run.endIteration(0, meanFitness(cost));
    for (int t = 1; t <= p_.iterations && run.mayContinue(np); ++t) {
        for (size_t i = 0; i < np; ++i) {
            trialF[i] = rng.uniform() < p_.tau1 ? p_.fLower + rng.uniform() * p_.fRange : F[i];
            trialCr[i] = rng.uniform() < p_.tau2 ? rng.uniform() : CR[i];
            size_t r1, r2, r3;
            do { r1 = size_t(rng.below(int(np))); } while (r1 == i);
            do { r2 = size_t(rng.below(int(np))); } while (r2 == i || r2 == r1);
            do { r3 = size_t(rng.below(int(np))); } while (r3 == i || r3 == r1 || r3 == r2);
            const size_t jRand = size_t(rng.below(int(dim)));
            for (size_t k = 0; k < dim; ++k) {
                if (k == jRand || rng.uniform() < trialCr[i]) {
                    double v = x[r1][k] + trialF[i] * (x[r2][k] - x[r3][k]);
                    if (v < lo[k]) v = 0.5 * (lo[k] + x[i][k]);
                    if (v > hi[k]) v = 0.5 * (hi[k] + x[i][k]);
                    trial[i][k] = v;
                } else {
                    trial[i][k] = x[i][k];
                }
            }
        }
        run.evaluate(trial, trialCost, &cost);
        for (size_t i = 0; i < np; ++i)
            if (!betterThan(cost[i], trialCost[i])) {
                x[i] = trial[i];
                cost[i] = trialCost[i];
                F[i] = trialF[i];
                CR[i] = trialCr[i];
            }
        run.endIteration(t, meanFitness(cost));
    }
    return run.finish();
}

} // namespace fp
