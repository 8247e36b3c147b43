#pragma once

#include "base/Fitness.h"

#include <cstddef>
#include <vector>

namespace fp {

// A bounded box-constrained problem in the pagmo style: bounds() and evaluate(x), the cost of x as a Fitness (J,
// its named terms, and feasibility, so every optimiser compares the same way: betterThan). evaluate() must be
// thread-safe.
class Problem {
public:
    virtual ~Problem() = default;
    virtual std::size_t dimension() const = 0;
    virtual void bounds(std::vector<double>& lower, std::vector<double>& upper) const = 0;
    virtual Fitness evaluate(const double* x) const = 0;
    // evaluate(x) unless betterThan(bound, result): once that is certain, a problem may stop and return a
    // fitness with abandoned set (an optimiser that keeps x only if it beats or ties the bound loses nothing).
    // Whatever is returned not abandoned is evaluate(x) exactly. The default never stops early.
    virtual Fitness evaluateAgainst(const double* x, const Fitness& bound) const {
        (void)bound;
        return evaluate(x);
    }
};

} // namespace fp
