#include "flight/CopterModel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Move makeMove(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double speedMps, double accelMps2, double startS) {
    Move m;
    m.fromM = from;
    m.startS = startS;
    const Eigen::Vector3d d = to - from;
    m.lengthM = d.norm();
    if (m.lengthM < 1e-9 || !(speedMps > 0) || !(accelMps2 > 0)) {
        m.lengthM = 0;
        return m;
    }
    m.dirM = d / m.lengthM;
    m.accelMps2 = accelMps2;
    // A leg too short to reach its speed peaks half way (a triangle profile).
    m.peakMps = std::min(speedMps, std::sqrt(accelMps2 * m.lengthM));
    const double accelTime = m.peakMps / accelMps2;
    const double accelDist = 0.5 * m.peakMps * accelTime;
    m.durationS = 2 * accelTime + std::max(0.0, m.lengthM - 2 * accelDist) / m.peakMps;
    return m;
}

} // namespace

double Move::distanceAt(double t) const {
    if (lengthM <= 0) return 0;
    const double tau = t - startS;
    if (tau <= 0) return 0;
    if (tau >= durationS) return lengthM;
    const double tA = accelTimeS();
    if (tau < tA) return 0.5 * accelMps2 * tau * tau;
    const double left = durationS - tau;
    if (left < tA) return lengthM - 0.5 * accelMps2 * left * left;
    return 0.5 * peakMps * tA + peakMps * (tau - tA);
}

double Move::speedAt(double t) const {
    if (lengthM <= 0) return 0;
    const double tau = t - startS;
    if (tau <= 0 || tau >= durationS) return 0;
    return std::min({peakMps, accelMps2 * tau, accelMps2 * (durationS - tau)});
}

void trackLimits(const Eigen::Vector3d& dir, double speedXyMps, const FlightSpec& spec, double& speedMps, double& accelMps2) {
    // AC_WPNav's S-curve keeps the horizontal component within the ground speed and WPNAV_ACCEL, and the vertical
    // one within WPNAV_SPEED_UP/_DN and WPNAV_ACCEL_Z: along a sloped track the tighter of the two governs.
    const double h = dir.head<2>().norm(), z = std::abs(dir.z());
    const double vz = dir.z() >= 0 ? spec.climbSpeedMps : spec.descentSpeedMps;
    speedMps = std::min(h > 1e-9 ? speedXyMps / h : kInf, z > 1e-9 ? vz / z : kInf);
    accelMps2 = std::min(h > 1e-9 ? spec.accelMps2 / h : kInf, z > 1e-9 ? spec.accelZMps2 / z : kInf);
}

DroneTrajectory flyDrone(const DroneFlightPlan& plan, const FlightSpec& spec) {
    DroneTrajectory tr;
    tr.name = plan.name;
    tr.startM = plan.groundM;
    // TAKEOFF: straight up to its altitude, complete there.
    const Eigen::Vector3d top(plan.groundM.x(), plan.groundM.y(), std::max(plan.groundM.z(), plan.takeoffHeightM));
    tr.moves.push_back(makeMove(plan.groundM, top, spec.climbSpeedMps, spec.accelZMps2, 0.0));
    double t = tr.moves.back().startS + tr.moves.back().durationS;
    tr.takeoffDoneS = t;

    Eigen::Vector3d at = top;
    long previousIndex = -1;  // the leg before, when the corner between them is flown through
    for (size_t k = 0; k < plan.waypointsM.size(); ++k) {
        const double setting = k < plan.legSpeedMps.size() ? plan.legSpeedMps[k] : spec.maxSpeedMps;
        const Eigen::Vector3d d = plan.waypointsM[k] - at;
        const Eigen::Vector3d dir = d.norm() > 1e-9 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::Zero();
        double v = 0, a = 0;
        trackLimits(dir, setting, spec, v, a);
        Move m = makeMove(at, plan.waypointsM[k], v, a, t);
        double overlap = 0;
        const Move* previous = previousIndex >= 0 ? &tr.moves[size_t(previousIndex)] : nullptr;
        if (previous && m.lengthM > 0) {
            overlap = std::min(previous->accelTimeS(), m.accelTimeS());
            // The rounded corner's innermost point, half way through the overlap, is (tau^2 / 8) |a2 d2 - a1 d1|
            // from the waypoint: keep it within WPNAV_RADIUS.
            const double bend = (m.accelMps2 * m.dirM - previous->accelMps2 * previous->dirM).norm();
            if (bend > 1e-9) overlap = std::min(overlap, std::sqrt(8.0 * spec.waypointRadiusM / bend));
            m.startS = t - overlap;
        }
        if (k > 0) tr.waypointTimesS.push_back(m.startS + 0.5 * overlap);
        tr.legPeakMps.push_back(m.peakMps * dir.head<2>().norm());
        tr.moves.push_back(m);
        t = m.startS + m.durationS;
        tr.legEndS.push_back(t);
        at = plan.waypointsM[k];
        if (m.lengthM > 0) previousIndex = long(tr.moves.size()) - 1;
    }
    if (!plan.waypointsM.empty()) tr.waypointTimesS.push_back(t);  // the last waypoint before LAND is stopped at

    // LAND: to its spot if it is elsewhere, then straight down.
    const Eigen::Vector3d above(plan.landM.x(), plan.landM.y(), at.z());
    if ((above - at).head<2>().norm() > 0.05) {
        const double setting = plan.legSpeedMps.empty() ? spec.maxSpeedMps : plan.legSpeedMps.back();
        double v = 0, a = 0;
        trackLimits((above - at).normalized(), setting, spec, v, a);
        tr.moves.push_back(makeMove(at, above, v, a, t));
        t += tr.moves.back().durationS;
    }
    tr.landingStartS = t;
    const double ground = plan.landM.z();
    Eigen::Vector3d cur = above;
    if (cur.z() - ground > spec.landAltLowM) {
        const Eigen::Vector3d low(above.x(), above.y(), ground + spec.landAltLowM);
        tr.moves.push_back(makeMove(cur, low, spec.descentSpeedMps, spec.accelZMps2, t));
        const Move& high = tr.moves.back();
        Move last = makeMove(low, {low.x(), low.y(), ground}, spec.landSpeedMps, spec.accelZMps2, 0);
        const double overlap = std::min(high.accelTimeS(), last.accelTimeS());
        last.startS = high.startS + high.durationS - overlap;
        tr.moves.push_back(last);
    } else if (cur.z() > ground) {
        tr.moves.push_back(makeMove(cur, {cur.x(), cur.y(), ground}, spec.landSpeedMps, spec.accelZMps2, t));
    }
    tr.touchdownS = tr.moves.back().startS + tr.moves.back().durationS;
    tr.touchdownS = std::max(tr.touchdownS, t);
    return tr;
}

Eigen::Vector3d DroneTrajectory::positionAt(double t) const {
    Eigen::Vector3d p = startM;
    for (const Move& m : moves)
        if (m.lengthM > 0) p += m.dirM * m.distanceAt(t);
    return p;
}

Eigen::Vector3d DroneTrajectory::velocityAt(double t) const {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (const Move& m : moves)
        if (m.lengthM > 0) v += m.dirM * m.speedAt(t);
    return v;
}

FlightPhase DroneTrajectory::phaseAt(double t) const {
    if (t <= 0) return FlightPhase::OnGround;
    if (t < takeoffDoneS) return FlightPhase::TakingOff;
    if (t < landingStartS) return FlightPhase::Cruising;
    if (t < touchdownS) return FlightPhase::Landing;
    return FlightPhase::Landed;
}

} // namespace fp
