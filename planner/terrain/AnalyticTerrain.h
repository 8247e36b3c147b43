#pragma once

#include "terrain/Terrain.h"

#include <cmath>
#include <typeinfo>

namespace fp {

// The scene files' "slope+hill" ground:
// T(e, n) = base + slope_east e + slope_north n + hill exp(-((e - hill_e)^2 + (n - hill_n)^2) / (2 sigma^2)).
struct SlopeHillParams {
    double baseM = 0.0;
    double slopeEast = 0.0;
    double slopeNorth = 0.0;
    double hillM = 0.0;
    double hillEastM = 0.0;
    double hillNorthM = 0.0;
    double hillSigmaM = 1.0;
};

class SlopeHillTerrain final : public Terrain {
public:
    explicit SlopeHillTerrain(const SlopeHillParams& p);
    double heightM(double eastM, double northM) const override { return heightAt(eastM, northM); }
    // The same, inline (no virtual call): the altitude term's samples use it.
    double heightAt(double e, double n) const {
        const double de = e - p_.hillEastM, dn = n - p_.hillNorthM;
        return p_.baseM + p_.slopeEast * e + p_.slopeNorth * n + p_.hillM * std::exp(-(de * de + dn * dn) * invTwoSigma2_);
    }
    std::string describe() const override;
    const SlopeHillParams& params() const { return p_; }
    // 1 / (2 sigma^2), as heightAt multiplies by it (the altitude term's four-lane copy of heightAt).
    double invTwoSigma2() const { return invTwoSigma2_; }

private:
    SlopeHillParams p_;
    double invTwoSigma2_;
};

// The terrain as a slope+hill when it is one (SlopeHillTerrain is final), else null.
inline const SlopeHillTerrain* asSlopeHillTerrain(const Terrain& t) {
    return typeid(t) == typeid(SlopeHillTerrain) ? static_cast<const SlopeHillTerrain*>(&t) : nullptr;
}

} // namespace fp
