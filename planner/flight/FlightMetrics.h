#pragma once

#include "flight/CopterModel.h"
#include "mission/Mission.h"

#include <string>
#include <vector>

namespace fp {

// What a flight of the formation shows, measured on the drones' trajectories sampled in time: how long each
// flies, how far the formation strays from its shape while all are airborne, how close any two come and when,
// and how far apart in time the drones pass each waypoint.
struct FlightSample {
    double timeS = 0.0;
    std::vector<Eigen::Vector3d> positionsM;
    double formationErrorM = 0.0;   // the largest |plan-view distance - nominal| over the pairs
    double leastSeparationM = 0.0;  // the least 3D distance over the pairs
};

struct FlightMetrics {
    std::vector<std::string> drones;
    std::vector<double> flightTimeS;       // per drone, take-off to touchdown
    double missionTimeS = 0.0;             // until the last touches down
    double allAirborneFromS = 0.0, allAirborneToS = 0.0;
    double maxFormationErrorM = 0.0;       // plan view, while all are airborne
    double maxFormationErrorAtS = 0.0;
    std::string formationErrorPair;        // "UAV1-UAV2"
    double minSeparationM = 1e9;           // 3D, centre to centre, over the whole flight
    double minSeparationAtS = 0.0;
    std::string separationPair;
    double separationRequiredM = 0.0;      // that pair's safe radii plus the margin
    double separationNominalM = 0.0;       // that pair's nominal plan-view distance
    double worstSeparationDeficitM = -1e9; // largest (required - distance) over pairs and time; > 0: too close
    std::vector<double> arrivalSpreadS;    // per NAV_WAYPOINT (when every drone has the same count)
    double maxArrivalSpreadS = 0.0;
    int worstArrivalWaypoint = -1;         // 1-based NAV_WAYPOINT number
    std::vector<FlightSample> series;      // when asked for
};

struct MeasureOptions {
    double stepS = 0.05;
    double separationMarginM = 0.2;
    bool keepSeries = false;
};

// drones: the mission's specs (offsets give each pair's nominal distance, safe radii the required separation),
// in the same order as the trajectories.
FlightMetrics measureFlight(const std::vector<DroneTrajectory>& flights, const std::vector<DroneSpec>& drones,
                            const MeasureOptions& options = {});

} // namespace fp
