#include "plan/FlightSchedule.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace fp {

namespace {

std::string fixed(double v, int decimals) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << v;
    return s.str();
}

} // namespace

FlightSchedule scheduleFlight(const Workspace& ws, const FormationPath& path, const std::vector<double>& legSpeedScale) {
    FlightSchedule r;
    const FlightSpec& spec = ws.flight;
    const size_t nd = path.drones.size(), nw = path.centroid.size();
    if (nd == 0 || nw < 2) {
        r.ok = false;
        r.problems.push_back("the path has no legs to schedule");
        return r;
    }
    const size_t legs = nw - 1;
    // Leg durations from the centroid's cruise speed, stretched where a drone would break a limit.
    r.legDurationS.assign(legs, 0.0);
    r.legLimitedBy.assign(legs, "");
    for (size_t j = 0; j < legs; ++j) {
        const double scale = j < legSpeedScale.size() ? legSpeedScale[j] : 1.0;
        double t = (path.centroid[j + 1] - path.centroid[j]).head<2>().norm() / (spec.cruiseSpeedMps * scale);
        if (scale < 1.0) r.legLimitedBy[j] = "the formation's shape in flight";
        for (size_t i = 0; i < nd; ++i) {
            const Eigen::Vector3d d = path.drones[i][j + 1] - path.drones[i][j];
            const double byXy = d.head<2>().norm() / spec.maxSpeedMps;
            const double byZ = d.z() >= 0 ? d.z() / spec.climbSpeedMps : -d.z() / spec.descentSpeedMps;
            if (byXy > t + 1e-9) { t = byXy; r.legLimitedBy[j] = ws.drones[i].name + "'s speed limit"; }
            if (byZ > t + 1e-9) { t = byZ; r.legLimitedBy[j] = ws.drones[i].name + (d.z() >= 0 ? "'s climb rate" : "'s descent rate"); }
        }
        r.legDurationS[j] = std::max(t, 1e-3);
        if (!r.legLimitedBy[j].empty() && scale >= 1.0)
            r.problems.push_back("leg " + std::to_string(j) + " is slowed to " + fixed(r.legDurationS[j], 2) + " s by " + r.legLimitedBy[j]);
    }
    // Each drone's mission: the rows the export writes (TAKEOFF over its spot, a waypoint per path point after the
    // first, LAND on its spot), each leg at the speed that fits the leg's duration.
    r.drones.resize(nd);
    for (size_t i = 0; i < nd; ++i) {
        DroneFlightPlan& p = r.drones[i];
        p.name = ws.drones[i].name;
        const Eigen::Vector2d home = droneGroundSpot(ws, i, true), land = droneGroundSpot(ws, i, false);
        p.groundM = {home.x(), home.y(), ws.terrain->heightM(home.x(), home.y())};
        p.landM = {land.x(), land.y(), ws.terrain->heightM(land.x(), land.y())};
        p.takeoffHeightM = path.drones[i][0].z();
        for (size_t j = 1; j < nw; ++j) p.waypointsM.push_back(path.drones[i][j]);
        for (size_t j = 0; j < legs; ++j) {
            const double xy = (path.drones[i][j + 1] - path.drones[i][j]).head<2>().norm();
            p.legSpeedMps.push_back(std::clamp(xy / r.legDurationS[j], spec.minSpeedMps, spec.maxSpeedMps));
        }
    }
    auto fly = [&] {
        r.flights.clear();
        for (const auto& p : r.drones) r.flights.push_back(flyDrone(p, spec));
    };
    fly();
    // Targets: each waypoint when the latest drone passes it (the middle of its rounded corner) at its leg's
    // constant speed; the others slow a little to wait for it (slowing is always possible, speeding up only to
    // the limit).
    r.waypointTimeS.assign(legs, 0.0);
    std::vector<double> increment(legs, 0.0);
    for (size_t i = 0; i < nd; ++i) {
        r.waypointTimeS[0] = std::max(r.waypointTimeS[0], r.flights[i].waypointTimesS[0]);
        for (size_t k = 1; k < legs; ++k)
            increment[k] = std::max(increment[k], r.flights[i].waypointTimesS[k] - r.flights[i].waypointTimesS[k - 1]);
    }
    for (size_t k = 1; k < legs; ++k) r.waypointTimeS[k] = r.waypointTimeS[k - 1] + increment[k];
    // Correct the speeds leg by leg, in order, sweeping until every drone passes every waypoint on time: a
    // passage depends on the legs before it and, through the corner's overlap, a little on the one after. A
    // passage comes no later as its leg's speed rises (until the leg is too short to reach it), so each speed is
    // found by bisection on the model's own flight.
    for (int sweep = 0; sweep < 20; ++sweep) {
        for (size_t k = 0; k < legs; ++k)
            for (size_t i = 0; i < nd; ++i) {
                const double xy = (path.drones[i][k + 1] - path.drones[i][k]).head<2>().norm();
                if (xy < 0.01) continue;  // a leg straight up or down: its time is the climb's, not the speed's
                double& v = r.drones[i].legSpeedMps[k];
                auto lateAt = [&](double speed) {
                    v = speed;
                    r.flights[i] = flyDrone(r.drones[i], spec);
                    return r.flights[i].waypointTimesS[k] - r.waypointTimeS[k];
                };
                if (std::abs(lateAt(v)) < 2e-4) continue;
                const double lateAtMax = lateAt(spec.maxSpeedMps);
                if (lateAtMax > 1e-6 && sweep > 0) {
                    // Too fast for this drone (its speed limit, or a leg too short to reach the speed): the
                    // formation waits for it from this waypoint on.
                    const double neededMps = xy / std::max(1e-3, k == 0 ? r.waypointTimeS[0] : r.waypointTimeS[k] - r.waypointTimeS[k - 1]);
                    for (size_t m = k; m < legs; ++m) r.waypointTimeS[m] += lateAtMax;
                    r.legLimitedBy[k] = ws.drones[i].name + (neededMps > spec.maxSpeedMps ? "'s speed limit" : "'s acceleration on a short leg");
                    continue;
                }
                if (lateAtMax > 0) continue;
                if (lateAt(spec.minSpeedMps) < 0) continue;  // early even at the least speed: reported below
                double lo = spec.minSpeedMps, hi = spec.maxSpeedMps;
                for (int step = 0; step < 50 && hi - lo > 1e-6; ++step) {
                    const double mid = 0.5 * (lo + hi);
                    (lateAt(mid) > 0 ? lo : hi) = mid;
                }
                lateAt(hi);
            }
        double worst = 0.0;
        for (size_t i = 0; i < nd; ++i)
            for (size_t k = 0; k < legs; ++k) worst = std::max(worst, std::abs(r.flights[i].waypointTimesS[k] - r.waypointTimeS[k]));
        if (worst < 1e-3) break;
    }
    r.maxTimingErrorS = 0.0;
    size_t worstDrone = 0, worstWaypoint = 0;
    for (size_t i = 0; i < nd; ++i)
        for (size_t k = 0; k < legs; ++k) {
            const double e = std::abs(r.flights[i].waypointTimesS[k] - r.waypointTimeS[k]);
            if (e > r.maxTimingErrorS) { r.maxTimingErrorS = e; worstDrone = i; worstWaypoint = k + 1; }
        }
    for (size_t k = 0; k < legs; ++k) r.legDurationS[k] = k == 0 ? r.waypointTimeS[0] - r.flights[0].takeoffDoneS
                                                                 : r.waypointTimeS[k] - r.waypointTimeS[k - 1];
    for (size_t i = 0; i < nd; ++i)
        for (size_t k = 0; k < legs; ++k) {
            const double xy = (path.drones[i][k + 1] - path.drones[i][k]).head<2>().norm();
            if (xy >= 0.01 && xy / r.legDurationS[k] < spec.minSpeedMps)
                r.problems.push_back(ws.drones[i].name + " leg " + std::to_string(k) + " needs " + fixed(xy / r.legDurationS[k], 2) +
                                     " m/s, below ArduCopter's least speed " + fixed(spec.minSpeedMps, 1) + " m/s: it arrives early");
        }
    if (r.maxTimingErrorS > kScheduleToleranceS) {
        r.ok = false;
        r.problems.push_back("cannot be scheduled: " + ws.drones[worstDrone].name + " passes waypoint " + std::to_string(worstWaypoint) +
                             " " + fixed(r.maxTimingErrorS, 2) + " s off the formation's time");
    }
    return r;
}

} // namespace fp
