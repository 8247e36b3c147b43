#pragma once

#include "flight/SCurve.h"
#include "mission/VehicleParams.h"

#include <Eigen/Core>

namespace fp {

// ArduCopter's straight-line waypoint controller, AC_WPNav (libraries/AC_WPNav/AC_WPNav.cpp, Copter 4.4-4.6), as
// far as a mission of NAV_WAYPOINTs uses it: three S-curve legs (the one before, for its tail in a corner; the
// one flown; the next, planned ahead when the waypoint is a "fast" one so the corner is blended), the desired
// horizontal speed a DO_CHANGE_SPEED sets, and when a waypoint counts as reached. Positions are local metres,
// up positive, in one altitude frame. The aircraft is taken to follow the controller's target exactly: tracking
// lag, wind and position error are outside the model (docs/planner.md says how the margins cover them).
class WaypointNav {
public:
    explicit WaypointNav(const VehicleParams& params);

    // wp_and_spline_init: the controller starts at stopPointM, at WPNAV_SPEED unless speedXyMps > 0 (Copter 4.5+
    // keeps a DO_CHANGE_SPEED given before, its desired_speed_override).
    void init(const Eigen::Vector3d& stopPointM, double speedXyMps = 0.0);
    // set_speed_NE_cms: ignored below ArduCopter's least speed; re-plans the legs under way (SCurve::set_speed_max).
    void setSpeedXy(double speedMps);
    // set_speed_up / set_speed_down (DO_CHANGE_SPEED of the climb or descent rate).
    void setSpeedUp(double speedMps);
    void setSpeedDown(double speedMps);
    // set_wp_destination_NEU_cm: the leg from the present destination to destinationM (the one planned ahead, when
    // the last waypoint was a fast one), and no next leg yet.
    void setDestination(const Eigen::Vector3d& destinationM);
    // set_wp_destination_next_NEU_cm: plans the next leg now, at the speed in force now, and makes the present
    // waypoint a fast one (flown through, its corner blended).
    void setDestinationNext(const Eigen::Vector3d& nextDestinationM);
    // advance_wp_target_along_track: moves the target on by dt.
    void update(double dtS);

    bool reachedDestination() const { return reached_; }
    bool fastWaypoint() const { return fast_; }
    const Eigen::Vector3d& targetPosM() const { return pos_; }
    const Eigen::Vector3d& targetVelMps() const { return vel_; }
    const Eigen::Vector3d& destinationM() const { return destination_; }
    double desiredSpeedXyMps() const { return speedXy_; }
    const SCurve& thisLeg() const { return this_; }
    const SCurve& nextLeg() const { return next_; }

private:
    VehicleParams params_;
    double jerk_ = 0, snap_ = 0, accelCorner_ = 0;
    double speedXy_ = 0, speedUp_ = 0, speedDown_ = 0;
    SCurve prev_, this_, next_;
    Eigen::Vector3d origin_{0, 0, 0}, destination_{0, 0, 0};
    bool fast_ = false, reached_ = true;
    Eigen::Vector3d pos_{0, 0, 0}, vel_{0, 0, 0}, accel_{0, 0, 0};
};

} // namespace fp
