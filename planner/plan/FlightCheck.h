#pragma once

#include "flight/FlightMetrics.h"
#include "plan/FlightSchedule.h"
#include "plan/Verdict.h"

#include <vector>

namespace fp {

// What the verdict asks of the formation in flight (docs/planner.md "The formation as it is flown").
inline constexpr double kFlightFormationToleranceM = 0.3;  // each pair's plan-view distance off its nominal
inline constexpr double kArrivalSpreadToleranceS = 0.25;   // the drones pass each waypoint within this of each other
// Where the flown formation strays, the legs round the worst moment are slowed by 0.7 a round, for at most this
// many rounds and to no less than this share of the cruise speed.
inline constexpr int kFlightSlowRounds = 12;
inline constexpr double kFlightLeastSpeedScale = 0.25;

struct FlightCheck {
    FlightSchedule schedule;       // leg speeds that keep the drones together in time
    FlightMetrics metrics;         // the flight model's flight of the schedule
    std::vector<Finding> findings; // for the verdict
};

// Schedules the formation's legs, flies the schedule with the flight model every 0.05 s from take-off to
// touchdown, and checks every pair of drones at the same moment (the climb after take-off and the descent to
// landing included) against their safe radii plus the margin. Findings: two drones' safe radii overlapping
// (safety); closer than the margin allows, a schedule that cannot be flown, the formation out by more than
// kFlightFormationToleranceM or arrivals spread by more than kArrivalSpreadToleranceS (requirements); legs the
// formation is slowed on (notes), by a drone's limits or to keep the formation's shape in flight.
FlightCheck checkFlight(const Workspace& ws, const FormationPath& path);

// The same at another cruise speed (the export's choice): the drones' limit is raised to it where it is lower.
FlightCheck checkFlightAt(const Workspace& ws, const FormationPath& path, double cruiseSpeedMps);

// One sentence for an operator: flight time and what the model's flight shows, and whether it holds.
std::string flightSummary(const FlightCheck& check);

} // namespace fp
