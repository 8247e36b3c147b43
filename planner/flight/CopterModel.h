#pragma once

#include "mission/FlightSpec.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fp {

// A kinematic model of how ArduCopter 4.x flies an AUTO mission of TAKEOFF, NAV_WAYPOINTs (each after its own
// DO_CHANGE_SPEED) and LAND. Read from ArduPilot's source (docs/planner.md "Flight model"):
// - TAKEOFF climbs straight up at WPNAV_SPEED_UP with WPNAV_ACCEL_Z and is complete at its altitude; the first
//   leg starts from rest.
// - Each leg is a straight 3D track with a speed profile that starts and ends at rest (AC_WPNav's S-curve; here
//   a trapezoid: constant acceleration, no jerk limit): ground speed at most the leg's DO_CHANGE_SPEED, vertical
//   speed at most WPNAV_SPEED_UP / _DN, acceleration WPNAV_ACCEL horizontally and WPNAV_ACCEL_Z vertically.
// - At a waypoint followed by another ("fast waypoint") the next leg's profile starts while this one's is
//   still braking, and the two add up: the corner is rounded, not stopped at, and on a straight continuation the
//   speed does not dip. The overlap is the shorter of this leg's braking and the next leg's acceleration, cut
//   back so the rounded corner stays within WPNAV_RADIUS of the waypoint.
// - The last waypoint before LAND is stopped at; LAND descends straight down at WPNAV_SPEED_DN above
//   LAND_ALT_LOW and LAND_SPEED below it, to the ground.
// Positions are the sum of the legs' displacements, so the model flies the rounded corners, not the polyline.
struct DroneFlightPlan {
    std::string name;
    Eigen::Vector3d groundM{0, 0, 0};            // where it stands at take-off (absolute height: the ground)
    double takeoffHeightM = 0.0;                 // absolute height TAKEOFF climbs to
    std::vector<Eigen::Vector3d> waypointsM;     // NAV_WAYPOINTs in order
    std::vector<double> legSpeedMps;             // ground speed in force on the leg to waypointsM[k] (DO_CHANGE_SPEED)
    Eigen::Vector3d landM{0, 0, 0};              // LAND's spot, at the ground there
};

// One straight move with a trapezoid speed profile that starts and ends at rest.
struct Move {
    Eigen::Vector3d fromM{0, 0, 0};
    Eigen::Vector3d dirM{0, 0, 0};   // unit
    double lengthM = 0.0;
    double startS = 0.0;
    double peakMps = 0.0;            // along the track
    double accelMps2 = 1.0;          // along the track
    double durationS = 0.0;
    double distanceAt(double t) const;   // travelled at absolute time t, 0 .. lengthM
    double speedAt(double t) const;
    double accelTimeS() const { return peakMps / accelMps2; }
};

enum class FlightPhase { OnGround, TakingOff, Cruising, Landing, Landed };

struct DroneTrajectory {
    std::string name;
    Eigen::Vector3d startM{0, 0, 0};
    std::vector<Move> moves;              // take-off climb, each leg, the LAND moves
    std::vector<double> waypointTimesS;   // when each NAV_WAYPOINT is passed (middle of the corner's overlap)
    std::vector<double> legEndS;          // when each leg's own profile comes to rest (the next one has begun)
    double takeoffDoneS = 0.0;            // TAKEOFF complete
    double landingStartS = 0.0;           // LAND begins its descent
    double touchdownS = 0.0;              // on the ground
    std::vector<double> legPeakMps;       // the ground speed each leg reaches (below its setting on a short leg)

    Eigen::Vector3d positionAt(double t) const;
    Eigen::Vector3d velocityAt(double t) const;
    FlightPhase phaseAt(double t) const;
};

// Flies one drone's plan from t = 0 (the moment it starts its take-off).
DroneTrajectory flyDrone(const DroneFlightPlan& plan, const FlightSpec& spec);

// Speed and acceleration along a 3D direction for a horizontal speed setting, with ArduCopter's vertical limits.
void trackLimits(const Eigen::Vector3d& dir, double speedXyMps, const FlightSpec& spec, double& speedMps, double& accelMps2);

} // namespace fp
