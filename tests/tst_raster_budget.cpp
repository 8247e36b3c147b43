// Huge rasters, real or only claimed: every read decodes a bounded number of pixels (issue 15's fuzz_raster
// finding: a 379-byte GeoTIFF declaring 16,392 x 65,528 UInt32 pixels took 2.17 GB and 350 s to open and draw).
// What a read decoded is measured by what GDAL's block cache gained: each block a read touches is decoded into it.
#include "Sanitizers.h"
#include "TestPaths.h"

#include "geo/LocalFrame.h"
#include "raster/BoundedRead.h"
#include "raster/GeoRaster.h"
#include "terrain/DemTerrain.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QtTest>
#include <QTemporaryDir>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

using namespace fp;

namespace {
// A GeoTIFF of w x h pixels whose blocks are never written (SPARSE_OK): a few kilobytes on disk that GDAL reads
// as zeros, so a test can ask for a billion pixels without writing them.
void writeSparse(const std::string& path, int w, int h, int bands, GDALDataType type, const double gt[6], const char* options[]) {
    ensureGdalRegistered();
    char** co = CSLSetNameValue(nullptr, "SPARSE_OK", "TRUE");
    for (int i = 0; options && options[i]; i += 2) co = CSLSetNameValue(co, options[i], options[i + 1]);
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.c_str(), w, h, bands, type, co);
    CSLDestroy(co);
    if (!ds) qFatal("cannot write %s: %s", path.c_str(), CPLGetLastErrorMsg());
    ds->SetGeoTransform(const_cast<double*>(gt));
    OGRSpatialReference s;
    s.importFromEPSG(32649);
    ds->SetSpatialRef(&s);
    GDALClose(ds);
}

// Bytes GDAL's block cache holds now (the tests close every dataset, which empties it, between measurements).
double cacheBytes() { return double(GDALGetCacheUsed64()); }

LocalFrame frameAtCentre(const GeoRaster& r) { return LocalFrame(r.pixelToGeo(r.width() / 2.0, r.height() / 2.0)); }

// The raster's extent in a local frame, as the map view asks for it.
void extentOf(const GeoRaster& r, const LocalFrame& f, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    lo = {1e300, 1e300};
    hi = {-1e300, -1e300};
    for (const GeoPoint& c : r.cornersGeo()) {
        lo = lo.cwiseMin(f.toLocal(c));
        hi = hi.cwiseMax(f.toLocal(c));
    }
}

const double utmGt[6] = {294900.0, 0.1, 0, 1353100.0, 0, -0.1};

// fuzz_raster's second out-of-memory input: 442 bytes declaring 4,104 x 520 pixels of 65,535 Byte bands stored
// pixel-interleaved in strips of 8 rows, so each strip holds every band: 4104 x 8 x 65535 = 2,151,645,120 bytes
// decoded, which GDAL allocated for the first pixel the open's corner probe read.
const char* const kManyBandsFile = "tests/fixtures/reproducers/raster-65535-bands-in-each-strip.tif";

// GDAL reports an allocation it could not make as CPLE_OutOfMemory (and carries on): counted here.
int gdalOutOfMemoryErrors = 0;
void countOutOfMemory(CPLErr, CPLErrorNum num, const char*) {
    if (num == CPLE_OutOfMemory) ++gdalOutOfMemoryErrors;
}

// Runs body in a child process allowed 512 MB more address space than it maps now, with GDAL's out-of-memory
// reports counted, and returns how it ended: body's exit status; 3 when 1 GB could still be allocated (the
// limit did not bite); 4 when GDAL reported running out of memory; -1 when it was killed by a signal (GDAL's
// CPLMalloc and CPLCalloc abort when they cannot allocate). Under AddressSanitizer, which reserves terabytes of
// address space, no limit can be set: there the child runs unlimited, so only the outcome is checked, and
// fuzz_raster's -rss_limit_mb=2048 (these files are among its seeds) bounds the memory in that build.
constexpr bool kAddressSpaceCanBeLimited = !FP_UNDER_ASAN;
constexpr int kLimitDidNotBite = 3, kGdalOutOfMemory = 4, kKilled = -1;
int underAddressSpaceLimit(const std::function<int()>& body) {
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child == 0) {
        long pages = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
            std::fclose(f);
        }
        rlimit lim{};
        lim.rlim_cur = lim.rlim_max = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE)) + (rlim_t(512) << 20);
        if (kAddressSpaceCanBeLimited) {
            ::setrlimit(RLIMIT_AS, &lim);
            void* volatile probe = std::malloc(size_t(1) << 30);
            if (probe) ::_exit(kLimitDidNotBite);
        }
        CPLSetErrorHandler(countOutOfMemory);
        const int status = body();
        ::_exit(gdalOutOfMemoryErrors > 0 ? kGdalOutOfMemory : status);
    }
    int status = 0;
    if (::waitpid(child, &status, 0) != child) return kKilled;
    return WIFEXITED(status) ? WEXITSTATUS(status) : kKilled;
}

// fuzz_raster's steps for one input: open, a 16 x 16 read of the whole image, the whole extent warped at 32
// pixels a side. 0 when they ran (whether or not each succeeded: a refusal is an answer), 5 when it did not open.
int fuzzRastersSteps(const std::string& path, std::string* diagnostics = nullptr) {
    Diagnostics d;
    auto r = GeoRaster::open(path, d);
    if (diagnostics) *diagnostics = d.toString();
    if (!r) return 5;
    RgbaImage img;
    std::string err;
    r->readRgba(0, 0, r->width(), r->height(), 16, 16, img, &err);
    const LocalFrame f = frameAtCentre(*r);
    Eigen::Vector2d lo, hi;
    extentOf(*r, f, lo, hi);
    const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    if (std::isfinite(side) && side > 0) r->warpToLocal(f, lo, hi, side / 32.0, img, &err);
    return 0;
}
} // namespace

class TestRasterBudget : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string at(const char* name) { return dir_.filePath(name).toStdString(); }

private slots:
    void initTestCase() { ensureGdalRegistered(); }

    void theFuzzersBillionPixelFileOpensAndDrawsWithinTheBudget() {
        const std::string path = sourcePath("tests/fixtures/reproducers/raster-declares-a-billion-pixels.tif").toStdString();
        const double before = cacheBytes();
        {
            Diagnostics d;
            auto r = GeoRaster::open(path, d);
            QVERIFY2(r, d.toString().c_str());
            QCOMPARE(r->width(), 16392);
            QCOMPARE(r->height(), 65528);
            // The operator hears why it looks coarse zoomed out, and what would fix it.
            QVERIFY2(d.toString().find("no overviews") != std::string::npos, d.toString().c_str());
            QVERIFY2(d.toString().find("gdaladdo") != std::string::npos, d.toString().c_str());
            // fuzz_raster's read: the whole image at 16 x 16. Bilinear over every pixel was what took 350 s.
            RgbaImage img;
            std::string err;
            QVERIFY2(r->readRgba(0, 0, r->width(), r->height(), 16, 16, img, &err), err.c_str());
            QCOMPARE(img.width, 16);
            const double afterRead = cacheBytes() - before;
            QVERIFY2(afterRead <= kDecodeBudgetPx * 4, qPrintable(QString("the 16 x 16 read decoded %1 MB").arg(afterRead / 1e6)));
            // The map view's first picture: the whole extent at 4096 px on its long side.
            const LocalFrame f = frameAtCentre(*r);
            Eigen::Vector2d lo, hi;
            extentOf(*r, f, lo, hi);
            const double res = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 4096.0;
            QVERIFY2(r->warpToLocal(f, lo, hi, res, img, &err), err.c_str());
            QVERIFY(img.height >= 4000);
            const double afterWarp = cacheBytes() - before;
            // UInt32 pixels: 4 bytes each; the budget plus one row of blocks for the edges.
            QVERIFY2(afterWarp <= kDecodeBudgetPx * 4 * 1.1, qPrintable(QString("the map's warp decoded %1 MB").arg(afterWarp / 1e6)));
        }
    }

    void aFileHoldingEveryBandInEachStripIsRefusedByItsBlocksDecodedSize() {
        // The 65,535 bands' strips are 32,832 pixels (under the pixel limit) but 2,152 MB decoded: refused by
        // that figure, naming the file and what would make it readable, before any pixel is read.
        const std::string path = sourcePath(kManyBandsFile).toStdString();
        Diagnostics d;
        QVERIFY(!GeoRaster::open(path, d));
        const std::string text = d.toString();
        QVERIFY2(text.find(path) != std::string::npos, text.c_str());
        QVERIFY2(text.find("blocks of 4104 x 8 pixels") != std::string::npos, text.c_str());
        QVERIFY2(text.find("65535 bands") != std::string::npos, text.c_str());
        QVERIFY2(text.find("2152 MB") != std::string::npos, text.c_str());
        QVERIFY2(text.find("INTERLEAVE=BAND") != std::string::npos, text.c_str());
    }

    void theManyBandFileIsRefusedWithinAnAddressSpaceLimit() {
        // The open must be refused by the block check without GDAL ever asking for memory it cannot have: it asked
        // for 2.15 GB, and under the limit said so with CPLE_OutOfMemory.
        const std::string path = sourcePath(kManyBandsFile).toStdString();
        const int status = underAddressSpaceLimit([&] {
            std::string text;
            if (fuzzRastersSteps(path, &text) == 0) return 5;  // opened
            return text.find("2152 MB") != std::string::npos ? 0 : 6;
        });
        QVERIFY2(status != kLimitDidNotBite, "1 GB was allocated under a 512 MB limit: the test's limit did not take effect");
        QVERIFY2(status != kGdalOutOfMemory, "GDAL asked for more memory than the limit allows: the open is not bounded");
        QCOMPARE(status, 0);
    }

    void aGeoreferenceOfPixels9e161MetresTallIsWarpedInBoundedMemory() {
        // fuzz_raster's next out-of-memory input (496 bytes): 16,392 x 65,528 UInt32 pixels 0.003 m wide and 9e161 m
        // tall. It opens (a georeference is not checked against the Earth's size: issue 15's fixture has 34 km
        // pixels), and the map view's warp asked GDAL for a resampling kernel of 1.9 GB (CPLCalloc, which aborts
        // when it cannot allocate): killed by a signal under the limit. Every step must now end, in bounded memory.
        const std::string path = sourcePath("tests/fixtures/reproducers/raster-pixels-9e161-m-tall.tif").toStdString();
        const int status = underAddressSpaceLimit([&] { return fuzzRastersSteps(path); });
        QVERIFY2(status != kLimitDidNotBite, "1 GB was allocated under a 512 MB limit: the test's limit did not take effect");
        QVERIFY2(status != kKilled, "killed by a signal: GDAL could not allocate what the warp asked for");
        QVERIFY2(status != kGdalOutOfMemory, "GDAL asked for more memory than the limit allows");
        QVERIFY2(status != 5, "the file no longer opens: the test no longer reaches the warp");
        QCOMPARE(status, 0);
    }

    void aReadOfSomeOfManyInterleavedBandsIsChargedForEveryBandDecoded() {
        // 8,192 x 8,192 pixels of 64 Byte bands, pixel-interleaved in 256-pixel tiles: each tile holds 4.2 MB, every
        // band, and reading one pixel of band 1 decodes (and caches) all 64. Written for real (DEFLATE, one empty
        // tile compressed and repeated: 4 MB on disk), since GDAL decodes no band of a tile never written.
        const char* opts[] = {"SPARSE_OK", "FALSE", "TILED", "YES", "COMPRESS", "DEFLATE", nullptr};
        writeSparse(at("64-bands.tif"), 8192, 8192, 64, GDT_Byte, utmGt, opts);
        const double before = cacheBytes();
        {
            Diagnostics d;
            auto r = GeoRaster::open(at("64-bands.tif"), d);
            QVERIFY2(r, d.toString().c_str());
            QCOMPARE(r->bandCount(), 64);
            // The app's read of the whole image at 16 x 16: 4 bands read (RGBA), so 4 x 16 million samples.
            // Charged per band read, it sampled 8 x 16 tiles: 128 x 4.2 MB, filling the 256 MB cache.
            RgbaImage img;
            std::string err;
            QVERIFY2(r->readRgba(0, 0, r->width(), r->height(), 16, 16, img, &err), err.c_str());
            QCOMPARE(img.width, 16);
            const double afterRead = cacheBytes() - before;
            QVERIFY2(afterRead <= kDecodeBudgetPx * 4, qPrintable(QString("the 16 x 16 read decoded %1 MB").arg(afterRead / 1e6)));
            // The map view's first picture reads 3 of the 64 bands: within 3 x 16 million samples, and a row of
            // blocks for the edges.
            const LocalFrame f = frameAtCentre(*r);
            Eigen::Vector2d lo, hi;
            extentOf(*r, f, lo, hi);
            QVERIFY2(r->warpToLocal(f, lo, hi, (hi.x() - lo.x()) / 1024.0, img, &err), err.c_str());
            const double afterWarp = cacheBytes() - before - afterRead;
            QVERIFY2(afterWarp <= kDecodeBudgetPx * 3 * 1.1, qPrintable(QString("the map's warp decoded %1 MB").arg(afterWarp / 1e6)));
        }
        // Zoomed in to 200 m at 1 m a pixel: a window of 4 million source pixels, under the budget for one band
        // but 64 bands' samples decoded with the 3 the warp reads. Warped from a bounded copy, as a bigger window
        // is; warped straight from the file, it decoded 64 tiles of 4.2 MB. (Opened again: closing the dataset
        // emptied the cache of what the reads above decoded.)
        const double beforeZoom = cacheBytes();
        {
            Diagnostics d;
            auto r = GeoRaster::open(at("64-bands.tif"), d);
            QVERIFY2(r, d.toString().c_str());
            const double opened = cacheBytes() - beforeZoom;
            RgbaImage img;
            std::string err;
            QVERIFY2(r->warpToLocal(frameAtCentre(*r), {-100, -100}, {100, 100}, 1.0, img, &err), err.c_str());
            QCOMPARE(img.width, 200);
            const double zoomed = cacheBytes() - beforeZoom - opened;
            QVERIFY2(zoomed <= kDecodeBudgetPx * 3 * 1.1, qPrintable(QString("the zoomed-in warp decoded %1 MB").arg(zoomed / 1e6)));
        }
    }

    void aHugeImageWithoutOverviewsIsDrawnFromSamplesAndZoomedInExactly() {
        // 30,000 x 30,000 RGB in 256-pixel tiles: 2.7 GB decoded, 8 KB on disk.
        const char* opts[] = {"TILED", "YES", nullptr};
        writeSparse(at("huge.tif"), 30000, 30000, 3, GDT_Byte, utmGt, opts);
        const double before = cacheBytes();
        {
            Diagnostics d;
            auto r = GeoRaster::open(at("huge.tif"), d);
            QVERIFY2(r, d.toString().c_str());
            const LocalFrame f = frameAtCentre(*r);
            Eigen::Vector2d lo, hi;
            extentOf(*r, f, lo, hi);
            RgbaImage img;
            std::string err;
            QVERIFY2(r->warpToLocal(f, lo, hi, (hi.x() - lo.x()) / 1024.0, img, &err), err.c_str());
            const double decoded = cacheBytes() - before;
            QVERIFY2(decoded <= kDecodeBudgetPx * 3 * 1.1, qPrintable(QString("the zoomed-out warp decoded %1 MB").arg(decoded / 1e6)));
            // Drawn, not blank: the image's pixels (zeros) opaque where the raster is.
            const std::uint8_t* centre = &img.pixels[(size_t(img.height / 2) * size_t(img.width) + size_t(img.width / 2)) * 4];
            QCOMPARE(int(centre[3]), 255);
            QCOMPARE(int(centre[0]), 0);
            // Zoomed in (40 m at 0.1 m a pixel: 160,000 source pixels), the warp reads the raster itself, as before.
            QVERIFY2(r->warpToLocal(f, {-20, -20}, {20, 20}, 0.1, img, &err), err.c_str());
            QCOMPARE(img.width, 400);
        }
        // The same read straight through GDAL would have filled the cache to its bound: the measure can fail.
        {
            GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(at("huge.tif").c_str(), GA_ReadOnly));
            std::vector<std::uint8_t> buf(64 * 64);
            const double start = cacheBytes();
            QCOMPARE(int(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, 8192, 8192, buf.data(), 64, 64, GDT_Byte, 0, 0, nullptr)), int(CE_None));
            QVERIFY2(cacheBytes() - start >= 8192.0 * 8192.0 * 0.9, "GDAL's cache does not count decoded blocks: the bounds above prove nothing");
            GDALClose(ds);
        }
    }

    void readsWithinTheBudgetAreUnchanged() {
        // A window the budget allows is read as GDAL reads it: bilinear, every pixel.
        const char* opts[] = {"TILED", "YES", nullptr};
        writeSparse(at("small.tif"), 3000, 3000, 1, GDT_Byte, utmGt, opts);
        GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(at("small.tif").c_str(), GA_Update));
        std::vector<std::uint8_t> ramp(3000 * 3000);
        for (int y = 0; y < 3000; ++y)
            for (int x = 0; x < 3000; ++x) ramp[size_t(y) * 3000 + size_t(x)] = std::uint8_t((x / 12 + y / 12) % 256);
        QCOMPARE(int(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 3000, 3000, ramp.data(), 3000, 3000, GDT_Byte, 0, 0, nullptr)), int(CE_None));
        std::vector<std::uint8_t> direct(300 * 300), bounded(300 * 300);
        GDALRasterIOExtraArg extra;
        INIT_RASTERIO_EXTRA_ARG(extra);
        extra.eResampleAlg = GRIORA_Bilinear;
        QCOMPARE(int(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, 3000, 3000, direct.data(), 300, 300, GDT_Byte, 0, 0, &extra)), int(CE_None));
        bool sampled = true;
        std::string err;
        QVERIFY2(readWindowBounded(*ds, {1}, 0, 0, 3000, 3000, 300, 300, GDT_Byte, bounded.data(), true, &sampled, &err), err.c_str());
        QVERIFY(!sampled);
        QVERIFY(direct == bounded);
        GDALClose(ds);
    }

    void oneBlockBiggerThanTheBudgetIsRefusedAtOpen() {
        // Tiles of 4,096 x 4,096: reading any pixel decodes 16.8 million. (A single strip is no test: GDAL
        // reads an image of one strip a row at a time.)
        const char* opts[] = {"TILED", "YES", "BLOCKXSIZE", "4096", "BLOCKYSIZE", "4096", nullptr};
        writeSparse(at("bigtiles.tif"), 5000, 5000, 1, GDT_Byte, utmGt, opts);
        Diagnostics d;
        QVERIFY(!GeoRaster::open(at("bigtiles.tif"), d));
        const std::string text = d.toString();
        QVERIFY2(text.find("blocks of 4096 x 4096 pixels") != std::string::npos, text.c_str());
        QVERIFY2(text.find("TILED=YES") != std::string::npos, text.c_str());
        QVERIFY2(text.find(at("bigtiles.tif")) != std::string::npos, text.c_str());
    }

    void anOverviewWithBlocksBiggerThanTheBudgetIsRefusedAtOpen() {
        // Base tiles of 256 pixels, an overview in tiles of 4,096 x 4,096: GDAL reads that overview, not the base,
        // for any picture zoomed out, so its blocks are bounded as the base's are. Its pixels are never computed
        // (resampling NONE): only its structure matters.
        const char* opts[] = {"TILED", "YES", nullptr};
        writeSparse(at("big-overview-tiles.tif"), 10000, 10000, 1, GDT_Byte, utmGt, opts);
        {
            CPLSetConfigOption("GDAL_TIFF_OVR_BLOCKSIZE", "4096");
            GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(at("big-overview-tiles.tif").c_str(), GA_Update));
            const int level = 2;
            QCOMPARE(int(ds->BuildOverviews("NONE", 1, &level, 0, nullptr, nullptr, nullptr)), int(CE_None));
            CPLSetConfigOption("GDAL_TIFF_OVR_BLOCKSIZE", nullptr);
            int bw = 0, bh = 0;
            ds->GetRasterBand(1)->GetOverview(0)->GetBlockSize(&bw, &bh);
            QCOMPARE(bw, 4096);
            GDALClose(ds);
        }
        Diagnostics d;
        QVERIFY(!GeoRaster::open(at("big-overview-tiles.tif"), d));
        const std::string text = d.toString();
        QVERIFY2(text.find("blocks of 4096 x 4096 pixels") != std::string::npos, text.c_str());
        QVERIFY2(text.find("in its overview 1") != std::string::npos, text.c_str());
        QVERIFY2(text.find("gdaladdo -clean") != std::string::npos, text.c_str());
    }

    void aDemFinerThanTheGridIsReadWholeInBandsOfRows() {
        // 6,000 x 4,000 heights at 0.05 m (24 million pixels, more than the budget): a plane, so the bilinear
        // samples are exact wherever they are taken from.
        const double gt[6] = {294900.0, 0.05, 0, 1353100.0, 0, -0.05};
        const char* opts[] = {"TILED", "YES", nullptr};
        writeSparse(at("fine-dem.tif"), 6000, 4000, 1, GDT_Float32, gt, opts);
        {
            GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(at("fine-dem.tif").c_str(), GA_Update));
            std::vector<float> row(6000);
            for (int y = 0; y < 4000; ++y) {
                for (int x = 0; x < 6000; ++x) row[size_t(x)] = float(0.001 * x + 0.002 * y);
                QCOMPARE(int(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, y, 6000, 1, row.data(), 6000, 1, GDT_Float32, 0, 0, nullptr)), int(CE_None));
            }
            GDALClose(ds);
        }
        Diagnostics d;
        auto r = GeoRaster::open(at("fine-dem.tif"), d);
        QVERIFY2(r, d.toString().c_str());
        const LocalFrame f = frameAtCentre(*r);
        auto grid = loadDemTerrain(at("fine-dem.tif"), f, {-130, -80}, {130, 80}, "", d);
        QVERIFY2(grid, d.toString().c_str());
        // Height at a local point: the plane at that point's pixel.
        double worst = 0;
        for (double e = -130; e <= 130; e += 6.5)
            for (double n = -80; n <= 80; n += 4.1) {
                double px = 0, py = 0;
                QVERIFY(r->geoToPixel(f.toGeo({e, n}), px, py));
                const double expected = 0.001 * (px - 0.5) + 0.002 * (py - 0.5);
                worst = std::max(worst, std::abs(grid->heightM(e, n) - expected));
            }
        QVERIFY2(worst < 0.01, qPrintable(QString("heights differ from the plane by %1 m").arg(worst)));
    }

    void aDemWithTooManyPixelsUnderTheBoxIsRefusedWithTheFix() {
        // 0.02 m over a 400 m box: 400 million pixels under it.
        const double gt[6] = {294900.0, 0.02, 0, 1353100.0, 0, -0.02};
        const char* opts[] = {"TILED", "YES", nullptr};
        writeSparse(at("too-fine-dem.tif"), 20000, 20000, 1, GDT_Float32, gt, opts);
        Diagnostics d;
        auto r = GeoRaster::open(at("too-fine-dem.tif"), d);
        QVERIFY2(r, d.toString().c_str());
        const LocalFrame f = frameAtCentre(*r);
        QVERIFY(!loadDemTerrain(at("too-fine-dem.tif"), f, {-190, -190}, {190, 190}, "", d));
        const std::string text = d.toString();
        QVERIFY2(text.find("pixels lie under the workspace") != std::string::npos, text.c_str());
        QVERIFY2(text.find("gdalwarp -tr") != std::string::npos, text.c_str());
    }
};

QTEST_APPLESS_MAIN(TestRasterBudget)
#include "tst_raster_budget.moc"
