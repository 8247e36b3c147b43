#pragma once

#include "flight/FlightMetrics.h"
#include "plan/FlightSchedule.h"

#include <nlohmann/json.hpp>

namespace fp {

// The flown figures as report.json and simulation.json both give them (one set of keys): times in seconds from
// the start (negative before it), distances in metres, rounded to millimetres and milliseconds.
nlohmann::ordered_json flightMetricsJson(const FlightMetrics& metrics, double startS);

// The schedule that the files carry: the start, the switch-on lead, the cruise, the stops and each leg's speed.
nlohmann::ordered_json flightScheduleJson(const FlightSchedule& schedule);

// A time of the shared clock as the UTC time of day, "12:00:07".
std::string utcTimeOfDay(double clockS);
// "HH:MM:SS" (or "HH:MM") as the second of the day; false for anything else (hours 0-23, minutes and seconds 0-59).
bool parseUtcTimeOfDay(const std::string& text, int& secondOfDay);

} // namespace fp
