#include "plan/FlightCheck.h"

#include "io/TextFormat.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fp {

namespace {

// A time on the shared clock as "12:00:07" (the UTC time of day) and as seconds after the start.
std::string clockText(double tS, double startS) {
    const long s = long(std::floor(std::fmod(std::fmod(tS, 86400.0) + 86400.0, 86400.0)));
    return formatText("%02ld:%02ld:%02ld UTC, %+.1f s from the start", s / 3600, (s / 60) % 60, s % 60, tS - startS);
}

std::atomic<long long> flightChecksRun_{0};

} // namespace

long long flightChecksRun() { return flightChecksRun_.load(std::memory_order_relaxed); }

FlightCheck checkFlight(const Workspace& ws, const FormationPath& path, const FlightCheckOptions& opt, bool pathSafeAsDrawn) {
    flightChecksRun_.fetch_add(1, std::memory_order_relaxed);
    FlightCheck c;
    FlightScheduleOptions so;
    so.remedies = pathSafeAsDrawn;
    so.cruiseSpeedMps = opt.cruiseSpeedMps;
    so.startSecondOfDay = opt.startSecondOfDay;
    so.frame = opt.frame;
    c.schedule = scheduleFlight(ws, path, so);
    const FlightMetrics& f = c.schedule.metrics;
    const double start = c.schedule.startS;
    // Where on the path a moment falls: "on leg 5 (waypoint 4 to 5)", or nothing before the start or after the end.
    const size_t points = path.centroid.size();
    // The leg is numbered as the audit numbers a drone's legs (leg j + 1 from path point j; 0 the climb-out), -1
    // for a moment outside the cruise.
    auto legAt = [&](double tS) { return tS < f.cruiseStartS || tS > f.cruiseEndS ? -1 : legFlownAt(c.schedule.flights, points, tS) + 1; };
    auto onLeg = [&](double tS) -> std::string {
        const int leg = legAt(tS);
        if (leg < 0) return "";
        return " on leg " + std::to_string(leg) + " (waypoint " + std::to_string(leg - 1) + " to " + std::to_string(leg) + ")";
    };

    if (!c.schedule.ok)
        c.findings.push_back({FindingSeverity::Requirement, "schedule", "", -1, 0.0,
                              c.schedule.problems.empty() ? std::string("the flight cannot be scheduled") : c.schedule.problems.back()});
    if (f.hasObstacles && f.leastClearanceM < 0)
        c.findings.push_back({FindingSeverity::Safety, "flown_collision", f.clearanceDrone, legAt(f.leastClearanceAtS), -f.leastClearanceM,
                              "flown as ArduCopter flies the files, " + f.clearanceDrone + " passes " + formatText("%.2f", -f.leastClearanceM) +
                                  " m inside " + obstacleName(ws, size_t(f.clearanceObstacle)) + "'s safety cylinder" + onLeg(f.leastClearanceAtS) +
                                  " at " + clockText(f.leastClearanceAtS, start)});
    if (f.worstSeparationDeficitM > 0) {
        const double touchingM = f.separationRequiredM - ws.flight.separationMarginM;
        const bool overlap = f.minSeparationM < touchingM;
        std::string s = "flown, " + f.separationPair + " pass " + formatText("%.2f", f.minSeparationM) + " m apart, centre to centre," +
                        onLeg(f.minSeparationAtS) + " at " + clockText(f.minSeparationAtS, start);
        s += overlap ? ": their safe radii (" + formatText("%.2f", touchingM) + " m together) overlap"
                     : ": closer than their safe radii plus the margin, " + formatText("%.2f", f.separationRequiredM) + " m";
        c.findings.push_back({overlap ? FindingSeverity::Safety : FindingSeverity::Requirement, "drones_too_close", f.separationPair, legAt(f.minSeparationAtS),
                              f.separationRequiredM - f.minSeparationM, s});
    }
    if (f.maxFormationErrorM > kFlightFormationToleranceM)
        c.findings.push_back({FindingSeverity::Requirement, "formation_in_flight", f.formationErrorPair, legAt(f.maxFormationErrorAtS), f.maxFormationErrorM,
                              "flown, the formation is out by " + formatText("%.2f", f.maxFormationErrorM) + " m (" + f.formationErrorPair +
                                  onLeg(f.maxFormationErrorAtS) + ", at " + clockText(f.maxFormationErrorAtS, start) + "; tolerance " + formatText("%.2f", kFlightFormationToleranceM) +
                                  " m): a lower cruise speed turns the formation more gently"});
    if (f.maxArrivalSpreadS > kArrivalSpreadToleranceS)
        c.findings.push_back({FindingSeverity::Requirement, "arrivals", "", f.worstArrivalWaypoint - 1, 0.0,
                              "flown, the drones pass waypoint " + std::to_string(f.worstArrivalWaypoint - 1) + " (the end of leg " +
                                  std::to_string(f.worstArrivalWaypoint - 1) + ") " +
                                  formatText("%.2f", f.maxArrivalSpreadS) + " s apart (tolerance " + formatText("%.2f", kArrivalSpreadToleranceS) + " s)"});
    const BandM band = ws.altitudeBandM;
    if (f.cruiseEndS > f.cruiseStartS) {
        if (f.minHeightM < band.minM - kBandToleranceM)
            c.findings.push_back({f.minHeightM <= 0 ? FindingSeverity::Safety : FindingSeverity::Requirement, "altitude_band_flown", f.minHeightDrone, legAt(f.minHeightAtS),
                                  band.minM - f.minHeightM,
                                  "flown, " + f.minHeightDrone + " is " + formatText("%.2f", f.minHeightM) + " m above the ground" + onLeg(f.minHeightAtS) +
                                      " at " + clockText(f.minHeightAtS, start) + ", under the band's " + formatText("%.2f", band.minM) + " m"});
        if (f.maxHeightM > band.maxM + kBandToleranceM)
            c.findings.push_back({FindingSeverity::Requirement, "altitude_band_flown", f.maxHeightDrone, legAt(f.maxHeightAtS), f.maxHeightM - band.maxM,
                                  "flown, " + f.maxHeightDrone + " is " + formatText("%.2f", f.maxHeightM) + " m above the ground" + onLeg(f.maxHeightAtS) +
                                      " at " + clockText(f.maxHeightAtS, start) + ", over the band's " + formatText("%.2f", band.maxM) + " m"});
    }
    if (opt.requireStartTime && !c.schedule.startGiven)
        c.findings.push_back({FindingSeverity::Requirement, "no_start_time", "", -1, 0.0,
                              "the files have no start time, so the drones cannot be started together by hand: give one "
                              "(--start-utc HH:MM:SS, or the export's start time)"});
    // The parameters the plan assumes and the operator's file does not give.
    const VehicleParams& vp = ws.flight.vehicle;
    if (!vp.fromFile.empty()) {
        std::string missing;
        for (const VehicleParamInfo& info : vehicleParamTable())
            if (std::find(vp.fromFile.begin(), vp.fromFile.end(), info.name) == vp.fromFile.end())
                missing += (missing.empty() ? "" : ", ") + std::string(info.name);
        if (!missing.empty())
            c.findings.push_back({FindingSeverity::Requirement, "vehicle_params", "", -1, 0.0,
                                  "the vehicle's parameter file lacks " + missing + ", which the plan assumes at ArduCopter's defaults (" +
                                      std::string(kFlightModelFirmware) + "): check the drones' firmware"});
    }
    // The battery: a drone draws it from switch-on (waiting at its slot for the start too) to touchdown.
    if (const auto endurance = ws.flight.enduranceS)
        for (size_t i = 0; i < f.flightTimeS.size() && i < f.drones.size(); ++i) {
            const double usableS = *endurance * (1.0 - ws.flight.batteryReservePct / 100.0);
            if (f.flightTimeS[i] > usableS)
                c.findings.push_back({FindingSeverity::Requirement, "endurance", f.drones[i], -1, 0.0,
                                      f.drones[i] + " flies " + formatText("%.0f", f.flightTimeS[i]) + " s from switch-on to touchdown, more than its endurance of " +
                                          formatText("%.0f", *endurance) + " s less the " + formatText("%.0f", ws.flight.batteryReservePct) + " % reserve (" +
                                          formatText("%.0f", usableS) + " s): it needs " + formatText("%.0f", 100.0 * f.flightTimeS[i] / *endurance) +
                                          " % of its battery: shorten the path, or check the endurance and reserve (flight.endurance_s, flight.battery_reserve_pct)"});
        }
    for (const auto& t : c.schedule.flights)
        for (const auto& n : t.notes) c.findings.push_back({FindingSeverity::Note, "flight_model", t.name, -1, 0.0, t.name + ": " + n});
    if (c.schedule.cruiseFactor > kCruiseFactorLimit)
        c.findings.push_back({FindingSeverity::Note, "slow_cruise", "", -1, 0.0,
                              "the cruise takes " + formatText("%.1f", c.schedule.cruiseS) + " s, " + formatText("%.2f", c.schedule.cruiseFactor) +
                                  " x the centroid's path at the cruise speed (the stops where the formation turns cost the rest)"});
    for (size_t s = 0; s < c.schedule.stops.size(); ++s)
        c.findings.push_back({FindingSeverity::Note, "stop", "", c.schedule.stops[s].pathPoint, 0.0,
                              "the drones stop at waypoint " + std::to_string(c.schedule.stops[s].pathPoint) + " (" + c.schedule.stopReasons[s] +
                                  ") and leave together " + std::to_string(c.schedule.stops[s].secondsAfterStart) + " s after the start"});
    std::string slowed;
    for (size_t k = 0; k < c.schedule.legLimitedBy.size(); ++k)
        if (!c.schedule.legLimitedBy[k].empty()) slowed += (slowed.empty() ? "" : ", ") + std::to_string(k + 1) + " (" + c.schedule.legLimitedBy[k] + ")";
    if (!slowed.empty())
        c.findings.push_back({FindingSeverity::Note, "schedule_slowed", "", -1, 0.0, "the formation flies slower than its cruise speed on legs " + slowed});
    c.findings.push_back({FindingSeverity::Note, "switch_on", "", -1, c.schedule.takeoffNeedS,
                          "switch each drone to AUTO, once it has GPS time, at least " + formatText("%.0f", std::ceil(c.schedule.takeoffNeedS + kSwitchOnMarginS)) +
                              " s before the start (its take-off takes " + formatText("%.1f", c.schedule.takeoffNeedS) + " s); a drone switched on after the "
                              "start waits at its slot for the next day's: land it"});
    return c;
}

std::string flightSummary(const FlightCheck& c) {
    const FlightMetrics& f = c.schedule.metrics;
    std::string s = "Flight " + formatText("%.1f", f.missionTimeS) + " s (cruise " + formatText("%.1f", c.schedule.cruiseS) + " s, " +
                    formatText("%.2f", c.schedule.cruiseFactor) + " x the path at " + formatText("%.1f", c.schedule.cruiseSpeedMps) +
                    " m/s). Flown as ArduCopter flies the files: formation within " + formatText("%.2f", f.maxFormationErrorM) + " m, drones at least " +
                    formatText("%.2f", f.minSeparationM) + " m apart, waypoints passed within " + formatText("%.2f", f.maxArrivalSpreadS) + " s" +
                    (f.hasObstacles ? ", least clearance " + formatText("%.2f", f.leastClearanceM) + " m" : std::string()) + ": ";
    // Only what the flight breaks: a missing start time or parameter is the verdict's to say, not the flight's.
    static const char* const flown[] = {"flown_collision", "drones_too_close", "formation_in_flight", "arrivals", "altitude_band_flown", "schedule"};
    std::string broken;
    for (const auto& x : c.findings)
        if (x.severity != FindingSeverity::Note && std::find(std::begin(flown), std::end(flown), x.kind) != std::end(flown))
            broken += (broken.empty() ? "" : "; ") + x.message;
    return s + (broken.empty() ? std::string("holds.") : "BREAKS: " + broken + ".");
}

} // namespace fp
