#pragma once

#include <QColor>

namespace fp {

// The map's colours, shared by its layers.
inline const QColor kMapBox(255, 220, 40), kMapProblem(230, 30, 30), kMapTree(40, 160, 60), kMapOther(150, 150, 160),
    kMapSelected(60, 170, 255);

} // namespace fp
