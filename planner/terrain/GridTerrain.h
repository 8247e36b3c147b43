#pragma once

#include "terrain/Terrain.h"

#include <typeinfo>
#include <vector>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace fp {

// A regular grid of heights sampled bilinearly; outside the grid the nearest edge value holds, so a path that
// strays beyond a DEM's extent still sees plausible ground rather than zero. Row 0 is the southern row.
struct HeightGrid {
    double originEastM = 0.0;   // east of column 0
    double originNorthM = 0.0;  // north of row 0
    double spacingM = 1.0;
    int cols = 0;
    int rows = 0;
    std::vector<double> heightsM;  // rows * cols, row-major from the south
};

class GridTerrain final : public Terrain {
public:
    explicit GridTerrain(HeightGrid grid);
    double heightM(double eastM, double northM) const override { return heightAt(eastM, northM); }
    // The same, inline (no virtual call): the cost's altitude samples and the formation's waypoints use it.
    inline double heightAt(double eastM, double northM) const;
    // heightAt at each point, two at a time where SSE2 is (heightAt2: the same heights bit for bit).
    void heightsAt(const double* eastM, const double* northM, double* heightsM, size_t count) const override;
#ifdef __SSE2__
    // Two lookups at once (lane by lane the same operations as heightAt, so the same heights bit for bit), with
    // the grid's constants broadcast once by lanes() and kept in registers by the caller's loop.
    struct Lanes {
        __m128d originE, originN, invSpacing, maxX, maxY, lastCellX, lastCellY, cols;
        const double* heights;
        int stepX, stepY;
    };
    Lanes lanes() const;
    static inline __m128d heightAt2(const Lanes& g, __m128d eastM, __m128d northM);
#endif
    // The lookup's constants, for vector kernels elsewhere (the altitude term's four-lane one).
    struct Params {
        double originEastM, originNorthM, invSpacing, maxX, maxY, lastCellX, lastCellY, cols;
        const double* heights;
        int stepX, stepY;
    };
    Params params() const {
        return {g_.originEastM, g_.originNorthM, invSpacing_, maxX_, maxY_, double(lastCellX_), double(lastCellY_), double(g_.cols),
                g_.heightsM.data(), stepX_, stepY_};
    }
    std::string describe() const override;
    const HeightGrid& grid() const { return g_; }

private:
    HeightGrid g_;
    double invSpacing_ = 1.0, maxX_ = 0.0, maxY_ = 0.0;
    int lastCellX_ = 0, lastCellY_ = 0, stepX_ = 0, stepY_ = 0;
};

// The terrain as a grid when it is one (a cheap type check: GridTerrain is final), else null.
inline const GridTerrain* asGridTerrain(const Terrain& t) {
    return typeid(t) == typeid(GridTerrain) ? static_cast<const GridTerrain*>(&t) : nullptr;
}

inline double GridTerrain::heightAt(double e, double n) const {
    // Hot: called for every altitude sample of every evaluation. Multiply by the inverse spacing and keep the
    // cell index inside the grid so the four neighbours always exist. Written so a NaN position lands on cell 0
    // (every comparison with NaN is false) instead of reaching the float-to-int conversion, which is undefined.
    double fx = (e - g_.originEastM) * invSpacing_, fy = (n - g_.originNorthM) * invSpacing_;
    fx = fx > 0 ? (fx < maxX_ ? fx : maxX_) : 0;
    fy = fy > 0 ? (fy < maxY_ ? fy : maxY_) : 0;
    int x0 = int(fx), y0 = int(fy);
    if (x0 > lastCellX_) x0 = lastCellX_;
    if (y0 > lastCellY_) y0 = lastCellY_;
    const double tx = fx - x0, ty = fy - y0;
    const double* row0 = g_.heightsM.data() + size_t(y0) * size_t(g_.cols) + size_t(x0);
    const double* row1 = row0 + stepY_;
    const double south = row0[0] + (row0[stepX_] - row0[0]) * tx;
    const double north = row1[0] + (row1[stepX_] - row1[0]) * tx;
    return south + (north - south) * ty;
}

#ifdef __SSE2__
inline GridTerrain::Lanes GridTerrain::lanes() const {
    return {_mm_set1_pd(g_.originEastM), _mm_set1_pd(g_.originNorthM), _mm_set1_pd(invSpacing_), _mm_set1_pd(maxX_),
            _mm_set1_pd(maxY_), _mm_set1_pd(double(lastCellX_)), _mm_set1_pd(double(lastCellY_)), _mm_set1_pd(double(g_.cols)),
            g_.heightsM.data(), stepX_, stepY_};
}

inline __m128d GridTerrain::heightAt2(const Lanes& g, __m128d e, __m128d n) {
    // maxpd(x, 0) is x > 0 ? x : 0 (0 for NaN) and minpd(x, m) is x < m ? x : m: heightAt's clamps.
    const __m128d zero = _mm_setzero_pd();
    __m128d fx = _mm_mul_pd(_mm_sub_pd(e, g.originE), g.invSpacing);
    __m128d fy = _mm_mul_pd(_mm_sub_pd(n, g.originN), g.invSpacing);
    fx = _mm_min_pd(_mm_max_pd(fx, zero), g.maxX);
    fy = _mm_min_pd(_mm_max_pd(fy, zero), g.maxY);
    // The cells as doubles (small integers, exact), clamped to the last cell, and the offsets into the heights.
    const __m128d x0 = _mm_min_pd(_mm_cvtepi32_pd(_mm_cvttpd_epi32(fx)), g.lastCellX);
    const __m128d y0 = _mm_min_pd(_mm_cvtepi32_pd(_mm_cvttpd_epi32(fy)), g.lastCellY);
    const __m128d tx = _mm_sub_pd(fx, x0), ty = _mm_sub_pd(fy, y0);
    const __m128i at = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(y0, g.cols), x0));
    const double* a = g.heights + _mm_cvtsi128_si32(at);
    const double* b = g.heights + _mm_cvtsi128_si32(_mm_shuffle_epi32(at, 1));
    const __m128d s0 = _mm_set_pd(b[0], a[0]), s1 = _mm_set_pd(b[g.stepX], a[g.stepX]);
    const __m128d n0 = _mm_set_pd(b[g.stepY], a[g.stepY]), n1 = _mm_set_pd(b[g.stepY + g.stepX], a[g.stepY + g.stepX]);
    const __m128d south = _mm_add_pd(s0, _mm_mul_pd(_mm_sub_pd(s1, s0), tx));
    const __m128d north = _mm_add_pd(n0, _mm_mul_pd(_mm_sub_pd(n1, n0), tx));
    return _mm_add_pd(south, _mm_mul_pd(_mm_sub_pd(north, south), ty));
}
#endif

} // namespace fp
