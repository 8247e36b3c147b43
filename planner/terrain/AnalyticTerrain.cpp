#include "terrain/AnalyticTerrain.h"

#include <cmath>
#include <sstream>

namespace fp {

SlopeHillTerrain::SlopeHillTerrain(const SlopeHillParams& p) : p_(p), invTwoSigma2_(1.0 / (2.0 * p.hillSigmaM * p.hillSigmaM)) {}

std::string SlopeHillTerrain::describe() const {
    std::ostringstream s;
    s << "slope+hill (slope east " << p_.slopeEast << ", north " << p_.slopeNorth << ", hill " << p_.hillM << " m at "
      << p_.hillEastM << " E, " << p_.hillNorthM << " N, sigma " << p_.hillSigmaM << " m)";
    return s.str();
}

} // namespace fp
