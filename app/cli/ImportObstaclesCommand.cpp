// formation-planner-cli import-obstacles: File > Import obstacles, scriptable: the points of a CSV or GeoJSON file
// appended to a mission's obstacles, and the result saved as a new mission (only if it is valid).
#include "Commands.h"

#include "mission/MissionJson.h"
#include "interop/ObstacleImport.h"
#include "mission/Validation.h"

#include <iostream>

namespace fp::cli {

int runImportObstacles(const Args& a) {
    if (a.positional.size() != 1) return usage("import-obstacles takes one CSV or GeoJSON file");
    if (!a.has("mission") || !a.has("out")) return usage("import-obstacles needs --mission MISSION and --out NEW_MISSION");
    const std::string file = a.positional[0];
    auto mission = load(*a.get("mission"));
    if (!mission) return kExitBadInput;
    const ObstacleImport imported = importObstacles(file, a.has("crs") ? *a.get("crs") : "EPSG:4326", ImportBox{mission->workspaceSw, mission->workspaceNe});
    std::cerr << imported.diagnostics.toString();
    if (!imported.ok) {
        std::cerr << *a.get("out") << ": not written: " << file << " cannot be imported.\n";
        return kExitBadInput;
    }
    const size_t before = mission->obstacles.size();
    mission->obstacles.insert(mission->obstacles.end(), imported.obstacles.begin(), imported.obstacles.end());
    // The mission with its new obstacles must still be one that plans: an obstacle on the take-off is refused here,
    // as the app would show it, rather than written into a file that will not validate. A problem with an imported
    // obstacle names the input's row or feature, where the operator can correct it.
    Diagnostics check;
    validateWithImported(*mission, *a.get("out"), before, file, imported, check);
    if (check.hasErrors()) {
        std::cerr << check.toString() << *a.get("out") << ": not written: the mission with the imported obstacles is not valid.\n";
        return kExitBadInput;
    }
    std::string err;
    if (!saveMissionFile(*mission, *a.get("out"), &err)) {
        std::cerr << err << "\n";
        return kExitIo;
    }
    std::cerr << file << ": imported " << imported.obstacles.size() << " obstacles (" << before << " before, "
              << mission->obstacles.size() << " now); wrote " << *a.get("out") << "\n";
    return kExitOk;
}

} // namespace fp::cli
