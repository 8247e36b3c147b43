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

void GridTerrain::heightsAt(const double* e, const double* n, double* h, size_t count) const {
    size_t k = 0;
#ifdef __SSE2__
    const Lanes g = lanes();
    for (; k + 2 <= count; k += 2) _mm_storeu_pd(h + k, heightAt2(g, _mm_loadu_pd(e + k), _mm_loadu_pd(n + k)));
#endif
    for (; k < count; ++k) h[k] = heightAt(e[k], n[k]);
}

std::string GridTerrain::describe() const {
    std::ostringstream s;
    s << "grid " << g_.cols << " x " << g_.rows << " at " << g_.spacingM << " m";
    return s.str();
}

} // namespace fp
