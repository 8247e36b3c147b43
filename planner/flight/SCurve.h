#pragma once

#include <Eigen/Core>

#include <array>

namespace fp {

// One straight leg of a waypoint mission as ArduCopter 4.1 and later plans and flies it: ArduPilot's SCurve
// (libraries/AP_Math/SCurve.cpp), re-implemented from its source with our own algebra (docs/planner.md "Flight
// model"). The leg's speed along the track is a jerk-limited profile of 23 time segments: the start (0), the
// acceleration from the start speed (1-7), a speed change (8-14, used when the speed limit changes in flight),
// the constant-speed cruise (15) and the deceleration (16-22). Each acceleration is three jerk segments: a
// raised-cosine ramp of the jerk up to its peak (snap-limited), a constant jerk, a ramp down; then constant
// acceleration; then the same mirrored. Positions, speeds and accelerations are along the track (metres); the
// 3D limits come from the horizontal and vertical ones through the track's slope (kinematicLimit).
//
// Thresholds are the firmware's: it computes in single precision and compares against FLT_EPSILON
// (AP_Math is_zero, is_positive); we compute in double with the same thresholds, so the decisions are its
// decisions and the figures agree to single-precision rounding.
class SCurve {
public:
    // calculate_path's answer: the jerk peak and the four segment durations of a speed change from v0 towards
    // velMax within length, with the accelerations limited to accelMax (all zero when no change is possible).
    struct PathTimes {
        double jerkMps3 = 0, jerkTimeS = 0, t2S = 0, t4S = 0, t6S = 0;
    };
    // SCurve::calculate_path (the function ArduPilot's own unit tests check, libraries/AP_Math/tests/test_scurve.cpp).
    static PathTimes calculatePath(double snapMax, double jerkMax, double v0, double accelMax, double velMax, double lengthM);

    SCurve() { init(); }
    void init();

    // SCurve::calculate_track for a straight leg (Copter never asks for an arc from a mission of NAV_WAYPOINTs).
    void calculateTrack(const Eigen::Vector3d& originM, const Eigen::Vector3d& destinationM, double speedXyMps, double speedUpMps,
                        double speedDownMps, double accelXyMps2, double accelZMps2, double snapMax, double jerkMax);

    // SCurve::set_speed_max: a new speed limit for a leg that may be under way. Applied in full only where the
    // leg has room (a change needs about 12 jerk times of cruise); otherwise in part, or not at all.
    void setSpeedMax(double speedXyMps, double speedUpMps, double speedDownMps);
    // SCurve::set_origin_speed_max / set_destination_speed_max (a leg that starts or ends moving).
    double setOriginSpeedMax(double speedMps);
    void setDestinationSpeedMax(double speedMps);

    // SCurve::advance_target_along_track: moves this leg (and the previous one's tail, and the next one once the
    // corner has begun) on by dt; pos must hold this leg's origin and is returned as the target. True once the
    // target has passed the middle of the corner into the next leg (fast waypoint) or reached the destination.
    bool advanceTargetAlongTrack(SCurve& prev, SCurve& next, double waypointRadiusM, double accelCornerMps2, bool fastWaypoint, double dtS,
                                 Eigen::Vector3d& pos, Eigen::Vector3d& vel, Eigen::Vector3d& accel);

    bool finished() const { return timeS_ >= timeEnd(); }
    bool braking() const;
    bool isZeroLength() const { return segments_ != kSegments; }
    const Eigen::Vector3d& originToDestination() const { return delta_; }
    double timeElapsedS() const { return timeS_; }
    double timeEnd() const;
    double timeRemainingS() const { return timeEnd() - timeS_; }
    double speedLimitMps() const { return velMax_; }   // along the track
    double accelLimitMps2() const { return accelMax_; }
    double lengthM() const { return delta_.norm(); }

    // Along-track jerk, acceleration, speed and distance at time t of this leg (get_jerk_accel_vel_pos_at_time).
    struct State {
        double jerk = 0, accel = 0, speed = 0, distanceM = 0;
    };
    State stateAt(double tS) const;

    // Segment end times, for tests and for the flight's timing: the end of the acceleration (7), of the speed
    // change (14), of the cruise (15, where braking starts) and of the deceleration (22).
    double accelEndS() const { return endTime(kAccelEnd); }
    double decelStartS() const { return endTime(kConst); }

private:
    enum class Jerk { Constant, Rising, Falling };
    struct Segment {
        Jerk type = Jerk::Constant;
        double jerk = 0;  // the constant jerk, or the peak of a ramp
        double endTimeS = 0, endAccel = 0, endSpeed = 0, endPosM = 0;
    };
    static constexpr int kSegments = 23, kInit = 0, kAccelMax = 4, kAccelEnd = 7, kSpeedChangeEnd = 14, kConst = 15, kDecelEnd = 22;

    double endTime(int i) const { return segments_ == kSegments ? seg_[size_t(i)].endTimeS : 0.0; }
    void addSegment(int& index, double endTimeS, Jerk type, double jerk, double endAccel, double endSpeed, double endPosM);
    void addConstantJerk(int& index, double durationS, double jerk);
    void addRisingJerk(int& index, double rampS, double peakJerk);
    void addFallingJerk(int& index, double rampS, double peakJerk);
    void addJerkRamp(int& index, double rampS, double peakJerk, Jerk kind);
    void addJerkBlock(int& index, double rampS, double peakJerk, double constantS);
    void addSegments(double lengthM);
    void fillFlat(int first, int last, int from);
    void extendCruiseTo(double lengthM);
    bool valid() const;
    // Position, speed and acceleration along the track, added to pos, vel, accel as 3D vectors.
    void addAlongTrack(double tS, Eigen::Vector3d& pos, Eigen::Vector3d& vel, Eigen::Vector3d& accel) const;

    double snapMax_ = 0, jerkMax_ = 0, accelMax_ = 0, accelZMax_ = 0, velMax_ = 0, timeS_ = 0;
    int segments_ = 0;
    std::array<Segment, kSegments> seg_{};
    Eigen::Vector3d delta_{0, 0, 0};
};

// AP_Math's kinematic_limit: the largest magnitude along a 3D direction (up positive) that keeps the horizontal
// part within maxXy and the vertical part within maxUp (climbing) or maxDown (descending).
double kinematicLimit(const Eigen::Vector3d& direction, double maxXy, double maxUp, double maxDown);

} // namespace fp
