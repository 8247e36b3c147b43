#include "flight/WaypointNav.h"

#include <algorithm>
#include <cmath>

namespace fp {

WaypointNav::WaypointNav(const VehicleParams& params) : params_(params) {
    jerk_ = scurveJerkMps3(params);
    snap_ = scurveSnapMps4(params);
    accelCorner_ = cornerAccelMps2(params);
    init(Eigen::Vector3d::Zero());
}

void WaypointNav::init(const Eigen::Vector3d& stopPointM, double speedXyMps) {
    speedXy_ = std::max(speedXyMps > 0 ? speedXyMps : params_.wpnavSpeedMps, 0.1);
    speedUp_ = params_.wpnavSpeedUpMps;
    speedDown_ = params_.wpnavSpeedDnMps;
    prev_.init();
    this_.init();
    next_.init();
    reached_ = true;
    fast_ = false;
    origin_ = destination_ = pos_ = stopPointM;
    vel_.setZero();
    accel_.setZero();
}

void WaypointNav::setSpeedXy(double speedMps) {
    // AC_WPNav::set_speed_NE_cms, then update_track_with_speed_accel_limits: both the leg flown and the one
    // planned ahead take the new limit as SCurve::set_speed_max allows.
    if (!(speedMps >= 0.1) || !(speedXy_ > 0)) return;
    speedXy_ = speedMps;
    this_.setSpeedMax(speedXy_, speedUp_, speedDown_);
    next_.setSpeedMax(speedXy_, speedUp_, speedDown_);
}

void WaypointNav::setSpeedUp(double speedMps) {
    speedUp_ = std::abs(speedMps);
    this_.setSpeedMax(speedXy_, speedUp_, speedDown_);
    next_.setSpeedMax(speedXy_, speedUp_, speedDown_);
}

void WaypointNav::setSpeedDown(double speedMps) {
    speedDown_ = std::abs(speedMps);
    this_.setSpeedMax(speedXy_, speedUp_, speedDown_);
    next_.setSpeedMax(speedXy_, speedUp_, speedDown_);
}

void WaypointNav::setDestination(const Eigen::Vector3d& destinationM) {
    // A destination given before the last was reached re-initialises the controller where its target is.
    if (!reached_) init(pos_, speedXy_);
    prev_ = this_;
    origin_ = destination_;
    destination_ = destinationM;
    if (fast_ && !next_.finished()) {
        this_ = next_;  // already planned, and in a corner already under way
    } else {
        this_.calculateTrack(origin_, destination_, speedXy_, speedUp_, speedDown_, params_.wpnavAccelMps2, params_.wpnavAccelZMps2, snap_, jerk_);
    }
    next_.init();
    fast_ = false;
    reached_ = false;
}

void WaypointNav::setDestinationNext(const Eigen::Vector3d& nextDestinationM) {
    next_.calculateTrack(destination_, nextDestinationM, speedXy_, speedUp_, speedDown_, params_.wpnavAccelMps2, params_.wpnavAccelZMps2, snap_, jerk_);
    fast_ = true;
}

void WaypointNav::update(double dtS) {
    // With the target followed exactly, the firmware's two time scalers (the target running ahead of the
    // aircraft, the terrain and pause offsets) are 1.
    pos_ = origin_;
    vel_.setZero();
    accel_.setZero();
    const bool finished = this_.advanceTargetAlongTrack(prev_, next_, params_.wpnavRadiusM, accelCorner_, fast_, dtS, pos_, vel_, accel_);
    if (!reached_ && finished) {
        // A fast waypoint is reached once the target passes its corner's middle; a stopping one when the aircraft
        // is within WPNAV_RADIUS of it too, which a target followed exactly is.
        reached_ = fast_ || (pos_ - destination_).squaredNorm() <= params_.wpnavRadiusM * params_.wpnavRadiusM;
    }
}

} // namespace fp
