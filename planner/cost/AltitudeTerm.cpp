#include "cost/AltitudeTerm.h"

#include "cost/VectorWidth.h"

#include <algorithm>
#include <cmath>
#ifdef FP_ALTITUDE_AVX2
#include <immintrin.h>
#endif

namespace fp {

double altitudeDeviationM(double h, const BandM& band) {
    if (h > band.maxM) return h - band.maxM;
    if (h >= band.minM) return 0.0;
    if (h > 0.0) return band.minM - h;
    return kGroundContactPenaltyM + (band.minM - h);
}

double longestLegInBandM(const Workspace& ws) {
    if (ws.terrainCurvaturePerM <= 0) return 0.0;
    const double width = ws.altitudeBandM.maxM - ws.altitudeBandM.minM;
    return std::sqrt(8.0 * 0.25 * width / ws.terrainCurvaturePerM);
}

double altitudeSampleSpacingM(const Workspace& ws) { return 0.5 * longestLegInBandM(ws); }

AltitudeResult AltitudeTerm::evaluate(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
#ifdef FP_ALTITUDE_AVX2
    if (grid_ && costUsesAvx2()) return evaluateGridAvx2(paths);
    if (hill_ && costUsesAvx2()) return evaluateHillAvx2(paths);
#endif
#ifdef __SSE2__
    if (grid_) return evaluateGrid(paths);
#else
    if (grid_) return evaluateWith(paths, [g = grid_](double e, double n) { return g->heightAt(e, n); });
#endif
    if (hill_) return evaluateWith(paths, [h = hill_](double e, double n) { return h->heightAt(e, n); });
    return evaluateWith(paths, [&t = terrain_](double e, double n) { return t.heightM(e, n); });
}

AltitudeResult AltitudeTerm::evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    return evaluateWith(paths, [&t = terrain_](double e, double n) { return t.heightM(e, n); });
}

inline AltitudeTerm::LegSamples AltitudeTerm::legSamplesOf(double planM, int inside, double step) const {
    const double strayM = curvaturePerM_ * std::pow(step * planM, 2) / 8.0;
    return {inside + 1, step, strayM, BandM{band_.minM + strayM, std::max(band_.minM + strayM, band_.maxM - strayM)}};
}

inline AltitudeTerm::LegSamples AltitudeTerm::legSamples(const Eigen::Vector3d& d) const {
    int inside = samplesPerLeg_;
    if (maxSpacingM_ > 0) inside = std::max(inside, int(std::ceil(d.head<2>().norm() / maxSpacingM_)) - 1);
    return legSamplesOf(d.head<2>().norm(), inside, 1.0 / double(inside + 1));
}

inline void AltitudeTerm::add(double h, const LegSamples& leg, AltitudeResult& out) const {
    const double dev = altitudeDeviationM(h, band_);
    out.cost += dev;
    if (h <= 0.0) {
        out.touchesGround = true;
        out.groundDepthM += -h + 1e-3;
    } else {
        out.outOfBandM += leg.strayM > 0 ? altitudeDeviationM(h, leg.narrowed) : dev;
    }
}

template <class Height>
AltitudeResult AltitudeTerm::evaluateWith(const std::vector<std::vector<Eigen::Vector3d>>& paths, Height&& height) const {
    AltitudeResult out;
    for (const auto& p : paths) {
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const Eigen::Vector3d& a = p[j];
            const Eigen::Vector3d d = p[j + 1] - a;
            const LegSamples leg = legSamples(d);
            for (int k = 1; k <= leg.count; ++k) {
                const Eigen::Vector3d q = a + (k * leg.step) * d;
                add(q.z() - height(q.x(), q.y()), leg, out);
            }
        }
    }
    return out;
}

#ifdef __SSE2__
namespace {
inline __m128d blend(__m128d mask, __m128d a, __m128d b) { return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b)); }
// altitudeDeviationM lane by lane: the same comparisons (NaN takes the same branches) and the same expressions.
inline __m128d deviation2(__m128d h, __m128d minM, __m128d maxM) {
    const __m128d below = _mm_sub_pd(minM, h);
    const __m128d low = blend(_mm_cmpngt_pd(h, _mm_setzero_pd()), _mm_add_pd(_mm_set1_pd(kGroundContactPenaltyM), below), below);
    return blend(_mm_cmpgt_pd(h, maxM), _mm_sub_pd(h, maxM), _mm_and_pd(_mm_cmpnge_pd(h, minM), low));
}
} // namespace

AltitudeResult AltitudeTerm::evaluateGrid(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    AltitudeResult out;
    const GridTerrain::Lanes g = grid_->lanes();
    const __m128d zero = _mm_setzero_pd(), bandMin = _mm_set1_pd(band_.minM), bandMax = _mm_set1_pd(band_.maxM);
    for (const auto& p : paths) {
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const Eigen::Vector3d& a = p[j];
            const Eigen::Vector3d d = p[j + 1] - a;
            const LegSamples leg = legSamples(d);
            // A sample adds nothing to any sum when it is above the ground and inside the band and the narrowed
            // band (x + 0 is x: the sums start at +0 and only grow): two such samples are skipped at once.
            const BandM& outer = leg.strayM > 0 ? leg.narrowed : band_;  // what outOfBandM measures against
            const __m128d lo = _mm_set1_pd(std::max(band_.minM, outer.minM)), hi = _mm_set1_pd(std::min(band_.maxM, outer.maxM));
            const __m128d outerMin = _mm_set1_pd(outer.minM), outerMax = _mm_set1_pd(outer.maxM);
            // Samples k and k + 1 in the two lanes: a + (k step) d as the reference computes it, component by
            // component; an odd last sample computes a lane past the leg and drops it.
            const __m128d ax = _mm_set1_pd(a.x()), ay = _mm_set1_pd(a.y()), az = _mm_set1_pd(a.z());
            const __m128d dx = _mm_set1_pd(d.x()), dy = _mm_set1_pd(d.y()), dz = _mm_set1_pd(d.z());
            const __m128d step = _mm_set1_pd(leg.step);
            __m128d kk = _mm_set_pd(2.0, 1.0);
            const __m128d two = _mm_set1_pd(2.0);
            for (int k = 1; k <= leg.count; k += 2, kk = _mm_add_pd(kk, two)) {
                const __m128d t = _mm_mul_pd(kk, step);
                const __m128d qx = _mm_add_pd(ax, _mm_mul_pd(t, dx)), qy = _mm_add_pd(ay, _mm_mul_pd(t, dy));
                const __m128d qz = _mm_add_pd(az, _mm_mul_pd(t, dz));
                const __m128d h = _mm_sub_pd(qz, GridTerrain::heightAt2(g, qx, qy));
                const __m128d quiet = _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(h, lo), _mm_cmple_pd(h, hi)), _mm_cmpgt_pd(h, zero));
                const bool both = k < leg.count;  // an odd count's last pair holds one sample
                const int lanes = both ? 3 : 1;
                if ((_mm_movemask_pd(quiet) & lanes) == lanes) continue;
                if (_mm_movemask_pd(_mm_cmple_pd(h, zero)) & lanes) {  // at or under the ground: the scalar sums
                    alignas(16) double hs[2];
                    _mm_store_pd(hs, h);
                    add(hs[0], leg, out);
                    if (both) add(hs[1], leg, out);
                    continue;
                }
                // Above the ground: the two sums in sample order.
                const __m128d dev = deviation2(h, bandMin, bandMax), off = deviation2(h, outerMin, outerMax);
                out.cost += _mm_cvtsd_f64(dev);
                if (both) out.cost += _mm_cvtsd_f64(_mm_unpackhi_pd(dev, dev));
                out.outOfBandM += _mm_cvtsd_f64(off);
                if (both) out.outOfBandM += _mm_cvtsd_f64(_mm_unpackhi_pd(off, off));
            }
        }
    }
    return out;
}
#endif

#ifdef FP_ALTITUDE_AVX2
namespace {
// GridTerrain::heightAt2 four lanes wide: the same clamps, cell arithmetic and interpolation, lane by lane.
__attribute__((target("avx2"))) inline __m256d heightAt4(const GridTerrain::Params& g, __m256d e, __m256d n) {
    const __m256d zero = _mm256_setzero_pd(), inv = _mm256_set1_pd(g.invSpacing);
    __m256d fx = _mm256_mul_pd(_mm256_sub_pd(e, _mm256_set1_pd(g.originEastM)), inv);
    __m256d fy = _mm256_mul_pd(_mm256_sub_pd(n, _mm256_set1_pd(g.originNorthM)), inv);
    fx = _mm256_min_pd(_mm256_max_pd(fx, zero), _mm256_set1_pd(g.maxX));
    fy = _mm256_min_pd(_mm256_max_pd(fy, zero), _mm256_set1_pd(g.maxY));
    const __m256d x0 = _mm256_min_pd(_mm256_cvtepi32_pd(_mm256_cvttpd_epi32(fx)), _mm256_set1_pd(g.lastCellX));
    const __m256d y0 = _mm256_min_pd(_mm256_cvtepi32_pd(_mm256_cvttpd_epi32(fy)), _mm256_set1_pd(g.lastCellY));
    const __m256d tx = _mm256_sub_pd(fx, x0), ty = _mm256_sub_pd(fy, y0);
    const __m128i at = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(y0, _mm256_set1_pd(g.cols)), x0));
    __m256d s0, s1, n0, n1;
    if (g.stepX == 1) {
        // A cell's two western and two eastern heights are neighbours in memory: a 16-byte load takes each pair
        // and two unpacks sort them into lanes. The same values as the gathers, which are slow on some CPUs
        // (several times these loads on AMD's first EPYCs).
        alignas(16) int cell[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(cell), at);
        const double* h = g.heights;
        const __m256d south02 = _mm256_set_m128d(_mm_loadu_pd(h + cell[2]), _mm_loadu_pd(h + cell[0]));
        const __m256d south13 = _mm256_set_m128d(_mm_loadu_pd(h + cell[3]), _mm_loadu_pd(h + cell[1]));
        h += g.stepY;
        const __m256d north02 = _mm256_set_m128d(_mm_loadu_pd(h + cell[2]), _mm_loadu_pd(h + cell[0]));
        const __m256d north13 = _mm256_set_m128d(_mm_loadu_pd(h + cell[3]), _mm_loadu_pd(h + cell[1]));
        s0 = _mm256_unpacklo_pd(south02, south13);
        s1 = _mm256_unpackhi_pd(south02, south13);
        n0 = _mm256_unpacklo_pd(north02, north13);
        n1 = _mm256_unpackhi_pd(north02, north13);
    } else {
        // A single column (stepX 0): the masked gathers (every lane on) only because GCC 12 warns about the plain
        // one's undefined source.
        const __m256d none = _mm256_setzero_pd(), all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
        s0 = _mm256_mask_i32gather_pd(none, g.heights, at, all, 8);
        s1 = _mm256_mask_i32gather_pd(none, g.heights + g.stepX, at, all, 8);
        n0 = _mm256_mask_i32gather_pd(none, g.heights + g.stepY, at, all, 8);
        n1 = _mm256_mask_i32gather_pd(none, g.heights + g.stepY + g.stepX, at, all, 8);
    }
    const __m256d south = _mm256_add_pd(s0, _mm256_mul_pd(_mm256_sub_pd(s1, s0), tx));
    const __m256d north = _mm256_add_pd(n0, _mm256_mul_pd(_mm256_sub_pd(n1, n0), tx));
    return _mm256_add_pd(south, _mm256_mul_pd(_mm256_sub_pd(north, south), ty));
}

// deviation2 four lanes wide.
__attribute__((target("avx2"))) inline __m256d deviation4(__m256d h, __m256d minM, __m256d maxM) {
    const __m256d below = _mm256_sub_pd(minM, h);
    const __m256d low = _mm256_blendv_pd(below, _mm256_add_pd(_mm256_set1_pd(kGroundContactPenaltyM), below),
                                         _mm256_cmp_pd(h, _mm256_setzero_pd(), _CMP_NGT_UQ));
    return _mm256_blendv_pd(_mm256_and_pd(_mm256_cmp_pd(h, minM, _CMP_NGE_UQ), low), _mm256_sub_pd(h, maxM),
                            _mm256_cmp_pd(h, maxM, _CMP_GT_OQ));
}
} // namespace

// The samples four at a time, their ground from heights4(e, n, valid) (valid: how many lanes are on the leg).
template <class Heights4>
__attribute__((target("avx2"), always_inline)) inline AltitudeResult AltitudeTerm::evaluateAvx2(const std::vector<std::vector<Eigen::Vector3d>>& paths,
                                                                         Heights4&& heights4) const {
    AltitudeResult out;
    const __m256d zero = _mm256_setzero_pd(), bandMin = _mm256_set1_pd(band_.minM), bandMax = _mm256_set1_pd(band_.maxM);
    // Every leg's plan-view length, inside sample count and step first, four legs at a time: the square root, the
    // division and ceil are correctly rounded lane by lane, so these are legSamples' values, without a square root
    // and two divisions in each leg's own chain (most legs here are one group of samples, and those were a sixth
    // of this loop's time). A leg whose count would not fit an int is left to legSamples (inside -1 marks it).
    thread_local std::vector<double> planM, steps;
    thread_local std::vector<int> insides;
    size_t legs = 0;
    for (const auto& p : paths) legs += p.empty() ? 0 : p.size() - 1;
    planM.resize(legs + 3);
    steps.resize(legs + 3);
    insides.resize(legs + 3);
    {
        size_t at = 0;
        for (const auto& p : paths)
            for (size_t j = 0; j + 1 < p.size(); ++j, ++at) {
                const double dx = p[j + 1].x() - p[j].x(), dy = p[j + 1].y() - p[j].y();
                planM[at] = dx * dx + dy * dy;  // squared here, the root below
            }
        for (size_t l = legs; l < legs + 3; ++l) planM[l] = 0.0;
        const __m256d spacing = _mm256_set1_pd(maxSpacingM_ > 0 ? maxSpacingM_ : 1.0), least = _mm256_set1_pd(double(samplesPerLeg_));
        const __m256d one = _mm256_set1_pd(1.0), fits = _mm256_set1_pd(double(1 << 30));
        for (size_t l = 0; l < legs; l += 4) {
            const __m256d len = _mm256_sqrt_pd(_mm256_loadu_pd(planM.data() + l));
            _mm256_storeu_pd(planM.data() + l, len);
            __m256d inside = least;
            int bad = 0;
            if (maxSpacingM_ > 0) {
                const __m256d q = _mm256_round_pd(_mm256_div_pd(len, spacing), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC);
                bad = _mm256_movemask_pd(_mm256_cmp_pd(q, fits, _CMP_NLT_UQ));  // NaN or too long for an int
                inside = _mm256_max_pd(inside, _mm256_sub_pd(q, one));       // int(q) - 1 exactly, where q fits
            }
            _mm256_storeu_pd(steps.data() + l, _mm256_div_pd(one, _mm256_add_pd(inside, one)));
            const __m128i insideI = _mm256_cvttpd_epi32(inside);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(insides.data() + l), insideI);
            for (int b = 0; b < 4; ++b)
                if (bad & (1 << b)) insides[l + size_t(b)] = -1;
        }
    }
    size_t at = 0;
    for (const auto& p : paths) {
        for (size_t j = 0; j + 1 < p.size(); ++j, ++at) {
            const Eigen::Vector3d& a = p[j];
            const Eigen::Vector3d d = p[j + 1] - a;
            const LegSamples leg = insides[at] >= 0 ? legSamplesOf(planM[at], insides[at], steps[at]) : legSamples(d);
            const BandM& outer = leg.strayM > 0 ? leg.narrowed : band_;
            const __m256d lo = _mm256_set1_pd(std::max(band_.minM, outer.minM)), hi = _mm256_set1_pd(std::min(band_.maxM, outer.maxM));
            const __m256d outerMin = _mm256_set1_pd(outer.minM), outerMax = _mm256_set1_pd(outer.maxM);
            const __m256d ax = _mm256_set1_pd(a.x()), ay = _mm256_set1_pd(a.y()), az = _mm256_set1_pd(a.z());
            const __m256d dx = _mm256_set1_pd(d.x()), dy = _mm256_set1_pd(d.y()), dz = _mm256_set1_pd(d.z());
            const __m256d step = _mm256_set1_pd(leg.step);
            // Samples k .. k + valid - 1 (valid 4 but in the last group): a literal 4 for the full groups lets the
            // compiler drop the lane masks' arithmetic and unroll the sums.
            auto group = [&](int k, int valid) __attribute__((target("avx2"), always_inline)) {
                const __m256d kk = _mm256_add_pd(_mm256_set1_pd(double(k)), _mm256_set_pd(3.0, 2.0, 1.0, 0.0));
                const __m256d t = _mm256_mul_pd(kk, step);
                const __m256d qx = _mm256_add_pd(ax, _mm256_mul_pd(t, dx)), qy = _mm256_add_pd(ay, _mm256_mul_pd(t, dy));
                const __m256d qz = _mm256_add_pd(az, _mm256_mul_pd(t, dz));
                const __m256d h = _mm256_sub_pd(qz, heights4(qx, qy, valid));
                const int lanes = (1 << valid) - 1;
                const __m256d quiet = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(h, lo, _CMP_GE_OQ), _mm256_cmp_pd(h, hi, _CMP_LE_OQ)),
                                                    _mm256_cmp_pd(h, zero, _CMP_GT_OQ));
                if ((_mm256_movemask_pd(quiet) & lanes) == lanes) return;
                alignas(32) double hs[4];
                _mm256_store_pd(hs, h);
                if (_mm256_movemask_pd(_mm256_cmp_pd(h, zero, _CMP_LE_OQ)) & lanes) {
                    for (int l = 0; l < valid; ++l) add(hs[l], leg, out);
                    return;
                }
                alignas(32) double dev[4], off[4];
                _mm256_store_pd(dev, deviation4(h, bandMin, bandMax));
                _mm256_store_pd(off, deviation4(h, outerMin, outerMax));
                for (int l = 0; l < valid; ++l) out.cost += dev[l];
                for (int l = 0; l < valid; ++l) out.outOfBandM += off[l];
            };
            int k = 1;
            for (; k + 3 <= leg.count; k += 4) group(k, 4);
            if (k <= leg.count) group(k, leg.count - k + 1);
        }
    }
    return out;
}

__attribute__((target("avx2"))) AltitudeResult AltitudeTerm::evaluateGridAvx2(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    const GridTerrain::Params g = grid_->params();
    return evaluateAvx2(paths, [&g](__m256d e, __m256d n, int) __attribute__((target("avx2"), always_inline)) { return heightAt4(g, e, n); });
}

// SlopeHillTerrain::heightAt four lanes wide, the same expressions in the same order; glibc's exp lane by lane (a
// vector exp would round some results differently, and so move the plans), only for the lanes on the leg.
__attribute__((target("avx2"))) AltitudeResult AltitudeTerm::evaluateHillAvx2(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    const SlopeHillParams& h = hill_->params();
    const __m256d base = _mm256_set1_pd(h.baseM), slopeE = _mm256_set1_pd(h.slopeEast), slopeN = _mm256_set1_pd(h.slopeNorth);
    const __m256d hillM = _mm256_set1_pd(h.hillM), hillE = _mm256_set1_pd(h.hillEastM), hillN = _mm256_set1_pd(h.hillNorthM);
    const __m256d inv = _mm256_set1_pd(hill_->invTwoSigma2()), sign = _mm256_set1_pd(-0.0), one = _mm256_set1_pd(1.0);
    // -(de^2 + dn^2) / (2 sigma^2), exp's argument (the negation flips the sign bit, as the scalar unary minus),
    // and the height given exp of it.
    auto expArg = [&](__m256d e, __m256d n) __attribute__((target("avx2"), always_inline)) {
        const __m256d de = _mm256_sub_pd(e, hillE), dn = _mm256_sub_pd(n, hillN);
        return _mm256_mul_pd(_mm256_xor_pd(_mm256_add_pd(_mm256_mul_pd(de, de), _mm256_mul_pd(dn, dn)), sign), inv);
    };
    auto height = [&](__m256d e, __m256d n, __m256d expOfArg) __attribute__((target("avx2"), always_inline)) {
        return _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(base, _mm256_mul_pd(slopeE, e)), _mm256_mul_pd(slopeN, n)), _mm256_mul_pd(hillM, expOfArg));
    };
    // No hill (a plain slope, as the generated blocks): hill * exp(x) is hill * 1 whatever x in [0, 1] exp gives
    // (a zero of hill's sign), and NaN where x is NaN; so no exp is taken.
    if (h.hillM == 0.0)
        return evaluateAvx2(paths, [&](__m256d e, __m256d n, int) __attribute__((target("avx2"), always_inline)) {
            const __m256d arg = expArg(e, n);
            return height(e, n, _mm256_blendv_pd(one, arg, _mm256_cmp_pd(arg, arg, _CMP_UNORD_Q)));
        });
    return evaluateAvx2(paths, [&](__m256d e, __m256d n, int valid) __attribute__((target("avx2"), always_inline)) {
        alignas(32) double x[4];
        _mm256_store_pd(x, expArg(e, n));
        // The results in four scalars put together in registers: four 8-byte stores read back as one 32-byte
        // load cannot be forwarded, and that stall was a sixth of this term's time on the farm.
        const double x0 = std::exp(x[0]), x1 = valid > 1 ? std::exp(x[1]) : 0.0;
        const double x2 = valid > 2 ? std::exp(x[2]) : 0.0, x3 = valid > 3 ? std::exp(x[3]) : 0.0;
        return height(e, n, _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_unpacklo_pd(_mm_set_sd(x0), _mm_set_sd(x1))),
                                                 _mm_unpacklo_pd(_mm_set_sd(x2), _mm_set_sd(x3)), 1));
    });
}
#endif

} // namespace fp
