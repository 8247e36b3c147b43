#pragma once

#include "optim/Optimizer.h"

#include <optional>
#include <string>

namespace fp {

// Generalized PSO (the paper's Section 3.2, Eqs. 15-21 and Table 1). Where the paper is garbled or silent the
// readings of ../shared/paper/NOTES.md are options; docs/planner.md says which is the default and why.
struct GepsoParams {
    enum class RandomFactors { Unit, UpToRmax };            // r_i ~ U(0, 1), or U(0, r_i max) with Table 1's r's
    enum class InertiaRule { Constant, PaperLiteral, Adaptive };  // Eq. 19: off, as printed, or repaired
    enum class InitialVelocity { SmallRandom, PaperLiteral };     // Eq. 21: gamma-sized random, or x + gamma
    enum class Constriction { Table, Clerc };
    enum class RandomVelocity { Uniform, OtherParticle };  // v_rand: U(-v_max, v_max), or a random particle's velocity  // psi: Table 1's 0.9, or Clerc's factor for the acceleration sum

    int particles = 100;
    int iterations = 100;
    double psi = 0.9;
    double w1 = 0.5, w2 = 0.5, w3 = 0.8, w4 = 0.8, w5 = 0.9;
    double alpha1 = 4.5, alpha2 = 2.0, alpha3 = 2.0;
    double phi1 = 2.0, phi2 = 3.0, phi3 = 2.0, phi4 = 2.0;
    double r1 = 2.0, r2 = 2.0, r3 = 1.5, r4 = 1.5;
    double wMin = 0.4, wMax = 0.9;             // Eq. 19's bounds (not in Table 1: the usual PSO range)
    double velocityClampFraction = 0.2;        // |v_k| <= this times coordinate k's range (pseudo-code line 15)
    double velocityClampFinalFraction = 0.01;  // ... shrinking linearly to this by the last iteration
    double initialVelocityFraction = 0.1;      // gamma: initial |v_k| up to this times the range
    RandomFactors randomFactors = RandomFactors::Unit;
    InertiaRule inertia = InertiaRule::Adaptive;
    InitialVelocity initialVelocity = InitialVelocity::SmallRandom;
    Constriction constriction = Constriction::Clerc;
    RandomVelocity randomVelocity = RandomVelocity::Uniform;

    // The constriction factor in force: psi, or 2 / |2 - phi - sqrt(phi^2 - 4 phi)| with phi the sum of the
    // largest acceleration coefficients (what Eq. 18 appears to intend; 1 when phi <= 4).
    double effectivePsi() const;

    // The paper read literally where it can be read at all.
    static GepsoParams paperLiteral();
    // Empty when valid; else names the first bad value and why.
    std::optional<std::string> validate() const;
    // Overrides fields from a JSON object; unknown keys and bad values are errors.
    static std::optional<GepsoParams> fromJson(const std::string& json, GepsoParams base, std::string* error);
};

class Gepso final : public Optimizer {
public:
    explicit Gepso(GepsoParams params);  // throws std::invalid_argument with validate()'s message
    std::string name() const override { return "gepso"; }
    OptimizerResult run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                        const RunControl& control) const override;
    const GepsoParams& params() const { return p_; }

private:
    GepsoParams p_;
};

} // namespace fp
