// Rasters through GDAL: every kind an operator brings, placed exactly, and every bad one refused clearly.
#include "TestPaths.h"

#include "geo/LocalFrame.h"
#include "mission/MissionJson.h"
#include "mission/Workspace.h"
#include "raster/GeoRaster.h"
#include "raster/GeoTiffCopy.h"
#include "raster/TileFetcher.h"
#include "OrchardTerrain.h"
#include "TestRasters.h"
#include "terrain/AnalyticTerrain.h"
#include "terrain/DemTerrain.h"

#include <GeographicLib/UTMUPS.hpp>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QtTest>
#include <QTemporaryDir>
#include <QDirIterator>
#include <fstream>

using namespace fp;

namespace {
// A small georeferenced raster written with GDAL: a gradient, so pixels can be told apart.
void writeRaster(const std::string& path, const char* driver, int w, int h, int bands, const double gt[6], const char* srs,
                 char** options = nullptr, GDALDataType type = GDT_Byte, double nodata = NAN) {
    ensureGdalRegistered();
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDataset* ds = mem->Create("", w, h, bands, type, nullptr);
    if (gt) ds->SetGeoTransform(const_cast<double*>(gt));
    if (srs) {
        OGRSpatialReference s;
        s.SetFromUserInput(srs);
        ds->SetSpatialRef(&s);
    }
    std::vector<double> v(size_t(w) * size_t(h));
    for (int b = 0; b < bands; ++b) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) v[size_t(y) * size_t(w) + size_t(x)] = (x * 2 + y * 3 + b * 50) % 250;
        if (!std::isnan(nodata)) {
            ds->GetRasterBand(b + 1)->SetNoDataValue(nodata);
            for (int y = h / 3; y < h / 2; ++y)
                for (int x = w / 3; x < w / 2; ++x) v[size_t(y) * size_t(w) + size_t(x)] = nodata;
        }
        if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, w, h, v.data(), w, h, GDT_Float64, 0, 0, nullptr) != CE_None)
            qFatal("cannot fill band %d of %s: %s", b + 1, path.c_str(), CPLGetLastErrorMsg());
    }
    GDALDataset* out = GetGDALDriverManager()->GetDriverByName(driver)->CreateCopy(path.c_str(), ds, FALSE, options, nullptr, nullptr);
    if (!out) qFatal("cannot write %s: %s", path.c_str(), CPLGetLastErrorMsg());
    GDALClose(out);
    GDALClose(ds);
}

double metresBetween(const GeoPoint& a, const GeoPoint& b) { return LocalFrame(a).toLocal(b).norm(); }

std::string errorsOf(const Diagnostics& d) { return d.toString(); }
} // namespace

class TestRaster : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string at(const char* name) { return dir_.filePath(name).toStdString(); }

private slots:
    void sharedUtmImageLandsWhereUtmSays() {
        REQUIRE_SHARED_FILE(sharedPath("maps/OSBS_029.tif"));
        Diagnostics d;
        auto r = GeoRaster::open(sharedPath("maps/OSBS_029.tif").toStdString(), d);
        QVERIFY2(r, errorsOf(d).c_str());
        QCOMPARE(r->width(), 400);
        QVERIFY(QString::fromStdString(r->crsName()).contains("UTM zone 17N"));
        // The corners in UTM 17N, as gdalinfo prints them, converted by GeographicLib (not GDAL, not PROJ).
        const double ux[4] = {404211.9, 404251.9, 404251.9, 404211.9}, uy[4] = {3285142.9, 3285142.9, 3285102.9, 3285102.9};
        const auto corners = r->cornersGeo();
        for (int i = 0; i < 4; ++i) {
            double lat, lon;
            GeographicLib::UTMUPS::Reverse(17, true, ux[i], uy[i], lat, lon);
            const double err = metresBetween({lat, lon}, corners[size_t(i)]);
            QVERIFY2(err < 0.1, qPrintable(QString("corner %1 off by %2 m").arg(i).arg(err)));
        }
        // And back: the centre's lat/lon lands on pixel 200, 200.
        double px, py;
        QVERIFY(r->geoToPixel(r->pixelToGeo(200, 200), px, py));
        QVERIFY(std::abs(px - 200) < 1e-6 && std::abs(py - 200) < 1e-6);
    }

    void sharedImageWarpsIntoTheLocalFrame() {
        REQUIRE_SHARED_FILE(sharedPath("maps/OSBS_029.tif"));
        Diagnostics d;
        auto r = GeoRaster::open(sharedPath("maps/OSBS_029.tif").toStdString(), d);
        QVERIFY(r);
        const auto c = r->cornersGeo();
        const LocalFrame frame(c[3]);  // the south-west corner
        RgbaImage img;
        std::string err;
        QVERIFY2(r->warpToLocal(frame, {0, 0}, {40, 40}, 0.2, img, &err), err.c_str());
        QCOMPARE(img.width, 200);
        QCOMPARE(img.height, 200);
        // Inside the photo every pixel is opaque; the colour at its centre is the photo's there.
        RgbaImage src;
        QVERIFY(r->readRgba(195, 195, 10, 10, 1, 1, src, &err));
        const std::uint8_t* mid = &img.pixels[(size_t(100) * 200 + 100) * 4];
        QCOMPARE(int(mid[3]), 255);
        QVERIFY(std::abs(int(mid[0]) - int(src.pixels[0])) < 40);
        // Overviews read a zoomed-out view.
        QVERIFY(r->readRgba(0, 0, 400, 400, 100, 100, src, &err));
        QCOMPARE(src.width, 100);
    }

    void geotiffInGeographicDegrees() {
        const double gt[6] = {109.1145, 1e-5, 0, 12.2336, 0, -1e-5};
        writeRaster(at("geo.tif"), "GTiff", 80, 50, 3, gt, "EPSG:4326");
        Diagnostics d;
        auto r = GeoRaster::open(at("geo.tif"), d);
        QVERIFY2(r, errorsOf(d).c_str());
        const GeoPoint ul = r->pixelToGeo(0, 0), lr = r->pixelToGeo(80, 50);
        QVERIFY(std::abs(ul.latDeg - 12.2336) < 1e-12 && std::abs(ul.lonDeg - 109.1145) < 1e-12);  // latitude first, whatever GDAL's axis order
        QVERIFY(std::abs(lr.latDeg - (12.2336 - 50e-5)) < 1e-12 && std::abs(lr.lonDeg - (109.1145 + 80e-5)) < 1e-12);
    }

    // An Erdas .img (a format a mission cannot name) copied to a GeoTIFF: the copy opens as a mission's raster,
    // lands where the original does and has its pixels; a second copy takes a new name, never the first's.
    void aGeoTiffCopyKeepsThePlaceAndThePixels() {
        const double gt[6] = {294900.0, 0.1, 0, 1353100.0, 0, -0.1};
        writeRaster(at("survey.img"), "HFA", 70, 50, 3, gt, "EPSG:32649");
        Diagnostics d;
        auto original = GeoRaster::open(at("survey.img"), d);
        QVERIFY2(original, errorsOf(d).c_str());
        QVERIFY(!missionCanName(*original));
        QVERIFY(!GeoRaster::open(at("survey.img"), d, RasterOrigin::NamedByMission));
        const std::string copyPath = geoTiffCopyPath(at("survey.img"));
        QCOMPARE(QString::fromStdString(copyPath), dir_.filePath("survey.tif"));
        QVERIFY2(writeGeoTiffCopy(*original, copyPath, d), errorsOf(d).c_str());
        Diagnostics named;
        auto copy = GeoRaster::open(copyPath, named, RasterOrigin::NamedByMission);
        QVERIFY2(copy, errorsOf(named).c_str());
        QVERIFY(missionCanName(*copy));
        QCOMPARE(copy->width(), 70);
        QCOMPARE(copy->bandCount(), 3);
        for (auto [px, py] : {std::pair{0.0, 0.0}, {70.0, 50.0}, {13.5, 41.25}})
            QVERIFY(metresBetween(original->pixelToGeo(px, py), copy->pixelToGeo(px, py)) < 1e-6);
        RgbaImage a, b;
        std::string error;
        QVERIFY(original->readRgba(0, 0, 70, 50, 70, 50, a, &error) && copy->readRgba(0, 0, 70, 50, 70, 50, b, &error));
        QVERIFY(a.pixels == b.pixels);
        QCOMPARE(QString::fromStdString(geoTiffCopyPath(at("survey.img"))), dir_.filePath("survey-2.tif"));
        // A PNG with a world file is named as it is.
        const double pngGt[6] = {294900.0, 0.1, 0, 1353100.0, 0, -0.1};
        char** co = CSLSetNameValue(nullptr, "WORLDFILE", "YES");
        writeRaster(at("named.png"), "PNG", 20, 20, 3, pngGt, "EPSG:32649", co);
        CSLDestroy(co);
        std::ofstream(at("named.prj")) << "EPSG:32649";
        auto png = GeoRaster::open(at("named.png"), d);
        QVERIFY2(png, errorsOf(d).c_str());
        QVERIFY(missionCanName(*png));
    }

    // A copy larger than the app writes (a sparse 60,000 x 60,000 RGB: kilobytes on disk, 10.8 GB decoded) is
    // refused before anything is written.
    void aHugeGeoTiffCopyIsRefusedBeforeWriting() {
        QTemporaryDir out;
        const std::string huge = out.filePath("huge.tif").toStdString();
        QVERIFY(writeSparseUtmTiff(huge, 60000, 60000, 3));
        Diagnostics d;
        auto r = GeoRaster::open(huge, d);
        QVERIFY2(r, errorsOf(d).c_str());
        QVERIFY(!writeGeoTiffCopy(*r, out.filePath("copy.tif").toStdString(), d));
        QVERIFY2(errorsOf(d).find("10.8 GB") != std::string::npos && errorsOf(d).find("gdal_translate") != std::string::npos, errorsOf(d).c_str());
        QCOMPARE(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);  // huge.tif alone
    }

    void pngWithAWorldFile() {
        // A screenshot with a world file and a .prj in UTM 49N, the orchard's zone.
        const double gt[6] = {294900.0, 0.1, 0, 1353100.0, 0, -0.1};
        char** co = CSLSetNameValue(nullptr, "WORLDFILE", "YES");
        writeRaster(at("shot.png"), "PNG", 60, 40, 3, gt, nullptr, co);
        CSLDestroy(co);
        OGRSpatialReference utm;
        utm.importFromEPSG(32649);
        char* wkt = nullptr;
        utm.exportToWkt(&wkt);
        std::ofstream(at("shot.prj")) << wkt;
        CPLFree(wkt);
        QVERIFY(QFileInfo::exists(dir_.filePath("shot.wld")));
        Diagnostics d;
        auto r = GeoRaster::open(at("shot.png"), d);
        QVERIFY2(r, errorsOf(d).c_str());
        double lat, lon;
        GeographicLib::UTMUPS::Reverse(49, true, 294900.0, 1353100.0, lat, lon);
        QVERIFY(metresBetween({lat, lon}, r->pixelToGeo(0, 0)) < 0.01);
    }

    void pngWithoutAWorldFileIsRefused() {
        writeRaster(at("bare.png"), "PNG", 20, 20, 3, nullptr, nullptr);
        Diagnostics d;
        QVERIFY(!GeoRaster::open(at("bare.png"), d));
        QVERIFY2(errorsOf(d).find("no georeference") != std::string::npos, errorsOf(d).c_str());
        QVERIFY(errorsOf(d).find(at("bare.png")) != std::string::npos);
        QVERIFY(errorsOf(d).find("world file") != std::string::npos);
    }

    void mbtiles() {
        // Two zoom-18 tiles' worth of Web Mercator, as MBTiles stores it.
        const double size = 2 * 20037508.342789244 / double(1 << 18);
        const double gt[6] = {12146570.0, size / 256, 0, 1370000.0, 0, -size / 256};
        writeRaster(at("area.mbtiles"), "MBTiles", 512, 256, 3, gt, "EPSG:3857");
        Diagnostics d;
        auto r = GeoRaster::open(at("area.mbtiles"), d);
        QVERIFY2(r, errorsOf(d).c_str());
        QVERIFY(QString::fromStdString(r->crsName()).contains("Pseudo-Mercator"));
        const GeoPoint ul = r->pixelToGeo(0, 0);
        QVERIFY2(std::abs(ul.lonDeg - 109.11) < 0.01 && std::abs(ul.latDeg - 12.2) < 0.1, qPrintable(QString("%1 %2").arg(ul.latDeg).arg(ul.lonDeg)));
    }

    void gdalWmsDescriptionOfLocalTiles() {
        // A GDAL WMS (TMS minidriver) description whose tiles are local files: what fetch-tiles's recipe uses.
        const int z = 18, x = 209063, y = 122410;
        QDir().mkpath(dir_.filePath(QString("tiles/%1/%2").arg(z).arg(x)));
        writeRaster(dir_.filePath(QString("tiles/%1/%2/%3.png").arg(z).arg(x).arg(y)).toStdString(), "PNG", 256, 256, 3, nullptr, nullptr);
        std::ofstream(at("service.xml")) << "<GDAL_WMS><Service name=\"TMS\"><ServerUrl>file://" << dir_.path().toStdString()
                                         << "/tiles/${z}/${x}/${y}.png</ServerUrl></Service><DataWindow><UpperLeftX>-20037508.342789244</UpperLeftX>"
                                            "<UpperLeftY>20037508.342789244</UpperLeftY><LowerRightX>20037508.342789244</LowerRightX><LowerRightY>-20037508.342789244</LowerRightY>"
                                            "<TileLevel>18</TileLevel><TileCountX>1</TileCountX><TileCountY>1</TileCountY><YOrigin>top</YOrigin></DataWindow>"
                                            "<Projection>EPSG:3857</Projection><BlockSizeX>256</BlockSizeX><BlockSizeY>256</BlockSizeY><BandsCount>3</BandsCount>"
                                            "</GDAL_WMS>\n";
        Diagnostics d;
        auto r = GeoRaster::open(at("service.xml"), d);
        QVERIFY2(r, errorsOf(d).c_str());
        QCOMPARE(r->width(), 256 << 18);
        // The tile's top-left pixel is at the tile's top-left corner.
        double px, py;
        const double n = double(1 << z);
        const double lon = x / n * 360.0 - 180.0, lat = std::atan(std::sinh(M_PI * (1 - 2 * y / n))) * 180.0 / M_PI;
        QVERIFY(r->geoToPixel({lat, lon}, px, py));
        QVERIFY(std::abs(px - 256.0 * x) < 1e-3 && std::abs(py - 256.0 * y) < 1e-3);
        RgbaImage img;
        std::string err;
        QVERIFY2(r->readRgba(256 * x, 256 * y, 256, 256, 256, 256, img, &err), err.c_str());
        QCOMPARE(int(img.pixels[(size_t(10) * 256 + 20) * 4]), (20 * 2 + 10 * 3) % 250);
    }

    void srtmHgtPlainAndZipped() {
        // An SRTM tile of 1201 x 1201 samples over N12E109 (heights above the EGM96 geoid).
        const double step = 1.0 / 1200;
        const double gt[6] = {109 - step / 2, step, 0, 13 + step / 2, 0, -step};
        writeRaster(at("N12E109.hgt"), "SRTMHGT", 1201, 1201, 1, gt, "EPSG:4326", nullptr, GDT_Int16);
        Diagnostics d;
        auto r = GeoRaster::open(at("N12E109.hgt"), d);
        QVERIFY2(r, errorsOf(d).c_str());
        QVERIFY(std::abs(r->pixelToGeo(0.5, 0.5).latDeg - 13.0) < 1e-9);
        writeRaster("/vsizip/" + at("N12E109.hgt.zip") + "/N12E109.hgt", "SRTMHGT", 1201, 1201, 1, gt, "EPSG:4326", nullptr, GDT_Int16);
        auto z = GeoRaster::open("/vsizip/" + at("N12E109.hgt.zip") + "/N12E109.hgt", d);
        QVERIFY2(z, errorsOf(d).c_str());
        // As a mission's terrain: the vertical datum defaults to EGM96 for SRTM.
        const std::string text = "{\"format\":\"formation-mission/1\",\"workspace\":{\"sw\":[12.233106,109.114506],\"ne\":[12.233563,109.11522]},"
                                 "\"takeoff\":[12.233194,109.114557],\"landing\":[12.233411,109.115187],"
                                 "\"formation\":{\"drones\":[{\"name\":\"A\",\"offset_m\":[0,0,0]}]},"
                                 "\"terrain\":{\"kind\":\"dem\",\"file\":\"N12E109.hgt\"}}";
        const MissionLoad l = loadMissionText(text, "srtm.json", dir_.path().toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        QCOMPARE(l.mission.terrain.verticalDatum, std::string("egm96"));
    }

    void demFeedsTheTerrain() {
        // The bundled sample DEM against the scene's formula it was made from.
        const MissionLoad l = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        QVERIFY(l.mission.terrain.kind == TerrainSpec::Kind::Dem);
        Diagnostics d;
        auto ws = buildWorkspace(l.mission, d);
        QVERIFY2(ws, errorsOf(d).c_str());
        const SlopeHillTerrain formula(orchardSceneTerrain());
        double worst = 0;
        for (double e = 0; e <= 77; e += 3.7)
            for (double n = 0; n <= 50; n += 2.9) worst = std::max(worst, std::abs(ws->terrain->heightM(e, n) - formula.heightM(e, n)));
        QVERIFY2(worst < 0.02, qPrintable(QString("DEM differs from the formula by %1 m").arg(worst)));
        QVERIFY(QFileInfo::exists(QString::fromStdString(l.mission.imageryFile)));
    }

    void badRastersAreRefusedClearly_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not a raster") << "text.tif" << "is not a raster GDAL can read";
        QTest::newRow("truncated") << "truncated.tif" << "truncated or corrupt";
        QTest::newRow("no georeference") << "nogeo.tif" << "no georeference";
        QTest::newRow("no CRS") << "nocrs.tif" << "no coordinate reference system";
        QTest::newRow("CRS not transformable") << "localcrs.tif" << "cannot be transformed to WGS 84";
        QTest::newRow("missing") << "missing.tif" << "no such file";
    }

    void badRastersAreRefusedClearly() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        std::ofstream(at("text.tif")) << "this is a note, not an image\n";
        const double gt[6] = {294900.0, 0.1, 0, 1353100.0, 0, -0.1};
        char** co = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
        writeRaster(at("whole.tif"), "GTiff", 300, 300, 3, gt, "EPSG:32649", co);
        CSLDestroy(co);
        {
            std::ifstream in(at("whole.tif"), std::ios::binary);
            std::string bytes((std::istreambuf_iterator<char>(in)), {});
            std::ofstream(at("truncated.tif"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
        }
        writeRaster(at("nogeo.tif"), "GTiff", 20, 20, 1, nullptr, nullptr);
        writeRaster(at("nocrs.tif"), "GTiff", 20, 20, 1, gt, nullptr);
        writeRaster(at("localcrs.tif"), "GTiff", 20, 20, 1, gt, "LOCAL_CS[\"site grid\",UNIT[\"metre\",1]]");
        Diagnostics d;
        const std::string path = at(file.toUtf8().constData());
        QVERIFY(!GeoRaster::open(path, d));
        const std::string text = errorsOf(d);
        QVERIFY2(text.find(expected.toStdString()) != std::string::npos, text.c_str());
        QVERIFY2(text.find(path) != std::string::npos, text.c_str());
        QVERIFY2(text.find("Fix:") != std::string::npos, text.c_str());
    }

    void demWithHolesOverTheBox() {
        // A UTM DEM over the orchard with a block of nodata in the middle.
        const double gt[6] = {294880.0, 0.5, 0, 1353110.0, 0, -0.5};
        writeRaster(at("holes.tif"), "GTiff", 200, 140, 1, gt, "EPSG:32649", nullptr, GDT_Float32, -9999);
        const LocalFrame frame({12.233106, 109.114506});
        Diagnostics d;
        QVERIFY(!loadDemTerrain(at("holes.tif"), frame, {0, 0}, {77, 50}, "m.json", d));
        QVERIFY2(errorsOf(d).find("holes") != std::string::npos, errorsOf(d).c_str());
        QVERIFY(errorsOf(d).find("gdal_fillnodata") != std::string::npos);
        // A DEM that does not reach the box at all.
        const double far[6] = {500000.0, 1, 0, 1000000.0, 0, -1};
        writeRaster(at("far.tif"), "GTiff", 50, 50, 1, far, "EPSG:32649", nullptr, GDT_Float32);
        Diagnostics d2;
        QVERIFY(!loadDemTerrain(at("far.tif"), frame, {0, 0}, {77, 50}, "m.json", d2));
        QVERIFY(!d2.items.empty());
    }

    void aNodataOutsideTheBandsRangeMarksNoPixelTransparent() {
        // fuzz_raster's finding (issue 15): a Byte band whose nodata is -9999 had it cast to uint8_t, which is
        // undefined behaviour (UBSan stops here in tools/sanitize.sh's build); on x86 the cast gave 241, so a
        // pixel of value 241 was drawn transparent. The fixture holds one such pixel, at column 5, row 3.
        const std::string path = sourcePath("tests/fixtures/reproducers/byte-band-nodata-minus-9999.tif").toStdString();
        Diagnostics d;
        auto r = GeoRaster::open(path, d);
        QVERIFY2(r, errorsOf(d).c_str());
        QCOMPARE(r->width(), 8);
        RgbaImage img;
        std::string err;
        QVERIFY2(r->readRgba(0, 0, 8, 8, 8, 8, img, &err), err.c_str());
        const std::uint8_t* p241 = &img.pixels[(size_t(3) * 8 + 5) * 4];
        QCOMPARE(int(p241[0]), 241);
        QCOMPARE(int(p241[3]), 255);
        for (size_t i = 0; i < 64; ++i) QCOMPARE(int(img.pixels[i * 4 + 3]), 255);  // no pixel equals -9999
        QCOMPARE(int(img.pixels[0]), 0);
        QCOMPARE(int(img.pixels[63 * 4]), 255);
    }

    void fetchTilesBuildsAGeoTiffAndCaches() {
        // Four zoom-19 tiles over the orchard, served from local files.
        const int z = 19;
        auto tx = [&](double lon) { return int(std::floor((lon + 180.0) / 360.0 * double(1 << z))); };
        auto ty = [&](double lat) {
            const double r = lat * M_PI / 180.0;
            return int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << z)));
        };
        const GeoPoint sw{12.2331, 109.1145}, ne{12.2335, 109.1152};
        for (int x = tx(sw.lonDeg); x <= tx(ne.lonDeg); ++x)
            for (int y = ty(ne.latDeg); y <= ty(sw.latDeg); ++y) {
                QDir().mkpath(dir_.filePath(QString("xyz/%1/%2").arg(z).arg(x)));
                writeRaster(dir_.filePath(QString("xyz/%1/%2/%3.png").arg(z).arg(x).arg(y)).toStdString(), "PNG", 256, 256, 3, nullptr, nullptr);
            }
        TileRequest req;
        req.urlTemplate = "file://" + dir_.path().toStdString() + "/xyz/{z}/{x}/{y}.png";
        req.sw = sw;
        req.ne = ne;
        req.zoom = z;
        req.cacheDir = at("cache");
        req.outPath = at("fetched.tif");
        TileResult r = fetchTiles(req);
        QVERIFY2(r.ok, r.error.c_str());
        QVERIFY(r.tiles >= 4);
        QCOMPARE(r.fromCache, 0);
        Diagnostics d;
        auto img = GeoRaster::open(req.outPath, d);
        QVERIFY2(img, errorsOf(d).c_str());
        // The mosaic covers the box.
        double px, py;
        QVERIFY(img->geoToPixel(sw, px, py) && px >= 0 && py <= img->height());
        QVERIFY(img->geoToPixel(ne, px, py) && px <= img->width() && py >= 0);
        QVERIFY(img->overviewCount() >= 1);
        // A second run needs no server: the cache serves every tile.
        QVERIFY(QDir(dir_.filePath("xyz")).removeRecursively());
        r = fetchTiles(req);
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.fromCache, r.tiles);
        // Refusals: no placeholders, an absurd zoom, an inverted box.
        req.urlTemplate = "http://example.invalid/tile.png";
        QVERIFY(fetchTiles(req).error.find("placeholders") != std::string::npos);
        req.urlTemplate = "file:///nowhere/{z}/{x}/{y}.png";
        req.maxTiles = 2;
        QVERIFY(fetchTiles(req).error.find("lower the zoom") != std::string::npos);
        req.maxTiles = 1024;
        QVERIFY(fetchTiles(req).error.find("no such tile") != std::string::npos);
        req.sw = ne;
        req.ne = sw;
        QVERIFY(fetchTiles(req).error.find("south < north") != std::string::npos);
    }

    void fetchTilesRefusesATileWhoseBlocksWouldTakeGigabytes() {
        // A server's bytes are as untrusted as a file: here every tile is fuzz_raster's 442-byte TIFF whose strips
        // each hold 65,535 bands (2.15 GB decoded, which GDAL allocated to read one pixel). Refused by that figure
        // before any pixel is read, and the tile is not kept in the cache.
        const int z = 19;
        const GeoPoint sw{12.2331, 109.1145}, ne{12.2335, 109.1152};
        TileRequest req;
        req.urlTemplate = "file://" + dir_.path().toStdString() + "/bomb/{z}/{x}/{y}.png";
        req.sw = sw;
        req.ne = ne;
        req.zoom = z;
        req.cacheDir = at("cache-bomb");
        req.outPath = at("bomb.tif");
        const TileEstimate e = estimateTiles(req);
        QVERIFY2(e.error.empty(), e.error.c_str());
        const int x0 = int(std::floor((sw.lonDeg + 180.0) / 360.0 * double(1 << z)));
        const double r = ne.latDeg * M_PI / 180.0;
        const int y0 = int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << z)));
        const QString bomb = sourcePath("tests/fixtures/reproducers/raster-65535-bands-in-each-strip.tif");
        for (int x = x0; x < x0 + e.widthPx / 256; ++x)
            for (int y = y0; y < y0 + e.heightPx / 256; ++y) {
                QDir().mkpath(dir_.filePath(QString("bomb/%1/%2").arg(z).arg(x)));
                QVERIFY(QFile::copy(bomb, dir_.filePath(QString("bomb/%1/%2/%3.png").arg(z).arg(x).arg(y))));
            }
        const TileResult res = fetchTiles(req);
        QVERIFY(!res.ok);
        QVERIFY2(res.error.find("the tile is stored in blocks of 4104 x 8 pixels with all 65535 bands") != std::string::npos, res.error.c_str());
        QVERIFY2(res.error.find("2152 MB") != std::string::npos, res.error.c_str());
        QVERIFY2(res.error.find("/bomb/19/") != std::string::npos, res.error.c_str());  // the tile's URL
        QCOMPARE(res.tiles, 0);
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath)));
        QDirIterator cached(QString::fromStdString(req.cacheDir), {"*.tile"}, QDir::Files, QDirIterator::Subdirectories);
        QVERIFY2(!cached.hasNext(), qPrintable(cached.hasNext() ? cached.next() : QString()));
    }

    void fetchTilesCanBeCancelledAndEstimated() {
        // A block of zoom-19 tiles served from local files; the estimate counts them before anything is read.
        const int z = 19;
        const GeoPoint sw{12.2331, 109.1145}, ne{12.2335, 109.1152};
        TileRequest req;
        req.urlTemplate = "file://" + dir_.path().toStdString() + "/tms/{z}/{x}/{y}.png";
        req.sw = sw;
        req.ne = ne;
        req.zoom = z;
        req.cacheDir = at("cache-cancel");
        req.outPath = at("cancelled.tif");
        const TileEstimate e = estimateTiles(req);
        QVERIFY2(e.error.empty(), e.error.c_str());
        QVERIFY(e.tiles >= 4);
        QCOMPARE(e.widthPx * e.heightPx, e.tiles * 256 * 256);
        const int x0 = int(std::floor((sw.lonDeg + 180.0) / 360.0 * double(1 << z)));
        // Every tile of the box (rows and columns from the estimate's size and the box's north-west tile).
        const double r = ne.latDeg * M_PI / 180.0;
        const int y0 = int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << z)));
        for (int x = x0; x < x0 + e.widthPx / 256; ++x)
            for (int y = y0; y < y0 + e.heightPx / 256; ++y) {
                QDir().mkpath(dir_.filePath(QString("tms/%1/%2").arg(z).arg(x)));
                writeRaster(dir_.filePath(QString("tms/%1/%2/%3.png").arg(z).arg(x).arg(y)).toStdString(), "PNG", 256, 256, 3, nullptr, nullptr);
            }
        // Cancel after the second tile: stopped there, cancelled, no output and no partial file.
        std::vector<int> seen;
        TileResult res = fetchTiles(req, [&](int done, int total) {
            seen.push_back(done);
            return !(done >= 2 && total == e.tiles);
        });
        QVERIFY(res.cancelled);
        QVERIFY(!res.ok);
        QCOMPARE(res.tiles, 2);
        QCOMPARE(seen, (std::vector<int>{0, 1, 2}));
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath)));
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath) + ".part.tif"));
        // Cancelled before the first tile: nothing read.
        res = fetchTiles(req, [](int, int) { return false; });
        QVERIFY(res.cancelled);
        QCOMPARE(res.tiles, 0);
        // Cancelled after the last tile, before the output is written: still nothing written.
        res = fetchTiles(req, [&](int done, int total) { return done < total; });
        QVERIFY(res.cancelled);
        QCOMPARE(res.tiles, e.tiles);
        QVERIFY(!QFileInfo::exists(QString::fromStdString(req.outPath)));
        // Not cancelled: the progress reaches the estimate's total, and the file is written.
        int last = -1, total = -1;
        res = fetchTiles(req, [&](int done, int t) {
            last = done;
            total = t;
            return true;
        });
        QVERIFY2(res.ok, res.error.c_str());
        QVERIFY(!res.cancelled);
        QCOMPARE(total, e.tiles);
        QCOMPARE(last, e.tiles);
        QVERIFY(QFileInfo::exists(QString::fromStdString(req.outPath)));
        // A template with some placeholders but not all is refused before any tile, naming what is missing.
        req.urlTemplate = "file://" + dir_.path().toStdString() + "/tms/{z}/{y}.png";
        const TileEstimate bad = estimateTiles(req);
        QVERIFY(bad.error.find("{x} is missing") != std::string::npos);
        QCOMPARE(fetchTiles(req).error, bad.error);
        req.urlTemplate = "file://" + dir_.path().toStdString() + "/tms/{z}/{x}/{-y}.png";
        QVERIFY(estimateTiles(req).error.empty());
        // Too many tiles: counted, and refused as the CLI refuses it.
        req.maxTiles = e.tiles - 1;
        const TileEstimate many = estimateTiles(req);
        QCOMPARE(many.tiles, e.tiles);
        QVERIFY(many.error.find("lower the zoom") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestRaster)
#include "tst_raster.moc"
