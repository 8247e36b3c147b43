#pragma once

namespace fp {

// A WGS 84 position in degrees. Heights live elsewhere (terrain datum), so this is 2D on purpose.
struct GeoPoint {
    double latDeg = 0.0;
    double lonDeg = 0.0;
};

// A mission's places (take-off, landing, the box's corners) start at 0, 0, which means "not set yet": nobody
// flies an orchard at the intersection of the equator and the prime meridian.
inline bool isUnsetPlace(const GeoPoint& g) { return g.latDeg == 0.0 && g.lonDeg == 0.0; }

} // namespace fp
