#pragma once

#include "geo/GeoPoint.h"

#include <string>

namespace fp {

// A position typed or pasted by an operator: "12.233194, 109.114557" (latitude first, as Google Maps and
// Mission Planner copy it), also with spaces, a semicolon, degree signs or N/S/E/W ("12.233194 N 109.114557 E").
// False with the reason in why when it is not two numbers that are a place on Earth.
bool parseLatLon(const std::string& text, GeoPoint& out, std::string* why = nullptr);

// The same position written back: 8 decimals (about 1 mm), "lat, lon".
std::string formatLatLon(const GeoPoint& p);

} // namespace fp
