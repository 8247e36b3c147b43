#pragma once

#include "cost/SafetyTerm.h"

#include <cstddef>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#define FP_SAFETY_PAIRS_AVX2 1
#endif

namespace fp {

// The safety term's exact test of a leg against an obstacle (legObstacleCost and legPenetration in one pass, as
// SafetyTerm's scalar loop takes it) four pairs at a time with AVX2, in two passes: keepReaching4 runs the first
// reject on one leg's candidates and keeps the pairs it passes; addKept4 runs the rest on every pair kept so far,
// packed four to a group, so the rest's square roots and divisions (on AMD's first EPYCs several times a
// multiplication; a leg holds few candidates, and fewer than half pass) are taken for lanes that need them. Each
// lane is the scalar's expressions in its order (std::clamp's, std::max's and std::min's NaN and -0 included; no
// fused multiply-add) and the sums are taken lane by lane in the pairs' order: the scalar loop's bit for bit.

// Every candidate list of a path one after another (structure of arrays, each list in its order), with three
// lanes of room past the last so a group's loads stay inside.
struct CandidateArrays {
    std::vector<double> e, n, radius, top, danger;
    size_t size = 0;
    void clear() { size = 0; }
    // The obstacles ids[0 .. count) of obstacles, as the next list.
    void append(const int* ids, size_t count, const std::vector<Obstacle>& obstacles) {
        if (e.size() < size + count + 3) {
            const size_t room = 2 * (size + count) + 8;
            for (auto* v : {&e, &n, &radius, &top, &danger}) v->resize(room, 0.0);
        }
        for (size_t q = 0; q < count; ++q) {
            const Obstacle& o = obstacles[size_t(ids[q])];
            e[size + q] = o.centerM.x();
            n[size + q] = o.centerM.y();
            radius[size + q] = o.radiusM;
            top[size + q] = o.topM;
            danger[size + q] = o.danger;
        }
        size += count;
    }
};

// A drone's leg as the four-lane kernel reads it.
struct LegFields {
    double ax, ay, abx, aby, len2, len, az, dz, safeR;
};

// The pairs the kernel's first reject kept, in the order the scalar loop meets them (drone by drone, leg by leg,
// candidate by candidate): each with its candidate's position in the arrays, its leg, and what the first pass
// computed for it (tMid, closest2, ac2, at the pair's place in the pass's order).
struct KeptPairs {
    std::vector<int> pairAt, candidateAt, legAt;
    std::vector<double> tMid, closest2, ac2;
    size_t count = 0, pairs = 0;
    void clear() { count = pairs = 0; }
    // Room for a leg of n more pairs, and three lanes past them.
    void grow(size_t n) {
        if (pairAt.size() < count + n + 4)
            for (auto* v : {&pairAt, &candidateAt, &legAt}) v->resize(2 * (count + n) + 8);
        if (tMid.size() < pairs + n + 4)
            for (auto* v : {&tMid, &closest2, &ac2}) v->resize(2 * (pairs + n) + 8);
    }
};


#ifdef FP_SAFETY_PAIRS_AVX2
// The first pass: the candidates at from .. from + count of c against leg legIndex of the caller's table (a leg
// with a length, len2 > 0), the pairs it passes appended to kept.
__attribute__((target("avx2"))) void keepReaching4(const LegFields& leg, int legIndex, const CandidateArrays& c, size_t from, size_t count,
                                                   double margin, KeptPairs& kept);
// The second pass, on every kept pair (the legs by index into legs, the candidates by position in c), adding to
// out; then none is kept.
__attribute__((target("avx2"))) void addKept4(KeptPairs& kept, const CandidateArrays& c, const std::vector<LegFields>& legs, double margin,
                                              SafetyResult& out);
#endif

} // namespace fp
