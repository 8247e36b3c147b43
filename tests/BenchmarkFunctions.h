#pragma once

#include "optim/Problem.h"

#include <cmath>

// Standard test functions as bounded problems: sphere, Rosenbrock, Rastrigin.
struct BenchmarkFunction : fp::Problem {
    enum Kind { Sphere, Rosenbrock, Rastrigin } kind;
    size_t dim;
    BenchmarkFunction(Kind k, size_t d) : kind(k), dim(d) {}
    size_t dimension() const override { return dim; }
    void bounds(std::vector<double>& lo, std::vector<double>& hi) const override {
        const double b = kind == Rosenbrock ? 2.048 : 5.12;
        lo.assign(dim, -b);
        hi.assign(dim, b);
    }
    fp::Fitness evaluate(const double* x) const override {
        fp::Fitness c;
        for (size_t i = 0; i < dim; ++i) {
            if (kind == Sphere) c.total += x[i] * x[i];
            if (kind == Rastrigin) c.total += x[i] * x[i] - 10 * std::cos(2 * M_PI * x[i]) + 10;
            if (kind == Rosenbrock && i + 1 < dim) c.total += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
        }
        return c;
    }
};
