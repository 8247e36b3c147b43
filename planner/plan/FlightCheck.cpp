#include "plan/FlightCheck.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fp {

FlightCheck checkFlight(const Workspace& ws, const FormationPath& path) {
    FlightCheck c;
    MeasureOptions mo;
    mo.separationMarginM = ws.flight.separationMarginM;
    c.schedule = scheduleFlight(ws, path);
    c.metrics = measureFlight(c.schedule.flights, ws.drones, mo);
    // Where the flown formation strays beyond its tolerances (shape, arrivals, or a schedule a drone cannot
    // keep on a leg too short to reach its speed), the legs round the worst place are flown slower: each drone's
    // accelerations and corners then take less time and need less speed, and the drones stay in step. The best
    // flight found is kept (slowing never moves a drone off the path).
    auto badness = [](const FlightSchedule& sc, const FlightMetrics& m) {
        return std::max({m.maxFormationErrorM / kFlightFormationToleranceM, m.maxArrivalSpreadS / kArrivalSpreadToleranceS,
                         sc.maxTimingErrorS / kScheduleToleranceS});
    };
    const size_t legs = c.schedule.legDurationS.size();
    std::vector<double> scale(legs, 1.0);
    double bad = badness(c.schedule, c.metrics);
    for (int round = 0; round < kFlightSlowRounds && bad > 1.0 && legs > 0; ++round) {
        size_t worst = 0;
        if (c.metrics.maxFormationErrorM / kFlightFormationToleranceM >= bad) {
            while (worst + 1 < legs && worst < c.schedule.waypointTimeS.size() && c.schedule.waypointTimeS[worst] < c.metrics.maxFormationErrorAtS)
                ++worst;
        } else if (c.metrics.worstArrivalWaypoint >= 1) {
            worst = std::min(legs - 1, size_t(c.metrics.worstArrivalWaypoint - 1));  // the leg that ends there
        }
        bool slowed = false;
        for (size_t k = worst > 0 ? worst - 1 : 0; k <= std::min(legs - 1, worst + 1); ++k)
            if (scale[k] > kFlightLeastSpeedScale) {
                scale[k] = std::max(kFlightLeastSpeedScale, scale[k] * 0.7);
                slowed = true;
            }
        if (!slowed) break;
        FlightSchedule schedule = scheduleFlight(ws, path, scale);
        FlightMetrics metrics = measureFlight(schedule.flights, ws.drones, mo);
        if (const double b = badness(schedule, metrics); b < bad) {
            bad = b;
            c.schedule = std::move(schedule);
            c.metrics = std::move(metrics);
        }
    }
    const FlightMetrics& f = c.metrics;
    std::ostringstream s;
    s << std::fixed << std::setprecision(2);
    if (f.worstSeparationDeficitM > 0) {
        const double touchingM = f.separationRequiredM - ws.flight.separationMarginM;
        const bool overlap = f.minSeparationM < touchingM;
        s << f.separationPair << " pass " << f.minSeparationM << " m apart, centre to centre, " << std::setprecision(1)
          << f.minSeparationAtS << " s into the flight" << std::setprecision(2);
        if (overlap) s << ": their safe radii (" << touchingM << " m together) overlap";
        else s << ": closer than their safe radii plus the margin, " << f.separationRequiredM << " m";
        c.findings.push_back({overlap ? FindingSeverity::Safety : FindingSeverity::Requirement, "drones_too_close", f.separationPair, -1,
                              f.separationRequiredM - f.minSeparationM, s.str()});
        s.str("");
    }
    if (!c.schedule.ok)
        c.findings.push_back({FindingSeverity::Requirement, "schedule", "", -1, 0.0, c.schedule.problems.back()});
    if (f.maxFormationErrorM > kFlightFormationToleranceM) {
        s << "flown, the formation is out by " << f.maxFormationErrorM << " m (" << f.formationErrorPair << ", " << std::setprecision(1)
          << f.maxFormationErrorAtS << " s into the flight" << std::setprecision(2) << "; tolerance " << kFlightFormationToleranceM
          << " m): lower flight.cruise_speed_mps or flight.max_heading_change_deg";
        c.findings.push_back({FindingSeverity::Requirement, "formation_in_flight", f.formationErrorPair, -1, f.maxFormationErrorM, s.str()});
        s.str("");
    }
    if (f.maxArrivalSpreadS > kArrivalSpreadToleranceS) {
        s << "the drones pass waypoint " << f.worstArrivalWaypoint << " " << f.maxArrivalSpreadS << " s apart (tolerance "
          << kArrivalSpreadToleranceS << " s)";
        c.findings.push_back({FindingSeverity::Requirement, "arrivals", "", -1, 0.0, s.str()});
        s.str("");
    }
    std::string slowed;
    for (size_t k = 0; k < c.schedule.legLimitedBy.size(); ++k)
        if (!c.schedule.legLimitedBy[k].empty()) slowed += (slowed.empty() ? "" : ", ") + std::to_string(k) + " (" + c.schedule.legLimitedBy[k] + ")";
    if (!slowed.empty())
        c.findings.push_back({FindingSeverity::Note, "schedule_slowed", "", -1, 0.0,
                              "the formation flies slower than its cruise speed on legs " + slowed});
    return c;
}

FlightCheck checkFlightAt(const Workspace& ws, const FormationPath& path, double cruiseSpeedMps) {
    Workspace at = ws;
    at.flight.cruiseSpeedMps = cruiseSpeedMps;
    at.flight.maxSpeedMps = std::max(at.flight.maxSpeedMps, cruiseSpeedMps);
    return checkFlight(at, path);
}

std::string flightSummary(const FlightCheck& c) {
    const FlightMetrics& f = c.metrics;
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "Flight time " << f.missionTimeS << " s. Flown with the flight model: formation within "
      << std::setprecision(2) << f.maxFormationErrorM << " m, drones at least " << f.minSeparationM << " m apart (" << f.separationPair
      << ", " << std::setprecision(1) << f.minSeparationAtS << " s), waypoints passed within " << std::setprecision(2) << f.maxArrivalSpreadS
      << " s of each other: ";
    std::string broken;
    for (const auto& x : c.findings)
        if (x.severity != FindingSeverity::Note) broken += (broken.empty() ? "" : "; ") + x.message;
    s << (broken.empty() ? std::string("holds.") : "BREAKS: " + broken + ".");
    return s.str();
}

} // namespace fp
