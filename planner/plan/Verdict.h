#pragma once

#include "base/Fitness.h"
#include "plan/RouteSeeder.h"
#include "plan/SafetyAudit.h"

#include <string>
#include <vector>

namespace fp {

// How a plan stands, one word for the CLI (message and exit status), report.json and the app (docs/planner.md).
// The first three are the verdict's levels (Verdict::level is one of them):
// - ReadyToFly: collision-free by the audit, inside the altitude band along every leg, formation kept;
// - NotReady:   collision-free, but a requirement an operator relies on is broken (outside the band, formation
//               not kept, ...): files are written only on an explicit override;
// - Unsafe:     a leg enters an obstacle's safety cylinder or touches the ground: nothing is written.
// The last two say why a plan's verdict is not the last word (PlanResult::status only):
// - Cancelled:  the run was stopped; the verdict is of the best path so far;
// - Invalid:    the mission could not be planned (the message says why); there is no verdict.
enum class PlanStatus { ReadyToFly = 0, NotReady = 1, Unsafe = 2, Cancelled = 3, Invalid = 4 };
const char* toString(PlanStatus s);  // "ready_to_fly", "not_ready", "unsafe", "cancelled", "invalid" (report.json)
const char* headline(PlanStatus s);  // "Ready to fly", "Collision-free but NOT ready to fly", "UNSAFE", "Cancelled", "Invalid mission"

// What one finding weighs: a note does not change the level; a requirement makes the plan NotReady; a safety
// finding makes it Unsafe.
enum class FindingSeverity { Note = 0, Requirement = 1, Safety = 2 };
const char* toString(FindingSeverity s);    // "note", "requirement", "safety"

// One thing the verdict found, with its figure and its place. Others add their own kinds (e.g. drones too close
// to each other, a schedule that cannot be flown) with Verdict::add.
struct Finding {
    FindingSeverity severity = FindingSeverity::Note;
    std::string kind;     // "collision", "ground_contact", "altitude_band", "formation", "route_search", ...
    std::string drone;    // which drone; empty: the formation as a whole
    int leg = -1;         // which leg of that drone's path (0: take-off to the first waypoint); -1: none in particular
    double amountM = 0.0; // by how much, in metres (into a cylinder, over or under the band, off the formation)
    std::string message;  // one sentence naming the place and the figure
};

struct Verdict {
    PlanStatus level = PlanStatus::ReadyToFly;  // ReadyToFly, NotReady or Unsafe
    std::vector<Finding> findings;  // worst first within each kind, as added

    void add(Finding f);            // raises the level to what the finding weighs
    bool readyToFly() const { return level == PlanStatus::ReadyToFly; }
    // The findings of at least this severity, as sentences joined by "; ".
    std::string describe(FindingSeverity atLeast, size_t maxItems = 3) const;
};

// Judges a plan from the independent audit, the cost's own feasibility and the route search.
Verdict judgePlan(const Workspace& ws, const AuditResult& audit, const Fitness& cost, const RouteResult* route);

} // namespace fp
