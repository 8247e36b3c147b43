#include "formation/Formation.h"

#include "geometry/Angle.h"
#include "terrain/Terrain.h"

#include <algorithm>
#include <cmath>

namespace fp {

double headingSpanM(const Workspace& ws) {
    // From the offsets themselves (as the turn bound below), so a workspace built by hand gets the same. Twice the
    // formation's width: an optimiser's path wiggles by a few degrees over shorter stretches, and following each
    // wiggle would turn the formation at every waypoint (its drones' legs then differ, which costs stops in flight).
    double radiusM = 0.0;
    for (const auto& d : ws.drones) radiusM = std::max(radiusM, d.offsetM.head<2>().norm());
    return std::max(kHeadingSpanRadii * radiusM, kStackedLegM);
}

void computeHeadings(const Workspace& ws, const std::vector<Eigen::Vector3d>& c, std::vector<double>& h) {
    const size_t n = c.size();
    h.assign(n, 0.0);
    if (!ws.turnWithHeading || n == 0) return;
    h.front() = ws.takeoffHeadingRad;
    h.back() = ws.landingHeadingRad;
    // Each leg's plan-view length once (the bisectors and the turn bounds below both use it).
    thread_local std::vector<double> legM;
    legM.resize(n - 1);
    for (size_t j = 0; j + 1 < n; ++j) legM[j] = (c[j + 1] - c[j]).head<2>().norm();
    // The direction of the path at the formation's own scale: the chord between the points headingSpanM before and
    // after the waypoint along the path (plan view). Where both legs are that long it is the bisector of the two
    // legs, so the formation turns half before and half after a corner. Where a leg is shorter the chord reaches
    // past it: a jog of centimetres or a leg that doubles back for less than the formation's size points anywhere,
    // backwards too, and as a bisector it swung the heading round so far that the formation spun a full turn
    // beside it (issue 30). The chord also keeps the heading continuous as such a leg shrinks to nothing.
    const double spanM = headingSpanM(ws);
    double previous = ws.takeoffHeadingRad;
    for (size_t j = 1; j + 1 < n; ++j) {
        const Eigen::Vector2d in = (c[j] - c[j - 1]).head<2>(), out = (c[j + 1] - c[j]).head<2>();
        Eigen::Vector2d dir;
        if (legM[j - 1] >= spanM && legM[j] >= spanM) {
            dir = in / legM[j - 1] + out / legM[j];
        } else {
            // Back along the path from W_j by spanM (or to the take-off), and on (or to the landing).
            size_t k = j;
            double restM = spanM;
            while (k > 0 && legM[k - 1] < restM) restM -= legM[--k];
            const Eigen::Vector2d before = k == 0 ? Eigen::Vector2d(c[0].head<2>())
                                                  : Eigen::Vector2d(c[k].head<2>() + (c[k - 1] - c[k]).head<2>() * (restM / legM[k - 1]));
            k = j;
            restM = spanM;
            while (k + 1 < n && legM[k] < restM) restM -= legM[k++];
            const Eigen::Vector2d after = k + 1 == n ? Eigen::Vector2d(c[n - 1].head<2>())
                                                     : Eigen::Vector2d(c[k].head<2>() + (c[k + 1] - c[k]).head<2>() * (restM / legM[k]));
            dir = after - before;
        }
        // A U-turn or stacked waypoints leave no direction: keep the previous heading.
        h[j] = dir.norm() > 1e-9 ? std::atan2(dir.x(), dir.y()) : previous;
        previous = h[j];
    }
    // Each leg's turn is also bounded by its length: turning by a on a leg of length L moves a drone r from the
    // centroid by about r a along the leg, so a pivot on a short leg leaves the inner drone almost still (below
    // ArduCopter's least speed, early at the next waypoint) while the outer one races. At most
    // kHeadingTurnPerLegFraction L / r keeps every drone's leg within that share of the centroid's.
    const double stepRad = ws.flight.maxHeadingChangeDeg * M_PI / 180.0;
    double radiusM = 0.0;
    for (const auto& d : ws.drones) radiusM = std::max(radiusM, d.offsetM.head<2>().norm());
    thread_local std::vector<double> steps;
    steps.assign(n - 1, stepRad);
    if (radiusM > 1e-9)
        for (size_t j = 0; j + 1 < n; ++j)
            steps[j] = std::min(stepRad, kHeadingTurnPerLegFraction * legM[j] / radiusM);
    // Hold the heading where the path allows: a waypoint keeps the heading before it unless the path's direction
    // there differs from it by more than kHeadingHoldRad. A formation that translates without turning gives its
    // drones the same legs, which ArduCopter flies the same whatever the details of its navigation; it is turning
    // that makes the legs, and so the flights, differ (plan/FlightSchedule.h).
    if (const double hold = kHeadingHoldRad; hold > 0) {
        double held = ws.takeoffHeadingRad;
        for (size_t j = 1; j + 1 < n; ++j) {
            if (std::abs(wrapPi(h[j] - held)) <= hold) h[j] = held;
            else held = h[j];
        }
    }
    limitHeadingChange(h, steps);
}

bool limitHeadingChange(std::vector<double>& h, double maxStepRad) {
    if (h.size() < 2 || !(maxStepRad > 0) || maxStepRad >= M_PI) return true;
    return limitHeadingChange(h, std::vector<double>(h.size() - 1, maxStepRad));
}

bool limitHeadingChange(std::vector<double>& h, const std::vector<double>& maxStepPerLegRad) {
    const size_t n = h.size();
    if (n < 2 || maxStepPerLegRad.size() + 1 < n) return true;
    // Unwrap into a continuous sequence (each step the shorter way round), the landing heading included.
    thread_local std::vector<double> u, fromStart, fromEnd;
    u.assign(n, 0.0);
    u[0] = h[0];
    for (size_t j = 1; j < n; ++j) u[j] = u[j - 1] + wrapPi(h[j] - h[j - 1]);
    // How far the heading can turn from the first waypoint to j, and from j to the last.
    fromStart.assign(n, 0.0);
    fromEnd.assign(n, 0.0);
    for (size_t j = 1; j < n; ++j) fromStart[j] = fromStart[j - 1] + std::min(M_PI, maxStepPerLegRad[j - 1]);
    for (size_t j = n - 1; j-- > 0;) fromEnd[j] = fromEnd[j + 1] + std::min(M_PI, maxStepPerLegRad[j]);
    const double first = u.front(), last = u.back();
    const bool feasible = std::abs(last - first) <= fromStart[n - 1] + 1e-12;
    for (size_t j = 1; j + 1 < n; ++j) {
        // Reachable from both ends at each leg's step, and within a step of the one before: the formation starts
        // turning early where the route turns more than a step allows (a forward pass, so the result is the
        // desired heading wherever that can be kept).
        const double step = maxStepPerLegRad[j - 1];
        double lo = std::max({first - fromStart[j], last - fromEnd[j], u[j - 1] - step});
        double hi = std::min({first + fromStart[j], last + fromEnd[j], u[j - 1] + step});
        if (lo > hi) {
            // Infeasible ends: spread the turn over the legs in proportion to what each allows.
            const double total = fromStart[n - 1];
            const double share = total > 1e-12 ? fromStart[j] / total : double(j) / double(n - 1);
            lo = hi = first + (last - first) * share;
        }
        u[j] = std::clamp(u[j], lo, hi);
    }
    for (size_t j = 1; j + 1 < n; ++j) h[j] = wrapPi(u[j]);
    return feasible;
}

void buildFormationPath(const Workspace& ws, FormationPath& path, const double* centroidGroundM) {
    computeHeadings(ws, path.centroid, path.headingRad);
    const size_t n = path.centroid.size(), drones = ws.drones.size();
    path.drones.resize(drones);
    for (auto& d : path.drones) d.resize(n);
    // Waypoint by waypoint: the heading's sine and cosine once for every drone (the same values rotateOffset
    // gives each drone, so the paths are unchanged).
    for (size_t j = 0; j < n; ++j) {
        const Eigen::Vector3d& c = path.centroid[j];
        const double s = std::sin(path.headingRad[j]), co = std::cos(path.headingRad[j]);
        for (size_t i = 0; i < drones; ++i) {
            const Eigen::Vector3d& o = ws.drones[i].offsetM;
            path.drones[i][j] = c + Eigen::Vector3d(o.y() * s + o.x() * co, o.y() * co - o.x() * s, o.z());
        }
    }
    if (!ws.heightsFollowTerrain) return;
    // Following the terrain, a drone keeps the centroid's height above the ground, over its own ground, plus its
    // up-offset: the band holds for every drone, not only for the centroid. The grounds are looked up a path at
    // a time (on a grid two at a time, the same heights), the centroid's only when the caller has not already.
    const size_t spots = drones * n + (centroidGroundM ? 0 : n);
    thread_local std::vector<double> east, north, ground;
    east.resize(spots);
    north.resize(spots);
    ground.resize(spots);
    for (size_t i = 0; i < drones; ++i)
        for (size_t j = 0; j < n; ++j) {
            east[i * n + j] = path.drones[i][j].x();
            north[i * n + j] = path.drones[i][j].y();
        }
    if (!centroidGroundM)
        for (size_t j = 0; j < n; ++j) {
            east[drones * n + j] = path.centroid[j].x();
            north[drones * n + j] = path.centroid[j].y();
        }
    ws.terrain->heightsAt(east.data(), north.data(), ground.data(), spots);
    const double* centroidGround = centroidGroundM ? centroidGroundM : ground.data() + drones * n;
    for (size_t i = 0; i < drones; ++i)
        for (size_t j = 0; j < n; ++j) path.drones[i][j].z() += ground[i * n + j] - centroidGround[j];
}

Eigen::Vector2d droneGroundSpot(const Workspace& ws, size_t drone, bool takeoff) {
    const double heading = ws.turnWithHeading ? (takeoff ? ws.takeoffHeadingRad : ws.landingHeadingRad) : 0.0;
    return (takeoff ? ws.takeoffM : ws.landingM) + rotateOffset(ws.drones[drone].offsetM, heading).head<2>();
}

} // namespace fp
