#include "flight/FlightMetrics.h"

#include <algorithm>
#include <cmath>

namespace fp {

FlightMetrics measureFlight(const std::vector<DroneTrajectory>& flights, const std::vector<DroneSpec>& drones,
                            const MeasureOptions& opt) {
    FlightMetrics r;
    const size_t n = flights.size();
    if (n == 0) return r;
    r.allAirborneToS = 1e18;
    for (const auto& f : flights) {
        r.drones.push_back(f.name);
        r.flightTimeS.push_back(f.touchdownS);
        r.missionTimeS = std::max(r.missionTimeS, f.touchdownS);
        r.allAirborneToS = std::min(r.allAirborneToS, f.touchdownS);
    }
    struct Pair { size_t a, b; double nominalM, requiredM; std::string name; };
    std::vector<Pair> pairs;
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
            const bool specs = a < drones.size() && b < drones.size();
            const double nominal = specs ? (drones[a].offsetM - drones[b].offsetM).head<2>().norm() : 0.0;
            const double required = specs ? drones[a].safeRadiusM + drones[b].safeRadiusM + opt.separationMarginM : opt.separationMarginM;
            pairs.push_back({a, b, nominal, required, flights[a].name + "-" + flights[b].name});
        }
    const double step = opt.stepS > 0 ? opt.stepS : 0.05;
    const long samples = long(std::ceil(r.missionTimeS / step));
    std::vector<Eigen::Vector3d> at(n);
    for (long s = 0; s <= samples; ++s) {
        const double t = std::min(r.missionTimeS, s * step);
        for (size_t i = 0; i < n; ++i) at[i] = flights[i].positionAt(t);
        FlightSample row;
        row.timeS = t;
        row.leastSeparationM = 1e9;
        const bool allAirborne = t > 0 && t < r.allAirborneToS;
        for (const Pair& p : pairs) {
            const Eigen::Vector3d d = at[p.a] - at[p.b];
            const double dist = d.norm();
            if (dist < row.leastSeparationM) row.leastSeparationM = dist;
            if (dist < r.minSeparationM) {
                r.minSeparationM = dist;
                r.minSeparationAtS = t;
                r.separationPair = p.name;
                r.separationRequiredM = p.requiredM;
                r.separationNominalM = p.nominalM;
            }
            r.worstSeparationDeficitM = std::max(r.worstSeparationDeficitM, p.requiredM - dist);
            if (p.a < drones.size() && p.b < drones.size()) {
                const double err = std::abs(d.head<2>().norm() - p.nominalM);
                row.formationErrorM = std::max(row.formationErrorM, err);
                if (allAirborne && err > r.maxFormationErrorM) {
                    r.maxFormationErrorM = err;
                    r.maxFormationErrorAtS = t;
                    r.formationErrorPair = p.name;
                }
            }
        }
        if (opt.keepSeries) {
            row.positionsM = at;
            r.series.push_back(std::move(row));
        }
    }
    if (r.allAirborneToS > 1e17) r.allAirborneToS = 0;
    const size_t wps = flights[0].waypointTimesS.size();
    bool same = true;
    for (const auto& f : flights) same = same && f.waypointTimesS.size() == wps;
    if (same)
        for (size_t k = 0; k < wps; ++k) {
            double lo = 1e18, hi = -1e18;
            for (const auto& f : flights) {
                lo = std::min(lo, f.waypointTimesS[k]);
                hi = std::max(hi, f.waypointTimesS[k]);
            }
            r.arrivalSpreadS.push_back(hi - lo);
            if (hi - lo > r.maxArrivalSpreadS || r.worstArrivalWaypoint < 0) {
                r.maxArrivalSpreadS = std::max(r.maxArrivalSpreadS, hi - lo);
                if (hi - lo >= r.maxArrivalSpreadS) r.worstArrivalWaypoint = int(k) + 1;
            }
        }
    return r;
}

} // namespace fp
