#pragma once

#include <cmath>
#include <cstdint>

namespace fp {

// xoshiro256** seeded by splitmix64: small, fast, and the same stream on every compiler and standard library
// (std::uniform_real_distribution is not), so a seed reproduces a plan anywhere.
class Random {
public:
    explicit Random(std::uint64_t seed) {
        std::uint64_t z = seed;
        for (auto& s : s_) s = splitmix(z);
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    int below(int n) { return int(uniform() * n); }                // [0, n)
    double normal() {
        // Box-Muller; one value per call keeps the stream simple to reason about.
        const double u1 = 1.0 - uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitmix(std::uint64_t& z) {
        z += 0x9e3779b97f4a7c15ull;
        std::uint64_t r = z;
        r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ull;
        r = (r ^ (r >> 27)) * 0x94d049bb133111ebull;
        return r ^ (r >> 31);
    }
    std::uint64_t s_[4];
};

} // namespace fp
