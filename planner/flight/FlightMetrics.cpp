#include "flight/FlightMetrics.h"

#include "geometry/ObstacleIndex.h"
#include "terrain/Terrain.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {

bool within(double t, double from, double to) { return !std::isnan(from) && t >= from && (std::isnan(to) || t <= to); }

} // namespace

FlightMetrics measureFlight(const Workspace& ws, const std::vector<FlownTrack>& flights, const MeasureOptions& opt) {
    FlightMetrics r;
    const size_t n = flights.size();
    if (n == 0) return r;
    r.firstSwitchOnS = 1e300;
    double end = -1e300, step = opt.stepS;
    r.allAirborneFromS = -1e300;
    r.allAirborneToS = 1e300;
    r.cruiseStartS = 1e300;
    r.cruiseEndS = -1e300;
    for (const auto& f : flights) {
        r.drones.push_back(f.name);
        r.firstSwitchOnS = std::min(r.firstSwitchOnS, f.startS);
        const double down = std::isnan(f.touchdownS) ? f.endS() : f.touchdownS;
        end = std::max(end, f.endS());
        r.allAirborneFromS = std::max(r.allAirborneFromS, std::isnan(f.liftoffS) ? f.endS() : f.liftoffS);
        r.allAirborneToS = std::min(r.allAirborneToS, down);
        if (!std::isnan(f.firstLegS)) r.cruiseStartS = std::min(r.cruiseStartS, f.firstLegS);
        if (!std::isnan(f.lastWaypointS)) r.cruiseEndS = std::max(r.cruiseEndS, f.lastWaypointS);
        if (!(step > 0)) step = f.dtS;
    }
    for (const auto& f : flights) r.flightTimeS.push_back((std::isnan(f.touchdownS) ? f.endS() : f.touchdownS) - f.startS);
    r.missionTimeS = end - r.firstSwitchOnS;
    if (r.cruiseStartS > r.cruiseEndS) r.cruiseStartS = r.cruiseEndS = r.firstSwitchOnS;
    if (!(step > 0)) step = 0.0025;

    struct Pair {
        size_t a, b;
        double nominalM, requiredM;
        std::string name;
    };
    std::vector<Pair> pairs;
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
            const bool specs = a < ws.drones.size() && b < ws.drones.size();
            const double nominal = specs ? (ws.drones[a].offsetM - ws.drones[b].offsetM).head<2>().norm() : 0.0;
            const double required = (specs ? ws.drones[a].safeRadiusM + ws.drones[b].safeRadiusM : 0.0) + opt.separationMarginM;
            pairs.push_back({a, b, nominal, required, flights[a].name + "-" + flights[b].name});
        }

    // The obstacles near each step's move, from a grid grown by the search distance.
    double largestSafe = 0.0;
    for (const auto& d : ws.drones) largestSafe = std::max(largestSafe, d.safeRadiusM);
    std::vector<ObstacleIndex::Circle> circles;
    for (const auto& o : ws.obstacles) circles.push_back({o.centerM, o.radiusM});
    r.hasObstacles = !circles.empty();
    const ObstacleIndex index(circles, largestSafe + kClearanceSearchM);
    r.leastClearanceM = kClearanceSearchM;
    std::vector<int> near;

    r.minSeparationM = 1e300;
    r.distanceM.assign(n, 0.0);
    r.droneLeastSeparationM.assign(n, 1e300);
    r.droneNearestDrone.assign(n, "");
    r.droneLeastClearanceM.assign(n, kClearanceSearchM);
    r.droneClearanceObstacle.assign(n, -1);
    r.minHeightM = 1e300;
    r.maxHeightM = -1e300;
    const long steps = long(std::ceil((end - r.firstSwitchOnS) / step));
    std::vector<Eigen::Vector3d> at(n), before(n);
    double nextSeriesS = r.firstSwitchOnS;
    for (long s = 0; s <= steps; ++s) {
        const double t = std::min(end, r.firstSwitchOnS + double(s) * step);
        ++flightWork().metricSteps;
        for (size_t i = 0; i < n; ++i) at[i] = flights[i].positionAt(t);
        if (s == 0) before = at;
        FlightSample row;
        row.timeS = t;
        row.leastSeparationM = 1e300;
        const bool allAirborne = t >= r.allAirborneFromS && t <= r.allAirborneToS;
        for (const Pair& p : pairs) {
            const Eigen::Vector3d d = at[p.a] - at[p.b];
            const double dist = d.norm();
            row.leastSeparationM = std::min(row.leastSeparationM, dist);
            if (dist < r.droneLeastSeparationM[p.a]) {
                r.droneLeastSeparationM[p.a] = dist;
                r.droneNearestDrone[p.a] = flights[p.b].name;
            }
            if (dist < r.droneLeastSeparationM[p.b]) {
                r.droneLeastSeparationM[p.b] = dist;
                r.droneNearestDrone[p.b] = flights[p.a].name;
            }
            if (dist < r.minSeparationM) {
                r.minSeparationM = dist;
                r.minSeparationAtS = t;
                r.separationPair = p.name;
                r.separationRequiredM = p.requiredM;
            }
            r.worstSeparationDeficitM = std::max(r.worstSeparationDeficitM, p.requiredM - dist);
            if (p.a < ws.drones.size() && p.b < ws.drones.size()) {
                const double err = std::abs(d.head<2>().norm() - p.nominalM);
                row.formationErrorM = std::max(row.formationErrorM, err);
                if (allAirborne && err > r.maxFormationErrorM) {
                    r.maxFormationErrorM = err;
                    r.maxFormationErrorAtS = t;
                    r.formationErrorPair = p.name;
                }
            }
        }
        for (size_t i = 0; i < n; ++i) {
            const FlownTrack& f = flights[i];
            const double safe = i < ws.drones.size() ? ws.drones[i].safeRadiusM : 0.0;
            r.distanceM[i] += (at[i] - before[i]).norm();
            if (r.hasObstacles && within(t, f.liftoffS, f.touchdownS)) {
                index.candidatesOnSegment(before[i].head<2>(), at[i].head<2>(), near);
                for (int k : near) {
                    const Obstacle& o = ws.obstacles[size_t(k)];
                    const double side = (at[i].head<2>() - o.centerM).norm() - o.radiusM - safe;
                    const double c = side >= 0 ? side : at[i].z() - o.topM - safe;  // inside the footprint: over the top?
                    if (c < r.droneLeastClearanceM[i]) {
                        r.droneLeastClearanceM[i] = c;
                        r.droneClearanceObstacle[i] = k;
                    }
                    if (c < r.leastClearanceM) {
                        r.leastClearanceM = c;
                        r.leastClearanceAtS = t;
                        r.clearanceDrone = f.name;
                        r.clearanceObstacle = k;
                        r.clearanceWhereM = at[i].head<2>();
                    }
                }
            }
            if (within(t, f.firstLegS, f.lastWaypointS)) {
                const double h = at[i].z() - ws.terrain->heightM(at[i].x(), at[i].y());
                if (h < r.minHeightM) {
                    r.minHeightM = h;
                    r.minHeightAtS = t;
                    r.minHeightDrone = f.name;
                }
                if (h > r.maxHeightM) {
                    r.maxHeightM = h;
                    r.maxHeightAtS = t;
                    r.maxHeightDrone = f.name;
                }
            }
        }
        before = at;
        if (opt.keepSeries && t >= nextSeriesS - 1e-9) {
            row.positionsM = at;
            r.series.push_back(std::move(row));
            nextSeriesS += opt.seriesStepS;
        }
    }
    if (r.minHeightM > r.maxHeightM) r.minHeightM = r.maxHeightM = 0.0;
    for (double& d : r.droneLeastSeparationM)
        if (d > 1e299) d = 0.0;  // a lone drone
    if (r.allAirborneFromS > r.allAirborneToS) r.allAirborneFromS = r.allAirborneToS = 0.0;
    const size_t wps = flights[0].waypointReachedS.size();
    bool same = true;
    for (const auto& f : flights) same = same && f.waypointReachedS.size() == wps;
    if (same)
        for (size_t k = 0; k < wps; ++k) {
            double lo = 1e300, hi = -1e300;
            bool missed = false;  // a drone that never got there
            bool slot = false;    // a waypoint over the take-off spot, reached during each drone's own take-off
            for (const auto& f : flights) {
                // Over the take-off spot (reached in each drone's own take-off), or a stop: the drones come to rest
                // there one by one and leave together, which the formation's error measures.
                slot = slot || std::isnan(f.firstLegS) || f.waypointReachedS[k] < f.firstLegS || f.waypointStopped[k];
                missed = missed || std::isnan(f.waypointReachedS[k]);
                lo = std::min(lo, f.waypointReachedS[k]);
                hi = std::max(hi, f.waypointReachedS[k]);
            }
            const double spread = slot && !missed ? 0.0 : missed ? 1e9 : hi - lo;
            r.arrivalSpreadS.push_back(spread);
            if (spread > r.maxArrivalSpreadS || r.worstArrivalWaypoint < 0) {
                if (spread >= r.maxArrivalSpreadS) r.worstArrivalWaypoint = int(k) + 1;
                r.maxArrivalSpreadS = std::max(r.maxArrivalSpreadS, spread);
            }
        }
    return r;
}

} // namespace fp
