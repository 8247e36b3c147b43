#include "study/SampleMap.h"

#include "mission/Workspace.h"
#include "base/Random.h"
#include "io/FolderTransaction.h"
#include "raster/GeoRaster.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace fp {

namespace {

// Smooth value noise in [0, 1]: a lattice of random values, interpolated with a smoothstep, a few octaves.
class Noise {
public:
    explicit Noise(std::uint64_t seed) : table_(4096) {
        Random rng(seed);
        for (auto& v : table_) v = rng.uniform();
    }
    double operator()(double x, double y, int octaves = 4) const {
        double sum = 0, amplitude = 1, norm = 0;
        for (int o = 0; o < octaves; ++o) {
            sum += amplitude * lattice(x, y, o);
            norm += amplitude;
            amplitude *= 0.5;
            x *= 2.03;
            y *= 2.03;
        }
        return sum / norm;
    }

private:
    double at(long ix, long iy, int o) const {
        const std::uint64_t h = std::uint64_t(ix) * 73856093ull ^ std::uint64_t(iy) * 19349663ull ^ std::uint64_t(o) * 83492791ull;
        return table_[h % table_.size()];
    }
    double lattice(double x, double y, int o) const {
        const double fx = std::floor(x), fy = std::floor(y);
        const long ix = long(fx), iy = long(fy);
        double tx = x - fx, ty = y - fy;
        tx = tx * tx * (3 - 2 * tx);
        ty = ty * ty * (3 - 2 * ty);
        const double a = at(ix, iy, o), b = at(ix + 1, iy, o), c = at(ix, iy + 1, o), d = at(ix + 1, iy + 1, o);
        return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
    }
    std::vector<double> table_;
};

struct Rgb {
    double r, g, b;
};
Rgb mix(const Rgb& a, const Rgb& b, double t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; }
Rgb scale(const Rgb& a, double k) { return {a.r * k, a.g * k, a.b * k}; }

int utmEpsg(const GeoPoint& g) {
    const int zone = std::clamp(int(std::floor((g.lonDeg + 180.0) / 6.0)) + 1, 1, 60);
    return (g.latDeg >= 0 ? 32600 : 32700) + zone;
}

// The finest resolution, from `wanted` up, at which a span of spanX x spanY metres needs at most maxCells cells;
// 0 when the span is not a size (not finite, not positive).
double fitResolution(double wanted, double spanX, double spanY, double maxCells) {
    if (!(spanX > 0 && spanY > 0 && std::isfinite(spanX) && std::isfinite(spanY) && wanted > 0)) return 0.0;
    auto cells = [&](double r) { return std::ceil(spanX / r) * std::ceil(spanY / r); };
    double r = std::max(wanted, std::sqrt(spanX * spanY / maxCells));
    while (cells(r) > maxCells) r *= 1.01;
    return r;
}

// A temporary file beside `target` for GDAL to write, renamed over the target only once whole and flushed.
class Temporary {
public:
    explicit Temporary(const std::string& target) : target_(target) {
        const std::filesystem::path t(target);
        const std::filesystem::path dir = t.parent_path().empty() ? std::filesystem::path(".") : t.parent_path();
        std::string tmpl = (dir / ("." + t.filename().string() + ".XXXXXX")).string();
        const int fd = ::mkstemp(tmpl.data());
        if (fd < 0) {
            error_ = target + ": cannot create a temporary file in " + dir.string() + " (" + std::strerror(errno) + ")";
            return;
        }
        ::fchmod(fd, 0644);
        ::close(fd);
        path_ = tmpl;
    }
    ~Temporary() {
        if (!path_.empty()) ::unlink(path_.c_str());
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;
    const std::string& path() const { return path_; }
    const std::string& error() const { return error_; }
    // Flushes the temporary to disk (GDAL does not) so a crash after the rename cannot leave a short file.
    bool flush(std::string* error) {
        const int fd = ::open(path_.c_str(), O_RDONLY);
        if (fd < 0 || ::fsync(fd) != 0) {
            if (error) *error = target_ + ": cannot flush to disk (" + std::strerror(errno) + "); the earlier file is as it was";
            if (fd >= 0) ::close(fd);
            return false;
        }
        ::close(fd);
        return true;
    }
    void renamedIn() { path_.clear(); }

private:
    std::string target_, path_, error_;
};

bool closeReportsNoError(GDALDataset* ds) {
    CPLErrorReset();
    GDALClose(ds);
    return CPLGetLastErrorType() < CE_Failure;
}

} // namespace

std::string sampleMapPairProblem(const std::string& imagePath, const std::string& demPath) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path image = fs::absolute(imagePath, ec).lexically_normal(), dem = fs::absolute(demPath, ec).lexically_normal();
    if (image.filename().empty() || dem.filename().empty() || image == dem)
        return "the image (" + imagePath + ") and the DEM (" + demPath + ") must be two files";
    if (image.parent_path() != dem.parent_path())
        return "the image (" + imagePath + ") and the DEM (" + demPath + ") must be in one folder: the pair is replaced as one change. "
               "Fix: give both in the same folder";
    return {};
}

bool writeSampleMap(const Mission& m, const std::string& imagePath, const std::string& demPath, const SampleMapOptions& opt,
                    std::string* error, SampleMapWritten* written) {
    // The pair is replaced as one change (a kill between the two renames once left a new image beside the old
    // DEM): in one folder, journaled (io/FolderTransaction.h).
    const std::string pairProblem = sampleMapPairProblem(imagePath, demPath);
    if (!pairProblem.empty()) {
        if (error) *error = pairProblem;
        return false;
    }
    ensureGdalRegistered();
    Diagnostics d;
    auto ws = buildWorkspace(m, d);
    if (!ws) {
        if (error) *error = d.toString();
        return false;
    }
    const GeoPoint centre = ws->frame.toGeo(0.5 * (ws->boxMinM + ws->boxMaxM));
    OGRSpatialReference utm, wgs;
    utm.importFromEPSG(utmEpsg(centre));
    wgs.SetWellKnownGeogCS("WGS84");
    utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> toUtm(OGRCreateCoordinateTransformation(&wgs, &utm));
    std::unique_ptr<OGRCoordinateTransformation> toWgs(OGRCreateCoordinateTransformation(&utm, &wgs));
    // The UTM rectangle around the box and its margin.
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (double e : {ws->boxMinM.x() - opt.marginM, ws->boxMaxM.x() + opt.marginM})
        for (double n : {ws->boxMinM.y() - opt.marginM, ws->boxMaxM.y() + opt.marginM}) {
            const GeoPoint g = ws->frame.toGeo({e, n});
            double x = g.lonDeg, y = g.latDeg;
            toUtm->Transform(1, &x, &y);
            minX = std::min(minX, x); maxX = std::max(maxX, x);
            minY = std::min(minY, y); maxY = std::max(maxY, y);
        }
    auto localOf = [&](double x, double y) {
        toWgs->Transform(1, &x, &y);
        return ws->frame.toLocal({y, x});
    };
    char* wkt = nullptr;
    utm.exportToWkt(&wkt);
    const std::string utmWkt = wkt ? wkt : "";
    CPLFree(wkt);
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    // Coarser than asked when the box needs it: a 10 km box at 0.1 m asked for 100,000^2 x 3 bytes (bad_alloc).
    const double res = fitResolution(opt.imageResolutionM, maxX - minX, maxY - minY, opt.maxImagePixels);
    const double dres = fitResolution(opt.demResolutionM, maxX - minX, maxY - minY, opt.maxDemSamples);
    if (res == 0.0 || dres == 0.0) {
        if (error) *error = imagePath + ": not written: the box's UTM rectangle is not a size (" + std::to_string(maxX - minX) + " x " +
                            std::to_string(maxY - minY) + " m).";
        return false;
    }
    Temporary imageTmp(imagePath), demTmp(demPath);
    for (const Temporary* t : {&imageTmp, &demTmp})
        if (!t->error().empty()) {
            if (error) *error = t->error();
            return false;
        }

    // --- Image.
    const int w = int(std::ceil((maxX - minX) / res)), h = int(std::ceil((maxY - minY) / res));
    std::vector<std::uint8_t> rgb(size_t(w) * size_t(h) * 3);
    Noise noise(opt.seed), leaves(opt.seed + 1);
    const Eigen::Vector2d shadowDir = Eigen::Vector2d(1, 1).normalized();  // sun in the south-west, low afternoon
    const double shadowPerMetre = 0.45;                                     // shadow length per metre of height
    // Which obstacles can touch a pixel, by cells of the local frame: a crown reaches at most 1.02 radii from its
    // centre and a shadow sweeps that disc along shadowDir, so an obstacle is listed in every cell its swept box
    // meets, in mission order (a later crown is drawn over an earlier one, as before). Without it the image cost
    // pixels x obstacles: a 600-tree farm took over 11 minutes.
    Eigen::Vector2d gridLo(1e300, 1e300), gridHi(-1e300, -1e300);
    for (double x : {minX, maxX})
        for (double y : {minY, maxY}) {
            const Eigen::Vector2d p = localOf(x, y);
            gridLo = gridLo.cwiseMin(p);
            gridHi = gridHi.cwiseMax(p);
        }
    gridLo -= Eigen::Vector2d(1, 1);  // the UTM rectangle's edges bow slightly in the local frame
    gridHi += Eigen::Vector2d(1, 1);
    const double cellM = std::max(4.0, std::max(gridHi.x() - gridLo.x(), gridHi.y() - gridLo.y()) / 512.0);
    const int gridCols = int(std::ceil((gridHi.x() - gridLo.x()) / cellM)) + 1, gridRows = int(std::ceil((gridHi.y() - gridLo.y()) / cellM)) + 1;
    std::vector<std::vector<int>> cells(size_t(gridCols) * size_t(gridRows));
    auto cellIndex = [&](double v, double lo, int n) { return std::clamp(int(std::floor((v - lo) / cellM)), 0, n - 1); };
    for (size_t k = 0; k < ws->obstacles.size(); ++k) {
        const auto& o = ws->obstacles[k];
        const Eigen::Vector2d tip = o.centerM + shadowDir * (o.heightM * shadowPerMetre);
        const double reach = 1.05 * o.radiusM + 0.01;
        const Eigen::Vector2d lo = o.centerM.cwiseMin(tip) - Eigen::Vector2d(reach, reach), hi = o.centerM.cwiseMax(tip) + Eigen::Vector2d(reach, reach);
        if (hi.x() < gridLo.x() || hi.y() < gridLo.y() || lo.x() > gridHi.x() || lo.y() > gridHi.y()) continue;  // off the map
        for (int cy = cellIndex(lo.y(), gridLo.y(), gridRows); cy <= cellIndex(hi.y(), gridLo.y(), gridRows); ++cy)
            for (int cx = cellIndex(lo.x(), gridLo.x(), gridCols); cx <= cellIndex(hi.x(), gridLo.x(), gridCols); ++cx)
                cells[size_t(cy) * size_t(gridCols) + size_t(cx)].push_back(int(k));
    }
    const Rgb soil{118, 96, 70}, grass{92, 118, 58}, dryGrass{140, 134, 86};
    for (int row = 0; row < h; ++row)
        for (int col = 0; col < w; ++col) {
            const double x = minX + (col + 0.5) * res, y = maxY - (row + 0.5) * res;
            const Eigen::Vector2d p = localOf(x, y);
            // Ground: patches of grass over soil, with fine texture.
            const double patch = noise(p.x() / 9.0, p.y() / 9.0);
            const double fine = noise(p.x() * 1.7, p.y() * 1.7, 3);
            Rgb c = mix(soil, mix(grass, dryGrass, noise(p.x() / 23.0 + 50, p.y() / 23.0)), std::clamp((patch - 0.35) * 2.2, 0.0, 1.0));
            c = scale(c, 0.85 + 0.3 * fine);
            // Shadows fall on the ground first; crowns and roofs are drawn over them.
            double shade = 1.0;
            const Rgb* top = nullptr;
            Rgb topColour{0, 0, 0};
            for (const int k : cells[size_t(cellIndex(p.y(), gridLo.y(), gridRows)) * size_t(gridCols) + size_t(cellIndex(p.x(), gridLo.x(), gridCols))]) {
                const auto& o = ws->obstacles[size_t(k)];
                const Eigen::Vector2d rel = p - o.centerM;
                const double along = rel.dot(shadowDir), across = rel.dot(Eigen::Vector2d(-shadowDir.y(), shadowDir.x()));
                const double reach = o.heightM * shadowPerMetre;
                const bool roof = !o.inspect && o.radiusM >= 0.5;
                if (o.radiusM < 0.5) {
                    // A pole: a long thin shadow.
                    if (std::abs(across) < o.radiusM && along > 0 && along < reach) shade = std::min(shade, 0.55);
                } else if (roof) {
                    // A shed: its square roof's shadow, swept from the walls to the roof's offset.
                    const double half = o.radiusM * 0.7;
                    for (double t = 0; t <= 1.0; t += 0.125) {
                        const Eigen::Vector2d q = rel - shadowDir * (reach * t);
                        if (std::abs(q.x()) < half && std::abs(q.y()) < half) shade = std::min(shade, 0.55);
                    }
                } else {
                    // A tree: the crown's disc swept from the trunk to its offset (a capsule), softer at its edge.
                    const double t = std::clamp(along / std::max(reach, 1e-6), 0.0, 1.0);
                    const double dist = (rel - shadowDir * (reach * t)).norm();
                    const double crownAtT = o.radiusM * (0.55 + 0.45 * t);
                    if (dist < crownAtT) shade = std::min(shade, 0.5 + 0.1 * std::clamp((dist - 0.8 * crownAtT) / (0.2 * crownAtT), 0.0, 1.0));
                }
                const double r = rel.norm();
                // Crowns are not perfect circles: a ragged edge.
                const double edge = o.inspect ? o.radiusM * (0.9 + 0.12 * leaves(std::atan2(rel.y(), rel.x()) * 2.0 + o.centerM.x(), o.centerM.y(), 2))
                                              : o.radiusM;
                if (r >= edge) continue;
                const double tr = r / o.radiusM;
                if (o.radiusM < 0.5) {  // a pole from above: a small grey disc
                    topColour = {150, 150, 146};
                } else if (o.inspect) {  // a tree crown: clumps of leaves, lit from the south-west, darker at the rim
                    const double clumps = leaves(p.x() * 2.2, p.y() * 2.2, 3);
                    const double lit = 0.5 + 0.5 * (-rel.normalized().dot(shadowDir)) * tr;
                    const Rgb leaf = mix(Rgb{34, 70, 30}, Rgb{86, 128, 52}, std::clamp(clumps * 0.9 + 0.25 * lit, 0.0, 1.0));
                    topColour = scale(leaf, 1.05 - 0.35 * tr * tr);
                } else {  // a roof: a square of corrugated metal inside the footprint, its two slopes lit differently
                    const double half = o.radiusM * 0.7;
                    if (std::abs(rel.x()) > half || std::abs(rel.y()) > half) continue;
                    const double ridge = rel.y() > 0 ? 0.85 : 1.05;
                    const double corrugation = 0.92 + 0.08 * std::sin(rel.x() * 20.0);
                    topColour = scale(Rgb{168, 170, 172}, ridge * corrugation);
                }
                top = &topColour;
            }
            if (top) c = *top;
            else c = scale(c, shade);
            std::uint8_t* px = &rgb[(size_t(row) * size_t(w) + size_t(col)) * 3];
            px[0] = std::uint8_t(std::clamp(c.r, 0.0, 255.0));
            px[1] = std::uint8_t(std::clamp(c.g, 0.0, 255.0));
            px[2] = std::uint8_t(std::clamp(c.b, 0.0, 255.0));
        }
    GDALDataset* img = mem->Create("", w, h, 3, GDT_Byte, nullptr);
    double gt[6] = {minX, res, 0, maxY, 0, -res};
    img->SetGeoTransform(gt);
    img->SetProjection(utmWkt.c_str());
    bool ok = img->RasterIO(GF_Write, 0, 0, w, h, rgb.data(), w, h, GDT_Byte, 3, nullptr, 3, 3 * w, 1, nullptr) == CE_None;
    int levels[] = {2, 4, 8};
    ok = ok && img->BuildOverviews("AVERAGE", 3, levels, 0, nullptr, nullptr, nullptr) == CE_None;
    char** co = nullptr;
    co = CSLSetNameValue(co, "COMPRESS", "JPEG");
    co = CSLSetNameValue(co, "JPEG_QUALITY", "88");
    co = CSLSetNameValue(co, "PHOTOMETRIC", "YCBCR");
    co = CSLSetNameValue(co, "TILED", "YES");
    co = CSLSetNameValue(co, "COPY_SRC_OVERVIEWS", "YES");
    GDALDataset* outImg = ok ? gtiff->CreateCopy(imageTmp.path().c_str(), img, FALSE, co, nullptr, nullptr) : nullptr;
    CSLDestroy(co);
    ok = outImg != nullptr;
    // GDALClose writes what is still buffered: a full disk shows there, as an error it reports (GDAL 3.6's
    // GDALClose returns nothing).
    if (outImg) ok = closeReportsNoError(outImg) && ok;
    GDALClose(img);
    std::vector<std::uint8_t>().swap(rgb);
    if (!ok) {
        if (error) *error = imagePath + ": cannot be written (" + std::string(CPLGetLastErrorMsg()) + "); the earlier file is as it was";
        return false;
    }
    if (!imageTmp.flush(error)) return false;

    // --- DEM.
    const int dw = int(std::ceil((maxX - minX) / dres)), dh = int(std::ceil((maxY - minY) / dres));
    std::vector<float> heights(size_t(dw) * size_t(dh));
    for (int row = 0; row < dh; ++row)
        for (int col = 0; col < dw; ++col) {
            const Eigen::Vector2d p = localOf(minX + (col + 0.5) * dres, maxY - (row + 0.5) * dres);
            heights[size_t(row) * size_t(dw) + size_t(col)] = float(ws->terrain->heightM(p.x(), p.y()));
        }
    char** dco = nullptr;
    dco = CSLSetNameValue(dco, "COMPRESS", "DEFLATE");
    dco = CSLSetNameValue(dco, "PREDICTOR", "3");
    GDALDataset* dem = gtiff->Create(demTmp.path().c_str(), dw, dh, 1, GDT_Float32, dco);
    CSLDestroy(dco);
    if (!dem) {
        if (error) *error = demPath + ": cannot be written (" + std::string(CPLGetLastErrorMsg()) + "); the earlier files are as they were";
        return false;
    }
    double dgt[6] = {minX, dres, 0, maxY, 0, -dres};
    dem->SetGeoTransform(dgt);
    dem->SetProjection(utmWkt.c_str());
    dem->GetRasterBand(1)->SetNoDataValue(-9999);
    dem->SetMetadataItem("VERTICAL_DATUM", "heights above the mission's terrain datum (AMSL)");
    ok = dem->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, dw, dh, heights.data(), dw, dh, GDT_Float32, 0, 0, nullptr) == CE_None;
    ok = closeReportsNoError(dem) && ok;
    if (!ok) {
        if (error) *error = demPath + ": cannot be written (" + std::string(CPLGetLastErrorMsg()) + "); the earlier files are as they were";
        return false;
    }
    // Both whole and flushed: only now is either target replaced, both as one change.
    if (!demTmp.flush(error)) return false;
    const std::filesystem::path folder = std::filesystem::path(imagePath).parent_path();
    if (!replaceFilesTogether(folder.string(), {{imageTmp.path(), std::filesystem::path(imagePath).filename().string()},
                                                {demTmp.path(), std::filesystem::path(demPath).filename().string()}}, error))
        return false;
    imageTmp.renamedIn();
    demTmp.renamedIn();
    if (written) *written = {w, h, dw, dh, res, dres};
    return true;
}

} // namespace fp
