#pragma once

#include "io/TextFormat.h"

#include <cstddef>
#include <string>

namespace fp {

// The heights ground has on Earth, metres: the Dead Sea shore to above Everest. Every terrain a mission gives is
// held within them over its box (docs/mission-format.md), so no altitude written from it leaves a reader's range.
inline constexpr double kMinGroundM = -500.0, kMaxGroundM = 9000.0;

// Ground height T(e, n) in metres above the mission's vertical datum, at east/north metres in the local frame.
// Implementations are immutable after construction, so one instance is shared by every evaluation thread.
class Terrain {
public:
    virtual ~Terrain() = default;
    virtual double heightM(double eastM, double northM) const = 0;
    // heightM at count points (eastM[k], northM[k]) into heightsM[k]: a path's waypoints at once (a grid two at a
    // time, the same heights).
    virtual void heightsAt(const double* eastM, const double* northM, double* heightsM, size_t count) const {
        for (size_t k = 0; k < count; ++k) heightsM[k] = heightM(eastM[k], northM[k]);
    }
    virtual std::string describe() const = 0;
};

class FlatTerrain final : public Terrain {
public:
    explicit FlatTerrain(double elevationM = 0.0) : elevationM_(elevationM) {}
    double heightM(double, double) const override { return elevationM_; }
    std::string describe() const override { return "flat at " + decimalText(elevationM_) + " m"; }
    double elevationM() const { return elevationM_; }

private:
    double elevationM_;
};

} // namespace fp
