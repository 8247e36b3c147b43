#pragma once

#include "formation/Formation.h"
#include "interop/MissionItem.h"
#include "base/Diagnostic.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

// QGroundControl's .plan JSON (fileType "Plan", version 1; mission version 2 of SimpleItems; geofence version
// 2). Export: one drone's mission items (row 0 becomes plannedHomePosition), the workspace box as an inclusion
// polygon and obstacles as exclusion circles of their own radius (the drone keeps its safe radius beyond): the
// ones an autopilot's fence store holds, nearest the paths first (interop/FenceSelection.h). Import: the
// SimpleItems and the planned home as items (home first, seq 0); complex items (surveys, corridors) are
// reported, not dropped silently.
struct PlanExportOptions {
    double cruiseSpeedMps = 5.0;
    double hoverSpeedMps = 3.0;
    // The obstacles written as exclusion circles (FenceSelection::kept), in that order; every obstacle when unset.
    std::optional<std::vector<size_t>> exclusionCircles;
};

std::string qgcPlanText(const Workspace& ws, const std::vector<MissionItem>& items, size_t drone, const PlanExportOptions& options = {});

struct PlanRead {
    bool ok = false;
    std::vector<MissionItem> items;
    int fencePolygons = 0, fenceCircles = 0;
    Diagnostics diagnostics;
};
PlanRead readQgcPlanText(const std::string& text, const std::string& file);

} // namespace fp
