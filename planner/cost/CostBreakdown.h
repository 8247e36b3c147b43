#pragma once

namespace fp {

// One evaluated path: the four weighted terms of Eq. 6, their sum, and feasibility.
struct CostBreakdown {
    double range = 0.0;
    double safe = 0.0;
    double alt = 0.0;
    double mission = 0.0;
    double total = 0.0;       // J = range + safe + alt + mission
    double violation = 0.0;   // how far from feasible: 0 when safe
    bool feasible = true;     // what feasibility-first compares: collision-free (and in band, when the band is a constraint)
    bool collisionFree = true; // no drone's leg enters an obstacle's safety cylinder or touches the ground
    double unsafePenalty = 0.0;

    // A scalar that orders like betterThan for plotting: an unsafe path sits above every safe one.
    double fitness() const { return feasible ? total : total + unsafePenalty + violation; }
};

// Feasibility first (the paper's pseudo-code lines 18-19): a safe path beats any unsafe one; among unsafe
// ones less violation wins; otherwise the lower cost.
inline bool betterThan(const CostBreakdown& a, const CostBreakdown& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (!a.feasible && a.violation != b.violation) return a.violation < b.violation;
    return a.total < b.total;
}

} // namespace fp
