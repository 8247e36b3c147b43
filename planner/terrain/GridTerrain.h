#pragma once

#include "terrain/Terrain.h"

#include <typeinfo>
#include <vector>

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

} // namespace fp
