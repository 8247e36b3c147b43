#pragma once

namespace fp {

// How the formation is flown: the centroid's cruise speed and what each drone's autopilot (ArduCopter) can do.
// Defaults are ArduCopter 4.x's own (libraries/AC_WPNav/AC_WPNav.cpp, ArduCopter/Parameters.cpp), so a mission
// that says nothing flies as a stock copter does; docs/planner.md "Flight schedule" lists them with their limits.
struct FlightSpec {
    double cruiseSpeedMps = 2.0;        // the centroid's ground speed (why 2 m/s: docs/planner.md "Flight schedule")
    double maxSpeedMps = 10.0;          // a drone's horizontal limit: WPNAV_SPEED's default, 1000 cm/s (range 20-2000)
    double minSpeedMps = 0.2;           // ArduCopter ignores a DO_CHANGE_SPEED below WPNAV_WP_SPEED_MIN (20 cm/s)
    double climbSpeedMps = 2.5;         // WPNAV_SPEED_UP, 250 cm/s (range 10-1000)
    double descentSpeedMps = 1.5;       // WPNAV_SPEED_DN, 150 cm/s (range 10-500)
    double accelMps2 = 2.5;             // WPNAV_ACCEL, 250 cm/s/s (range 50-500)
    double accelZMps2 = 1.0;            // WPNAV_ACCEL_Z, 100 cm/s/s (range 50-500)
    double landSpeedMps = 0.5;          // LAND_SPEED, 50 cm/s: the final descent, below LAND_ALT_LOW
    double landAltLowM = 10.0;          // LAND_ALT_LOW, 1000 cm: above it LAND descends at WPNAV_SPEED_DN
    double waypointRadiusM = 2.0;       // WPNAV_RADIUS, 200 cm: bounds how far a corner is cut
    double maxHeadingChangeDeg = 25.0;  // the formation's heading may turn at most this much per waypoint
    double separationMarginM = 0.2;     // drones keep the sum of their safe radii plus this from each other
};

} // namespace fp
