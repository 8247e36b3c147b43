#include "cost/AltitudeTerm.h"

#include <algorithm>
#include <cmath>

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
#ifdef __SSE2__
    if (grid_) return evaluateGrid(paths);
#else
    if (grid_) return evaluateWith(paths, [g = grid_](double e, double n) { return g->heightAt(e, n); });
#endif
    return evaluateWith(paths, [&t = terrain_](double e, double n) { return t.heightM(e, n); });
}

AltitudeResult AltitudeTerm::evaluateReference(const std::vector<std::vector<Eigen::Vector3d>>& paths) const {
    return evaluateWith(paths, [&t = terrain_](double e, double n) { return t.heightM(e, n); });
}

inline AltitudeTerm::LegSamples AltitudeTerm::legSamples(const Eigen::Vector3d& d) const {
    int inside = samplesPerLeg_;
    if (maxSpacingM_ > 0) inside = std::max(inside, int(std::ceil(d.head<2>().norm() / maxSpacingM_)) - 1);
    const double step = 1.0 / double(inside + 1);
    const double strayM = curvaturePerM_ * std::pow(step * d.head<2>().norm(), 2) / 8.0;
    return {inside + 1, step, strayM, BandM{band_.minM + strayM, std::max(band_.minM + strayM, band_.maxM - strayM)}};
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

} // namespace fp
