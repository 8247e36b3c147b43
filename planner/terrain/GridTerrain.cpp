#include "terrain/GridTerrain.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fp {

GridTerrain::GridTerrain(HeightGrid grid) : g_(std::move(grid)) {
    if (g_.cols < 1 || g_.rows < 1 || g_.spacingM <= 0.0 ||
        g_.heightsM.size() != static_cast<size_t>(g_.cols) * static_cast<size_t>(g_.rows))
        throw std::invalid_argument("height grid: cols * rows must match the number of heights and spacing must be > 0");
    invSpacing_ = 1.0 / g_.spacingM;
    maxX_ = double(g_.cols - 1);
    maxY_ = double(g_.rows - 1);
    lastCellX_ = std::max(g_.cols - 2, 0);
    lastCellY_ = std::max(g_.rows - 2, 0);
    stepX_ = g_.cols > 1 ? 1 : 0;
    stepY_ = g_.rows > 1 ? g_.cols : 0;
}

double GridTerrain::heightM(double e, double n) const {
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

std::string GridTerrain::describe() const {
    std::ostringstream s;
    s << "grid " << g_.cols << " x " << g_.rows << " at " << g_.spacingM << " m";
    return s.str();
}

} // namespace fp
