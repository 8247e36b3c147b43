#pragma once

#include <cmath>

namespace fp {

// An angle in radians wrapped to [-pi, pi]: std::remainder(a, 2 pi), exactly, without the library call where the
// quotient is 0 or +-1 (the path's headings, every evaluation). For |a| <= pi (pi is half of 2 pi exactly) the
// nearest multiple is 0 (a tie at pi goes to the even 0); for pi < |a| <= 4 pi the difference |a| - 2 pi is exact
// (Sterbenz), and when it is under pi the nearest multiple is +-1, the result +-(|a| - 2 pi) with a's sign (so a
// zero keeps it, as remainder's does).
inline double wrapPi(double a) {
    constexpr double turn = 2 * M_PI;
    const double m = std::abs(a);
    if (m <= M_PI) return a;
    if (m <= 2 * turn) {
        const double r = m - turn;
        if (r < M_PI) return a < 0 ? -r : r;
    }
    return std::remainder(a, turn);
}

} // namespace fp
