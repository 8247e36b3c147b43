#include "optim/Gepso.h"

#include "io/TextFormat.h"
#include "optim/ParamsJson.h"

#include <nlohmann/json.hpp>
#include "base/Random.h"
#include "optim/RunTracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fp {

GepsoParams GepsoParams::paperLiteral() {
    GepsoParams p;
    p.randomFactors = RandomFactors::UpToRmax;
    p.inertia = InertiaRule::PaperLiteral;
    p.initialVelocity = InitialVelocity::PaperLiteral;
    p.constriction = Constriction::Table;
    p.randomVelocity = RandomVelocity::Uniform;
    p.velocityClampFinalFraction = p.velocityClampFraction;
    return p;
}

double GepsoParams::effectivePsi() const {
    if (constriction == Constriction::Table) return psi;
    const bool upTo = randomFactors == RandomFactors::UpToRmax;
    const double phi = w2 * phi1 * (upTo ? r1 : 1.0) + w3 * alpha1 * phi2 * (upTo ? r2 : 1.0) + w4 * alpha2 * phi3 * (upTo ? r3 : 1.0);
    if (phi <= 4.0) return 1.0;
    return 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
}

std::optional<std::string> GepsoParams::validate() const {
    if (particles < 2) return "particles must be >= 2 (got " + std::to_string(particles) + ")";
    if (iterations < 1) return "iterations must be >= 1 (got " + std::to_string(iterations) + ")";
    const std::pair<const char*, double> positive[] = {{"psi", psi}, {"phi1", phi1}, {"phi2", phi2}, {"phi3", phi3}, {"phi4", phi4},
                                                      {"r1", r1}, {"r2", r2}, {"r3", r3}, {"r4", r4},
                                                      {"velocity_clamp_fraction", velocityClampFraction},
                                                      {"velocity_clamp_final_fraction", velocityClampFinalFraction}};
    for (const auto& [name, v] : positive)
        if (!(v > 0) || !std::isfinite(v)) return std::string(name) + " must be a finite number > 0 (got " + decimalText(v) + ")";
    const std::pair<const char*, double> nonNegative[] = {{"w1", w1}, {"w2", w2}, {"w3", w3}, {"w4", w4}, {"w5", w5},
                                                         {"alpha1", alpha1}, {"alpha2", alpha2}, {"alpha3", alpha3},
                                                         {"initial_velocity_fraction", initialVelocityFraction}};
    for (const auto& [name, v] : nonNegative)
        if (!(v >= 0) || !std::isfinite(v)) return std::string(name) + " must be a finite number >= 0 (got " + decimalText(v) + ")";
    if (!(wMin >= 0 && wMin <= wMax)) return "w_min must be >= 0 and <= w_max (got w_min " + decimalText(wMin) + ", w_max " + decimalText(wMax) + ")";
    if (velocityClampFraction > 1.0) return "velocity_clamp_fraction must be <= 1 (got " + decimalText(velocityClampFraction) + ")";
    if (velocityClampFinalFraction > velocityClampFraction)
        return "velocity_clamp_final_fraction must be <= velocity_clamp_fraction (got " + decimalText(velocityClampFinalFraction) + ")";
    return std::nullopt;
}

std::optional<GepsoParams> GepsoParams::fromJson(const std::string& text, GepsoParams p, std::string* error) {
    int randomFactors = int(p.randomFactors), inertia = int(p.inertia), initialVelocity = int(p.initialVelocity);
    int constriction = int(p.constriction), randomVelocity = int(p.randomVelocity);
    std::string preset;
    // A preset sets the readings first; explicit keys then override it, whatever their order in the file.
    {
        const nlohmann::json j = nlohmann::json::parse(text.empty() ? "{}" : text, nullptr, false);
        if (j.is_object() && j.contains("preset") && j["preset"].is_string()) preset = j["preset"].get<std::string>();
    }
    if (!preset.empty()) {
        if (preset != "paper" && preset != "default") {
            if (error) *error = "preset must be \"default\" or \"paper\" (got \"" + preset + "\")";
            return std::nullopt;
        }
        const GepsoParams base = preset == "paper" ? paperLiteral() : GepsoParams{};
        randomFactors = int(base.randomFactors);
        inertia = int(base.inertia);
        initialVelocity = int(base.initialVelocity);
        constriction = int(base.constriction);
        randomVelocity = int(base.randomVelocity);
        p.velocityClampFinalFraction = base.velocityClampFinalFraction;
    }
    const bool ok = readParams(text,
                               {{"psi", &p.psi}, {"w1", &p.w1}, {"w2", &p.w2}, {"w3", &p.w3}, {"w4", &p.w4}, {"w5", &p.w5},
                                {"alpha1", &p.alpha1}, {"alpha2", &p.alpha2}, {"alpha3", &p.alpha3}, {"phi1", &p.phi1},
                                {"phi2", &p.phi2}, {"phi3", &p.phi3}, {"phi4", &p.phi4}, {"r1", &p.r1}, {"r2", &p.r2},
                                {"r3", &p.r3}, {"r4", &p.r4}, {"w_min", &p.wMin}, {"w_max", &p.wMax},
                                {"velocity_clamp_fraction", &p.velocityClampFraction},
                                {"velocity_clamp_final_fraction", &p.velocityClampFinalFraction},
                                {"initial_velocity_fraction", &p.initialVelocityFraction}},
                               {{"random_factors", &randomFactors, {"unit", "up_to_rmax"}},
                                {"inertia", &inertia, {"constant", "paper_literal", "adaptive"}},
                                {"initial_velocity", &initialVelocity, {"small_random", "paper_literal"}},
                                {"constriction", &constriction, {"table", "clerc"}},
                                {"random_velocity", &randomVelocity, {"uniform", "other_particle"}}},
                               "GEPSO", error, &preset);
    if (!ok) return std::nullopt;
    p.randomFactors = RandomFactors(randomFactors);
    p.inertia = InertiaRule(inertia);
    p.initialVelocity = InitialVelocity(initialVelocity);
    p.constriction = Constriction(constriction);
    p.randomVelocity = RandomVelocity(randomVelocity);
    if (auto bad = p.validate()) {
        if (error) *error = *bad;
        return std::nullopt;
    }
    return p;
}

Gepso::Gepso(GepsoParams params) : p_(params) {
    if (auto bad = p_.validate()) throw std::invalid_argument("GEPSO: " + *bad);
}

OptimizerResult Gepso::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                           const RunControl& control) const {
    const size_t dim = problem.dimension();
    const size_t np = size_t(p_.particles);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    std::vector<double> range(dim), vMax(dim);
    for (size_t k = 0; k < dim; ++k) {
        range[k] = hi[k] - lo[k];
        vMax[k] = p_.velocityClampFraction * range[k];
    }
    Random rng(seed);
    // Eq. 20 with the box repaired: x_min + rand (x_max - x_min).
    std::vector<std::vector<double>> x = initialPopulation(lo, hi, startPoints, np, rng), v = x;
    for (size_t i = 0; i < np; ++i)
        for (size_t k = 0; k < dim; ++k) {
            const double gamma = rng.uniform(-1.0, 1.0) * p_.initialVelocityFraction * range[k];
            // Eq. 21: as printed v = x + gamma (then clamped); our reading: a small random velocity gamma.
            v[i][k] = std::clamp(p_.initialVelocity == GepsoParams::InitialVelocity::PaperLiteral ? x[i][k] + gamma : gamma,
                                 -vMax[k], vMax[k]);
        }

    RunTracker run(problem, control);
    std::vector<Fitness> cost(np);
    run.evaluate(x, cost);
    std::vector<std::vector<double>> pBest = x;
    std::vector<Fitness> pBestCost = cost;
    // The global best is updated once per iteration, after the whole swarm has moved (pseudo-code line 22).
    std::vector<double> gBest = run.bestX();
    run.endIteration(0, meanFitness(cost));

    double w1 = p_.w1;
    double fPrev1 = run.best().fitness(), fPrev2 = fPrev1;  // f(p_g^{t-1}), f(p_g^{t-2})
    const double N = double(p_.iterations);
    const bool upToRmax = p_.randomFactors == GepsoParams::RandomFactors::UpToRmax;
    const double rMax1 = upToRmax ? p_.r1 : 1.0, rMax2 = upToRmax ? p_.r2 : 1.0;
    const double rMax3 = upToRmax ? p_.r3 : 1.0, rMax4 = upToRmax ? p_.r4 : 1.0;
    const double c2 = p_.w2 * p_.phi1, c3 = p_.w3 * p_.alpha1 * p_.phi2, c4 = p_.w4 * p_.alpha2 * p_.phi3;
    const double c5 = p_.w5 * p_.alpha3 * p_.phi4;
    const double psi = p_.effectivePsi();

    for (int t = 1; t <= p_.iterations && run.mayContinue(np); ++t) {
        // Eq. 19 once per iteration, from the last two changes of the global best.
        switch (p_.inertia) {
        case GepsoParams::InertiaRule::Constant: w1 = p_.w1; break;
        case GepsoParams::InertiaRule::PaperLiteral:
            w1 = std::min(p_.wMin, w1 - (p_.wMax - p_.wMin) / N * t * (fPrev1 - fPrev2));
            break;
        case GepsoParams::InertiaRule::Adaptive: {
            // Repaired: a linear decay from w_max to w_min, held up while the global best still improves
            // (by its relative change, so the cost's scale does not matter: a 10% gain holds w at w_max),
            // always inside [w_min, w_max].
            const double relativeGain = std::abs(fPrev1 - fPrev2) / std::max(std::abs(fPrev2), 1e-12);
            const double linear = p_.wMax - (p_.wMax - p_.wMin) * t / N;
            w1 = std::clamp(linear + (p_.wMax - p_.wMin) * std::min(1.0, 10.0 * relativeGain), p_.wMin, p_.wMax);
            break;
        }
        }
        // Pseudo-code line 15's clamp, narrowing over the run: wide to explore, fine to settle.
        const double clampFraction = p_.velocityClampFraction + (p_.velocityClampFinalFraction - p_.velocityClampFraction) * t / N;
        for (size_t k = 0; k < dim; ++k) vMax[k] = clampFraction * range[k];
        const bool uniformVRand = p_.randomVelocity == GepsoParams::RandomVelocity::Uniform;
        for (size_t i = 0; i < np; ++i) {
            // p_rand: a random other particle's best; in the other_particle reading v_rand is another one's velocity.
            size_t j = np > 1 ? size_t(rng.below(int(np - 1))) : 0;
            if (j >= i) ++j;
            size_t m = np > 1 ? size_t(rng.below(int(np - 1))) : 0;
            if (m >= i) ++m;
            const std::vector<double>& pRand = pBest[std::min(j, np - 1)];
            const std::vector<double>& vOther = v[std::min(m, np - 1)];
            for (size_t k = 0; k < dim; ++k) {
                const double r1 = rng.uniform() * rMax1, r2 = rng.uniform() * rMax2;
                const double r3 = rng.uniform() * rMax3, r4 = rng.uniform() * rMax4;
                const double vRand = uniformVRand ? rng.uniform(-vMax[k], vMax[k]) : vOther[k];
                double vk = psi * (w1 * v[i][k] + c2 * r1 * (pBest[i][k] - x[i][k]) + c3 * r2 * (gBest[k] - x[i][k]) +
                                   c4 * r3 * (pRand[k] - x[i][k]) + c5 * r4 * vRand);  // Eq. 17
                vk = std::clamp(vk, -vMax[k], vMax[k]);
                double xk = x[i][k] + vk;  // Eq. 15
                if (xk < lo[k] || xk > hi[k]) {
                    xk = std::clamp(xk, lo[k], hi[k]);
                    vk = 0.0;  // stop at the wall instead of pushing through it again next iteration
                }
                v[i][k] = vk;
                x[i][k] = xk;
            }
        }
        run.evaluate(x, cost, &pBestCost);
        keepPersonalBests(x, cost, pBest, pBestCost);
        gBest = run.bestX();
        fPrev2 = fPrev1;
        fPrev1 = run.best().fitness();
        run.endIteration(t, meanFitness(cost));
    }
    return run.finish();
}

} // namespace fp
