#pragma once

#include <string>

namespace fp {

// printf-style formatting into a string sized to fit: nothing is ever cut short (a fixed buffer once cut a
// .waypoints row of 1e300-metre altitudes into 132 fields).
std::string formatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

// Appends x as printf's "%.<decimals>f" would print it, through std::to_chars (specified to give printf's text
// in the C locale, and several times faster: a 20,000-tree plan.kml holds 740,000 coordinates).
void appendFixed(std::string& out, double x, int decimals);

} // namespace fp
