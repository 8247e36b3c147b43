#pragma once

#include <string>

namespace fp {

// The stem of a drone's exported files (UAV1 -> UAV1.waypoints, UAV1.plan): letters, digits, '-' and '_' kept,
// anything else '_', "drone" when nothing is left. Validation uses it to refuse drones whose files would collide.
std::string droneFileStem(const std::string& droneName);

} // namespace fp
