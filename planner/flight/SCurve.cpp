#include "flight/SCurve.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace fp {

namespace {

// AP_Math's comparisons, in single precision as the firmware makes them.
constexpr double kEps = FLT_EPSILON;
bool isZero(double x) { return std::abs(x) < kEps; }
bool isPositive(double x) { return x >= kEps; }
bool isNegative(double x) { return x <= -kEps; }
bool isEqual(double a, double b) { return std::abs(a - b) < kEps; }
double safeSqrt(double x) { return x > 0 ? std::sqrt(x) : 0.0; }

// The distance-limited constant-acceleration time of a speed change: the larger root t4 of
//   (a/2) t4^2 + (v0 + 3 a k / 2) t4 + (2 k v0 + a k^2 - L) = 0,   k = tj + a / jm,
// which is the distance (v0 + (v0 + a (k + t4))) / 2 * (2 k + t4) of a change whose acceleration profile is
// symmetric about its middle, set equal to L. (The firmware writes the same root expanded.)
double cruiseAccelTimeForLength(double a, double jm, double tj, double v0, double lengthM) {
    const double k = tj + a / jm;
    const double b = v0 + 1.5 * a * k;
    const double disc = (v0 - 0.5 * a * k) * (v0 - 0.5 * a * k) + 2.0 * a * lengthM;
    return (-b + safeSqrt(disc)) / a;
}

} // namespace

double kinematicLimit(const Eigen::Vector3d& direction, double maxXy, double maxUp, double maxDown) {
    // AP_Math/control.cpp kinematic_limit.
    if (isZero(direction.squaredNorm())) return 0.0;
    maxXy = std::abs(maxXy);
    maxUp = std::abs(maxUp);
    maxDown = std::abs(maxDown);
    const Eigen::Vector3d d = direction.normalized();
    const double xy = d.head<2>().norm();
    if (isZero(xy)) return isPositive(d.z()) ? maxUp : maxDown;
    if (isZero(d.z())) return maxXy;
    const double slope = d.z() / xy;
    const double maxZ = isPositive(slope) ? maxUp : maxDown;
    if (std::abs(slope) < maxZ / maxXy) return maxXy / xy;
    return std::abs(maxZ / d.z());
}

SCurve::PathTimes SCurve::calculatePath(double snapMax, double jerkMax, double v0, double accelMax, double velMax, double lengthM) {
    // SCurve::calculate_path. The change from v0 towards velMax is an acceleration phase of two jerk blocks and
    // a constant acceleration between: [ramp tj | constant jerk t2 | ramp tj] [constant accel t4] [the mirror,
    // t6 = t2]. Its peak acceleration is jm (tj + t2), its speed gain a (tj + a / jm + t4), and it must fit
    // within lengthM (the caller passes half a leg for a leg that starts and ends at rest).
    PathTimes out;
    if (!isPositive(snapMax) || !isPositive(jerkMax) || !isPositive(accelMax) || !isPositive(velMax) || !isPositive(lengthM)) return out;
    if (v0 >= velMax) return out;  // no change to make

    double jm = jerkMax, am = accelMax;
    // The raised-cosine ramp whose snap peaks at snapMax reaches jm in tj.
    double tj = jm * M_PI / (2.0 * snapMax);
    // The acceleration the change can use: the limit, what the speed gain allows with bare ramps, what the length allows.
    const double at = std::min({am, (velMax - v0) / (2.0 * tj), (lengthM - 4.0 * v0 * tj) / (4.0 * tj * tj)});
    if (!isPositive(at)) return out;
    double t2 = 0, t4 = 0, t6 = 0;
    if (std::abs(at) < jm * tj) {
        // The ramps alone overshoot: no constant-jerk segment.
        if (isZero(v0)) {
            // From rest: shorter ramps (and so a lower jerk), the longest that fits the length, the speed and the
            // acceleration limit.
            tj = std::min({tj, std::pow(lengthM * M_PI / (8.0 * snapMax), 0.25), std::pow(velMax * M_PI / (4.0 * snapMax), 1.0 / 3.0),
                           safeSqrt(am * M_PI / (2.0 * snapMax))});
            jm = 2.0 * snapMax * tj / M_PI;
            am = jm * tj;
        } else {
            // Moving already: the ramp time stays, the jerk drops.
            am = at;
            jm = am / tj;
        }
        if (velMax <= v0 + 2.0 * am * tj || lengthM <= 4.0 * v0 * tj + 4.0 * am * tj * tj) {
            // (the firmware's solution 0: two bare ramps)
        } else {
            // Solution 2: two bare ramps with constant acceleration between, as long as the speed and length allow.
            const double bySpeed = (velMax - v0 - am * tj - am * am / jm) / am;
            t4 = std::max(0.0, std::min(bySpeed, cruiseAccelTimeForLength(am, jm, tj, v0, lengthM)));
        }
    } else {
        const double speedAtAm = v0 + am * tj + am * am / jm;  // the gain with t4 = 0 at the full acceleration
        const double k = tj + am / jm;
        const double lengthAtAm = 2.0 * k * v0 + am * k * k;
        if (velMax < speedAtAm || lengthM < lengthAtAm) {
            // Solution 5: the acceleration peaks below the limit, no constant-acceleration segment. The peak is the
            // smaller of what the speed gain allows (a^2 / jm + a tj = velMax - v0) and what the length allows,
            // the real root of the cubic  a^3 + 2 jm tj a^2 + (jm^2 tj^2 + 2 jm v0) a + jm^2 (2 v0 tj - L) = 0
            // (Cardano, as the firmware solves it).
            const double bySpeed = jm * (safeSqrt(tj * tj + 4.0 * (velMax - v0) / jm) - tj) / 2.0;
            const double b = 2.0 * jm * tj, c = jm * jm * tj * tj + 2.0 * jm * v0, d = jm * jm * (2.0 * v0 * tj - lengthM);
            const double p3 = (c - b * b / 3.0) / 3.0;                               // p / 3 of the depressed cubic
            const double q2 = (2.0 * b * b * b / 27.0 - b * c / 3.0 + d) / 2.0;      // q / 2
            // powf(x, 1/3) of a negative x is NaN in the firmware, which then rejects the whole answer.
            const double inner = -q2 + safeSqrt(q2 * q2 + p3 * p3 * p3);
            const double u = inner >= 0 ? std::cbrt(inner) : std::nan("");
            const double byLength = u - p3 / u - b / 3.0;
            am = std::min({am, bySpeed, byLength});
        } else {
            // Solution 7: full ramps, constant jerk, constant acceleration.
            const double bySpeed = (velMax - v0 - am * tj - am * am / jm) / am;
            t4 = std::max(0.0, std::min(bySpeed, cruiseAccelTimeForLength(am, jm, tj, v0, lengthM)));
        }
        t2 = t6 = am / jm - tj;
    }
    out = {jm, tj, t2, t4, t6};
    for (double v : {out.jerkMps3, out.jerkTimeS, out.t2S, out.t4S, out.t6S})
        if (!std::isfinite(v) || isNegative(v)) {
            // The firmware logs an internal error and keeps the ramp time with every other output zero.
            out = {0, tj, 0, 0, 0};
            break;
        }
    return out;
}

void SCurve::init() {
    snapMax_ = jerkMax_ = accelMax_ = accelZMax_ = velMax_ = timeS_ = 0.0;
    segments_ = kInit;
    addSegment(segments_, 0.0, Jerk::Constant, 0.0, 0.0, 0.0, 0.0);
    delta_.setZero();
}

void SCurve::addSegment(int& index, double endTimeS, Jerk type, double jerk, double endAccel, double endSpeed, double endPosM) {
    seg_[size_t(index)] = {type, jerk, endTimeS, endAccel, endSpeed, endPosM};
    ++index;
}

void SCurve::addConstantJerk(int& index, double durationS, double jerk) {
    const Segment& p = seg_[size_t(index - 1)];
    if (!isPositive(durationS)) {
        addSegment(index, p.endTimeS, Jerk::Constant, jerk, p.endAccel, p.endSpeed, p.endPosM);
        return;
    }
    const double t = durationS;
    addSegment(index, p.endTimeS + t, Jerk::Constant, jerk, p.endAccel + jerk * t, p.endSpeed + p.endAccel * t + 0.5 * jerk * t * t,
               p.endPosM + p.endSpeed * t + 0.5 * p.endAccel * t * t + jerk * t * t * t / 6.0);
}

// The jerk ramps are half a cosine period: rising j(t) = (J/2)(1 - cos(pi t / tj)), falling (J/2)(1 + cos(pi t / tj)).
// Over a whole ramp of either kind the acceleration gains J tj / 2; the speed and distance gains follow by integration.
void SCurve::addRisingJerk(int& index, double rampS, double peakJerk) { addJerkRamp(index, rampS, peakJerk, Jerk::Rising); }

void SCurve::addFallingJerk(int& index, double rampS, double peakJerk) { addJerkRamp(index, rampS, peakJerk, Jerk::Falling); }

// The two ramps differ only in the sign of the cosine's share of the speed and distance gains.
void SCurve::addJerkRamp(int& index, double rampS, double peakJerk, Jerk kind) {
    const Segment p = seg_[size_t(index - 1)];
    if (!isPositive(rampS)) {
        addSegment(index, p.endTimeS, Jerk::Constant, 0.0, p.endAccel, p.endSpeed, p.endPosM);
        return;
    }
    const double t = rampS, alpha = peakJerk / 2.0, beta = M_PI / t, sign = kind == Jerk::Rising ? -1.0 : 1.0;
    const double a = p.endAccel + alpha * t;
    const double v = p.endSpeed + p.endAccel * t + alpha * (t * t / 2.0 + sign * 2.0 / (beta * beta));
    const double x = p.endPosM + p.endSpeed * t + p.endAccel * t * t / 2.0 + alpha * (t * t * t / 6.0 + sign * t / (beta * beta));
    addSegment(index, p.endTimeS + t, kind, peakJerk, a, v, x);
}

void SCurve::addJerkBlock(int& index, double rampS, double peakJerk, double constantS) {
    addRisingJerk(index, rampS, peakJerk);
    addConstantJerk(index, constantS, peakJerk);
    addFallingJerk(index, rampS, peakJerk);
}

void SCurve::fillFlat(int first, int last, int from) {
    const Segment s = seg_[size_t(from)];
    for (int i = first; i <= last; ++i) seg_[size_t(i)] = {Jerk::Constant, 0.0, s.endTimeS, 0.0, s.endSpeed, s.endPosM};
}

void SCurve::extendCruiseTo(double lengthM) {
    // SCurve::extend_const_vel_to: lengthen the cruise so the deceleration ends at lengthM.
    const double dP = std::max(0.0, lengthM - seg_[kDecelEnd].endPosM);
    const double dT = isPositive(seg_[kConst].endSpeed) ? dP / seg_[kConst].endSpeed : 0.0;
    for (int i = kConst; i <= kDecelEnd; ++i) {
        seg_[size_t(i)].endTimeS += dT;
        seg_[size_t(i)].endPosM += dP;
    }
}

void SCurve::addSegments(double lengthM) {
    // SCurve::add_segments: from rest to rest over lengthM, the acceleration fitting half of it.
    if (isZero(lengthM)) return;
    const PathTimes p = calculatePath(snapMax_, jerkMax_, 0.0, accelMax_, velMax_, lengthM * 0.5);
    addJerkBlock(segments_, p.jerkTimeS, p.jerkMps3, p.t2S);
    addConstantJerk(segments_, p.t4S, 0.0);
    addJerkBlock(segments_, p.jerkTimeS, -p.jerkMps3, p.t6S);
    seg_[kAccelEnd].endAccel = 0.0;
    for (int i = kAccelEnd + 1; i <= kSpeedChangeEnd; ++i) addConstantJerk(segments_, 0.0, 0.0);
    const Segment& top = seg_[kSpeedChangeEnd];
    addConstantJerk(segments_, std::max(0.0, (lengthM - 2.0 * top.endPosM) / top.endSpeed), 0.0);
    addJerkBlock(segments_, p.jerkTimeS, -p.jerkMps3, p.t6S);
    addConstantJerk(segments_, p.t4S, 0.0);
    addJerkBlock(segments_, p.jerkTimeS, p.jerkMps3, p.t2S);
    seg_[kDecelEnd].endAccel = 0.0;
    seg_[kDecelEnd].endSpeed = 0.0;
}

bool SCurve::valid() const {
    if (segments_ != kSegments) return false;
    for (int i = 0; i < kSegments; ++i) {
        const Segment& s = seg_[size_t(i)];
        if (!std::isfinite(s.jerk) || !std::isfinite(s.endTimeS) || !std::isfinite(s.endAccel) || !std::isfinite(s.endSpeed) ||
            isNegative(s.endSpeed) || !std::isfinite(s.endPosM))
            return false;
        if (i > 0 && (isNegative(s.endTimeS - seg_[size_t(i - 1)].endTimeS) || isNegative(s.endPosM - seg_[size_t(i - 1)].endPosM))) return false;
    }
    return isZero(seg_[kDecelEnd].endAccel);
}

void SCurve::calculateTrack(const Eigen::Vector3d& originM, const Eigen::Vector3d& destinationM, double speedXyMps, double speedUpMps,
                            double speedDownMps, double accelXyMps2, double accelZMps2, double snapMax, double jerkMax) {
    init();
    const Eigen::Vector3d d = destinationM - originM;
    if (d.isZero(0.0) || isZero(d.squaredNorm())) return;
    delta_ = d;
    const double length = d.norm();
    if (isZero(length)) {
        delta_.setZero();
        return;
    }
    snapMax_ = snapMax;
    jerkMax_ = jerkMax;
    velMax_ = kinematicLimit(d, speedXyMps, speedUpMps, speedDownMps);
    accelMax_ = kinematicLimit(d, accelXyMps2, accelZMps2, accelZMps2);
    accelZMax_ = std::abs(accelZMps2);
    if (!isPositive(snapMax_) || !isPositive(jerkMax_) || !isPositive(accelMax_) || !isPositive(velMax_)) {
        init();
        return;
    }
    addSegments(length);
    if (!valid()) init();
}

void SCurve::setSpeedMax(double speedXyMps, double speedUpMps, double speedDownMps) {
    // SCurve::set_speed_max. Accelerations are fixed when a leg is made; only the speed can change, and only
    // from the present time on.
    if (segments_ != kSegments) return;
    const double trackSpeed = kinematicLimit(delta_, speedXyMps, speedUpMps, speedDownMps);
    if (isEqual(velMax_, trackSpeed) || isZero(trackSpeed)) return;
    velMax_ = trackSpeed;
    if (timeS_ >= seg_[kConst].endTimeS) return;  // already braking: nothing to change

    const double endPos = seg_[kDecelEnd].endPosM;
    double endSpeed = std::min(velMax_, seg_[kDecelEnd].endSpeed);

    if (isZero(timeS_)) {
        // Not started: plan it again at the new speed.
        const double startSpeed = std::min(velMax_, seg_[kInit].endSpeed);
        segments_ = kInit;
        addSegment(segments_, 0.0, Jerk::Constant, 0.0, 0.0, 0.0, 0.0);
        addSegments(endPos);
        setOriginSpeedMax(startSpeed);
        setDestinationSpeedMax(endSpeed);
        return;
    }

    if (timeS_ >= seg_[kAccelEnd].endTimeS && timeS_ <= seg_[kSpeedChangeEnd].endTimeS) {
        // In an earlier speed change: it becomes the acceleration, leaving the change segments free.
        seg_[kInit] = {Jerk::Constant, 0.0, seg_[kAccelEnd].endTimeS, seg_[kAccelEnd].endAccel, seg_[kAccelEnd].endSpeed, seg_[kAccelEnd].endPosM};
        for (int i = kInit + 1; i <= kAccelEnd; ++i) seg_[size_t(i)] = seg_[size_t(i + 7)];
        fillFlat(kAccelEnd + 1, kSpeedChangeEnd, kAccelEnd);
    } else if (timeS_ > seg_[kSpeedChangeEnd].endTimeS && timeS_ <= seg_[kConst].endTimeS) {
        // Cruising: the past collapses into the present position and speed.
        const State now = stateAt(timeS_);
        seg_[kInit] = {Jerk::Constant, 0.0, seg_[kSpeedChangeEnd].endTimeS, 0.0, seg_[kSpeedChangeEnd].endSpeed, seg_[kSpeedChangeEnd].endPosM};
        for (int i = kInit + 1; i <= kSpeedChangeEnd; ++i) seg_[size_t(i)] = {Jerk::Constant, 0.0, timeS_, 0.0, now.speed, now.distanceM};
    }

    if (timeS_ <= seg_[kAccelMax].endTimeS && isPositive(seg_[kAccelMax].endTimeS - seg_[kAccelMax - 1].endTimeS) &&
        velMax_ < seg_[kAccelEnd].endSpeed && isPositive(seg_[kAccelMax].endAccel)) {
        // Still in the constant acceleration: end it early, as close to the new speed as shortening it allows.
        const double startSpeed = seg_[kInit].endSpeed;
        const double lowest = seg_[kAccelEnd].endSpeed -
                              seg_[kAccelMax].endAccel * (seg_[kAccelMax].endTimeS - std::max(timeS_, seg_[kAccelMax - 1].endTimeS));
        PathTimes p = calculatePath(snapMax_, jerkMax_, startSpeed, accelMax_, std::max(lowest, velMax_), endPos * 0.5);
        int s = kInit + 1;
        addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
        addConstantJerk(s, p.t4S, 0.0);
        addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
        seg_[kAccelEnd].endAccel = 0.0;
        fillFlat(kAccelEnd + 1, kConst, kAccelEnd);
        p = calculatePath(snapMax_, jerkMax_, 0.0, accelMax_, std::max(lowest, velMax_), endPos * 0.5);
        s = kConst + 1;
        addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
        addConstantJerk(s, p.t4S, 0.0);
        addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
        seg_[kDecelEnd].endAccel = 0.0;
        seg_[kDecelEnd].endSpeed = std::max(0.0, seg_[kDecelEnd].endSpeed);
        extendCruiseTo(endPos);
    }

    // The speed change itself, in segments 8-14, where the cruise has room for it: the firmware estimates a
    // change as 12 jerk times long and makes it only if the remaining cruise lasts that long at the present speed.
    fillFlat(kAccelEnd + 1, kSpeedChangeEnd, kAccelEnd);
    const double cruiseSpeed = seg_[kAccelEnd].endSpeed;
    if (!isEqual(velMax_, cruiseSpeed)) {
        const double room = seg_[kConst].endPosM - seg_[kAccelEnd].endPosM;
        // (Copter 4.5 and 4.6 write this cube root as powf(x, 1/3), an integer 1/3 that makes it 1: the two differ
        // only for changes below 0.2 m/s with the default jerk and snap, where the ramp time then governs.)
        const double jerkTime = std::min(std::cbrt(std::abs(velMax_ - cruiseSpeed) * M_PI / (4.0 * snapMax_)), jerkMax_ * M_PI / (2.0 * snapMax_));
        PathTimes p;
        double jm = 0;
        if (velMax_ < cruiseSpeed && jerkTime * 12.0 < room / cruiseSpeed) {
            p = calculatePath(snapMax_, jerkMax_, velMax_, accelMax_, cruiseSpeed, room * 0.5);
            std::swap(p.t2S, p.t6S);
            jm = -p.jerkMps3;
        } else if (velMax_ > cruiseSpeed && room / (jerkTime * 12.0) > cruiseSpeed) {
            p = calculatePath(snapMax_, jerkMax_, cruiseSpeed, accelMax_, std::min(velMax_, room / (jerkTime * 12.0)), room * 0.5);
            jm = p.jerkMps3;
        }
        if (!isZero(jm) && !isNegative(p.t2S) && !isNegative(p.t4S) && !isNegative(p.t6S)) {
            int s = kAccelEnd + 1;
            addJerkBlock(s, p.jerkTimeS, jm, p.t2S);
            addConstantJerk(s, p.t4S, 0.0);
            addJerkBlock(s, p.jerkTimeS, -jm, p.t6S);
            seg_[kSpeedChangeEnd].endAccel = 0.0;
        }
    }

    // The deceleration from the (new) cruise speed.
    int s = kConst;
    endSpeed = std::min(endSpeed, seg_[kSpeedChangeEnd].endSpeed);
    addConstantJerk(s, 0.0, 0.0);
    if (endSpeed < seg_[kSpeedChangeEnd].endSpeed) {
        const PathTimes p = calculatePath(snapMax_, jerkMax_, endSpeed, accelMax_, seg_[kConst].endSpeed, endPos - seg_[kConst].endPosM);
        addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
        addConstantJerk(s, p.t4S, 0.0);
        addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
    } else {
        fillFlat(kConst + 1, kDecelEnd, kConst);
    }
    seg_[kDecelEnd].endAccel = 0.0;
    seg_[kDecelEnd].endSpeed = std::max(0.0, seg_[kDecelEnd].endSpeed);
    extendCruiseTo(endPos);
    if (!valid()) init();
}

double SCurve::setOriginSpeedMax(double speedMps) {
    // SCurve::set_origin_speed_max.
    if (segments_ != kSegments) return 0.0;
    speedMps = std::abs(speedMps);
    if (isEqual(seg_[kInit].endSpeed, speedMps)) return speedMps;
    const double length = delta_.norm();
    const double top = seg_[kAccelEnd].endSpeed;
    speedMps = std::min(speedMps, top);
    PathTimes p = calculatePath(snapMax_, jerkMax_, speedMps, accelMax_, top, length * 0.5);
    int s = kInit;
    addSegment(s, 0.0, Jerk::Constant, 0.0, 0.0, speedMps, 0.0);
    addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
    addConstantJerk(s, p.t4S, 0.0);
    addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
    seg_[kAccelEnd].endAccel = 0.0;
    // An acceleration that does not fit half the leg is shifted to start before the origin.
    const double dP = std::min(0.0, length * 0.5 - seg_[kAccelEnd].endPosM);
    const double dT = dP / seg_[kAccelEnd].endSpeed;
    for (int i = kInit; i <= kAccelEnd; ++i) {
        seg_[size_t(i)].endTimeS += dT;
        seg_[size_t(i)].endPosM += dP;
    }
    fillFlat(kAccelEnd + 1, kSpeedChangeEnd, kAccelEnd);
    s = kConst;
    addConstantJerk(s, 0.0, 0.0);
    p = calculatePath(snapMax_, jerkMax_, 0.0, accelMax_, seg_[kConst].endSpeed, length * 0.5);
    addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
    addConstantJerk(s, p.t4S, 0.0);
    addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
    seg_[kDecelEnd].endAccel = 0.0;
    seg_[kDecelEnd].endSpeed = std::max(0.0, seg_[kDecelEnd].endSpeed);
    extendCruiseTo(length);
    if (!valid()) {
        init();
        return 0.0;
    }
    return speedMps;
}

void SCurve::setDestinationSpeedMax(double speedMps) {
    // SCurve::set_destination_speed_max.
    if (segments_ != kSegments) return;
    speedMps = std::abs(speedMps);
    if (isEqual(seg_[kDecelEnd].endSpeed, speedMps)) return;
    const double length = delta_.norm();
    const double top = seg_[kConst].endSpeed;
    speedMps = std::min(speedMps, top);
    const PathTimes p = calculatePath(snapMax_, jerkMax_, speedMps, accelMax_, top, length * 0.5);
    int s = kConst;
    addConstantJerk(s, 0.0, 0.0);
    addJerkBlock(s, p.jerkTimeS, -p.jerkMps3, p.t6S);
    addConstantJerk(s, p.t4S, 0.0);
    addJerkBlock(s, p.jerkTimeS, p.jerkMps3, p.t2S);
    seg_[kDecelEnd].endAccel = 0.0;
    seg_[kDecelEnd].endSpeed = std::max(0.0, seg_[kDecelEnd].endSpeed);
    extendCruiseTo(length);
    if (!valid()) init();
}

double SCurve::timeEnd() const { return endTime(kDecelEnd); }

bool SCurve::braking() const { return segments_ != kSegments || timeS_ >= seg_[kConst].endTimeS; }

SCurve::State SCurve::stateAt(double tS) const {
    // SCurve::get_jerk_accel_vel_pos_at_time: the first segment not yet ended at tS, integrated from the end of
    // the one before (before segment 0 and after the last, the state of that end held).
    State r;
    if (segments_ != kSegments) return r;
    int k = kSegments;
    for (int i = 0; i < kSegments; ++i)
        if (tS < seg_[size_t(i)].endTimeS) {
            k = i;
            break;
        }
    Jerk type = Jerk::Constant;
    double jm = 0, ramp = 0;
    const Segment* from = nullptr;
    if (k == 0) {
        from = &seg_[0];
    } else if (k == kSegments) {
        from = &seg_[kSegments - 1];
    } else {
        type = seg_[size_t(k)].type;
        jm = seg_[size_t(k)].jerk;
        ramp = seg_[size_t(k)].endTimeS - seg_[size_t(k - 1)].endTimeS;
        from = &seg_[size_t(k - 1)];
    }
    const double t = tS - from->endTimeS, a0 = from->endAccel, v0 = from->endSpeed, p0 = from->endPosM;
    if (type == Jerk::Constant || !isPositive(ramp)) {
        const double j = type == Jerk::Constant ? jm : 0.0;
        r.jerk = j;
        r.accel = a0 + j * t;
        r.speed = v0 + a0 * t + 0.5 * j * t * t;
        r.distanceM = p0 + v0 * t + 0.5 * a0 * t * t + j * t * t * t / 6.0;
    } else {
        const double alpha = jm / 2.0, beta = M_PI / ramp, s = std::sin(beta * t), c = std::cos(beta * t);
        const double sign = type == Jerk::Rising ? 1.0 : -1.0;  // falling: j = alpha (1 + cos)
        r.jerk = alpha * (1.0 - sign * c);
        r.accel = a0 + alpha * t - sign * alpha / beta * s;
        r.speed = v0 + a0 * t + alpha * t * t / 2.0 + sign * alpha / (beta * beta) * (c - 1.0);
        r.distanceM = p0 + v0 * t + a0 * t * t / 2.0 + alpha * t * t * t / 6.0 - sign * alpha / (beta * beta) * t + sign * alpha / (beta * beta * beta) * s;
    }
    r.distanceM = std::max(0.0, r.distanceM);
    return r;
}

void SCurve::addAlongTrack(double tS, Eigen::Vector3d& pos, Eigen::Vector3d& vel, Eigen::Vector3d& accel) const {
    if (segments_ != kSegments) return;
    const double length = delta_.norm();
    if (isZero(length)) return;
    const Eigen::Vector3d unit = delta_ / length;
    const State s = stateAt(tS);
    pos += unit * s.distanceM;
    vel += unit * s.speed;
    accel += unit * s.accel;
}

bool SCurve::advanceTargetAlongTrack(SCurve& prev, SCurve& next, double waypointRadiusM, double accelCornerMps2, bool fastWaypoint,
                                     double dtS, Eigen::Vector3d& pos, Eigen::Vector3d& vel, Eigen::Vector3d& accel) {
    // SCurve::advance_target_along_track. The target is the sum of the legs' displacements: the previous leg's
    // remainder (its position less its whole length), this leg's progress and, once the corner has begun, the next
    // leg's progress, so a corner is a blend of braking on one leg and accelerating on the next.
    prev.timeS_ = std::min(prev.timeS_ + dtS, prev.timeEnd());
    prev.addAlongTrack(prev.timeS_, pos, vel, accel);
    pos -= prev.delta_;
    timeS_ = std::min(timeS_ + dtS, timeEnd());
    addAlongTrack(timeS_, pos, vel, accel);
    bool done = finished();
    const double toGo = timeRemainingS();
    if (fastWaypoint && isZero(next.timeS_) && timeS_ >= endTime(kConst) && toGo <= next.endTime(kAccelEnd)) {
        // The corner may begin now if its middle (half the remaining time on, on both legs) lies within the
        // waypoint radius, below both legs' speed limits and within the corner and vertical accelerations.
        Eigen::Vector3d turnPos = -delta_, turnVel = Eigen::Vector3d::Zero(), turnAccel = Eigen::Vector3d::Zero();
        addAlongTrack(timeS_ + toGo * 0.5, turnPos, turnVel, turnAccel);
        next.addAlongTrack(toGo * 0.5, turnPos, turnVel, turnAccel);
        const double speedMin = std::min(velMax_, next.velMax_);
        const double accelZ = std::min(accelZMax_, next.accelZMax_);
        if (turnPos.norm() < waypointRadiusM && turnVel.norm() < speedMin && turnAccel.head<2>().norm() < accelCornerMps2 &&
            std::abs(turnAccel.z()) < accelZ) {
            next.timeS_ = std::min(next.timeS_ + dtS, next.timeEnd());
            next.addAlongTrack(next.timeS_, pos, vel, accel);
        }
    } else if (!isZero(next.timeS_)) {
        next.timeS_ = std::min(next.timeS_ + dtS, next.timeEnd());
        next.addAlongTrack(next.timeS_, pos, vel, accel);
        // The waypoint counts as passed half way through the corner.
        if (next.timeS_ >= timeRemainingS()) done = true;
    }
    return done;
}

} // namespace fp
