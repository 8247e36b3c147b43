#pragma once

#include <string>
#include <vector>

namespace fp {

// The ArduCopter parameters that decide how AUTO flies the exported files, in SI units, with the firmware's
// defaults (Copter 4.5-4.6, whose defaults Copter 4.1-4.4 share but for WPNAV_ACCEL_C, below). A plan is made
// for these values; an operator's saved .param file (interop/ParamFile.h) replaces the defaults with the drones'
// own, and the verdict names any parameter the files depend on that the file lacks.
struct VehicleParams {
    double wpnavSpeedMps = 10.0;        // WPNAV_SPEED (cm/s): the horizontal speed when no DO_CHANGE_SPEED is in force
    double wpnavSpeedUpMps = 2.5;       // WPNAV_SPEED_UP (cm/s)
    double wpnavSpeedDnMps = 1.5;       // WPNAV_SPEED_DN (cm/s)
    double wpnavAccelMps2 = 2.5;        // WPNAV_ACCEL (cm/s/s)
    double wpnavAccelZMps2 = 1.0;       // WPNAV_ACCEL_Z (cm/s/s)
    double wpnavAccelCMps2 = 0.0;       // WPNAV_ACCEL_C (cm/s/s), Copter 4.4+: 0 is 2 x WPNAV_ACCEL (4.5+; 1 x in 4.4)
    double wpnavJerkMps3 = 1.0;         // WPNAV_JERK (m/s/s/s)
    double wpnavRadiusM = 2.0;          // WPNAV_RADIUS (cm): a stopping waypoint is reached within it; a corner is cut by less
    double atcInputTcS = 0.15;          // ATC_INPUT_TC (s): sets the snap, so the jerk ramps' time (0.10 from Copter 4.7)
    double atcAccelRMaxDegS2 = 1100.0;  // ATC_ACCEL_R_MAX (cdeg/s/s): limits the snap with ATC_ACCEL_P_MAX (0: no limit)
    double atcAccelPMaxDegS2 = 1100.0;  // ATC_ACCEL_P_MAX (cdeg/s/s)
    double atcRateRMaxDegS = 0.0;       // ATC_RATE_R_MAX (deg/s): limits the jerk with ATC_RATE_P_MAX (0: no limit)
    double atcRatePMaxDegS = 0.0;       // ATC_RATE_P_MAX (deg/s)
    double landSpeedMps = 0.5;          // LAND_SPEED (cm/s): the last part of a landing
    double landSpeedHighMps = 0.0;      // LAND_SPEED_HIGH (cm/s): above LAND_ALT_LOW (0: WPNAV_SPEED_DN)
    double landAltLowM = 10.0;          // LAND_ALT_LOW (cm)
    double pscJerkZMps3 = 5.0;          // PSC_JERK_Z (m/s/s/s): the take-off's vertical jerk
    double motSpoolTimeS = 0.5;         // MOT_SPOOL_TIME (s): motors spinning up before a take-off
    double takeoffSlewTimeS = 2.0;      // TKOFF_SLEW_TIME (s): the longest the throttle takes to lift off
    std::vector<std::string> fromFile;  // the names an operator's .param file gave (the rest are the defaults)
    std::string fromFileName;           // that file's name (kept in the mission as flight.vehicle_params_file)
};

// One parameter as ArduPilot names it and a Mission Planner .param file stores it.
struct VehicleParamInfo {
    const char* name;
    double VehicleParams::*member;
    double fileToSi;      // the .param file's value times this is ours (cm -> m: 0.01)
    double minSi, maxSi;  // the firmware's documented range, in our units
    const char* meaning;  // one line, for the .param file's comments and messages
};

// Every parameter the flight model uses, in the order a .param file lists them.
const std::vector<VehicleParamInfo>& vehicleParamTable();
const VehicleParamInfo* findVehicleParam(const std::string& name);

// The ArduCopter releases whose AUTO mode the flight model follows (docs/planner.md "Flight model").
inline constexpr const char* kFlightModelFirmware = "ArduCopter 4.5-4.6 (S-curve navigation of Copter 4.1+)";

// Derived limits of the waypoint controller (AC_WPNav::calc_scurve_jerk_and_snap, get_corner_acceleration).
double scurveJerkMps3(const VehicleParams& p);
double scurveSnapMps4(const VehicleParams& p);
double cornerAccelMps2(const VehicleParams& p);

// The least horizontal speed a DO_CHANGE_SPEED may set: ArduCopter ignores a lower one (WPNAV_WP_SPEED_MIN,
// 20 cm/s up to 4.4 and 10 cm/s after; the higher of the two, so a file works on every release).
inline constexpr double kLeastChangeSpeedMps = 0.2;

} // namespace fp
