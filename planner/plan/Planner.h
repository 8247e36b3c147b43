#pragma once

#include "mission/Mission.h"
#include "optim/Optimizer.h"
#include "plan/PathCodec.h"
#include "plan/RouteSeeder.h"
#include "flight/FlightMetrics.h"
#include "plan/FlightSchedule.h"
#include "plan/SafetyAudit.h"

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
    std::function<bool()> shouldStop;
    std::function<void(const IterationReport&)> onIteration;
    // The best path so far, decoded, whenever an iteration improves it (on the optimiser's thread): what a live
    // view draws while the swarm flies. The final plan may still differ (stacked waypoints are spread after).
    std::function<void(const BestPathReport&)> onBestPath;
};


enum class PlanStatus { Safe, Unsafe, Cancelled, Invalid };
const char* toString(PlanStatus s);

struct PlanResult {
    PlanStatus status = PlanStatus::Invalid;
    std::string message;                 // one plain sentence for the operator
    std::shared_ptr<const Workspace> workspace;
    FormationPath path;                  // what is flown and exported
    CostBreakdown cost;                  // of that path
    AuditResult audit;
    FlightSchedule schedule;             // leg speeds that keep the drones together in time
    FlightMetrics flight;                // the flight model's flight of the schedule (separation, formation, arrivals)
    RouteResult route;
    OptimizerResult optimizer;
    std::string algorithm;
    std::uint64_t seed = 0;
    int particles = 0, iterations = 0, waypoints = 0;
    long evaluations = 0;
    double wallTimeS = 0.0;
};

// Schedules the formation's legs, flies the schedule with the flight model and checks every pair of drones
// at the same moment (take-off, legs, landing). Appends what it finds to problems; false when two drones' safe
// radii overlap.
bool checkFlight(const Workspace& ws, const FormationPath& path, FlightSchedule& schedule, FlightMetrics& flight,
                 std::vector<std::string>& problems);

// The whole job (docs/planner.md): compile the mission, find a coarse safe route, seed the swarm with it, run the
// optimiser, tidy stacked waypoints, and audit the result independently. Never throws on bad input.
PlanResult planMission(const Mission& mission, const PlanOptions& options = {});

} // namespace fp
