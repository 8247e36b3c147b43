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

std::string GridTerrain::describe() const {
    std::ostringstream s;
    s << "grid " << g_.cols << " x " << g_.rows << " at " << g_.spacingM << " m";
    return s.str();
}

} // namespace fp
