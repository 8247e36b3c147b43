#pragma once

#include "mission/VehicleParams.h"

#include <optional>

namespace fp {

// How the formation is flown: the centroid's cruise speed, how fast the formation may turn, how far apart the
// drones keep, and the autopilot parameters the plan is made for (ArduCopter's defaults unless the mission or an
// operator's .param file gives the drones' own; docs/planner.md "Flight model").
struct FlightSpec {
    double cruiseSpeedMps = 2.0;        // the centroid's ground speed (why 2 m/s: docs/planner.md "Flight schedule")
    double maxHeadingChangeDeg = 25.0;  // the formation's heading may turn at most this much per waypoint
    double separationMarginM = 0.2;     // drones keep the sum of their safe radii plus this from each other
    // The battery: how long a drone flies on a charge (hovering and cruising alike, from switch-on to touchdown),
    // and the share of it kept in reserve. Unset: no drone's flight time is judged against a battery.
    std::optional<double> enduranceS;
    double batteryReservePct = 20.0;
    VehicleParams vehicle;
};

} // namespace fp
