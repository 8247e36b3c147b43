#pragma once

#include "flight/AutoMission.h"
#include "flight/FlownTrack.h"
#include "mission/VehicleParams.h"

#include <functional>
#include <optional>

namespace fp {

// How one drone is started and how finely it is flown.
struct AutoStart {
    double switchOnS = 0.0;   // when the operator switches it to AUTO (armed, on its take-off spot), shared clock
    bool gpsTime = true;      // the autopilot knows the time of day (AP_RTC from GPS): without it NAV_DELAY to a time does not wait
    double dtS = 0.0025;      // the main loop's period (400 Hz); larger steps are for searches, never for a verdict
    double recordStepS = 0.01;  // the track keeps a sample this often (linear between them is within 0.1 mm of the
                                // 400 Hz target: a·dt²/8 at the accelerations flown); events keep the loop's times
    double maxDurationS = 4.0 * 3600.0;  // a bound on what is simulated (a file that never ends)
    // Airborne already: hovering here with the waypoint controller running, as after a NAV_DELAY (the schedule flies
    // a stretch of a mission between two stops this way). The mission then need not start with a TAKEOFF.
    std::optional<Eigen::Vector3d> hoverAtM;
};

// Flies one drone's mission as ArduCopter's AUTO mode does (AP_Mission's command sequencing, ModeAuto's
// take-off, waypoint, delay and land handling, AC_WPNav's S-curve legs; docs/planner.md "Flight model"):
// - each loop the mission is updated first, then the controller runs (ModeAuto::run);
// - a navigation command that completes starts the DO commands written after it (the first at once, the rest one
//   a loop) and then the next navigation command; so a DO_CHANGE_SPEED before a NAV_WAYPOINT takes effect when the
//   waypoint before it is reached: with a fast waypoint, in the middle of the corner, through SCurve::set_speed_max;
// - a NAV_WAYPOINT with no hold time followed by another NAV_WAYPOINT is a fast waypoint: the next leg is planned
//   when this one starts, at the speed in force then, and the corner is blended; any other next command (a
//   NAV_DELAY, LAND) stops the drone at the waypoint;
// - TAKEOFF climbs where the drone stands (MOT_SPOOL_TIME and TKOFF_SLEW_TIME before lift-off, an upper bound),
//   complete at 90 % of its climb with the climb rate below 10 % of WPNAV_SPEED_UP (Mode::auto_takeoff_run);
// - NAV_DELAY waits its seconds, or until a time of day (AP_RTC::get_time_utc: today, or tomorrow once past);
// - LAND flies to its position at the present height, then descends at LAND_SPEED_HIGH (or WPNAV_SPEED_DN) and
//   from LAND_ALT_LOW at LAND_SPEED, complete a second after touchdown (the land detector).
// The aircraft follows the controller's target exactly.
FlownTrack flyAuto(const AutoMission& mission, const Eigen::Vector3d& groundM, const VehicleParams& params, const AutoStart& start,
                   const std::function<double(double, double)>& groundHeightM = {});

} // namespace fp
