#pragma once

#include "export/WaypointsWriter.h"
#include "flight/FlightMetrics.h"
#include "flight/FlownTrack.h"
#include "formation/Formation.h"
#include "interop/MissionItem.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

// Time as part of the plan: what each drone's file says so that three ArduCopters, each flying its own file in
// AUTO, fly as one formation (docs/planner.md "Flight schedule").
// - The drones are switched to AUTO by hand, in any order, before the start time; each takes off, climbs to its
//   slot and waits there (NAV_DELAY to the start's time of day), so all leave together.
// - Where the formation does not turn, the three drones' legs are the same vectors: they get the same speeds,
//   ArduCopter plans and blends their corners the same, and they stay in formation whatever the details of its
//   navigation. The centroid flies at the cruise speed, slower on a leg where a drone would exceed WPNAV_SPEED or
//   its climb or descent rate.
// - Where the formation turns, the drones' legs differ: the turning legs are flown from rest to rest, the drones
//   stopping before and after them and leaving each stop together at a whole second (a NAV_DELAY to that second
//   of the minute), each drone's speed chosen with the flight model so that all take the leg's time.
// - The result is flown with the flight model (flight/AutoFlight.h); where the rounded track of a blended corner
//   comes too close to an obstacle or the formation strays, the drones stop at that waypoint too, and the schedule
//   is flown again.
struct FlightScheduleOptions {
    std::optional<double> cruiseSpeedMps;     // else the mission's
    std::optional<int> startSecondOfDay;      // the export's start time; without one the flight is planned for a
                                              // placeholder (it is the same flight at any start time)
    AltitudeFrame frame = AltitudeFrame::RelativeToHome;
    double dtS = 0.0025;                      // the model's step (ArduCopter's 400 Hz loop)
    // Stops and slowed legs where the flown track needs them. Off for a path unsafe as drawn (its polyline enters a
    // safety cylinder or the ground): no schedule makes that safe, and its remedies would only spend rounds (seconds).
    bool remedies = true;
};

struct FlightSchedule {
    bool ok = true;                             // every leg could be given speeds that keep the drones together
    double cruiseSpeedMps = 0.0;
    int startSecondOfDay = 0;                   // the one flown (the placeholder when none was given)
    bool startGiven = false;
    std::vector<double> legSpeedMps;            // per leg j (path point j to j + 1): the centroid's ground speed
    std::vector<std::string> legLimitedBy;      // per leg: "" (the cruise speed) or what slowed it
    std::vector<bool> legTurns;                 // per leg: the drones' legs differ (the formation turns on it)
    std::vector<std::vector<double>> droneLegSpeedsMps;  // [drone][leg]: the DO_CHANGE_SPEED written for that leg
    std::vector<WaypointStop> stops;            // where the drones stop and leave together
    std::vector<std::string> stopReasons;       // per stop
    WaypointsOptions exportOptions;             // the frame, start and stops; the leg speeds per drone above
    std::vector<std::vector<MissionItem>> items;  // [drone]: the rows the files hold
    std::vector<FlownTrack> flights;            // the model's flight of those rows
    FlightMetrics metrics;                      // measured on those flights (separation margin the mission's)
    std::vector<double> switchOnS;              // when each drone was switched to AUTO in that flight (shared clock)
    double startS = 0.0;                        // the start time on the shared clock
    double takeoffNeedS = 0.0;                  // switched on to waiting at its slot: the longest of the drones
    double cruiseS = 0.0;                       // the first leg begins to the last waypoint reached
    double centroidHorizontalM = 0.0;
    double cruiseFactor = 0.0;                  // cruiseS over the centroid's length at the cruise speed
    std::vector<std::string> problems;          // legs slowed, stops made, what could not be kept
};

// The schedule's rules of thumb, each from the flight model's figures (docs/planner.md "Flight schedule").
inline constexpr double kLegsEqualM = 0.01;           // legs this close (plan view) fly as one
inline constexpr double kSyncMarginS = 0.5;           // a stop's whole second is at least this after the last arrival
inline constexpr double kSwitchOnSkewS = 1.5;         // the flight the verdict judges: drones switched on this far apart
inline constexpr double kSwitchOnMarginS = 5.0;       // and the last this long before the start beyond its take-off
inline constexpr int kMaxStopRounds = 24;             // flights of the schedule that may each add a stop or slow a stretch
inline constexpr int kMaxUndoTrials = 16;             // schedules flown to undo remedies a later one made needless
inline constexpr double kLeastStretchSpeedMps = 0.5;  // a stretch is slowed to no less than this
inline constexpr double kTurnThroughSpeedMps = 1.2;   // a turning leg flown through is slowed to this before it gets stops
inline constexpr double kStopFormationErrorM = 0.25;  // flown through, a corner that strays more than this becomes a stop
inline constexpr double kStopArrivalSpreadS = 0.2;    // and one the drones pass further apart in time than this
inline constexpr double kCruiseFactorLimit = 1.6;     // the cruise at most this times the centroid's length at cruise speed
inline constexpr int kPlaceholderStartSecondOfDay = 12 * 3600;
inline constexpr double kFitStepS = 0.005;            // the model's step while fitting speeds (the verdict's flight is at dtS)

FlightSchedule scheduleFlight(const Workspace& ws, const FormationPath& path, const FlightScheduleOptions& options = {});

// The leg of the path (index j: from point j to j + 1) being flown at time tS of the flights' clock: every drone
// has reached point j, not all point j + 1.
int legFlownAt(const std::vector<FlownTrack>& flights, size_t pathPoints, double tS);

// The same rows for one drone, as exported (the items of schedule.items), for a reader that has only the plan.
std::vector<MissionItem> scheduledMissionItems(const Workspace& ws, const FormationPath& path, const FlightSchedule& schedule, size_t drone);

} // namespace fp
