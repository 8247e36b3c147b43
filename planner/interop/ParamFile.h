#pragma once

#include "base/Diagnostic.h"
#include "mission/VehicleParams.h"

#include <map>
#include <string>

namespace fp {

// An autopilot parameter file, as ground stations save a vehicle's full parameter list: Mission Planner's
// "NAME,VALUE" lines (also "NAME VALUE" or tab-separated, as MAVProxy writes), QGroundControl's .params rows
// ("sysid compid NAME VALUE type"), '#' comment lines. Mission Planner's own reader (ParamFile.loadParamFile)
// skips lines starting with '#' and splits on spaces, commas and tabs; the writer keeps to what every reader takes.
struct ParamFileRead {
    bool ok = false;
    std::map<std::string, double> values;   // as the file stores them (WPNAV_SPEED in cm/s)
    std::map<std::string, int> lines;       // where each was read, 1-based
    Diagnostics diagnostics;
};

// Bounds on what a parameter file may hold (a vehicle has about 1,500 parameters).
inline constexpr size_t kMaxParamFileBytes = 4u << 20;
inline constexpr size_t kMaxParamFileLines = 100000;

ParamFileRead readParamFileText(const std::string& text, const std::string& file);
ParamFileRead readParamFile(const std::string& path);

// The flight model's parameters from a file: each one the file gives replaces the default (and is listed in
// fromFile); a value outside ArduCopter's range is an error naming the line. Parameters the model does not use
// are ignored.
bool applyParamFile(const ParamFileRead& file, const std::string& path, VehicleParams& params, Diagnostics& diagnostics);

// The parameters a plan assumes, as a Mission Planner .param file (Config > Full Parameter List > Load from
// file): '#' header lines (what the file is, the firmware range the model follows, which values came from the
// operator's file), then "NAME,VALUE" in ArduPilot's units, in the order of vehicleParamTable().
std::string paramFileText(const VehicleParams& params, const std::string& headerComment);

} // namespace fp
