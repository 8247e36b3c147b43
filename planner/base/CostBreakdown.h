#pragma once

#include <limits>

namespace fp {

// Which cost a path is ranked under (betterThan): collision first, then the altitude band, then J. The best of a
// run moves only down this list, and within one entry its value (CostBreakdown::rankedValue) never rises; across
// entries the numbers are in different units and do not compare (issue 30: convergence.csv's best_fitness rose from
// 5,952 to 379,703 while every step was an improvement under the ranking).
enum class RankedBy { Cost = 0, BandViolation = 1, Collision = 2 };
// "cost" (J), "band_violation_m" (metres outside the band, summed over the altitude samples), "collision_m" (metres
// inside safety cylinders, under the ground and between drones): report.json and convergence.csv.
inline const char* toString(RankedBy r) {
    switch (r) {
    case RankedBy::Cost: return "cost";
    case RankedBy::BandViolation: return "band_violation_m";
    case RankedBy::Collision: return "collision_m";
    }
    return "?";
}

// One evaluated path: the four weighted terms of Eq. 6, their sum, and feasibility.
struct CostBreakdown {
    double range = 0.0;
    double safe = 0.0;
    double alt = 0.0;
    double mission = 0.0;
    double total = 0.0;       // J = range + safe + alt + mission
    double violation = 0.0;   // how far from collision-free (metres inside cylinders, under the ground): 0 when clear
    double bandViolationM = 0.0;  // summed over the altitude samples: how far outside the band (0: inside everywhere)
    bool feasible = true;     // what feasibility-first compares: collision-free (and in band, when the band is a constraint)
    bool collisionFree = true; // no drone's leg enters an obstacle's safety cylinder or touches the ground
    double unsafePenalty = 0.0;
    // Evaluated against a bound (Problem::evaluateAgainst) and stopped once the bound was certainly betterThan it:
    // the path is worse than that bound, and nothing else about it is known; the other fields are unset.
    bool abandoned = false;

    // J, plus unsafe_penalty, the violation and the band violation when infeasible: one scalar over a population
    // (its mean, a study's averages). It does NOT order like betterThan among infeasible paths (J counts beside the
    // violations here, after them there), so a run's best is recorded by rankedBy and rankedValue. NaN when
    // abandoned (no cost is known).
    double fitness() const {
        if (abandoned) return std::numeric_limits<double>::quiet_NaN();
        return feasible ? total : total + unsafePenalty + violation + bandViolationM;
    }
    // The cost betterThan ranks this path under first, and its value there: J when feasible; the collision
    // violation when not collision-free; else the band violation. NaN when abandoned.
    RankedBy rankedBy() const {
        if (feasible) return RankedBy::Cost;
        return !collisionFree || violation > 0 ? RankedBy::Collision : RankedBy::BandViolation;
    }
    double rankedValue() const {
        if (abandoned) return std::numeric_limits<double>::quiet_NaN();
        switch (rankedBy()) {
        case RankedBy::Cost: return total;
        case RankedBy::BandViolation: return bandViolationM;
        case RankedBy::Collision: return violation;
        }
        return total;
    }
};

// What an abandoned evaluation returns: nothing known, and nothing in it that reads as a result (infeasible, not
// collision-free, NaN sums), should a caller look past the flag.
inline CostBreakdown abandonedCost() {
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    CostBreakdown c;
    c.range = c.safe = c.alt = c.mission = c.total = c.violation = c.bandViolationM = unknown;
    c.feasible = c.collisionFree = false;
    c.abandoned = true;
    return c;
}

// Feasibility first (the paper's pseudo-code lines 18-19): a feasible path beats any infeasible one; among
// infeasible ones a collision-free one wins, then less collision, then (the band a constraint) less band
// violation; otherwise the lower cost. An abandoned cost lost to its bound, and callers compare it only with
// that bound or what is at least as good: so it never wins, and anything not abandoned beats it.
inline bool betterThan(const CostBreakdown& a, const CostBreakdown& b) {
    if (a.abandoned) return false;
    if (b.abandoned) return true;
    if (a.feasible != b.feasible) return a.feasible;
    if (!a.feasible) {
        // As the comment says (rankedBy's order): a leg that only grazes a cylinder has no violation to compare.
        if (a.collisionFree != b.collisionFree) return a.collisionFree;
        if (a.violation != b.violation) return a.violation < b.violation;
        if (a.bandViolationM != b.bandViolationM) return a.bandViolationM < b.bandViolationM;
    }
    return a.total < b.total;
}

} // namespace fp
