#pragma once

// What a multi-copter formation can fly, and what the planner's numbers stay finite over: the ranges
// mission/Validation.cpp checks, here so the app's controls take the same ranges (docs/mission-format.md states
// each). Beyond them a value is a mistake (a unit, a pasted number), not a mission.
namespace fp::limits {

inline constexpr double kMaxBoxSideM = 10000.0;       // the planner's flat local frame; a multi-copter's range
inline constexpr double kMaxHeightM = 1000.0;         // box height, altitude band, inspection distance
inline constexpr double kMaxOffsetM = 500.0;          // each component of a drone's offset
inline constexpr double kMaxSafeRadiusM = 100.0;      // a drone's safe radius, the cost's safety margin
inline constexpr double kMaxObstacleRadiusM = 5000.0;
inline constexpr double kMaxObstacleHeightM = 1000.0; // the tallest structures are 830 m
inline constexpr double kMaxDanger = 1000.0;
inline constexpr double kMaxWeight = 1e6;             // cost weights range, safe, alt, mission
inline constexpr double kMaxPenalty = 1e9;            // cost_weights.unsafe_penalty
inline constexpr double kMinReferenceM = 0.01, kMaxReferenceM = 1e6;  // a reference path's length in a box 10 km a side
inline constexpr int kMaxParticles = 100000, kMaxIterations = 1000000, kMaxThreads = 1024;  // the CLI's flags' limits
inline constexpr int kMinParticles = 2, kMinIterations = 1;
inline constexpr int kMinWaypoints = 1, kMaxWaypoints = 200;  // more is more than an autopilot mission should carry
inline constexpr double kMaxGroundHeadingDeg = 360.0;         // take-off and landing headings, +-
inline constexpr double kMinCruiseSpeedMps = 0.2;             // up to the vehicle's WPNAV_SPEED
inline constexpr double kMinHeadingChangeDeg = 1.0, kMaxHeadingChangeDeg = 180.0;  // per waypoint
inline constexpr double kMaxSeparationMarginM = 10.0;
// A minute to two hours on a charge: the multi-copters this plans for fly 10 to 40 minutes.
inline constexpr double kMinEnduranceS = 60.0, kMaxEnduranceS = 7200.0;
inline constexpr double kMaxBatteryReservePct = 80.0;
inline constexpr double kMaxGeoidUndulationM = 150.0;         // the geoid is within -107 .. +86 m of the ellipsoid

} // namespace fp::limits
