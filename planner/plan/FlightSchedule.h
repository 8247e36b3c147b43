#pragma once

#include "flight/CopterModel.h"
#include "formation/Formation.h"

#include <string>
#include <vector>

namespace fp {

// Time as part of the plan: for every drone and leg the ground speed (written as a DO_CHANGE_SPEED before the
// leg) that makes all drones pass each waypoint together while each autopilot flies its own mission.
// Each leg's duration is set by the centroid's cruise speed; a leg on which any drone would exceed its speed,
// climb or descent limit is stretched, slowing the whole formation on it. The speeds are then corrected, with
// the flight model (flight/CopterModel.h), for what constant leg speeds miss: each drone's own take-off time
// (its ground and cruise height differ), acceleration from rest, and the speed changes at waypoints.
struct FlightSchedule {
    bool ok = true;                              // every drone passes every waypoint within kScheduleToleranceS
    std::vector<double> legDurationS;            // per formation leg j (waypoint j to j+1 of the path)
    std::vector<double> waypointTimeS;           // target passage of path waypoints 1 .. n+1 (index 0: waypoint 1)
    std::vector<std::string> legLimitedBy;       // per leg: "" (cruise speed) or what stretched it
    std::vector<DroneFlightPlan> drones;         // each drone's mission as flown, with its leg speeds
    std::vector<DroneTrajectory> flights;        // the model's flight of it
    double maxTimingErrorS = 0.0;                // largest |passage - target| left after the correction
    std::vector<std::string> problems;           // legs slowed, speeds an autopilot cannot fly, residual timing
};

inline constexpr double kScheduleToleranceS = 0.1;

// legSpeedScale (per leg, optional): the centroid flies leg j at cruise speed x legSpeedScale[j], so that a check
// of the flown formation can slow the legs where the drones stray (checkFlight).
FlightSchedule scheduleFlight(const Workspace& ws, const FormationPath& path, const std::vector<double>& legSpeedScale = {});

} // namespace fp
