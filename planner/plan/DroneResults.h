#pragma once

#include "plan/Planner.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace fp {

// The plan per drone, as the operator reads it in a ground station's mission table: each row of the drone's
// exported file with what the flight model made of it, and the drone's totals. The numbers come from the plan's
// own schedule and flight (the ones the verdict judged), and from the audit's leg geometry.
struct DroneResultRow {
    int seq = 0;                  // the row's number in the file (0: home)
    int command = 0;              // MAV_CMD
    std::string commandName;      // "NAV_WAYPOINT", "DO_CHANGE_SPEED", ...
    bool hasPosition = false;     // a row with a place: lat, lon, alt below mean something
    double latDeg = 0, lonDeg = 0;
    double altM = 0;              // as the file writes it, in its frame
    int frame = 0;                // MAV_FRAME of that altitude (0 absolute, 3 relative to home, 10 above terrain)
    double speedMps = 0;          // ground speed: the DO_CHANGE_SPEED's own, or in effect on the leg to a NAV_WAYPOINT; NaN otherwise
    double reachedS = 0;          // when the model reaches it (a waypoint) or completes it (take-off, delay, land),
                                  // a speed change when it runs: seconds after the start; NaN when never (or home)
    double legClearanceM = 0;     // the straight leg to this waypoint: least clearance beyond the safe radius to any
                                  // obstacle's safety cylinder; NaN for a row without a leg, or with no obstacle
    std::string clearanceObstacle;  // which obstacle, by the name the app shows
    int pathPoint = -1;           // the drone's path point this row flies to (0: its slot over take-off), else -1
    bool editable = false;        // a free waypoint: moving it moves the formation's waypoint (centroidForDroneMove)
};

struct DroneResult {
    std::string name;
    std::vector<DroneResultRow> rows;
    double flightTimeS = 0;          // switched on to touchdown, as flown by the model
    double distanceM = 0;            // the flown track's length
    double leastClearanceM = 0;      // flown, beyond the safe radius (kClearanceSearchM: nothing within that)
    std::string clearanceObstacle;   // empty: none within kClearanceSearchM
    double leastSeparationM = 0;     // flown, centre to centre, to the nearest other drone
    std::string nearestDrone;
    std::optional<double> enduranceS;  // the mission's; unset: no battery figures
    double reservePct = 0;
    double usableS = 0;              // endurance less the reserve
    double batteryNeededPct = 0;     // flight time over endurance
    bool withinEndurance = true;     // flight time <= usable
};

// Per drone, from the plan's schedule and flight (empty when it was not flown: a cancelled run).
std::vector<DroneResult> droneResults(const PlanResult& plan);

// The centroid path after moving one drone's waypoint (its path point, a free waypoint) to targetM (local metres,
// absolute height): the formation's waypoint moves by the same offset, so the formation stays rigid, and the
// formation's heading there follows the new path; the offset is corrected a few times so that the drone's
// waypoint ends where it was put (within 0.01 mm, or as near as eight rounds come). Empty for a point that is not
// a free waypoint.
std::vector<Eigen::Vector3d> centroidForDroneMove(const Workspace& ws, const FormationPath& path, size_t drone, int pathPoint,
                                                  const Eigen::Vector3d& targetM);

// The same for a row edited in the table: its latitude, longitude and altitude in the row's frame. Empty with
// why set when the row is not a free waypoint or the altitude has no height in that frame.
std::vector<Eigen::Vector3d> centroidForRowEdit(const PlanResult& plan, size_t drone, int seq, double latDeg, double lonDeg, double altM,
                                                std::string* why = nullptr);

} // namespace fp
