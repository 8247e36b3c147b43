#include "geo/CoordinateText.h"

#include "io/TextFormat.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace fp {

bool parseLatLon(const std::string& text, GeoPoint& out, std::string* why) {
    auto fail = [&](const std::string& reason) {
        if (why) *why = reason;
        return false;
    };
    // Numbers with their hemisphere letter, if any; separators are anything else.
    std::vector<double> values;
    std::vector<char> hemisphere;
    const char* s = text.c_str();
    while (*s) {
        if (std::isdigit(static_cast<unsigned char>(*s)) || ((*s == '-' || *s == '+' || *s == '.') && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.'))) {
            char* end = nullptr;
            const double v = parseDecimal(s, &end);
            if (end == s) return fail("\"" + text + "\" is not a latitude and longitude.");
            values.push_back(v);
            hemisphere.push_back(0);
            s = end;
            continue;
        }
        const char c = char(std::toupper(static_cast<unsigned char>(*s)));
        if ((c == 'N' || c == 'S' || c == 'E' || c == 'W') && !values.empty() && !hemisphere.back()) {
            hemisphere.back() = c;
        } else if (std::isalpha(static_cast<unsigned char>(*s))) {
            return fail("\"" + text + "\" is not a latitude and longitude (a letter other than N, S, E, W).");
        }
        ++s;
    }
    if (values.size() != 2) return fail("give two numbers, latitude then longitude, e.g. 12.233194, 109.114557.");
    double lat = values[0], lon = values[1];
    // Letters may put longitude first ("109.1 E 12.2 N").
    if (hemisphere[0] == 'E' || hemisphere[0] == 'W') {
        std::swap(lat, lon);
        std::swap(hemisphere[0], hemisphere[1]);
    }
    if (hemisphere[0] == 'S') lat = -std::abs(lat);
    if (hemisphere[1] == 'W') lon = -std::abs(lon);
    if (!std::isfinite(lat) || !std::isfinite(lon) || std::abs(lat) > 90 || std::abs(lon) > 180)
        return fail("latitude must be within +-90 and longitude within +-180 degrees (is the order latitude, longitude?).");
    out = {lat, lon};
    return true;
}

std::string formatLatLon(const GeoPoint& p) {
    return formatText("%.8f, %.8f", p.latDeg, p.lonDeg);
}

} // namespace fp
