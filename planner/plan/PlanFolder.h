#pragma once

#include "io/FolderTransaction.h"
#include "plan/Planner.h"

#include <string>
#include <vector>

namespace fp {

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
};

PlanFolderFiles planFolderFiles(const Mission& mission, const PlanResult& result, bool writeMissions);

} // namespace fp
