#include "raster/TileFetcher.h"

#include "io/AtomicFile.h"
#include "raster/BoundedRead.h"
#include "raster/GeoRaster.h"

#include "io/TextFormat.h"
#include "raster/GdalError.h"

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <curl/curl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>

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

// How a byte count is said: "8 MiB" when it is whole mebibytes, else the bytes.
std::string sizeText(long long bytes) {
    return bytes % (1LL << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// The format a tile's first bytes announce, of the four fetch-tiles reads; empty when none.
std::string imageFormat(const std::string& b) {
    auto starts = [&](const char* magic, size_t n, size_t at = 0) { return b.size() >= at + n && b.compare(at, n, magic, n) == 0; };
    if (starts("\x89PNG\r\n\x1a\n", 8)) return "PNG";
    if (starts("\xff\xd8\xff", 3)) return "JPEG";
    if (starts("RIFF", 4) && starts("WEBP", 4, 8)) return "WebP";
    if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return "TIFF";
    return "";
}

// What an answer begins with, for a message: text quoted (at most 40 characters, others as '.'), else the first
// 8 bytes in hex. Enough to tell a VRT document, an HTML error page or a GeoPackage ("SQLite format 3") apart.
std::string describeStart(const std::string& b) {
    const size_t n = std::min<size_t>(b.size(), 40);
    size_t printable = 0;
    for (size_t i = 0; i < n; ++i) printable += (b[i] >= 0x20 && b[i] < 0x7f) || b[i] == '\n' || b[i] == '\r' || b[i] == '\t' || b[i] == 0;
    if (n > 0 && printable * 10 >= n * 9) {
        std::string q;
        for (size_t i = 0; i < n; ++i) q += b[i] >= 0x20 && b[i] < 0x7f ? b[i] : '.';
        return "\"" + q + (b.size() > n ? "...\"" : "\"");
    }
    std::string hex = "bytes";
    for (size_t i = 0; i < std::min<size_t>(b.size(), 8); ++i) hex += formatText(" %02x", unsigned(static_cast<unsigned char>(b[i])));
    return hex;
}

// GDAL's message, at most 200 characters of it: a message quotes, never pastes (it may hold the server's text).
std::string clipped(const std::string& gdal) { return gdal.size() <= 200 ? gdal : gdal.substr(0, 200) + "..."; }

// A GDAL configuration option for this thread only, put back as it was when the scope ends: the app fetches on a
// worker thread while the map view opens the operator's rasters on the GUI thread.
class ThreadConfig {
public:
    ThreadConfig(const char* key, const char* value) : key_(key) {
        const char* old = CPLGetThreadLocalConfigOption(key, nullptr);
        hadOld_ = old != nullptr;
        if (old) old_ = old;
        CPLSetThreadLocalConfigOption(key, value);
    }
    ~ThreadConfig() { CPLSetThreadLocalConfigOption(key_, hadOld_ ? old_.c_str() : nullptr); }
    ThreadConfig(const ThreadConfig&) = delete;
    ThreadConfig& operator=(const ThreadConfig&) = delete;

private:
    const char* key_;
    std::string old_;
    bool hadOld_ = false;
};

// A local tile or a cached one: a plain file of at most maxBytes (checked before reading: an older build cached
// 1 GiB answers, and a FIFO or /dev/zero would never end).
bool readFileBounded(const std::filesystem::path& path, long long maxBytes, std::string& bytes, std::string& why) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        why = "no such tile: " + path.string() + " does not exist (check the URL template and the zoom)";
        return false;
    }
    if (!std::filesystem::is_regular_file(path, ec)) {
        why = path.string() + " is not a plain file";
        return false;
    }
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) {
        why = path.string() + " cannot be read (" + ec.message() + ")";
        return false;
    }
    if ((long long)size > maxBytes) {
        why = path.string() + " is " + std::to_string((unsigned long long)size) + " bytes, more than the " + sizeText(maxBytes) +
              " a tile may be";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    bytes.assign(size_t(size), '\0');
    if (!in.read(bytes.data(), std::streamsize(size))) {
        why = path.string() + " cannot be read";
        return false;
    }
    return true;
}

// What one http(s) request collects: the body (curl has already gzip-decoded it), bounded as it comes, and for the
// message the last answer's Content-Length and whether it was gzip-encoded.
struct HttpBody {
    std::string bytes;
    long long maxBytes = 0;
    bool overflowed = false;
    bool gzip = false;
    std::string declaredLength;  // empty: not given
};

size_t onBody(char* data, size_t size, size_t count, void* user) {
    auto* body = static_cast<HttpBody*>(user);
    const size_t n = size * count;
    if ((long long)(body->bytes.size() + n) > body->maxBytes) {
        body->overflowed = true;
        return 0;  // curl stops the transfer: CURLE_WRITE_ERROR
    }
    body->bytes.append(data, n);
    return n;
}

size_t onHeader(char* data, size_t size, size_t count, void* user) {
    auto* body = static_cast<HttpBody*>(user);
    const size_t n = size * count;
    std::string line(data, n);
    std::transform(line.begin(), line.end(), line.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (line.rfind("http/", 0) == 0) {  // a new answer (after a redirect): its own headers
        body->gzip = false;
        body->declaredLength.clear();
    } else if (line.rfind("content-encoding:", 0) == 0 && line.find("gzip") != std::string::npos) {
        body->gzip = true;
    } else if (line.rfind("content-length:", 0) == 0) {
        for (char ch : line.substr(15))
            if (std::isdigit(static_cast<unsigned char>(ch)) && body->declaredLength.size() < 20) body->declaredLength += ch;
    }
    return n;
}

// One tile over http(s), with libcurl directly (GDAL's CPLHTTPFetch follows a redirect to ftp://, and takes no
// protocol list): http and https only, for the request and every redirect (at most 5); CONNECTTIMEOUT,
// LOW_SPEED_LIMIT/TIME (a drip, or a server that never answers), TIMEOUT (the whole request); MAXFILESIZE refuses a
// declared Content-Length past maxTileBytes before the body, and the body callback stops a body that grows past
// it, counting bytes after gzip decoding (a gzip bomb stops there too). No retries. why says in plain words what
// failed and what to do.
bool fetchHttp(const std::string& url, const TileLimits& lim, double timeoutS, bool timeoutIsTotal, std::string& bytes, std::string& why) {
    static std::once_flag curlReady;
    std::call_once(curlReady, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
    const std::unique_ptr<CURL, void (*)(CURL*)> curl(curl_easy_init(), curl_easy_cleanup);
    if (!curl) {
        why = "cannot be fetched (libcurl could not start a request)";
        return false;
    }
    HttpBody body;
    body.maxBytes = lim.maxTileBytes;
    char curlError[CURL_ERROR_SIZE] = "";
    auto ms = [](double s) { return long(std::clamp(std::ceil(s * 1000.0), 1.0, 1e9)); };  // never 0: no limit to curl
    CURL* c = curl.get();
    curl_easy_setopt(c, CURLOPT_URL, url.c_str());
#if LIBCURL_VERSION_NUM >= 0x075500  // 7.85
    curl_easy_setopt(c, CURLOPT_PROTOCOLS_STR, "http,https");
    curl_easy_setopt(c, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
#else
    curl_easy_setopt(c, CURLOPT_PROTOCOLS, long(CURLPROTO_HTTP | CURLPROTO_HTTPS));
    curl_easy_setopt(c, CURLOPT_REDIR_PROTOCOLS, long(CURLPROTO_HTTP | CURLPROTO_HTTPS));
#endif
    curl_easy_setopt(c, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(c, CURLOPT_MAXREDIRS, 5L);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);  // the app fetches on a worker thread
    curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT_MS, ms(lim.connectTimeoutS));
    curl_easy_setopt(c, CURLOPT_TIMEOUT_MS, ms(timeoutS));
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_LIMIT, long(std::max(1, lim.stallBytesPerS)));
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_TIME, long(std::max(1, lim.stallTimeoutS)));
    curl_easy_setopt(c, CURLOPT_MAXFILESIZE_LARGE, curl_off_t(lim.maxTileBytes));
    curl_easy_setopt(c, CURLOPT_ACCEPT_ENCODING, "");  // what this curl decodes (gzip, deflate), decoded before counting
    curl_easy_setopt(c, CURLOPT_USERAGENT, "formation-planner fetch-tiles");  // tile servers' policies ask for a name
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, onBody);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, &body);
    curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, onHeader);
    curl_easy_setopt(c, CURLOPT_HEADERDATA, &body);
    curl_easy_setopt(c, CURLOPT_ERRORBUFFER, curlError);
    const CURLcode status = curl_easy_perform(c);
    long httpCode = 0;
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &httpCode);
    const std::string curlText = *curlError ? std::string(curlError) : std::string(curl_easy_strerror(status));
    const long long got = (long long)body.bytes.size();
    const std::string notATile = ": check that the URL template names the server's image tiles";
    auto has = [&](const char* text) { return curlText.find(text) != std::string::npos; };
    if (status == CURLE_OK) {
        if (httpCode == 404) why = "the server has no such tile (HTTP 404): check the URL template and the zoom";
        else if (httpCode == 401 || httpCode == 403) why = "the server refused the tile (HTTP " + std::to_string(httpCode) + "): a key or a login may be needed";
        else if (httpCode >= 300) why = "the server answered HTTP " + std::to_string(httpCode);
        else if (body.bytes.empty()) why = "the server sent an empty answer";
        else {
            bytes = std::move(body.bytes);
            return true;
        }
        return false;
    }
    if (status == CURLE_FILESIZE_EXCEEDED)
        why = "the server declares a body of " + (body.declaredLength.empty() ? std::string("?") : body.declaredLength) +
              " bytes (Content-Length), more than the " + sizeText(lim.maxTileBytes) + " a tile may be" + notATile;
    else if (status == CURLE_WRITE_ERROR && body.overflowed)
        why = std::string(body.gzip ? "the gzip-compressed answer (Content-Encoding: gzip) inflated to" : "the answer ran to") + " more than " +
              sizeText(lim.maxTileBytes) + ", the most a tile may be; stopped there" + notATile;
    else if (status == CURLE_OPERATION_TIMEDOUT && has("onnection timed out"))
        why = formatText("no connection within %g s: the server is down or unreachable (check the host in the URL template)", lim.connectTimeoutS);
    else if (status == CURLE_OPERATION_TIMEDOUT && has("too slow"))
        why = formatText("the server stalled: under %d bytes a second for %d s (%s), so it was given up; try again later",
                         lim.stallBytesPerS, lim.stallTimeoutS,
                         got == 0 ? "no answer at all" : (std::to_string(got) + " bytes had come").c_str());
    else if (status == CURLE_OPERATION_TIMEDOUT)
        why = timeoutIsTotal ? formatText("the fetch passed its %g s in all while this tile came (%lld bytes had come); the tiles before it "
                                          "are cached, so running it again goes on",
                                          lim.totalTimeoutS, got)
                             : formatText("the tile took more than %g s (%lld bytes had come): the server is too slow; try again later",
                                          lim.tileTimeoutS, got);
    else if (status == CURLE_UNSUPPORTED_PROTOCOL)  // the template's own scheme was checked: this is a redirect
        why = "the server redirected to a URL that is not http(s), which is never followed (" + clipped(curlText) + ")";
    else if (status == CURLE_TOO_MANY_REDIRECTS)
        why = "the server redirected more than 5 times (" + clipped(curlText) + ")";
    else if (status == CURLE_GOT_NOTHING)
        why = "the server closed the connection without an answer";
    else if (status == CURLE_PARTIAL_FILE)
        why = "the server closed the connection before the whole tile came (" + clipped(curlText) + ")";
    else if (status == CURLE_COULDNT_RESOLVE_HOST || status == CURLE_COULDNT_CONNECT)
        why = "no answer from the server (no network, or a wrong host name?): " + clipped(curlText);
    else
        why = "cannot be fetched (" + clipped(curlText) + ")";
    return false;
}

// A tile's bytes from where its URL says: a local file (file://) or the server.
bool readTile(const std::string& url, const TileLimits& lim, double timeoutS, bool timeoutIsTotal, std::string& bytes, std::string& why) {
    if (url.rfind("file://", 0) == 0) return readFileBounded(url.substr(7), lim.maxTileBytes, bytes, why);
    return fetchHttp(url, lim, timeoutS, timeoutIsTotal, bytes, why);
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
    std::string scheme = t.substr(0, t.find("://") == std::string::npos ? 0 : t.find("://") + 3);
    std::transform(scheme.begin(), scheme.end(), scheme.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (scheme != "http://" && scheme != "https://" && scheme != "file://") {
        // Anything else would reach curl's other protocols (ftp, gopher, ...) or GDAL's /vsi paths.
        e.error = "the URL template must start with http://, https:// or file:// (\"" + t + "\")";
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

bool decodeTile(const std::string& bytes, const TileLimits& limits, std::vector<std::uint8_t>& planes, std::string* why) {
    ensureGdalRegistered();
    auto fail = [&](const std::string& text) {
        if (why) *why = text;
        return false;
    };
    if (bytes.empty()) return fail("the answer is empty");
    if ((long long)bytes.size() > limits.maxTileBytes)
        return fail("the answer is " + std::to_string(bytes.size()) + " bytes, more than the " + sizeText(limits.maxTileBytes) + " a tile may be");
    // A name of its own per call: the app's worker thread and a test may decode at once.
    static std::atomic<unsigned long long> serial{0};
    const std::string vsi = "/vsimem/fp_tile_" + std::to_string(++serial);
    VSIFCloseL(VSIFileFromMemBuffer(vsi.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(bytes.data())), vsi_l_offset(bytes.size()), FALSE));
    struct Unlink {
        const std::string& path;
        ~Unlink() { VSIUnlink(path.c_str()); }
    } unlink{vsi};
    // The server's bytes, not the operator's file: only the four image drivers (a VRT, a GDAL WMS or any format
    // that names other files would read what the server says: issue 31's /etc/passwd, a /vsicurl/ request), and
    // no sidecar (.aux.xml, .ovr, world file) is looked for beside it.
    static const char* const kImageDrivers[] = {"PNG", "JPEG", "WEBP", "GTiff", nullptr};
    const ThreadConfig noSidecars("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
    CPLErrorReset();
    GDALDataset* opened = static_cast<GDALDataset*>(GDALOpenEx(vsi.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, kImageDrivers, nullptr, nullptr));
    std::string format = imageFormat(bytes);
    if (!opened) {
        if (!format.empty()) return fail("the " + format + " image is damaged (" + clipped(lastGdalError()) + ")");
        return fail("the answer is not a PNG, JPEG, WebP or TIFF image (it begins " + describeStart(bytes) +
                    "), the only tiles fetch-tiles reads: check that the URL template names the server's image tiles");
    }
    const std::unique_ptr<GDALDataset, void (*)(GDALDataset*)> ds(opened, [](GDALDataset* d) { GDALClose(d); });
    if (format.empty()) format = ds->GetDriver() ? ds->GetDriver()->GetDescription() : "tile";  // a variant the sniff missed
    const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize(), bands = ds->GetRasterCount();
    if (bands < 1 || w < 1 || h < 1) return fail("the " + format + " image has no raster bands, so no picture");
    if (double(w) * double(h) > double(limits.maxTilePixels))
        return fail(formatText("the image declares %d x %d pixels, more than the %lld a tile may have; a map tile is 256 or 512 "
                               "pixels a side: check that the URL template names the server's tiles",
                               w, h, limits.maxTilePixels));
    std::string blocks;
    if (!blocksWithinBounds(*ds, &blocks, nullptr)) return fail("the tile " + blocks);
    const std::vector<int> bandList = bands >= 3 ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 1, 1};  // grey (+ alpha): band 1 thrice
    planes.assign(size_t(3) * kTileSidePx * kTileSidePx, 0);
    std::string readError;
    if (!readWindowBounded(*ds, bandList, 0, 0, w, h, kTileSidePx, kTileSidePx, GDT_Byte, planes.data(), false, nullptr, &readError))
        return fail("the " + format + " image cannot be decoded (" + clipped(readError) + "): it is truncated or damaged");
    return true;
}

TileResult fetchTiles(const TileRequest& req, const std::function<bool(int, int)>& progress) {
    ensureGdalRegistered();
    TileResult r;
    const TileEstimate estimate = estimateTiles(req);
    if (!estimate.error.empty()) {
        r.error = estimate.error;
        return r;
    }
    const TileLimits& lim = req.limits;
    const auto started = std::chrono::steady_clock::now();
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
    const int tile = kTileSidePx;
    const int w = nx * tile, h = ny * tile;
    std::vector<std::uint8_t> rgb(size_t(w) * size_t(h) * 3, 0);
    std::vector<std::uint8_t> planes;
    int done = 0;
    for (int ty = y0; ty <= y1; ++ty)
        for (int tx = x0; tx <= x1; ++tx) {
            const std::string url = substitute(req.urlTemplate, z, tx, ty);
            const std::string name = formatText("tile %d/%d/%d (", z, tx, ty) + url + "): ";
            const std::filesystem::path cached = std::filesystem::path(cacheRoot) / std::to_string(z) / std::to_string(tx) / (std::to_string(ty) + ".tile");
            std::string bytes, why, cacheNote;
            std::error_code ec;
            bool decoded = false;
            if (std::filesystem::exists(cached, ec)) {
                // A cached tile is checked as a fetched one is: an older build cached before decoding (and 1 GiB
                // answers), so a bad copy would fail every later run, offline too.
                if (readFileBounded(cached, lim.maxTileBytes, bytes, why) && decodeTile(bytes, lim, planes, &why)) {
                    decoded = true;
                    ++r.fromCache;
                } else {
                    std::filesystem::remove(cached, ec);
                    cacheNote = "its cached copy " + cached.string() + " was bad (" + why + ") and was removed; fetched again, ";
                }
            }
            if (!decoded) {
                const double elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                const double leftS = lim.totalTimeoutS - elapsedS;
                if (leftS <= 0) {
                    r.error = name + cacheNote +
                              formatText("not fetched: the fetch passed its %g s in all after %d of %d tiles; those are cached, so running "
                                         "it again goes on",
                                         lim.totalTimeoutS, done, nx * ny);
                    return r;
                }
                if (!readTile(url, lim, std::min(lim.tileTimeoutS, leftS), leftS < lim.tileTimeoutS, bytes, why) ||
                    !decodeTile(bytes, lim, planes, &why)) {
                    r.error = name + cacheNote + why;
                    return r;
                }
                // Only a tile that decoded is kept, written whole (a crash leaves the old file or none).
                std::filesystem::create_directories(cached.parent_path(), ec);
                std::string werr;
                writeFileAtomically(cached.string(), bytes, &werr);  // a cache that cannot be written only costs a re-fetch
            }
            for (int c = 0; c < 3; ++c)
                for (int y = 0; y < tile; ++y)
                    for (int x = 0; x < tile; ++x)
                        rgb[((size_t(ty - y0) * tile + size_t(y)) * size_t(w) + size_t(tx - x0) * tile + size_t(x)) * 3 + size_t(c)] =
                            planes[(size_t(c) * tile + size_t(y)) * tile + size_t(x)];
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
