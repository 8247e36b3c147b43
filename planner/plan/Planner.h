#pragma once

#include "mission/Mission.h"
#include "optim/Optimizer.h"
#include "plan/PathCodec.h"
#include "plan/RouteSeeder.h"
#include "plan/FlightCheck.h"
#include "plan/SafetyAudit.h"
#include "plan/Verdict.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace fp {

// The best path so far during a run, decoded (see PlanOptions::onBestPath).
struct BestPathReport {
    IterationReport report;
    std::shared_ptr<const Workspace> workspace;
    FormationPath path;
};

// Overrides of the mission's own settings, as the command line and the GUI give them.
struct PlanOptions {
    std::optional<std::string> algorithm;
    std::optional<std::uint64_t> seed;
    std::optional<int> particles;
    std::optional<int> iterations;
    std::optional<int> waypoints;
    std::optional<int> threads;
    std::optional<bool> seedRoute;
    // A centroid path to start from (take-off .. landing, absolute heights; its free waypoints must number the
    // mission's waypoints): one particle starts there. The app's "Plan from here" after an edit by hand.
    std::optional<std::vector<Eigen::Vector3d>> startCentroid;
    std::function<bool()> shouldStop;
    std::function<void(const IterationReport&)> onIteration;
    // The route search's progress (before the first iteration), on the planning thread; shouldStop stops it too.
    std::function<void(const RouteProgress&)> onRouteProgress;
    // The best path so far, decoded, whenever an iteration improves it (on the optimiser's thread): what a live
    // view draws while the swarm flies. The final plan may still differ (stacked waypoints are spread or merged after).
    std::function<void(const BestPathReport&)> onBestPath;
    // How the files will be flown: the export's start time, cruise speed and altitude frame (the schedule and
    // the verdict fly exactly those rows).
    FlightCheckOptions flight;
};


struct PlanResult {
    // A finished run's status is its verdict's level; Cancelled (the verdict is of the best path so far) or
    // Invalid (no verdict) otherwise (plan/Verdict.h).
    PlanStatus status = PlanStatus::Invalid;
    std::string message;                 // one plain sentence for the operator
    bool editedByHand = false;           // the path is the operator's edit of a planned one (reviewEditedPath)
    bool threadsRefused = false;         // Invalid because the system would not start the threads asked for
    std::shared_ptr<const Workspace> workspace;
    FormationPath path;                  // what is flown and exported
    Fitness cost;                  // of that path
    AuditResult audit;
    Verdict verdict;                     // of that path: ready to fly, not ready (and why), unsafe (and where)
    FlightCheckOptions flightOptions;    // the export's start, speed and frame the schedule was made for
    // What the files say (speeds, stops, start), the model's flight of them and what was measured on it
    // (schedule.metrics: formation, separation, arrivals, clearance, heights).
    FlightSchedule schedule;
    RouteResult route;
    OptimizerResult optimizer;
    std::string algorithm;
    std::uint64_t seed = 0;
    int particles = 0, iterations = 0, waypoints = 0;
    long evaluations = 0;
    double wallTimeS = 0.0;
};

// The most free waypoints a plan carries (validation's limit on the mission's count).
inline constexpr int kMaxFreeWaypoints = 200;

// How many free waypoints a plan carries: the mission's count, or more where the ground bends, so that no leg of
// the route is longer than a straight leg can fly and stay in the band (longestLegInBandM; docs/planner.md). The
// route's length, or the straight line where none was found; and at least the corners the route needs
// (routeCornersNeeded).
int freeWaypointsFor(const Workspace& ws, int missionWaypoints, const RouteResult& route);
// Of those, what the ground alone needs: ceil(length / longestLegInBandM) - 1, 0 where the ground does not bend.
int bandWaypointsFor(const Workspace& ws, const RouteResult& route);

// The whole job (docs/planner.md): compile the mission, find a coarse safe route, seed the swarm with it, run the
// optimiser, spread or merge stacked waypoints, and audit the result independently. Never throws on bad input.
PlanResult planMission(const Mission& mission, const PlanOptions& options = {});

// The same plan flown as another export gives it (a start time, a cruise speed, an altitude frame): the schedule,
// its flight and the verdict made again; the path, cost and audit unchanged.
PlanResult rescheduleFlight(const PlanResult& base, const FlightCheckOptions& options);

// A plan whose centroid path was edited by hand (a waypoint dragged, inserted or deleted): the drones' paths,
// cost, audit and verdict recomputed for centroid (take-off and landing included, heights absolute).
PlanResult reviewEditedPath(const PlanResult& base, const std::vector<Eigen::Vector3d>& centroid);

// The plan kept with the mission file (Mission::plan) judged afresh for the mission as it is: the drones' paths,
// cost, audit, schedule, flight and verdict made for that centroid path exactly as for a planned one; a hand edit
// says so in its message. Invalid, with why, when the mission is not valid or has no plan.
// why: what the message starts with (opening a file by default).
PlanResult reviewSavedPlan(const Mission& mission, const FlightCheckOptions& flight = {}, const std::string& why = "");

// The plan's centroid as the mission file keeps it (Mission::plan).
SavedPlan savedPlanOf(const PlanResult& plan);

} // namespace fp
