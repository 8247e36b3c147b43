#include "terrain/DemTerrain.h"

#include "io/FolderTransaction.h"
#include "io/TextFormat.h"

#include "geo/LocalFrame.h"
#include "raster/GeoRaster.h"

#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <mutex>

namespace fp {

namespace {

constexpr double kMaxDemSamples = 16e6;  // docs/mission-format.md: "a DEM over the box"
constexpr double kMaxDemSpanM = 20000.0; // twice validation's 10 km: a box that reaches here was never validated

// A mission's DEM is resampled once per (file, modification time, frame, box), not at every validation and plan.
struct CacheKey {
    std::string path;
    std::filesystem::file_time_type modified;
    double lat, lon, e0, n0, e1, n1;
    bool operator==(const CacheKey& o) const {
        return path == o.path && modified == o.modified && lat == o.lat && lon == o.lon && e0 == o.e0 && n0 == o.n0 && e1 == o.e1 && n1 == o.n1;
    }
};
std::mutex cacheMutex;
std::deque<std::pair<CacheKey, std::shared_ptr<GridTerrain>>> cache;

std::shared_ptr<GridTerrain> resample(const std::string& path, const LocalFrame& frame, const Eigen::Vector2d& lo,
                                      const Eigen::Vector2d& hi, const std::string& missionFile, Diagnostics& d);

} // namespace

bool isHeightRaster(const GeoRaster& raster, const std::string& path, Diagnostics& d) {
    // An aerial image (RGB, RGBA) opens as a raster too, and its first band would read as "heights" full of
    // holes and jumps: a DEM is one band of heights.
    if (raster.bandCount() == 1) return true;
    d.error(path, "", "has " + std::to_string(raster.bandCount()) + " bands, so it is an image, not a DEM (a DEM is one band of heights).",
            "choose a DEM (GeoTIFF of heights, SRTM .hgt); use this file as the imagery instead.");
    return false;
}

bool checkDemFile(const std::string& path, Diagnostics& d) {
    auto raster = GeoRaster::open(path, d);
    return raster && isHeightRaster(*raster, path, d);
}

std::shared_ptr<GridTerrain> loadDemTerrain(const std::string& path, const LocalFrame& frame, const Eigen::Vector2d& lo,
                                            const Eigen::Vector2d& hi, const std::string& missionFile, Diagnostics& d) {
    // A pair make-sample-map was replacing when it was killed is put back first (io/FolderTransaction.h).
    const FolderRecovery back = recoverFolder(std::filesystem::path(path).parent_path().empty() ? std::string(".") : std::filesystem::path(path).parent_path().string());
    if (back.found && !back.ok) {
        d.error(path, "", back.message + ".", "make the map again (formation-planner-cli make-sample-map).");
        return nullptr;
    }
    if (back.found) d.warning(path, "", back.message + ".");
    std::error_code ec;
    const auto modified = std::filesystem::last_write_time(path, ec);
    const CacheKey key{path, ec ? std::filesystem::file_time_type{} : modified, frame.origin().latDeg, frame.origin().lonDeg,
                       lo.x(), lo.y(), hi.x(), hi.y()};
    {
        std::lock_guard<std::mutex> lock(cacheMutex);
        for (const auto& [k, t] : cache)
            if (k == key) return t;
    }
    auto t = resample(path, frame, lo, hi, missionFile, d);
    if (t) {
        std::lock_guard<std::mutex> lock(cacheMutex);
        cache.emplace_back(key, t);
        if (cache.size() > 4) cache.pop_front();
    }
    return t;
}

namespace {

std::shared_ptr<GridTerrain> resample(const std::string& path, const LocalFrame& frame, const Eigen::Vector2d& lo,
                                      const Eigen::Vector2d& hi, const std::string& missionFile, Diagnostics& d) {
    // The file a mission names: the mission's drivers only (a VRT DEM once read any file the user could).
    auto raster = GeoRaster::open(path, d, RasterOrigin::NamedByMission);
    if (!raster || !isHeightRaster(*raster, path, d)) return nullptr;
    // The DEM's resolution in metres, measured where the workspace is.
    double px = 0, py = 0;
    const GeoPoint centre = frame.toGeo(0.5 * (lo + hi));
    if (!raster->geoToPixel(centre, px, py)) {
        d.error(path, "", "the workspace cannot be placed in this DEM's CRS.", "use a DEM in a CRS that covers the workspace.");
        return nullptr;
    }
    const Eigen::Vector2d a = frame.toLocal(raster->pixelToGeo(px, py)), b = frame.toLocal(raster->pixelToGeo(px + 1, py));
    const double resolution = (b - a).norm();
    const double spacing = std::clamp(std::isfinite(resolution) ? resolution : 1.0, 0.25, 5.0);
    const double margin = std::max(10.0, 2 * spacing);
    HeightGrid g;
    g.originEastM = lo.x() - margin;
    g.originNorthM = lo.y() - margin;
    g.spacingM = spacing;
    // Counted in doubles, each side checked before the product: a box thousands of kilometres wide overflows an
    // int, and one whose local rectangle is inverted (a continent-wide box on the tangent plane) has a negative
    // side, whose product with another negative side passed a "<= 16e6" check once.
    const double spanEastM = hi.x() - lo.x(), spanNorthM = hi.y() - lo.y();
    if (!(spanEastM > 0 && spanNorthM > 0 && spanEastM <= kMaxDemSpanM && spanNorthM <= kMaxDemSpanM)) {
        d.error(path, "", formatText("the workspace box is %.0f m east by %.0f m north in its local frame: no DEM is sampled over that.", spanEastM,
                                     spanNorthM),
                "draw the box around the area to fly (at most 10 km a side; docs/mission-format.md).");
        return nullptr;
    }
    const double cols = std::ceil((spanEastM + 2 * margin) / spacing) + 1, rows = std::ceil((spanNorthM + 2 * margin) / spacing) + 1;
    if (!(cols >= 1 && rows >= 1 && cols * rows <= kMaxDemSamples)) {
        d.error(path, "", formatText("the workspace needs %.0f x %.0f DEM samples at %.2f m, more than 16 million.", cols, rows, spacing),
                "use a coarser DEM or a smaller box.");
        return nullptr;
    }
    g.cols = int(cols);
    g.rows = int(rows);
    std::string err, fix;
    if (!raster->sampleLocalGrid(frame, {g.originEastM, g.originNorthM}, spacing, g.cols, g.rows, g.heightsM, &err, &fix)) {
        d.error(path, "", err + ".", fix.empty() ? "use a DEM that covers the workspace." : fix);
        return nullptr;
    }
    auto inBox = [&](int c, int r) {
        const double e = g.originEastM + c * spacing, n = g.originNorthM + r * spacing;
        return e >= lo.x() - spacing && e <= hi.x() + spacing && n >= lo.y() - spacing && n <= hi.y() + spacing;
    };
    int holes = 0, firstC = 0, firstR = 0;
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c)
            if (inBox(c, r) && !std::isfinite(g.heightsM[size_t(r) * size_t(g.cols) + size_t(c)]) && holes++ == 0) {
                firstC = c;
                firstR = r;
            }
    if (holes > 0) {
        const GeoPoint where = frame.toGeo({g.originEastM + firstC * spacing, g.originNorthM + firstR * spacing});
        const std::string buf = formatText("has %d holes (nodata or outside the raster) over the workspace, the first near %.6f, %.6f.",
                      holes, where.latDeg, where.lonDeg);
        d.error(path, missionFile.empty() ? "" : "", buf, "fill them (gdal_fillnodata.py) or use a DEM that covers the whole box.");
        return nullptr;
    }
    // Heights a DEM should not hold (feet or centimetres taken for metres, an unset nodata of -3.4e38): each would
    // be flown over, and written into the files as an altitude our own readers refuse.
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            const double v = g.heightsM[size_t(r) * size_t(g.cols) + size_t(c)];
            if (std::isfinite(v) && !(v >= kMinGroundM && v <= kMaxGroundM)) {
                const GeoPoint where = frame.toGeo({g.originEastM + c * spacing, g.originNorthM + r * spacing});
                d.error(path, "", formatText("holds a height of %.6g m (resampled to the box) near %.6f, %.6f, outside %.0f .. %.0f m, the heights ground has on Earth.", v,
                                             where.latDeg, where.lonDeg, kMinGroundM, kMaxGroundM),
                        "check the DEM's unit (metres) and its nodata value (gdalinfo shows both).");
                return nullptr;
            }
        }
    // Margin holes: the nearest height inside, by clamping into the box's index range.
    const int c0 = int(std::ceil((lo.x() - g.originEastM) / spacing)), c1 = int(std::floor((hi.x() - g.originEastM) / spacing));
    const int r0 = int(std::ceil((lo.y() - g.originNorthM) / spacing)), r1 = int(std::floor((hi.y() - g.originNorthM) / spacing));
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            double& v = g.heightsM[size_t(r) * size_t(g.cols) + size_t(c)];
            if (!std::isfinite(v))
                v = g.heightsM[size_t(std::clamp(r, r0, r1)) * size_t(g.cols) + size_t(std::clamp(c, c0, c1))];
        }
    return std::make_shared<GridTerrain>(std::move(g));
}

} // namespace

} // namespace fp
