#pragma once

#include "base/Diagnostic.h"
#include "mission/Mission.h"

#include <string>

namespace fp {

// Reading and writing mission files ("formation-mission/1", docs/mission-format.md). The reader also takes the
// benchmark scene format ("formation-scene/1", ../shared/scenes/README.md) so any scene plans as it is.
// Neither function throws: problems come back as diagnostics naming the file, the field and the fix.
struct MissionLoad {
    bool ok = false;          // parsed and valid (warnings allowed)
    bool parsed = false;      // read into a Mission (its problems, if any, are semantic: an editor can open it)
    Mission mission;
    Diagnostics diagnostics;  // syntax, type and validation problems
    std::string errorString() const { return diagnostics.toString(); }
};

inline constexpr const char* kMissionFormat = "formation-mission/1";
inline constexpr const char* kSceneFormat = "formation-scene/1";

MissionLoad loadMissionFile(const std::string& path);
// baseDir: where relative DEM and imagery paths start (the mission file's folder); empty leaves them as written.
MissionLoad loadMissionText(const std::string& text, const std::string& fileLabel, const std::string& baseDir = "");

// saveDir: map paths under it are written relative to it.
std::string missionToJsonText(const Mission& mission, const std::string& saveDir = "");
// Atomic: the old file stays intact until the new one is complete on disk.
bool saveMissionFile(const Mission& mission, const std::string& path, std::string* error);

} // namespace fp
