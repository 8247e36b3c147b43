#include "geo/LocalFrame.h"
#include "mission/ObstacleImport.h"

#include <GeographicLib/UTMUPS.hpp>
#include <QtTest>
#include <QTemporaryDir>
#include <fstream>

using namespace fp;

class TestObstacleImport : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string write(const char* name, const std::string& text) {
        const std::string p = dir_.filePath(name).toStdString();
        std::ofstream(p) << text;
        return p;
    }
    static bool warnedAtLine(const Diagnostics& d, int line, const std::string& text) {
        for (const auto& i : d.items)
            if (!i.isError() && i.line == line && i.message.find(text) != std::string::npos) return true;
        return false;
    }

private slots:
    void csvInDegreesWithBadRowsReported() {
        const std::string p = write("trees.csv",
                                    "name,lon,lat,radius_m,height_m,danger\n"
                                    "apple 1,109.114583,12.233154,1.26,6.38,1\n"
                                    "apple 2,109.114670,12.233151,wide,6.02,1\n"
                                    "pole,109.114782,12.233233,0.3,9,2\n"
                                    ",,,1,5,1\n"
                                    "apple 5,109.114758,12.233150,1.06,-4,1\n");
        const ObstacleImport r = importObstacles(p);
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.obstacles.size(), size_t(2));
        QCOMPARE(r.obstacles[0].name, std::string("apple 1"));
        QCOMPARE(r.obstacles[0].center.latDeg, 12.233154);
        QCOMPARE(r.obstacles[0].center.lonDeg, 109.114583);
        QCOMPARE(r.obstacles[0].radiusM, 1.26);
        QCOMPARE(r.obstacles[1].danger, 2.0);
        // Each bad row is reported with its line, none dropped silently.
        QVERIFY(warnedAtLine(r.diagnostics, 3, "radius \"wide\""));
        QVERIFY(warnedAtLine(r.diagnostics, 5, "no position"));
        QVERIFY(warnedAtLine(r.diagnostics, 6, "height \"-4\""));
        QCOMPARE(int(r.diagnostics.items.size()), 3);
    }

    void positionsOffTheEarthOrNotNumbersAreLeftOut() {
        // Degrees in WGS 84 are taken without a PROJ transformation (the identity): the range check alone must
        // then refuse what is off the Earth, NaN and infinity included.
        const std::string p = write("odd.csv",
                                    "lon,lat,radius_m,height_m\n"
                                    "109.1146,12.2332,1,5\n"
                                    "nan,12.2332,1,5\n"
                                    "109.1146,nan,1,5\n"
                                    "inf,12.2332,1,5\n"
                                    "109.1146,-inf,1,5\n"
                                    "109.1146,90.5,1,5\n"
                                    "180.5,12.2332,1,5\n");
        const ObstacleImport r = importObstacles(p);
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.obstacles.size(), size_t(1));
        for (int line = 3; line <= 6; ++line) QVERIFY2(warnedAtLine(r.diagnostics, line, "left out"), r.diagnostics.toString().c_str());
        for (int line = 7; line <= 8; ++line) QVERIFY2(warnedAtLine(r.diagnostics, line, "not on Earth"), r.diagnostics.toString().c_str());
        const std::string g = write("odd.geojson", R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"radius_m":1,"height_m":5},"geometry":{"type":"Point","coordinates":[109.1146,95]}},
 {"type":"Feature","properties":{"radius_m":1,"height_m":5},"geometry":{"type":"Point","coordinates":[200,12.2]}},
 {"type":"Feature","properties":{"radius_m":1,"height_m":5},"geometry":{"type":"Point","coordinates":[NaN,12.2]}},
 {"type":"Feature","properties":{"radius_m":1,"height_m":5},"geometry":{"type":"Point","coordinates":[109.1,-Infinity]}}
]})");
        const ObstacleImport rg = importObstacles(g);
        QVERIFY2(rg.obstacles.empty(), rg.diagnostics.toString().c_str());  // json-c reads NaN and -Infinity
    }

    void csvInUtm() {
        double e, n;
        int zone;
        bool north;
        GeographicLib::UTMUPS::Forward(12.233154, 109.114583, zone, north, e, n);
        QCOMPARE(zone, 49);
        const std::string p = write("utm.csv", "easting,northing,radius,height\n" + std::to_string(e) + "," + std::to_string(n) + ",1.5,6\n");
        const ObstacleImport r = importObstacles(p, "EPSG:32649");
        QVERIFY2(r.ok && r.obstacles.size() == 1, r.diagnostics.toString().c_str());
        QVERIFY(LocalFrame({12.233154, 109.114583}).toLocal(r.obstacles[0].center).norm() < 0.01);
        QVERIFY(!importObstacles(p, "EPSG:999999").ok);
    }

    void geojsonPointsAndNotPoints() {
        const std::string p = write("trees.geojson", R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"name":"t1","radius_m":1.2,"height_m":6,"kind":"tree"},"geometry":{"type":"Point","coordinates":[109.1146,12.2332]}},
 {"type":"Feature","properties":{"name":"fence","radius_m":0.2,"height_m":2},"geometry":{"type":"LineString","coordinates":[[109.1146,12.2332],[109.1147,12.2333]]}},
 {"type":"Feature","properties":{"name":"t3","radius_m":1.0},"geometry":{"type":"Point","coordinates":[109.1148,12.2334]}},
 {"type":"Feature","properties":{"name":"shed","radius_m":3,"height_m":3.5,"kind":"shed","inspect":false},"geometry":{"type":"Point","coordinates":[109.1150,12.2335]}}
]})");
        const ObstacleImport r = importObstacles(p);
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.obstacles.size(), size_t(2));
        QCOMPARE(r.obstacles[0].center.latDeg, 12.2332);
        QVERIFY(r.obstacles[0].inspect);
        QVERIFY(!r.obstacles[1].inspect);
        const std::string text = r.diagnostics.toString();
        QVERIFY2(text.find("feature 2 left out: a LINESTRING") != std::string::npos, text.c_str());
        QVERIFY2(text.find("feature 3 left out: height") != std::string::npos, text.c_str());
    }

    void unusableFiles() {
        QVERIFY(!importObstacles(write("notes.csv", "just,a,table\n1,2,3\n")).ok);
        QVERIFY(importObstacles(write("notes2.csv", "just,a,table\n1,2,3\n")).diagnostics.toString().find("radius") != std::string::npos);
        const ObstacleImport missing = importObstacles(dir_.filePath("nothing.geojson").toStdString());
        QVERIFY(!missing.ok);
        QVERIFY(missing.diagnostics.toString().find("nothing.geojson") != std::string::npos);
    }

    // Only CSV and GeoJSON are read: a KML of points (which GDAL's KML driver would open) is refused by name, not
    // half-understood by a driver the importer does not promise.
    void otherVectorFormatsAreRefused() {
        const std::string p = write("trees.kml",
                                    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                    "<kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document><Placemark><name>t</name>"
                                    "<ExtendedData><Data name=\"radius_m\"><value>1</value></Data><Data name=\"height_m\"><value>5</value></Data>"
                                    "</ExtendedData><Point><coordinates>109.1145,12.2331,0</coordinates></Point></Placemark></Document></kml>\n");
        const ObstacleImport r = importObstacles(p);
        QVERIFY(!r.ok);
        QVERIFY(r.obstacles.empty());
        const std::string text = r.diagnostics.toString();
        QVERIFY2(text.find("trees.kml") != std::string::npos && text.find("not a CSV or GeoJSON file") != std::string::npos, text.c_str());
    }
};

QTEST_APPLESS_MAIN(TestObstacleImport)
#include "tst_obstacle_import.moc"
