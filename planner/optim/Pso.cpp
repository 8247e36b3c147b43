#include "optim/Pso.h"

#include "io/TextFormat.h"
#include "optim/ParamsJson.h"
#include "base/Random.h"
#include "optim/RunTracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fp {

std::optional<std::string> PsoParams::validate() const {
    if (particles < 2) return "particles must be >= 2 (got " + std::to_string(particles) + ")";
    if (iterations < 1) return "iterations must be >= 1 (got " + std::to_string(iterations) + ")";
    const std::pair<const char*, double> nonNegative[] = {{"w", w}, {"c1", c1}, {"c2", c2}, {"w_start", wStart}, {"w_end", wEnd},
                                                         {"initial_velocity_fraction", initialVelocityFraction}};
    for (const auto& [name, v] : nonNegative)
        if (!(v >= 0) || !std::isfinite(v)) return std::string(name) + " must be a finite number >= 0 (got " + decimalText(v) + ")";
    if (!(velocityClampFraction > 0 && velocityClampFraction <= 1))
        return "velocity_clamp_fraction must be in (0, 1] (got " + decimalText(velocityClampFraction) + ")";
    return std::nullopt;
}

std::optional<PsoParams> PsoParams::fromJson(const std::string& json, PsoParams p, std::string* error) {
    int inertia = int(p.inertia);
    if (!readParams(json,
                    {{"w", &p.w}, {"c1", &p.c1}, {"c2", &p.c2}, {"w_start", &p.wStart}, {"w_end", &p.wEnd},
                     {"velocity_clamp_fraction", &p.velocityClampFraction}, {"initial_velocity_fraction", &p.initialVelocityFraction}},
                    {{"inertia", &inertia, {"constant", "linear_decreasing"}}}, "PSO", error))
        return std::nullopt;
    p.inertia = Inertia(inertia);
    if (auto bad = p.validate()) {
        if (error) *error = *bad;
        return std::nullopt;
    }
    return p;
}

Pso::Pso(PsoParams params, std::string name) : p_(params), name_(std::move(name)) {
    if (auto bad = p_.validate()) throw std::invalid_argument("PSO: " + *bad);
}

OptimizerResult Pso::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                         const RunControl& control) const {
    const size_t dim = problem.dimension(), np = size_t(p_.particles);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    std::vector<double> vMax(dim);
    for (size_t k = 0; k < dim; ++k) vMax[k] = p_.velocityClampFraction * (hi[k] - lo[k]);
    Random rng(seed);
    std::vector<std::vector<double>> x = initialPopulation(lo, hi, startPoints, np, rng), v = x;
    for (auto& vi : v)
        for (size_t k = 0; k < dim; ++k) vi[k] = rng.uniform(-1.0, 1.0) * p_.initialVelocityFraction * (hi[k] - lo[k]);
    RunTracker run(problem, control);
    std::vector<Fitness> cost;
    run.evaluate(x, cost);
    std::vector<std::vector<double>> pBest = x;
    std::vector<Fitness> pBestCost = cost;
    std::vector<double> gBest = run.bestX();
    run.endIteration(0, meanFitness(cost));
    for (int t = 1; t <= p_.iterations && run.mayContinue(np); ++t) {
        const double w = p_.inertia == PsoParams::Inertia::Constant
                             ? p_.w
                             : p_.wStart + (p_.wEnd - p_.wStart) * double(t - 1) / std::max(1, p_.iterations - 1);
        for (size_t i = 0; i < np; ++i)
            for (size_t k = 0; k < dim; ++k) {
                const double r1 = rng.uniform(), r2 = rng.uniform();
                double vk = w * v[i][k] + p_.c1 * r1 * (pBest[i][k] - x[i][k]) + p_.c2 * r2 * (gBest[k] - x[i][k]);
                vk = std::clamp(vk, -vMax[k], vMax[k]);
                double xk = x[i][k] + vk;
                if (xk < lo[k] || xk > hi[k]) {
                    xk = std::clamp(xk, lo[k], hi[k]);
                    vk = 0.0;
                }
                v[i][k] = vk;
                x[i][k] = xk;
            }
        run.evaluate(x, cost, &pBestCost);
        keepPersonalBests(x, cost, pBest, pBestCost);
        gBest = run.bestX();
        run.endIteration(t, meanFitness(cost));
    }
    return run.finish();
}

namespace {

// The problem seen through the phase angles: theta in [-pi/2, pi/2] per coordinate.
class ThetaProblem final : public Problem {
public:
    explicit ThetaProblem(const Problem& inner) : inner_(inner) { inner_.bounds(lo_, hi_); }
    size_t dimension() const override { return inner_.dimension(); }
    void bounds(std::vector<double>& lower, std::vector<double>& upper) const override {
        lower.assign(dimension(), -M_PI / 2);
        upper.assign(dimension(), M_PI / 2);
    }
    Fitness evaluate(const double* theta) const override { return inner_.evaluate(toX(theta)); }
    Fitness evaluateAgainst(const double* theta, const Fitness& bound) const override {
        return inner_.evaluateAgainst(toX(theta), bound);
    }
    // Into per-thread scratch.
    const double* toX(const double* theta) const {
        thread_local std::vector<double> x;
        x.resize(dimension());
        toX(theta, x.data());
        return x.data();
    }
    void toX(const double* theta, double* x) const {
        for (size_t k = 0; k < dimension(); ++k) x[k] = ((hi_[k] - lo_[k]) * std::sin(theta[k]) + hi_[k] + lo_[k]) / 2;
    }
    std::vector<double> toTheta(const std::vector<double>& x) const {
        std::vector<double> t(x.size());
        for (size_t k = 0; k < x.size(); ++k) {
            const double s = hi_[k] > lo_[k] ? (2 * x[k] - hi_[k] - lo_[k]) / (hi_[k] - lo_[k]) : 0.0;
            t[k] = std::asin(std::clamp(s, -1.0, 1.0));
        }
        return t;
    }

private:
    const Problem& inner_;
    std::vector<double> lo_, hi_;
};

} // namespace

ThetaPso::ThetaPso(PsoParams params) : p_(params) {
    if (auto bad = p_.validate()) throw std::invalid_argument("theta-PSO: " + *bad);
}

OptimizerResult ThetaPso::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                              const RunControl& control) const {
    ThetaProblem angles(problem);
    std::vector<std::vector<double>> starts;
    for (const auto& s : startPoints) starts.push_back(angles.toTheta(s));
    OptimizerResult r = Pso(p_, "theta-pso").run(angles, starts, seed, control);
    std::vector<double> x(r.bestX.size());
    angles.toX(r.bestX.data(), x.data());
    r.bestX = std::move(x);
    return r;
}

} // namespace fp
