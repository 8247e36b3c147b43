#include "mission/Workspace.h"

#include "terrain/AnalyticTerrain.h"
#include "terrain/DemTerrain.h"
#include "terrain/GridTerrain.h"

#include <algorithm>
#include <cmath>

namespace fp {

std::shared_ptr<const Terrain> buildTerrain(const TerrainSpec& spec, const std::string& file, const LocalFrame& frame,
                                            const Eigen::Vector2d& boxMinM, const Eigen::Vector2d& boxMaxM, Diagnostics& diags) {
    switch (spec.kind) {
    case TerrainSpec::Kind::Flat: return std::make_shared<FlatTerrain>(spec.flatElevationM);
    case TerrainSpec::Kind::SlopeHill: return std::make_shared<SlopeHillTerrain>(spec.slopeHill);
    case TerrainSpec::Kind::Grid:
        if (spec.grid.cols < 1 || spec.grid.rows < 1 || spec.grid.spacingM <= 0 ||
            spec.grid.heightsM.size() != size_t(spec.grid.cols) * size_t(spec.grid.rows)) {
            diags.error(file, "/terrain/heights_m", "the grid needs cols * rows heights and a spacing > 0.",
                        "give exactly cols * rows heights, row by row from the south.");
            return nullptr;
        }
        return std::make_shared<GridTerrain>(spec.grid);
    case TerrainSpec::Kind::Dem: {
        Diagnostics demDiags;
        auto t = loadDemTerrain(spec.demFile, frame, boxMinM, boxMaxM, file, demDiags);
        for (auto& d : demDiags.items) {
            // Name the mission field too: the DEM is what is wrong, the mission is where it was chosen.
            d.message += " (from " + (file.empty() ? std::string("the mission") : file) + ", /terrain/file)";
            diags.items.push_back(d);
        }
        return t;
    }
    }
    return nullptr;
}

std::shared_ptr<const Workspace> buildWorkspace(const Mission& m, Diagnostics& diags) {
    auto ws = std::make_shared<Workspace>();
    ws->frame = LocalFrame(m.workspaceSw);
    const Eigen::Vector2d ne = ws->frame.toLocal(m.workspaceNe);
    const Eigen::Vector2d se = ws->frame.toLocal({m.workspaceSw.latDeg, m.workspaceNe.lonDeg});
    const Eigen::Vector2d nw = ws->frame.toLocal({m.workspaceNe.latDeg, m.workspaceSw.lonDeg});
    // A lat/lon box is not a perfect rectangle in metres: take the rectangle inside all four corners.
    ws->boxMinM = {std::max(0.0, nw.x()), std::max(0.0, se.y())};
    ws->boxMaxM = {std::min(ne.x(), se.x()), std::min(ne.y(), nw.y())};
    ws->terrain = buildTerrain(m.terrain, m.sourcePath, ws->frame, ws->boxMinM, ws->boxMaxM, diags);
    if (!ws->terrain) return nullptr;
    ws->datumAmslM = m.terrain.amslOffsetM();
    ws->maxHeightM = m.maxHeightM;
    for (const auto& o : m.obstacles) {
        Obstacle ob;
        ob.centerM = ws->frame.toLocal(o.center);
        ob.radiusM = o.radiusM;
        ob.heightM = o.heightM;
        ob.topM = ws->terrain->heightM(ob.centerM.x(), ob.centerM.y()) + o.heightM;
        ob.danger = o.danger;
        ob.inspect = o.inspect;
        ws->obstacles.push_back(ob);
    }
    ws->takeoffM = ws->frame.toLocal(m.takeoff);
    ws->landingM = ws->frame.toLocal(m.landing);
    const double towardsLanding = bearingRad(ws->takeoffM, ws->landingM);
    ws->takeoffHeadingRad = m.takeoffHeadingDeg ? *m.takeoffHeadingDeg * M_PI / 180.0 : towardsLanding;
    ws->landingHeadingRad = m.landingHeadingDeg ? *m.landingHeadingDeg * M_PI / 180.0 : towardsLanding;
    ws->drones = m.drones;
    ws->turnWithHeading = m.turnWithHeading;
    ws->altitudeBandM = m.altitudeBandM;
    ws->inspectionBandM = m.inspectionBandM;
    ws->weights = m.weights;
    ws->flight = m.flight;
    for (const auto& d : m.drones) {
        ws->formationRadiusM = std::max(ws->formationRadiusM, std::hypot(d.offsetM.x(), d.offsetM.y()));
        ws->largestSafeRadiusM = std::max(ws->largestSafeRadiusM, d.safeRadiusM);
    }
    return ws;
}

} // namespace fp
