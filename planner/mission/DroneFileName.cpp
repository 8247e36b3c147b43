#include "mission/DroneFileName.h"

#include <cctype>

namespace fp {

std::string droneFileStem(const std::string& name) {
    std::string s;
    for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    return s.empty() ? "drone" : s;
}

} // namespace fp
