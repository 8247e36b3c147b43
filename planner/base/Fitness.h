#pragma once

#include <cassert>
#include <cstring>
#include <limits>

namespace fp {

// Which cost a path is ranked under (betterThan): collision first, then the altitude band, then J. The best of a
// run moves only down this list, and within one entry its value (Fitness::rankedValue) never rises; across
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

// One weighted term of a fitness: its name (a string literal or other static storage: it is a report key and a
// column name, copied with the fitness) and its value.
struct FitnessTerm {
    const char* name = "";
    double value = 0.0;
};

// The terms of one evaluation, in the problem's order: a fixed capacity so that an evaluation (millions per plan)
// allocates nothing. A problem with more terms raises kCapacity.
struct FitnessTerms {
    static constexpr int kCapacity = 6;
    FitnessTerm items[kCapacity];
    int count = 0;

    void add(const char* name, double value) {
        assert(count < kCapacity && "FitnessTerms::kCapacity is too small for the problem's terms");
        items[count++] = {name, value};
    }
    const FitnessTerm* begin() const { return items; }
    const FitnessTerm* end() const { return items + count; }
    int size() const { return count; }
    const FitnessTerm& operator[](int i) const { return items[i]; }
    // The term of this name, or null (a lookup for reports and tests, not for the optimiser's loop).
    const FitnessTerm* find(const char* name) const {
        for (int i = 0; i < count; ++i)
            if (std::strcmp(items[i].name, name) == 0) return &items[i];
        return nullptr;
    }
    bool has(const char* name) const { return find(name) != nullptr; }
    // Its value; NaN when there is no such term.
    double value(const char* name) const {
        const FitnessTerm* t = find(name);
        return t ? t->value : std::numeric_limits<double>::quiet_NaN();
    }
};

// What an optimiser gets from Problem::evaluate, in pagmo's manner: a value to minimise (J, the sum of the named
// terms) and the constraints' state that feasibility-first ranking needs. The names and what the terms measure
// are the problem's (for a plan, cost/PathCost.h); nothing here knows them.
struct Fitness {
    FitnessTerms terms;       // weighted, summed in this order into total
    double total = 0.0;       // J
    double violation = 0.0;   // how far from meeting the hard constraint (for a plan: metres inside cylinders, under the ground): 0 when met
    double bandViolationM = 0.0;  // how far from meeting the constraint ranked second (for a plan: metres outside the altitude band, summed)
    bool feasible = true;     // what feasibility-first compares: the hard constraint met (and the band, when it is a constraint)
    bool collisionFree = true; // the hard constraint met, grazing included (for a plan: no leg enters a safety cylinder or the ground)
    double unsafePenalty = 0.0;  // added to fitness() when infeasible, so a population's mean shows the jump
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
inline Fitness abandonedCost() {
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    Fitness c;
    c.total = c.violation = c.bandViolationM = unknown;
    c.feasible = c.collisionFree = false;
    c.abandoned = true;
    return c;
}

// Feasibility first (the paper's pseudo-code lines 18-19): a feasible path beats any infeasible one; among
// infeasible ones a collision-free one wins, then less collision, then (the band a constraint) less band
// violation; otherwise the lower cost. An abandoned cost lost to its bound, and callers compare it only with
// that bound or what is at least as good: so it never wins, and anything not abandoned beats it.
inline bool betterThan(const Fitness& a, const Fitness& b) {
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
