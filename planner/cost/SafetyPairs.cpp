#include "cost/SafetyPairs.h"

#ifdef FP_SAFETY_PAIRS_AVX2
#include <immintrin.h>

namespace fp {

namespace {

// std::clamp(v, 0, 1) lane by lane: v < 0 ? 0 : (1 < v ? 1 : v), so NaN and -0 come out as the scalar's.
__attribute__((target("avx2"), always_inline)) inline __m256d clamp01(__m256d v) {
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    return _mm256_blendv_pd(_mm256_blendv_pd(v, one, _mm256_cmp_pd(one, v, _CMP_LT_OQ)), zero, _mm256_cmp_pd(v, zero, _CMP_LT_OQ));
}

alignas(16) constexpr int kLanesOf[16][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0},
                                             {1, 2, 0, 0}, {0, 1, 2, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
                                             {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};

// Writes first + each lane set in mask (ascending) at out, four ints whatever the mask; returns how many count.
__attribute__((target("avx2"), always_inline)) inline int storeLanes(int* out, int first, int mask) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                     _mm_add_epi32(_mm_set1_epi32(first), _mm_load_si128(reinterpret_cast<const __m128i*>(kLanesOf[mask]))));
    return __builtin_popcount(unsigned(mask));
}

// The four values of v at the positions at[0 .. 3] (AMD's first EPYCs gather slower than four loads).
__attribute__((target("avx2"), always_inline)) inline __m256d gather(const std::vector<double>& v, const int* at) {
    return _mm256_set_pd(v[size_t(at[3])], v[size_t(at[2])], v[size_t(at[1])], v[size_t(at[0])]);
}
template <double LegFields::*field>
__attribute__((target("avx2"), always_inline)) inline __m256d gatherLeg(const std::vector<LegFields>& legs, const int* at) {
    return _mm256_set_pd(legs[size_t(at[3])].*field, legs[size_t(at[2])].*field, legs[size_t(at[1])].*field, legs[size_t(at[0])].*field);
}

} // namespace

__attribute__((target("avx2"))) void keepReaching4(const LegFields& leg, int legIndex, const CandidateArrays& c, size_t from, size_t count,
                                                   double margin, KeptPairs& kept) {
    kept.grow(count);
    const __m256d ax = _mm256_set1_pd(leg.ax), ay = _mm256_set1_pd(leg.ay), abx = _mm256_set1_pd(leg.abx), aby = _mm256_set1_pd(leg.aby);
    const __m256d len2 = _mm256_set1_pd(leg.len2), inflation = _mm256_set1_pd(leg.safeR + margin), slack = _mm256_set1_pd(1.0 + 1e-12);
    const __m128i legs = _mm_set1_epi32(legIndex);
    for (size_t k = 0; k < count; k += 4) {
        const size_t left = count - k;
        const int lanes = left >= 4 ? 15 : (1 << left) - 1;
        const size_t at = from + k, pair = kept.pairs + k;
        const __m256d ce = _mm256_loadu_pd(c.e.data() + at), cn = _mm256_loadu_pd(c.n.data() + at);
        const __m256d acx = _mm256_sub_pd(ce, ax), acy = _mm256_sub_pd(cn, ay);
        const __m256d tMid = _mm256_div_pd(_mm256_add_pd(_mm256_mul_pd(acx, abx), _mm256_mul_pd(acy, aby)), len2);
        const __m256d tClosest = clamp01(tMid);
        const __m256d ex = _mm256_sub_pd(_mm256_add_pd(ax, _mm256_mul_pd(tClosest, abx)), ce);
        const __m256d ey = _mm256_sub_pd(_mm256_add_pd(ay, _mm256_mul_pd(tClosest, aby)), cn);
        const __m256d closest2 = _mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey));
        const __m256d r = _mm256_add_pd(_mm256_loadu_pd(c.radius.data() + at), inflation);
        const int live = _mm256_movemask_pd(_mm256_cmp_pd(closest2, _mm256_mul_pd(_mm256_mul_pd(r, r), slack), _CMP_NGE_UQ)) & lanes;
        if (!live) continue;  // outside the grown circle
        _mm256_storeu_pd(kept.tMid.data() + pair, tMid);
        _mm256_storeu_pd(kept.closest2.data() + pair, closest2);
        _mm256_storeu_pd(kept.ac2.data() + pair, _mm256_add_pd(_mm256_mul_pd(acx, acx), _mm256_mul_pd(acy, acy)));
        storeLanes(kept.pairAt.data() + kept.count, int(pair), live);
        storeLanes(kept.candidateAt.data() + kept.count, int(at), live);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(kept.legAt.data() + kept.count), legs);
        kept.count += size_t(__builtin_popcount(unsigned(live)));
    }
    kept.pairs += count;
}

__attribute__((target("avx2"))) void addKept4(KeptPairs& kept, const CandidateArrays& c, const std::vector<LegFields>& legs, double margin,
                                              SafetyResult& out) {
    const size_t n = kept.count;
    if (n == 0) {
        kept.clear();
        return;
    }
    for (size_t g = n; g < n + 4; ++g) {  // a valid pair for the idle lanes
        kept.pairAt[g] = kept.pairAt[0];
        kept.candidateAt[g] = kept.candidateAt[0];
        kept.legAt[g] = kept.legAt[0];
    }
    const __m256d zero = _mm256_setzero_pd(), vMargin = _mm256_set1_pd(margin);
    for (size_t g = 0; g < n; g += 4) {
        const int *pair = kept.pairAt.data() + g, *cand = kept.candidateAt.data() + g, *leg = kept.legAt.data() + g;
        const size_t left = n - g;
        int live = left >= 4 ? 15 : (1 << left) - 1;
        const __m256d safeR = gatherLeg<&LegFields::safeR>(legs, leg), radius = gather(c.radius, cand);
        const __m256d inflation = _mm256_add_pd(safeR, vMargin);
        const __m256d r = _mm256_add_pd(radius, inflation), r2 = _mm256_mul_pd(r, r);
        const __m256d closest = _mm256_sqrt_pd(gather(kept.closest2, pair));
        live &= _mm256_movemask_pd(_mm256_cmp_pd(closest, r, _CMP_NGE_UQ));
        if (!live) continue;
        const __m256d tMid = gather(kept.tMid, pair), len2 = gatherLeg<&LegFields::len2>(legs, leg), len = gatherLeg<&LegFields::len>(legs, leg);
        const __m256d az = gatherLeg<&LegFields::az>(legs, leg), dz = gatherLeg<&LegFields::dz>(legs, leg), top = gather(c.top, cand);
        const __m256d perp2 = _mm256_max_pd(_mm256_sub_pd(gather(kept.ac2, pair), _mm256_mul_pd(_mm256_mul_pd(tMid, tMid), len2)), zero);
        const __m256d halfChord = _mm256_div_pd(_mm256_sqrt_pd(_mm256_max_pd(_mm256_sub_pd(r2, perp2), zero)), len);
        const __m256d tEnter = clamp01(_mm256_sub_pd(tMid, halfChord)), tExit = clamp01(_mm256_add_pd(tMid, halfChord));
        const __m256d l = _mm256_mul_pd(_mm256_sub_pd(tExit, tEnter), len);
        const __m256d lowest = _mm256_min_pd(_mm256_add_pd(az, _mm256_mul_pd(tExit, dz)), _mm256_add_pd(az, _mm256_mul_pd(tEnter, dz)));
        live &= _mm256_movemask_pd(_mm256_cmp_pd(lowest, _mm256_add_pd(top, inflation), _CMP_NGE_UQ));
        const __m256d rl = _mm256_mul_pd(r, l);
        const __m256d cost = _mm256_blendv_pd(_mm256_div_pd(rl, closest), rl, _mm256_cmp_pd(closest, l, _CMP_LE_OQ));
        live &= _mm256_movemask_pd(_mm256_cmp_pd(cost, zero, _CMP_NLE_UQ));
        if (!live) continue;
        alignas(32) double add[4], violation[4];
        _mm256_store_pd(add, _mm256_mul_pd(gather(c.danger, cand), cost));
        const __m256d rs = _mm256_add_pd(radius, safeR);
        int inside = _mm256_movemask_pd(_mm256_cmp_pd(closest, rs, _CMP_NGE_UQ)) & live;
        if (inside) {
            const __m256d halfChordS = _mm256_div_pd(_mm256_sqrt_pd(_mm256_max_pd(_mm256_sub_pd(_mm256_mul_pd(rs, rs), perp2), zero)), len);
            const __m256d sEnter = clamp01(_mm256_sub_pd(tMid, halfChordS)), sExit = clamp01(_mm256_add_pd(tMid, halfChordS));
            const __m256d lowestS = _mm256_min_pd(_mm256_add_pd(az, _mm256_mul_pd(sExit, dz)), _mm256_add_pd(az, _mm256_mul_pd(sEnter, dz)));
            inside &= _mm256_movemask_pd(_mm256_cmp_pd(lowestS, _mm256_add_pd(top, safeR), _CMP_LT_OQ));
            _mm256_store_pd(violation, _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(sExit, sEnter), len), _mm256_sub_pd(rs, closest)));
        }
        for (int b = 0; b < 4; ++b) {
            if (!(live & (1 << b))) continue;
            out.cost += add[b];
            if (inside & (1 << b)) {
                out.penetrates = true;
                out.violationM += violation[b];
            }
        }
    }
    kept.clear();
}

} // namespace fp

#endif
