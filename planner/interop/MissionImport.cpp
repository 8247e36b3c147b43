#include "interop/MissionImport.h"

#include "interop/FrameHeight.h"

#include <algorithm>
#include <cmath>

namespace fp {

ImportedPath missionItemsToPath(const Workspace& ws, const std::vector<MissionItem>& items) {
    ImportedPath out;
    // Home: row 0 when it has a position, else the first positioned item (what ArduPilot would arm at).
    Eigen::Vector2d home(0, 0);
    bool haveHome = false;
    for (const auto& it : items)
        if ((it.seq == 0 || commandIsDestination(it.command)) && (it.latDeg != 0 || it.lonDeg != 0) && positionProblem(it, true).empty()) {
            home = ws.frame.toLocal({it.latDeg, it.lonDeg});
            haveHome = true;
            break;
        }
    const double homeGround = ws.terrain->heightM(home.x(), home.y());
    for (const auto& it : items) {
        const std::string where = it.line ? " (line " + std::to_string(it.line) + ")" : "";
        if (it.seq == 0) continue;  // home is where the vehicle stands, not a waypoint
        if (!commandIsDestination(it.command)) {
            out.notes.push_back(commandName(it.command) + where + (commandHasPosition(it.command) ? ": a location not flown to" : ": no position"));
            continue;
        }
        // The readers refuse positions off the Earth; a position that still cannot be used (an unset altitude,
        // or an item made by hand) is left out rather than converted.
        if (!positionProblem(it).empty()) {
            out.notes.push_back(commandName(it.command) + where + ": " + (std::isnan(it.altM) ? std::string("no altitude") : positionProblem(it)));
            continue;
        }
        // At 0, 0 ArduPilot flies the item where the vehicle is: the previous point, or home before any.
        const bool here = it.latDeg == 0 && it.lonDeg == 0;
        Eigen::Vector2d en = here ? (out.points.empty() ? home : Eigen::Vector2d(out.points.back().head<2>())) : ws.frame.toLocal({it.latDeg, it.lonDeg});
        if (here && !haveHome && out.points.empty()) {
            out.notes.push_back(commandName(it.command) + where + ": at 0, 0 with no home to stand for it");
            continue;
        }
        const std::optional<double> height = localHeightInFrameM(ws, it.frame, en, it.altM, homeGround);
        if (!height) {
            out.notes.push_back(commandName(it.command) + where + ": frame " + frameName(it.frame) + " has no geographic height");
            continue;
        }
        const double z = *height;
        if (it.command == mav::NavLand || it.command == mav::NavVtolLand) {
            // Over the spot at the arrival height, then down (ArduCopter's NAV_LAND); from home if nothing before.
            out.points.push_back({en.x(), en.y(), out.points.empty() ? std::max(z, homeGround) : out.points.back().z()});
            out.lines.push_back(it.line);
            out.landingsM.push_back(en);
            continue;
        }
        out.points.push_back({en.x(), en.y(), z});
        out.lines.push_back(it.line);
    }
    return out;
}

} // namespace fp
