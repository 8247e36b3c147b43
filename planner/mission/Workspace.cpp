#include "mission/Workspace.h"

#include "terrain/AnalyticTerrain.h"
#include "terrain/DemTerrain.h"
#include "terrain/GridTerrain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fp {

namespace {

// Where a slope+hill leaves the heights ground has (each of its numbers can be in range and the ground not: a
// 10 m/m slope over a 10 km box rises 100 km, and a plan over it wrote 195 km altitudes our readers refuse): the
// corners, the hill's top and a 200 x 200 lattice over the box. Empty when it stays within them.
std::string slopeHillOutOfRange(const SlopeHillTerrain& t, const LocalFrame& frame, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    const SlopeHillParams& p = t.params();
    std::vector<Eigen::Vector2d> at = {lo, hi, {lo.x(), hi.y()}, {hi.x(), lo.y()},
                                       {std::clamp(p.hillEastM, lo.x(), hi.x()), std::clamp(p.hillNorthM, lo.y(), hi.y())}};
    constexpr int kLattice = 200;
    for (int j = 0; j <= kLattice; ++j)
        for (int i = 0; i <= kLattice; ++i) at.push_back(lo + (hi - lo).cwiseProduct(Eigen::Vector2d(i, j) / kLattice));
    double worst = 0.0;
    const Eigen::Vector2d* where = nullptr;
    for (const auto& q : at) {
        const double h = t.heightAt(q.x(), q.y());
        if (!(h >= kMinGroundM && h <= kMaxGroundM) && (!where || std::abs(h) > std::abs(worst))) {
            worst = h;
            where = &q;
        }
    }
    if (!where) return {};
    const GeoPoint g = frame.toGeo(*where);
    return formatText("the ground reaches %.0f m at %.6f, %.6f (%.0f m east, %.0f m north of the box's south-west corner), outside "
                      "%.0f .. %.0f m, the heights ground has on Earth",
                      worst, g.latDeg, g.lonDeg, where->x(), where->y(), kMinGroundM, kMaxGroundM);
}

} // namespace

std::shared_ptr<const Terrain> buildTerrain(const TerrainSpec& spec, const std::string& file, const LocalFrame& frame,
                                            const Eigen::Vector2d& boxMinM, const Eigen::Vector2d& boxMaxM, Diagnostics& diags) {
    switch (spec.kind) {
    case TerrainSpec::Kind::Flat: return std::make_shared<FlatTerrain>(spec.flatElevationM);
    case TerrainSpec::Kind::SlopeHill: {
        auto t = std::make_shared<SlopeHillTerrain>(spec.slopeHill);
        if (const std::string why = slopeHillOutOfRange(*t, frame, boxMinM, boxMaxM); !why.empty()) {
            diags.error(file, "/terrain", why + ".", "lower slope_east / slope_north, base_m or hill_m, or draw a smaller box, so the ground stays within " +
                                                         formatText("%.0f .. %.0f m", kMinGroundM, kMaxGroundM) + " over it.");
            return nullptr;
        }
        return t;
    }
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

namespace {

// The ground's largest bend over the box: the largest second difference of heights along east, north and both
// diagonals, on a lattice at the DEM's own spacing (or a 500th of the box's diagonal for a formula), at most
// 600 x 600 points. It bounds how far the ground strays from a straight leg (docs/planner.md).
void measureCurvature(Workspace& ws) {
    const Eigen::Vector2d lo = ws.boxMinM, hi = ws.boxMaxM, size = hi - lo;
    double g = std::max(0.5, size.norm() / 500.0);
    if (auto grid = std::dynamic_pointer_cast<const GridTerrain>(ws.terrain)) g = std::max(grid->grid().spacingM, 0.25);
    g = std::max({g, size.x() / 599.0, size.y() / 599.0});
    const int nx = int(size.x() / g) + 1, ny = int(size.y() / g) + 1;
    if (nx < 3 || ny < 3 || std::dynamic_pointer_cast<const FlatTerrain>(ws.terrain)) return;
    std::vector<double> h(size_t(nx) * size_t(ny));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) h[size_t(j) * size_t(nx) + size_t(i)] = ws.terrain->heightM(lo.x() + i * g, lo.y() + j * g);
    auto at = [&](int i, int j) { return h[size_t(j) * size_t(nx) + size_t(i)]; };
    double k = 0.0;
    for (int j = 1; j + 1 < ny; ++j)
        for (int i = 1; i + 1 < nx; ++i) {
            const double c = 2.0 * at(i, j);
            k = std::max({k, std::abs(at(i - 1, j) + at(i + 1, j) - c) / (g * g), std::abs(at(i, j - 1) + at(i, j + 1) - c) / (g * g),
                          std::abs(at(i - 1, j - 1) + at(i + 1, j + 1) - c) / (2 * g * g),
                          std::abs(at(i - 1, j + 1) + at(i + 1, j - 1) - c) / (2 * g * g)});
        }
    ws.terrainCurvaturePerM = k < 1e-9 ? 0.0 : k;  // a plane's second differences are rounding only
    ws.terrainCurvatureSpacingM = g;
}

} // namespace

std::string obstacleName(const Workspace& ws, size_t k) {
    if (k < ws.obstacles.size() && !ws.obstacles[k].name.empty()) return ws.obstacles[k].name;
    return "obstacle " + std::to_string(k + 1);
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
    {
        std::ostringstream basis;
        basis.precision(3);
        basis << std::fixed;
        if (m.siteElevationAmslM) {
            // The site's stated elevation at take-off fixes the datum: ground there + datum = that elevation.
            const Eigen::Vector2d t = ws->frame.toLocal(m.takeoff);
            ws->datumAmslM = *m.siteElevationAmslM - ws->terrain->heightM(t.x(), t.y());
            basis << "the mission's site elevation, " << *m.siteElevationAmslM << " m above sea level at take-off (site_elevation_amsl_m)";
        } else if (m.terrain.datumStated && m.terrain.kind == TerrainSpec::Kind::Dem) {
            basis << "the DEM's stated vertical datum (" << m.terrain.verticalDatum << ")";
            if (m.terrain.datumAmslM != 0.0) basis << " plus terrain.datum_amsl_m = " << m.terrain.datumAmslM << " m";
        } else if (m.terrain.datumStated) {
            basis << "the terrain's stated datum, " << ws->datumAmslM << " m above sea level (terrain.datum_amsl_m)";
        }
        ws->absoluteAltitudeBasis = basis.str();
    }
    ws->maxHeightM = m.maxHeightM;
    for (const auto& o : m.obstacles) {
        Obstacle ob;
        ob.name = obstacleName(o, ws->obstacles.size());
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
    ws->heightsFollowTerrain = m.heightsFollowTerrain;
    ws->altitudeBandM = m.altitudeBandM;
    ws->inspectionBandM = m.inspectionBandM;
    ws->weights = m.weights;
    ws->flight = m.flight;
    for (const auto& d : m.drones) {
        ws->formationRadiusM = std::max(ws->formationRadiusM, std::hypot(d.offsetM.x(), d.offsetM.y()));
        ws->largestSafeRadiusM = std::max(ws->largestSafeRadiusM, d.safeRadiusM);
    }
    measureCurvature(*ws);
    return ws;
}

} // namespace fp
