#include "mission/VehicleParams.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {
constexpr double kGravityMps2 = 9.80665;
constexpr double kDegToRad = M_PI / 180.0;
} // namespace

const std::vector<VehicleParamInfo>& vehicleParamTable() {
    // Ranges from the parameters' @Range in AC_WPNav.cpp, AC_AttitudeControl.cpp, Copter's Parameters.cpp and
    // AP_Motors; units converted to ours.
    static const std::vector<VehicleParamInfo> table = {
        {"WPNAV_SPEED", &VehicleParams::wpnavSpeedMps, 0.01, 0.1, 20.0, "waypoint horizontal speed, cm/s"},
        {"WPNAV_SPEED_UP", &VehicleParams::wpnavSpeedUpMps, 0.01, 0.1, 10.0, "waypoint climb speed, cm/s"},
        {"WPNAV_SPEED_DN", &VehicleParams::wpnavSpeedDnMps, 0.01, 0.1, 5.0, "waypoint descent speed, cm/s"},
        {"WPNAV_ACCEL", &VehicleParams::wpnavAccelMps2, 0.01, 0.5, 5.0, "waypoint horizontal acceleration, cm/s/s"},
        {"WPNAV_ACCEL_Z", &VehicleParams::wpnavAccelZMps2, 0.01, 0.5, 5.0, "waypoint vertical acceleration, cm/s/s"},
        {"WPNAV_ACCEL_C", &VehicleParams::wpnavAccelCMps2, 0.01, 0.0, 5.0, "cornering acceleration, cm/s/s (0: 2 x WPNAV_ACCEL)"},
        {"WPNAV_JERK", &VehicleParams::wpnavJerkMps3, 1.0, 1.0, 20.0, "waypoint horizontal jerk, m/s/s/s"},
        {"WPNAV_RADIUS", &VehicleParams::wpnavRadiusM, 0.01, 0.05, 10.0, "waypoint radius, cm"},
        {"ATC_INPUT_TC", &VehicleParams::atcInputTcS, 1.0, 0.0, 1.0, "attitude input time constant, s"},
        {"ATC_ACCEL_R_MAX", &VehicleParams::atcAccelRMaxDegS2, 0.01, 0.0, 1800.0, "roll acceleration limit, cdeg/s/s (0: none)"},
        {"ATC_ACCEL_P_MAX", &VehicleParams::atcAccelPMaxDegS2, 0.01, 0.0, 1800.0, "pitch acceleration limit, cdeg/s/s (0: none)"},
        {"ATC_RATE_R_MAX", &VehicleParams::atcRateRMaxDegS, 1.0, 0.0, 1080.0, "roll rate limit, deg/s (0: none)"},
        {"ATC_RATE_P_MAX", &VehicleParams::atcRatePMaxDegS, 1.0, 0.0, 1080.0, "pitch rate limit, deg/s (0: none)"},
        {"LAND_SPEED", &VehicleParams::landSpeedMps, 0.01, 0.3, 2.0, "final landing descent speed, cm/s"},
        {"LAND_SPEED_HIGH", &VehicleParams::landSpeedHighMps, 0.01, 0.0, 5.0, "landing descent above LAND_ALT_LOW, cm/s (0: WPNAV_SPEED_DN)"},
        {"LAND_ALT_LOW", &VehicleParams::landAltLowM, 0.01, 1.0, 100.0, "altitude where the landing slows to LAND_SPEED, cm"},
        {"PSC_JERK_Z", &VehicleParams::pscJerkZMps3, 1.0, 5.0, 50.0, "vertical jerk, m/s/s/s"},
        {"MOT_SPOOL_TIME", &VehicleParams::motSpoolTimeS, 1.0, 0.05, 2.0, "motor spool-up time, s"},
        {"TKOFF_SLEW_TIME", &VehicleParams::takeoffSlewTimeS, 1.0, 0.25, 5.0, "take-off throttle slew time, s"},
    };
    return table;
}

const VehicleParamInfo* findVehicleParam(const std::string& name) {
    for (const auto& p : vehicleParamTable())
        if (name == p.name) return &p;
    return nullptr;
}

double scurveJerkMps3(const VehicleParams& p) {
    // The lean rate limits bound how fast the acceleration (the lean) can change; 0 means no limit.
    const double rateRad = std::min(p.atcRateRMaxDegS, p.atcRatePMaxDegS) * kDegToRad;
    if (rateRad > 0) return std::min(rateRad * kGravityMps2, p.wpnavJerkMps3);
    return p.wpnavJerkMps3;
}

double scurveSnapMps4(const VehicleParams& p) {
    // The jerk ramps over about twice the attitude time constant; the lean acceleration limits may cap the snap;
    // the firmware then halves it, as a margin on what the aircraft can do.
    const double jerk = scurveJerkMps3(p);
    double snap = jerk * M_PI / (2.0 * std::max(p.atcInputTcS, 0.1));
    const double accelRad = std::min(p.atcAccelRMaxDegS2, p.atcAccelPMaxDegS2) * kDegToRad;
    if (accelRad > 0) snap = std::min(snap, accelRad * kGravityMps2);
    return snap * 0.5;
}

double cornerAccelMps2(const VehicleParams& p) { return p.wpnavAccelCMps2 > 0 ? p.wpnavAccelCMps2 : 2.0 * p.wpnavAccelMps2; }

} // namespace fp
