// fetch-tiles against what a hostile or broken tile server (or an older build's cache) hands it (issue 31): a tile
// is decoded only as an image, within bounds on bytes and pixels, and the cache keeps only tiles that decoded.
// Served from local files (file://), so every case is exact and quick; tests/hostile_tiles.py does the same over
// HTTP (bodies, gzip, timeouts) against the CLI.
#include "TestPaths.h"

#include "raster/GeoRaster.h"
#include "raster/TileFetcher.h"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <QDirIterator>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fp;

namespace {

constexpr int kZoom = 19;
const GeoPoint kSw{12.2333, 109.1148}, kNe{12.23331, 109.11481};  // inside one zoom-19 tile

int tileX(double lon) { return int(std::floor((lon + 180.0) / 360.0 * double(1 << kZoom))); }
int tileY(double lat) {
    const double r = lat * M_PI / 180.0;
    return int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << kZoom)));
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A tile of one colour per band (40, 160, 60, 255 ...) in the driver's format, as its bytes.
std::string tileBytes(const char* driver, int bands, int sidePx = 256) {
    ensureGdalRegistered();
    const std::string path = "/vsimem/tst_tiles_" + std::string(driver) + std::to_string(bands);
    GDALDataset* mem = GetGDALDriverManager()->GetDriverByName("MEM")->Create("", sidePx, sidePx, bands, GDT_Byte, nullptr);
    const double fill[4] = {40, 160, 60, 255};
    for (int b = 0; b < bands; ++b) mem->GetRasterBand(b + 1)->Fill(fill[b]);
    char** options = std::string(driver) == "WEBP" ? CSLSetNameValue(nullptr, "LOSSLESS", "YES") : nullptr;
    GDALDataset* out = GetGDALDriverManager()->GetDriverByName(driver)->CreateCopy(path.c_str(), mem, FALSE, options, nullptr, nullptr);
    CSLDestroy(options);
    if (!out) qFatal("cannot write a %s tile: %s", driver, CPLGetLastErrorMsg());
    GDALClose(out);
    GDALClose(mem);
    vsi_l_offset size = 0;
    GByte* data = VSIGetMemFileBuffer(path.c_str(), &size, FALSE);
    std::string bytes(reinterpret_cast<const char*>(data), size_t(size));
    VSIUnlink(path.c_str());
    return bytes;
}

// A GDAL VRT document whose one band is the raw bytes of a local file: what issue 31's server answered.
std::string vrtReading(const std::string& path) {
    return "<VRTDataset rasterXSize=\"256\" rasterYSize=\"256\"><VRTRasterBand dataType=\"Byte\" band=\"1\" subClass=\"VRTRawRasterBand\">"
           "<SourceFilename relativeToVRT=\"0\">" + path + "</SourceFilename><ImageOffset>0</ImageOffset><PixelOffset>1</PixelOffset>"
           "<LineOffset>16</LineOffset></VRTRasterBand></VRTDataset>";
}

std::vector<std::string> filesUnder(const QString& dir) {
    std::vector<std::string> out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) out.push_back(it.next().toStdString());
    return out;
}

} // namespace

class TestTiles : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string at(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

    // A one-tile request served from DIR/srv/{z}/{x}/{y}.png, cached in DIR/cache-NAME, written to DIR/NAME.tif.
    TileRequest request(const std::string& name) const {
        TileRequest req;
        req.urlTemplate = "file://" + at(name + "-srv") + "/{z}/{x}/{y}.png";
        req.sw = kSw;
        req.ne = kNe;
        req.zoom = kZoom;
        req.cacheDir = at("cache-" + name);
        req.outPath = at(name + ".tif");
        return req;
    }
    // Puts bytes where request(name) finds its one tile; returns the tile's path.
    std::string serve(const std::string& name, const std::string& bytes) const {
        const std::string folder = at(name + "-srv") + "/" + std::to_string(kZoom) + "/" + std::to_string(tileX(kSw.lonDeg));
        std::filesystem::create_directories(folder);
        const std::string path = folder + "/" + std::to_string(tileY(kSw.latDeg)) + ".png";
        std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
        return path;
    }
    static std::string tileName() { return "tile 19/" + std::to_string(tileX(kSw.lonDeg)) + "/" + std::to_string(tileY(kSw.latDeg)) + " ("; }
    // The request failed naming its tile and URL and saying `why`, and left no output and no cached tile.
    void checkRefused(const TileRequest& req, const TileResult& r, const std::string& why) {
        QVERIFY2(!r.ok, "the tile was accepted");
        const std::string url = req.urlTemplate.substr(0, req.urlTemplate.find("{z}")) + "19/" + std::to_string(tileX(kSw.lonDeg)) + "/" +
                                std::to_string(tileY(kSw.latDeg)) + ".png";
        QVERIFY2(r.error.find(tileName() + url + "): ") != std::string::npos, r.error.c_str());
        QVERIFY2(r.error.find(why) != std::string::npos, r.error.c_str());
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath)));
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath + ".part.tif")));
        const auto cached = filesUnder(QString::fromStdString(req.cacheDir));
        QVERIFY2(cached.empty(), cached.empty() ? "" : cached.front().c_str());
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        const TileEstimate e = estimateTiles(request("probe"));
        QVERIFY2(e.error.empty() && e.tiles == 1, e.error.c_str());
    }

    void aTileIsReadOnlyAsAnImage() {
        // Issue 31: a server answered a VRT document whose raw band read a local file; GDALOpen took it with every
        // driver and the file's bytes went into the output, exit 0. A GeoPackage with two raster tables opens
        // with 0 bands; an HTML page is a server's error. Each is refused by what it is, naming the tile.
        const std::string secret = at("secret.bin");
        std::ofstream(secret, std::ios::binary) << std::string(4096, 'S');
        for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
                 {"vrt", vrtReading(secret)},
                 {"gpkg", readBytes(sourcePath("tests/fixtures/hostile-tiles/two-raster-tables.gpkg").toStdString())},
                 {"html", "<html><body>Too many requests</body></html>"}}) {
            const TileRequest req = request("image-only-" + name);
            serve("image-only-" + name, bytes);
            const TileResult r = fetchTiles(req);
            checkRefused(req, r, "is not a PNG, JPEG, WebP or TIFF image (it begins \"" + bytes.substr(0, 10));
            std::vector<std::uint8_t> planes;
            std::string why;
            QVERIFY(!decodeTile(bytes, TileLimits{}, planes, &why));
        }
    }

    void eachImageFormatOfTileServersDecodes() {
        // PNG, JPEG, WebP and TIFF tiles, grey or colour, each decoded to its colours (grey with alpha as grey:
        // the alpha band is not a colour).
        for (const auto& [driver, bands] : std::vector<std::pair<const char*, int>>{{"PNG", 3}, {"PNG", 4}, {"PNG", 1}, {"PNG", 2}, {"JPEG", 3}, {"WEBP", 3}, {"GTiff", 3}}) {
            std::vector<std::uint8_t> planes;
            std::string why;
            QVERIFY2(decodeTile(tileBytes(driver, bands), TileLimits{}, planes, &why), (std::string(driver) + ": " + why).c_str());
            QCOMPARE(planes.size(), size_t(3) * kTileSidePx * kTileSidePx);
            const size_t mid = size_t(128) * kTileSidePx + 128, plane = size_t(kTileSidePx) * kTileSidePx;
            const int want[3] = {40, bands < 3 ? 40 : 160, bands < 3 ? 40 : 60};
            for (int c = 0; c < 3; ++c)
                QVERIFY2(std::abs(int(planes[size_t(c) * plane + mid]) - want[c]) <= 3,
                         qPrintable(QString("%1 with %2 bands, channel %3: %4").arg(driver).arg(bands).arg(c).arg(planes[size_t(c) * plane + mid])));
        }
        // A 512-pixel tile (a "retina" server) is scaled into the mosaic's 256.
        std::vector<std::uint8_t> planes;
        std::string why;
        QVERIFY2(decodeTile(tileBytes("PNG", 3, 512), TileLimits{}, planes, &why), why.c_str());
    }

    void aTileDeclaringMorePixelsThanTheBoundIsRefused() {
        // Checked on the header, before any pixel: a few bytes of PNG can declare 60,000 x 60,000 (the HTTP test
        // serves that one); here the bound is lowered under an ordinary tile.
        TileRequest req = request("pixels");
        req.limits.maxTilePixels = 128 * 128;
        serve("pixels", tileBytes("PNG", 3));
        checkRefused(req, fetchTiles(req), "the image declares 256 x 256 pixels, more than the 16384 a tile may have");
    }

    void aTileFileBeyondTheByteBoundIsNotRead() {
        // A good PNG followed by 64 MiB of nothing (a sparse file): refused by its size, before it is read.
        const TileRequest req = request("bytes");
        const std::string path = serve("bytes", tileBytes("PNG", 3));
        std::filesystem::resize_file(path, 64ull << 20);
        // (Named by its path: the file's size, before reading; decodeTile's own bound on the bytes read says "the
        // answer is".)
        checkRefused(req, fetchTiles(req), path + " is 67108864 bytes, more than the 8 MiB a tile may be");
        // Nor a folder where the tile should be.
        std::filesystem::remove(path);
        std::filesystem::create_directories(path);
        checkRefused(req, fetchTiles(req), "is not a plain file");
    }

    void theCacheKeepsOnlyTilesThatDecode() {
        // A good tile is fetched and cached.
        const TileRequest req = request("cache");
        const std::string good = tileBytes("PNG", 3);
        const std::string served = serve("cache", good);
        TileResult r = fetchTiles(req);
        QVERIFY2(r.ok, r.error.c_str());
        auto cached = filesUnder(QString::fromStdString(req.cacheDir));
        QCOMPARE(cached.size(), size_t(1));
        QCOMPARE(readBytes(cached[0]), good);
        // An older build cached before decoding: a VRT reading a local file, the GeoPackage that opened with 0
        // bands (it crashed every later run from the cache, offline too), a 1 GiB answer (sparse here). Each is
        // decoded again when used, found bad, removed and fetched again; the run goes on from the server.
        const std::string secret = at("cache-secret.bin");
        std::ofstream(secret, std::ios::binary) << std::string(4096, 'S');
        const std::string gpkg = readBytes(sourcePath("tests/fixtures/hostile-tiles/two-raster-tables.gpkg").toStdString());
        QVERIFY(gpkg.rfind("SQLite format 3", 0) == 0);
        for (const std::string& bad : {vrtReading(secret), gpkg, std::string("1 GiB")}) {
            std::ofstream(cached[0], std::ios::binary | std::ios::trunc) << (bad == "1 GiB" ? good : bad);
            if (bad == "1 GiB") std::filesystem::resize_file(cached[0], 1ull << 30);
            r = fetchTiles(req);
            QVERIFY2(r.ok, r.error.c_str());
            QCOMPARE(r.fromCache, 0);
            QCOMPARE(readBytes(cached[0]), good);
        }
        // Offline (the server has lost the tile) with a bad cached copy: an error that says both, and the bad
        // copy is gone, so it cannot fail later runs.
        std::ofstream(cached[0], std::ios::binary | std::ios::trunc) << vrtReading(secret);
        std::filesystem::remove(served);
        r = fetchTiles(req);
        QVERIFY(!r.ok);
        QVERIFY2(r.error.find("its cached copy " + cached[0] + " was bad (the answer is not a PNG") != std::string::npos, r.error.c_str());
        QVERIFY2(r.error.find("fetched again, no such tile") != std::string::npos, r.error.c_str());
        QVERIFY(filesUnder(QString::fromStdString(req.cacheDir)).empty());
        // A tile that does not decode is not cached at all (nor is an output written).
        std::filesystem::remove(req.outPath);
        serve("cache", "<html>busy</html>");
        checkRefused(req, fetchTiles(req), "not a PNG, JPEG, WebP or TIFF image");
    }

    void aFetchStopsAtItsTotalTime() {
        // The whole fetch's bound, checked before each tile fetched: at 0 s, the first tile is not fetched.
        // (The per-tile time, stall and connect bounds are curl's, over HTTP: tests/hostile_tiles.py.)
        TileRequest req = request("total");
        serve("total", tileBytes("PNG", 3));
        req.limits.totalTimeoutS = 0;
        checkRefused(req, fetchTiles(req), "not fetched: the fetch passed its 0 s in all after 0 of 1 tiles");
    }

    void onlyHttpHttpsAndFileUrlsAreFetched() {
        // Anything else would reach curl's other protocols or GDAL's virtual file systems.
        for (const char* url : {"ftp://tiles.example.com/{z}/{x}/{y}.png", "/vsicurl/https://tiles.example.com/{z}/{x}/{y}.png",
                                "gopher://tiles.example.com/{z}/{x}/{y}"}) {
            TileRequest req = request("scheme");
            req.urlTemplate = url;
            const TileEstimate e = estimateTiles(req);
            QVERIFY2(e.error.find("must start with http://, https:// or file://") != std::string::npos, url);
            QCOMPARE(fetchTiles(req).error, e.error);
        }
        TileRequest req = request("scheme");
        req.urlTemplate = "HTTPS://tiles.example.com/{z}/{x}/{y}.png";
        QVERIFY(estimateTiles(req).error.empty());
    }
};

QTEST_GUILESS_MAIN(TestTiles)
#include "tst_tiles.moc"
