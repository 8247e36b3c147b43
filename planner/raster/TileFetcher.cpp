#include "raster/TileFetcher.h"

#include "io/AtomicFile.h"
#include "raster/BoundedRead.h"
#include "raster/GeoRaster.h"

#include <cpl_http.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace fp {

namespace {

constexpr double kOriginShift = 20037508.342789244;  // half the Web Mercator world, metres

// The tile holding a longitude / latitude at zoom z (clamped to the world: 180 degrees east is in the last column).
int tileX(double lon, int z) { return std::clamp(int(std::floor((lon + 180.0) / 360.0 * double(1 << z))), 0, (1 << z) - 1); }
int tileY(double lat, int z) {
    const double r = lat * M_PI / 180.0;
    return std::clamp(int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << z))), 0, (1 << z) - 1);
}

std::string substitute(std::string s, int z, int x, int y) {
    auto replace = [&](const std::string& key, const std::string& value) {
        for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
    };
    replace("${z}", std::to_string(z));
    replace("${x}", std::to_string(x));
    replace("${y}", std::to_string(y));
    replace("{-y}", std::to_string((1 << z) - 1 - y));
    replace("{z}", std::to_string(z));
    replace("{x}", std::to_string(x));
    replace("{y}", std::to_string(y));
    return s;
}

// GDAL's curl message said plainly: "HTTP error code : 404" is a tile the server does not have; no connection at
// all is said as such.
std::string plainFetchError(const std::string& gdal) {
    const size_t http = gdal.find("HTTP error code");
    if (http != std::string::npos) {
        const size_t colon = gdal.find(':', http);
        const int code = colon == std::string::npos ? -1 : std::atoi(gdal.c_str() + colon + 1);
        if (code == 404) return "the server has no such tile (HTTP 404): check the URL template and the zoom";
        if (code == 401 || code == 403) return "the server refused the tile (HTTP " + std::to_string(code) + "): a key or a login may be needed";
        return "the server answered HTTP " + std::to_string(code);
    }
    for (const char* offline : {"resolve host", "Couldn't connect", "Could not connect", "timed out", "Connection refused", "Network is unreachable"})
        if (gdal.find(offline) != std::string::npos)
            return "no answer from the server (no network, or a wrong host name?): " + gdal;
    return "cannot be fetched (" + (gdal.empty() ? std::string("no reason given") : gdal) + ")";
}

bool readAll(const std::string& url, std::string& bytes, std::string& error) {
    if (url.rfind("file://", 0) == 0) {
        std::ifstream in(url.substr(7), std::ios::binary);
        if (!in) {
            error = url + ": no such tile";
            return false;
        }
        std::ostringstream ss;
        ss << in.rdbuf();
        bytes = ss.str();
        return true;
    }
    CPLPushErrorHandler(CPLQuietErrorHandler);  // the error is returned, not printed
    CPLErrorReset();
    CPLHTTPResult* res = CPLHTTPFetch(url.c_str(), nullptr);
    const std::string gdalError = res && res->pszErrBuf ? std::string(res->pszErrBuf) : std::string(CPLGetLastErrorMsg());
    CPLPopErrorHandler();
    const bool ok = res && res->nStatus == 0 && !(res->pszErrBuf && *res->pszErrBuf);
    if (ok) bytes.assign(reinterpret_cast<const char*>(res->pabyData), size_t(res->nDataLen));
    if (res) CPLHTTPDestroyResult(res);
    if (!ok) {
        error = url + ": " + plainFetchError(gdalError);
        return false;
    }
    if (bytes.empty()) {
        error = url + ": the server sent nothing";
        return false;
    }
    return true;
}

} // namespace

std::string defaultTileCacheDir() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    const std::string base = xdg && *xdg ? xdg : std::string(home ? home : "/tmp") + "/.cache";
    return base + "/formation-planner/tiles";
}

TileEstimate estimateTiles(const TileRequest& req) {
    TileEstimate e;
    const std::string& t = req.urlTemplate;
    auto has = [&](const char* key) { return t.find(key) != std::string::npos || t.find(std::string("$") + key) != std::string::npos; };
    std::string missing;
    for (const char* key : {"{z}", "{x}"})
        if (!has(key)) missing += std::string(missing.empty() ? "" : " and ") + key;
    if (!has("{y}") && !has("{-y}")) missing += std::string(missing.empty() ? "" : " and ") + "{y}";
    if (!missing.empty()) {
        e.error = "the URL template needs the {z}, {x} and {y} placeholders ({-y} for TMS numbering); " + missing +
                  (missing.find(" and ") == std::string::npos ? " is" : " are") + " missing in \"" + t + "\"";
        return e;
    }
    if (req.zoom < 0 || req.zoom > 23) {
        e.error = "zoom " + std::to_string(req.zoom) + " is outside 0 .. 23";
        return e;
    }
    if (!(req.sw.latDeg < req.ne.latDeg && req.sw.lonDeg < req.ne.lonDeg) || std::abs(req.ne.latDeg) > 85.05 ||
        std::abs(req.sw.latDeg) > 85.05 || req.sw.lonDeg < -180.0 || req.ne.lonDeg > 180.0) {
        e.error = "the box must be south,west,north,east with south < north and west < east, within +-85 degrees";
        return e;
    }
    const int z = req.zoom;
    const long long nx = tileX(req.ne.lonDeg, z) - tileX(req.sw.lonDeg, z) + 1;
    const long long ny = tileY(req.sw.latDeg, z) - tileY(req.ne.latDeg, z) + 1;
    const long long n = nx * ny;
    e.tiles = int(std::min<long long>(n, std::numeric_limits<int>::max()));
    e.widthPx = int(std::min<long long>(nx * 256, std::numeric_limits<int>::max()));
    e.heightPx = int(std::min<long long>(ny * 256, std::numeric_limits<int>::max()));
    if (n > req.maxTiles)
        e.error = "the box needs " + std::to_string(n) + " tiles at zoom " + std::to_string(z) + ", more than " +
                  std::to_string(req.maxTiles) + "; lower the zoom";
    return e;
}

TileResult fetchTiles(const TileRequest& req, const std::function<bool(int, int)>& progress) {
    ensureGdalRegistered();
    TileResult r;
    const TileEstimate estimate = estimateTiles(req);
    if (!estimate.error.empty()) {
        r.error = estimate.error;
        return r;
    }
    const int z = req.zoom;
    const int x0 = tileX(req.sw.lonDeg, z), x1 = tileX(req.ne.lonDeg, z);
    const int y0 = tileY(req.ne.latDeg, z), y1 = tileY(req.sw.latDeg, z);
    const int nx = x1 - x0 + 1, ny = y1 - y0 + 1;
    auto goOn = [&](int done) {
        if (!progress || progress(done, nx * ny)) return true;
        r.cancelled = true;
        r.error = "cancelled after " + std::to_string(done) + " of " + std::to_string(nx * ny) + " tiles; nothing was written";
        return false;
    };
    if (!goOn(0)) return r;
    const std::string cacheRoot = (req.cacheDir.empty() ? defaultTileCacheDir() : req.cacheDir) + "/" +
                                  std::to_string(std::hash<std::string>{}(req.urlTemplate));
    const int tile = 256;
    const int w = nx * tile, h = ny * tile;
    std::vector<std::uint8_t> rgb(size_t(w) * size_t(h) * 3, 0);
    int done = 0;
    for (int ty = y0; ty <= y1; ++ty)
        for (int tx = x0; tx <= x1; ++tx) {
            const std::filesystem::path cached = std::filesystem::path(cacheRoot) / std::to_string(z) / std::to_string(tx) / (std::to_string(ty) + ".tile");
            std::string bytes;
            std::error_code ec;
            if (std::filesystem::exists(cached, ec)) {
                std::ifstream in(cached, std::ios::binary);
                std::ostringstream ss;
                ss << in.rdbuf();
                bytes = ss.str();
                ++r.fromCache;
            } else {
                if (!readAll(substitute(req.urlTemplate, z, tx, ty), bytes, r.error)) return r;
                std::filesystem::create_directories(cached.parent_path(), ec);
                std::string werr;
                writeFileAtomically(cached.string(), bytes, &werr);  // a cache that cannot be written only costs a re-fetch
            }
            const std::string vsi = "/vsimem/fp_tile_" + std::to_string(tx) + "_" + std::to_string(ty);
            VSILFILE* mf = VSIFileFromMemBuffer(vsi.c_str(), reinterpret_cast<GByte*>(bytes.data()), vsi_l_offset(bytes.size()), FALSE);
            VSIFCloseL(mf);
            // A server's bytes are read as the operator's files are (GeoRaster::open): any format GDAL knows, so the
            // blocks are checked before any pixel is read, and the read is bounded.
            CPLErrorReset();
            GDALDataset* t = static_cast<GDALDataset*>(GDALOpen(vsi.c_str(), GA_ReadOnly));
            bool decoded = false;
            std::string why;
            if (t) {
                const int bands = t->GetRasterCount();
                if (bands < 1) why = "not an image (no raster bands)";
                else if (!blocksWithinBounds(*t, &why, nullptr)) why = "the tile " + why;
                else {
                    std::vector<int> bandList;
                    for (int c = 0; c < 3; ++c) bandList.push_back(std::min(c + 1, bands));  // grey: band 1 thrice
                    std::vector<std::uint8_t> planes(size_t(tile) * size_t(tile) * 3);
                    decoded = readWindowBounded(*t, bandList, 0, 0, t->GetRasterXSize(), t->GetRasterYSize(), tile, tile, GDT_Byte,
                                                planes.data(), false, nullptr, &why);
                    for (int c = 0; c < 3 && decoded; ++c)
                        for (int y = 0; y < tile; ++y)
                            for (int x = 0; x < tile; ++x)
                                rgb[((size_t(ty - y0) * tile + size_t(y)) * size_t(w) + size_t(tx - x0) * tile + size_t(x)) * 3 + size_t(c)] =
                                    planes[(size_t(c) * tile + size_t(y)) * tile + size_t(x)];
                    if (!decoded) why = "not an image (" + why + ")";
                }
                GDALClose(t);
            } else {
                why = "not an image (" + std::string(CPLGetLastErrorMsg()) + ")";
            }
            VSIUnlink(vsi.c_str());
            if (!decoded) {
                std::filesystem::remove(cached, ec);
                r.error = substitute(req.urlTemplate, z, tx, ty) + ": " + why;
                return r;
            }
            ++r.tiles;
            if (!goOn(++done)) return r;
        }
    const double size = 2 * kOriginShift / double(1 << z);
    double gt[6] = {-kOriginShift + x0 * size, size / tile, 0, kOriginShift - y0 * size, 0, -size / tile};
    OGRSpatialReference merc;
    merc.importFromEPSG(3857);
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDataset* ds = mem->Create("", w, h, 3, GDT_Byte, nullptr);
    ds->SetGeoTransform(gt);
    ds->SetSpatialRef(&merc);
    bool ok = ds->RasterIO(GF_Write, 0, 0, w, h, rgb.data(), w, h, GDT_Byte, 3, nullptr, 3, 3 * w, 1, nullptr) == CE_None;
    int levels[] = {2, 4, 8};
    ok = ok && ds->BuildOverviews("AVERAGE", 3, levels, 0, nullptr, nullptr, nullptr) == CE_None;
    char** co = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    co = CSLSetNameValue(co, "TILED", "YES");
    co = CSLSetNameValue(co, "COPY_SRC_OVERVIEWS", "YES");
    const std::string tmp = req.outPath + ".part.tif";
    GDALDataset* out = ok ? GetGDALDriverManager()->GetDriverByName("GTiff")->CreateCopy(tmp.c_str(), ds, FALSE, co, nullptr, nullptr) : nullptr;
    CSLDestroy(co);
    GDALClose(ds);
    std::error_code ec;
    if (!out) {
        r.error = req.outPath + ": cannot be written (" + std::string(CPLGetLastErrorMsg()) + ")";
        std::filesystem::remove(tmp, ec);
        return r;
    }
    GDALClose(out);
    std::filesystem::rename(tmp, req.outPath, ec);  // whole or not at all
    if (ec) {
        r.error = req.outPath + ": " + ec.message();
        std::filesystem::remove(tmp, ec);
        return r;
    }
    r.ok = true;
    return r;
}

} // namespace fp
