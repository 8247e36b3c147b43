#pragma once

#include "flight/FlightMetrics.h"
#include "plan/FlightSchedule.h"
#include "plan/Verdict.h"

#include <optional>
#include <vector>

namespace fp {

// What the verdict asks of the formation as ArduCopter flies the files (docs/planner.md "The formation as it is
// flown"): the flown track, rounded corners included, out of every safety cylinder; each pair's plan-view
// distance within kFlightFormationToleranceM of nominal while all are airborne; the drones at least their safe
// radii plus the margin apart; each waypoint passed within kArrivalSpreadToleranceS; heights in the band over
// the cruise; a synchronised start.
inline constexpr double kFlightFormationToleranceM = 0.3;
inline constexpr double kArrivalSpreadToleranceS = 0.25;

struct FlightCheckOptions {
    std::optional<double> cruiseSpeedMps;   // the export's cruise speed, else the mission's
    std::optional<int> startSecondOfDay;    // the export's start time (UTC second of the day)
    AltitudeFrame frame = AltitudeFrame::RelativeToHome;
    // A plan without a start time cannot be flown by hand as a formation: the command line requires one for its
    // files (--start-utc); the app judges the plan for the start time its export dialog will give; studies and
    // benchmarks judge the flight, which is the same at any start time.
    bool requireStartTime = false;
};

struct FlightCheck {
    FlightSchedule schedule;        // what the files say (speeds, stops, start), the model's flight of them and its metrics
    std::vector<Finding> findings;  // for the verdict
};

// pathSafeAsDrawn: the audit found the polylines clear (FlightScheduleOptions::remedies).
FlightCheck checkFlight(const Workspace& ws, const FormationPath& path, const FlightCheckOptions& options = {}, bool pathSafeAsDrawn = true);
// How many flights checkFlight has scheduled and flown in this process, on any thread: the tests' count of the
// work an export does (the flight is scheduled once per export, by the export dialog's preview).
long long flightChecksRun();

// One sentence for an operator: flight time and what the flown formation shows, and whether it holds.
std::string flightSummary(const FlightCheck& check);

} // namespace fp
