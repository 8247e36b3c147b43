#include "io/TextFormat.h"

#include <cctype>
#include <charconv>
#include <clocale>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <locale.h>

namespace fp {

namespace {

// The C locale as a locale object, made once (newlocale is thread-safe; the object is never freed).
locale_t cLocale() {
    static const locale_t c = newlocale(LC_ALL_MASK, "C", locale_t(nullptr));
    return c;
}

// Switches this thread (only this one: uselocale is per thread) to the C locale for a scope.
class CLocaleScope {
public:
    CLocaleScope() : previous_(uselocale(cLocale())) {}
    ~CLocaleScope() { uselocale(previous_); }
    CLocaleScope(const CLocaleScope&) = delete;
    CLocaleScope& operator=(const CLocaleScope&) = delete;

private:
    locale_t previous_;
};

} // namespace

std::string formatText(const char* format, ...) {
    const CLocaleScope c;
    // Most texts (a coordinate, a .waypoints row) fit a small buffer: formatted once. Only a longer one is
    // measured by that first pass and formatted again into a string of its size (printing floating point is
    // most of writing a 20,000-tree plan's files, so twice for every text was a sixth of that plan).
    char small[256];
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    const int n = std::vsnprintf(small, sizeof small, format, args);
    va_end(args);
    std::string out;
    if (n > 0 && size_t(n) < sizeof small) {
        out.assign(small, size_t(n));
    } else if (n > 0) {
        out.resize(size_t(n) + 1);
        std::vsnprintf(out.data(), out.size(), format, again);
        out.resize(size_t(n));
    }
    va_end(again);
    return out;
}

void appendFixed(std::string& out, double x, int decimals) {
    char text[400];  // the largest double has 309 digits before the point
    const std::to_chars_result r = std::to_chars(text, text + sizeof text, x, std::chars_format::fixed, decimals);
    if (r.ec == std::errc()) out.append(text, r.ptr);
    else out += formatText("%.*f", decimals, x);  // more decimals than the buffer holds
}

std::string decimalText(double x) { return formatText("%f", x); }

double parseDecimal(const char* text, char** end) { return strtod_l(text, end, cLocale()); }

bool parseDecimal(const std::string& text, double& out) {
    const char* s = text.c_str();
    char* end = nullptr;
    out = parseDecimal(s, &end);
    if (end == s) return false;
    while (*end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    return *end == '\0';
}

} // namespace fp
