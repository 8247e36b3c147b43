#pragma once

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace fp {

// The work simulate's model does, counted (per thread) for the tests of its complexity (tst_flight: 10 times the
// rows must cost about 10 times the work, never 100): the model's steps, the mission commands its scans look at,
// the samples a position or velocity lookup reads, and the steps of measureFlight. Counts, not times: the same on
// any machine. Once DroneTrajectory::positionAt scanned the whole track each step (10,000 rows 51 s).
struct FlightWork {
    long long modelSteps = 0, commandsScanned = 0, samplesRead = 0, metricSteps = 0;
    long long total() const { return modelSteps + commandsScanned + samplesRead + metricSteps; }
};
FlightWork& flightWork();

// One drone's flight as the model flew it (flight/AutoFlight.h): its position sampled every dtS from the moment
// it was switched to AUTO, on a clock all the drones of a formation share (seconds; NAV_DELAY's time of day is
// this clock modulo 86,400), and when each command of its mission began and ended.
struct FlownTrack {
    std::string name;
    double startS = 0.0;                        // switched to AUTO (the mission starts)
    double dtS = 0.01;                          // the samples' step (the model runs at ArduCopter's 400 Hz loop)
    Eigen::Vector3d groundM{0, 0, 0};           // where it stood
    std::vector<Eigen::Vector3d> positionsM;    // sample k at startS + k dtS
    std::vector<Eigen::Vector3d> velocitiesMps;

    // Per mission command (the AutoMission's order): when AUTO began it and when it was complete, NaN if never.
    std::vector<double> commandStartS, commandDoneS;
    // Per NAV_WAYPOINT in mission order: its index in the mission, and when it counted as reached (a fast
    // waypoint half way through its corner, a stopping one on arrival; a hold comes after).
    std::vector<int> waypointCommand;
    std::vector<double> waypointReachedS;
    std::vector<bool> waypointStopped;          // the drone came to rest there (a stopping waypoint, not a corner)

    double liftoffS = nan(), takeoffDoneS = nan();
    double firstLegS = nan();       // the first leg towards a waypoint away from the take-off spot begins
    double lastWaypointS = nan();   // the last NAV_WAYPOINT reached
    double landingStartS = nan();   // the descent begins
    double touchdownS = nan();      // on the ground
    bool completed = false;         // the mission ran to its end (landed)
    std::vector<std::string> notes; // what the model met and did not fly, or flew differently from the file's intent

    // The position at any time of the shared clock: the ground spot before the start, the last sample after the end.
    Eigen::Vector3d positionAt(double tS) const;
    Eigen::Vector3d velocityAt(double tS) const;
    double endS() const { return startS + dtS * double(positionsM.empty() ? 0 : positionsM.size() - 1); }

    static double nan() { return std::numeric_limits<double>::quiet_NaN(); }
};

} // namespace fp
