#include "formation/Formation.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {

double wrapPi(double a) { return std::remainder(a, 2 * M_PI); }

} // namespace

void computeHeadings(const Workspace& ws, const std::vector<Eigen::Vector3d>& c, std::vector<double>& h) {
    const size_t n = c.size();
    h.assign(n, 0.0);
    if (!ws.turnWithHeading || n == 0) return;
    h.front() = ws.takeoffHeadingRad;
    h.back() = ws.landingHeadingRad;
    double previous = ws.takeoffHeadingRad;
    for (size_t j = 1; j + 1 < n; ++j) {
        Eigen::Vector2d in = (c[j] - c[j - 1]).head<2>();
        Eigen::Vector2d out = (c[j + 1] - c[j]).head<2>();
        const double inLen = in.norm(), outLen = out.norm();
        Eigen::Vector2d dir = Eigen::Vector2d::Zero();
        if (inLen > 1e-9) dir += in / inLen;
        if (outLen > 1e-9) dir += out / outLen;
        // A U-turn or stacked waypoints leave no direction: keep the previous heading.
        h[j] = dir.norm() > 1e-9 ? std::atan2(dir.x(), dir.y()) : previous;
        previous = h[j];
    }
    limitHeadingChange(h, ws.flight.maxHeadingChangeDeg * M_PI / 180.0);
}

bool limitHeadingChange(std::vector<double>& h, double maxStepRad) {
    const size_t n = h.size();
    if (n < 2 || !(maxStepRad > 0) || maxStepRad >= M_PI) return true;
    // Unwrap into a continuous sequence (each step the shorter way round), the landing heading included.
    std::vector<double> u(n);
    u[0] = h[0];
    for (size_t j = 1; j < n; ++j) u[j] = u[j - 1] + wrapPi(h[j] - h[j - 1]);
    const double first = u.front(), last = u.back();
    const double span = double(n - 1) * maxStepRad;
    const bool feasible = std::abs(last - first) <= span + 1e-12;
    for (size_t j = 1; j + 1 < n; ++j) {
        // Reachable from both ends at maxStepRad a waypoint, and within a step of the one before: the formation
        // starts turning early where the route turns more than a step allows (a forward pass, so the result is
        // the desired heading wherever that can be kept).
        const double fromStart = double(j) * maxStepRad, fromEnd = double(n - 1 - j) * maxStepRad;
        double lo = std::max({first - fromStart, last - fromEnd, u[j - 1] - maxStepRad});
        double hi = std::min({first + fromStart, last + fromEnd, u[j - 1] + maxStepRad});
        if (lo > hi) lo = hi = first + (last - first) * double(j) / double(n - 1);  // infeasible ends: spread evenly
        u[j] = std::clamp(u[j], lo, hi);
    }
    for (size_t j = 1; j + 1 < n; ++j) h[j] = wrapPi(u[j]);
    return feasible;
}

void buildFormationPath(const Workspace& ws, FormationPath& path) {
    computeHeadings(ws, path.centroid, path.headingRad);
    path.drones.resize(ws.drones.size());
    for (size_t i = 0; i < ws.drones.size(); ++i) {
        auto& d = path.drones[i];
        d.resize(path.centroid.size());
        for (size_t j = 0; j < path.centroid.size(); ++j) {
            d[j] = path.centroid[j] + rotateOffset(ws.drones[i].offsetM, path.headingRad[j]);
            // Following the terrain, a drone keeps the centroid's height above the ground, over its own ground,
            // plus its up-offset: the band holds for every drone, not only for the centroid.
            if (ws.heightsFollowTerrain) {
                const Eigen::Vector3d& c = path.centroid[j];
                d[j].z() += ws.terrain->heightM(d[j].x(), d[j].y()) - ws.terrain->heightM(c.x(), c.y());
            }
        }
    }
}

Eigen::Vector2d droneGroundSpot(const Workspace& ws, size_t drone, bool takeoff) {
    const double heading = ws.turnWithHeading ? (takeoff ? ws.takeoffHeadingRad : ws.landingHeadingRad) : 0.0;
    return (takeoff ? ws.takeoffM : ws.landingM) + rotateOffset(ws.drones[drone].offsetM, heading).head<2>();
}

} // namespace fp
