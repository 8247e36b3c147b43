#pragma once

#include "base/CostBreakdown.h"

#include <cstddef>
#include <vector>

namespace fp {

// A bounded box-constrained problem in the pagmo style: bounds() and cost(x). Cost carries feasibility so
// every optimiser compares the same way (betterThan). evaluate() must be thread-safe.
class Problem {
public:
    virtual ~Problem() = default;
    virtual std::size_t dimension() const = 0;
    virtual void bounds(std::vector<double>& lower, std::vector<double>& upper) const = 0;
    virtual CostBreakdown evaluate(const double* x) const = 0;
    // evaluate(x) unless betterThan(bound, result): once that is certain, a problem may stop and return a
    // breakdown with abandoned set (an optimiser that keeps x only if it beats or ties the bound loses nothing).
    // Whatever is returned not abandoned is evaluate(x) exactly. The default never stops early.
    virtual CostBreakdown evaluateAgainst(const double* x, const CostBreakdown& bound) const {
        (void)bound;
        return evaluate(x);
    }
};

} // namespace fp
