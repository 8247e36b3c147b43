#pragma once

#include "TestPaths.h"

#include "mission/MissionJson.h"
#include "mission/Workspace.h"

#include <QtGlobal>

#include <memory>

// The fixtures the cost and route tests share: a mission that does not load or build stops the test with its
// diagnostics (a broken fixture is not a result).
inline fp::Mission sampleMission() {
    const fp::MissionLoad l = fp::loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
    if (!l.ok) qFatal("%s", l.errorString().c_str());
    return l.mission;
}

inline std::shared_ptr<const fp::Workspace> workspaceOf(const fp::Mission& m) {
    fp::Diagnostics d;
    auto ws = fp::buildWorkspace(m, d);
    if (!ws) qFatal("%s", d.toString().c_str());
    return ws;
}
