#pragma once

#include <cmath>
#include <string>

namespace fp {

// Every number the core writes or reads goes through these, never through the C library's locale-dependent
// printf or strtod: the desktop app runs with the user's locale (Qt calls setlocale(LC_ALL, "")), and under a
// comma-decimal locale (de_DE, fr_FR, vi_VN, pt_BR, ...) "%.8f" prints "12,23319400", which corrupts a .waypoints
// file, and strtod stops at the '.' of "12.233". The GUI may show numbers the user's way; files never do.

// printf-style formatting into a string sized to fit, in the C locale whatever the process's locale is: nothing is
// ever cut short (a fixed buffer once cut a .waypoints row of 1e300-metre altitudes into 132 fields).
std::string formatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

// Appends x as printf's "%.<decimals>f" would print it in the C locale, through std::to_chars (locale-independent
// by definition, and several times faster: a 20,000-tree plan.kml holds 740,000 coordinates).
void appendFixed(std::string& out, double x, int decimals);

// std::to_string(double)'s text ("%f") in the C locale: std::to_string follows the C locale, like printf.
std::string decimalText(double x);

// A figure to three decimals (a millimetre, a thousandth of a second) as report.json and simulation.json give it:
// readable, and the same on every platform rather than differing in the last bits.
inline double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

// strtod in the C locale: the same syntax strtod accepts ("1.5", "-2e3", " +4", "inf"), a '.' for the decimal point
// whatever the process's locale. end (may be null) is set as strtod sets it.
double parseDecimal(const char* text, char** end);

// The whole of text is one number in the C locale's syntax (surrounding blanks allowed): true and out set.
bool parseDecimal(const std::string& text, double& out);

} // namespace fp
