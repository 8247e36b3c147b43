#pragma once

#include "flight/FlownTrack.h"
#include "mission/Workspace.h"

#include <string>
#include <vector>

namespace fp {

// What a formation's flight shows, measured on the drones' flown tracks (flight/AutoFlight.h) at every step of
// the shared clock: how far the formation strays from its shape while all are airborne, how close any two come,
// how far apart in time they pass each waypoint, how close the rounded track comes to any obstacle's safety
// cylinder, and the heights above the ground over the cruise.
struct FlightSample {
    double timeS = 0.0;
    std::vector<Eigen::Vector3d> positionsM;
    double formationErrorM = 0.0;   // the largest |plan-view distance - nominal| over the pairs
    double leastSeparationM = 0.0;  // the least 3D distance over the pairs
};

struct FlightMetrics {
    std::vector<std::string> drones;
    std::vector<double> flightTimeS;       // per drone, switched on to touchdown
    std::vector<double> distanceM;         // per drone, the flown track's 3D length
    std::vector<double> droneLeastSeparationM;  // per drone, the least 3D distance to any other drone over the flight
    std::vector<std::string> droneNearestDrone; // and which
    std::vector<double> droneLeastClearanceM;   // per drone, as leastClearanceM (kClearanceSearchM when nothing is near)
    std::vector<int> droneClearanceObstacle;    // and which obstacle (-1: none within the search)
    double firstSwitchOnS = 0.0;           // the shared clock's reading when the first drone was switched on
    double missionTimeS = 0.0;             // from then until the last touches down
    double cruiseStartS = 0.0, cruiseEndS = 0.0;  // the first leg away from the take-off spots begins; the last waypoint reached (shared clock)
    double allAirborneFromS = 0.0, allAirborneToS = 0.0;
    double maxFormationErrorM = 0.0;       // plan view, while all are airborne
    double maxFormationErrorAtS = 0.0;     // shared clock
    std::string formationErrorPair;        // "UAV1-UAV2"
    double minSeparationM = 0.0;           // 3D, centre to centre, over the whole flight
    double minSeparationAtS = 0.0;
    std::string separationPair;
    double separationRequiredM = 0.0;      // that pair's safe radii plus the margin
    double worstSeparationDeficitM = -1e9; // largest (required - distance) over pairs and time; > 0: too close
    std::vector<double> arrivalSpreadS;    // per NAV_WAYPOINT (when every drone has the same count) flown through; 0 for
                                           // one over the take-off spots (reached in each drone's own take-off) and for a
                                           // stop (the drones leave it together; the formation error covers the arrivals)
    double maxArrivalSpreadS = 0.0;
    int worstArrivalWaypoint = -1;         // 1-based NAV_WAYPOINT number
    // The flown track against the obstacles' safety cylinders (radius plus the drone's safe radius, up to the top
    // plus the safe radius): least clearance, negative inside, and where. Tracks more than kClearanceSearchM from
    // every cylinder report that distance as a floor.
    bool hasObstacles = false;
    double leastClearanceM = 0.0;
    double leastClearanceAtS = 0.0;
    std::string clearanceDrone;
    int clearanceObstacle = -1;
    Eigen::Vector2d clearanceWhereM{0, 0};
    // Height above the ground under each drone over the cruise (first leg to last waypoint).
    double minHeightM = 0.0, maxHeightM = 0.0;
    double minHeightAtS = 0.0, maxHeightAtS = 0.0;
    std::string minHeightDrone, maxHeightDrone;
    std::vector<FlightSample> series;      // when asked for
};

struct MeasureOptions {
    double stepS = 0.0;             // 0: the tracks' own step
    double separationMarginM = 0.2;
    bool keepSeries = false;
    double seriesStepS = 0.05;      // the series is kept at this step (the measures use every step)
};

inline constexpr double kClearanceSearchM = 5.0;

// drones: the mission's specs in the same order as the tracks (offsets give each pair's nominal distance, safe
// radii the required separation and the safety cylinders).
FlightMetrics measureFlight(const Workspace& ws, const std::vector<FlownTrack>& flights, const MeasureOptions& options = {});

} // namespace fp
