#pragma once

#include "interop/FenceSelection.h"
#include "io/FolderTransaction.h"
#include "plan/Planner.h"

#include <string>
#include <vector>

namespace fp {

// The geofence an export writes (docs/interop.md "The geofence an autopilot can hold"): the box as the inclusion
// polygon and, as exclusion circles, the obstacles whose edges are nearest to any drone's planned or flown path,
// as many as ArduCopter's fence store holds beside the box; plan.kml draws the kKmlObstacleLimit nearest, those in
// the fence apart. The same for every drone's .plan, the CLI's plan and the app's export.
struct ExportFence {
    FenceCapacity capacity;
    FenceSelection fence;  // the .plan's exclusion circles
    FenceSelection kml;    // plan.kml's obstacles
    // What the CLI and the export dialog say when circles were left out (how many, the nearest's distance from
    // the paths, why that is safe); empty when the fence holds every obstacle.
    std::string note;
};
ExportFence exportFence(const PlanResult& result, const FenceCapacity& capacity = {});
// How many fences exportFence has chosen in this process, on any thread: the tests' count of an export's work
// (the app's export dialog chooses one for its note and the export writes that one).
long long exportFencesChosen();

// Everything a plan folder holds, composed in memory for one change of the folder (io/FolderTransaction.h), the
// same for the command line's plan and the app's export: per drone its .waypoints and .plan (the schedule's rows,
// exactly what the flight model flew), plan.kml, vehicle.param (the parameters the plan assumes, for Mission
// Planner's "Load from file"), report.json and convergence.csv. The missions only when writeMissions; otherwise
// any earlier ones are removed, since files beside a report that withholds them could be flown by mistake.
// An earlier `simulate`'s simulation.json and simulation.csv are always removed: they flew the earlier files.
struct PlanFolderFiles {
    bool ok = false;
    std::string error;                    // a figure that is not a number: nothing may be written
    FolderChange change;
    std::vector<std::string> missionFiles;  // the .waypoints written, in the drones' order
    ExportFence fence;                      // the .plan's geofence and plan.kml's obstacles (when the missions are written)
};

// fence: exportFence(result) when the caller has it already (the app's export dialog chose it for its note).
PlanFolderFiles planFolderFiles(const Mission& mission, const PlanResult& result, bool writeMissions, const ExportFence* fence = nullptr);

} // namespace fp
