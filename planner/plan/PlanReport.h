#pragma once

#include "plan/Planner.h"

#include <string>

namespace fp {

struct ExportFence;

// report.json: the plan's figures (each cost term, safe or not, lengths, clearance, heights, evaluations, wall
// time, best cost per iteration; the geofence the .plan files hold, when fence is given), and convergence.csv: one
// row per iteration.
std::string planReportJson(const Mission& mission, const PlanResult& result, const std::vector<std::string>& files, const ExportFence* fence = nullptr);
std::string convergenceCsv(const PlanResult& result);

// The first figure of the plan's outputs that is not a finite number ("cost.safe", "iteration 12 mean"), or
// empty when all are. Validation's ranges keep every figure finite; this is the last check before a write, so a
// bug shows as a refusal, never as "inf" in a CSV or null in report.json.
std::string firstNonFiniteOutput(const PlanResult& result);

} // namespace fp
