#include "plan/FlightReport.h"

#include "io/TextFormat.h"
#include "mission/VehicleParams.h"

#include <cmath>

namespace fp {

std::string utcTimeOfDay(double clockS) {
    const long s = long(std::floor(std::fmod(std::fmod(clockS, 86400.0) + 86400.0, 86400.0)));
    return formatText("%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
}

bool parseUtcTimeOfDay(const std::string& text, int& secondOfDay) {
    int field[3] = {0, 0, 0};
    int fields = 0;
    size_t i = 0;
    while (fields < 3) {
        size_t digits = 0;
        int v = 0;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9' && digits < 2) v = v * 10 + (text[i++] - '0'), ++digits;
        if (digits == 0) return false;
        field[fields++] = v;
        if (i == text.size()) break;
        if (text[i++] != ':') return false;
    }
    if (i != text.size() || fields < 2 || field[0] > 23 || field[1] > 59 || field[2] > 59) return false;
    secondOfDay = field[0] * 3600 + field[1] * 60 + field[2];
    return true;
}

nlohmann::ordered_json flightMetricsJson(const FlightMetrics& f, double startS) {
    nlohmann::ordered_json spread = nlohmann::ordered_json::array();
    for (double x : f.arrivalSpreadS) spread.push_back(round3(x));
    nlohmann::ordered_json j = {
        {"model", kFlightModelFirmware},
        {"mission_time_s", round3(f.missionTimeS)},
        {"cruise_from_s", round3(f.cruiseStartS - startS)},
        {"cruise_to_s", round3(f.cruiseEndS - startS)},
        {"max_formation_error_m", round3(f.maxFormationErrorM)},
        {"max_formation_error_at_s", round3(f.maxFormationErrorAtS - startS)},
        {"max_formation_error_pair", f.formationErrorPair},
        {"min_separation_m", round3(f.minSeparationM)},
        {"min_separation_at_s", round3(f.minSeparationAtS - startS)},
        {"min_separation_pair", f.separationPair},
        {"min_separation_allowed_m", round3(f.separationRequiredM)},
        {"arrival_spread_s", spread},
        {"max_arrival_spread_s", round3(f.maxArrivalSpreadS)},
        {"worst_arrival_waypoint", f.worstArrivalWaypoint - 1},
        {"min_height_above_ground_m", round3(f.minHeightM)},
        {"max_height_above_ground_m", round3(f.maxHeightM)},
    };
    if (f.hasObstacles) {
        j["least_clearance_m"] = round3(f.leastClearanceM);
        j["least_clearance_at_s"] = round3(f.leastClearanceAtS - startS);
        j["least_clearance_drone"] = f.clearanceDrone;
        j["least_clearance_obstacle"] = f.clearanceObstacle + 1;
    }
    nlohmann::ordered_json times = nlohmann::ordered_json::array();
    for (size_t i = 0; i < f.drones.size(); ++i) times.push_back({{"name", f.drones[i]}, {"flight_time_s", round3(f.flightTimeS[i])}});
    j["drones"] = times;
    return j;
}

nlohmann::ordered_json flightScheduleJson(const FlightSchedule& s) {
    nlohmann::ordered_json stops = nlohmann::ordered_json::array();
    for (size_t k = 0; k < s.stops.size(); ++k)
        stops.push_back({{"waypoint", s.stops[k].pathPoint}, {"leave_after_start_s", s.stops[k].secondsAfterStart},
                         {"reason", k < s.stopReasons.size() ? s.stopReasons[k] : ""}});
    nlohmann::ordered_json legs = nlohmann::ordered_json::array();
    for (size_t j = 0; j < s.legSpeedMps.size(); ++j)
        legs.push_back({{"leg", j + 1}, {"speed_mps", round3(s.legSpeedMps[j])}, {"turns", bool(s.legTurns[j])}, {"limited_by", s.legLimitedBy[j]}});
    return {{"cruise_speed_mps", s.cruiseSpeedMps},
            {"start_utc", s.startGiven ? nlohmann::ordered_json(utcTimeOfDay(s.startS)) : nlohmann::ordered_json(nullptr)},
            {"switch_on_before_start_s", std::ceil(s.takeoffNeedS + kSwitchOnMarginS)},
            {"takeoff_s", round3(s.takeoffNeedS)},
            {"cruise_s", round3(s.cruiseS)},
            {"cruise_factor", round3(s.cruiseFactor)},
            {"cruise_factor_limit", kCruiseFactorLimit},
            {"scheduled", s.ok},
            {"stops", stops},
            {"legs", legs}};
}

} // namespace fp
