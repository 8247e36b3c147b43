#pragma once

#include <string>

namespace fp {

// printf-style formatting into a string sized to fit: nothing is ever cut short (a fixed buffer once cut a
// .waypoints row of 1e300-metre altitudes into 132 fields).
std::string formatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

} // namespace fp
