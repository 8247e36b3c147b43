#pragma once

#include <QColor>

#include <cstddef>

namespace fp {

// One colour per drone, the same in every view: bright ones over imagery and the 3D view's dark sky, deeper
// ones of the same hue on the white of the profile charts.
inline QColor droneColour(size_t drone) {
    static const QColor colours[] = {QColor(255, 90, 60), QColor(60, 140, 255), QColor(255, 210, 40), QColor(190, 90, 255), QColor(60, 220, 200)};
    return colours[drone % 5];
}
inline QColor droneColourOnLight(size_t drone) {
    static const QColor colours[] = {QColor(220, 70, 50), QColor(50, 120, 230), QColor(220, 170, 20), QColor(150, 70, 220), QColor(40, 180, 160)};
    return colours[drone % 5];
}

} // namespace fp
