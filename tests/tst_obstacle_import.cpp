#include "TestPaths.h"

#include "geo/LocalFrame.h"
#include "interop/ObstacleImport.h"

#include <GeographicLib/UTMUPS.hpp>
#include <QtTest>
#include <QTemporaryDir>
#include <arpa/inet.h>
#include <fstream>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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

    static std::string fixture(const char* name) { return sourcePath(QString("tests/fixtures/import/") + name).toStdString(); }
    static bool errorSays(const ObstacleImport& r, const std::string& text) {
        for (const auto& i : r.diagnostics.items)
            if (i.isError() && i.toString().find(text) != std::string::npos) return true;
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

    // --- issue 31, point 4: files the importer must refuse as a whole (tests/fixtures/import/README.md) ---

    // x,y (local metres) and lon,lat in one CSV: GDAL took x, y as the position and put the mast at latitude 22.
    void bothXyAndLonLatColumnsAreAnErrorNamingThem() {
        const std::string p = fixture("xy-and-lonlat.csv");
        const ObstacleImport r = importObstacles(p);
        QVERIFY2(!r.ok && r.obstacles.empty(), r.diagnostics.toString().c_str());
        QVERIFY2(errorSays(r, p + ":1: error: its header row is ambiguous: columns \"x\" and \"lon\""), r.diagnostics.toString().c_str());
        // One pair, either pair, still imports.
        QVERIFY(importObstacles(write("lonlat.csv", "name,lon,lat,radius_m,height_m\nmast,109.1150,12.2334,0.5,30\n")).ok);
        QVERIFY(importObstacles(write("xy.csv", "name,x,y,radius_m,height_m\nmast,109.1150,12.2334,0.5,30\n")).ok);
    }

    // A GeoJSON "crs" of type link is an HTTP URL GDAL fetches while it opens the file. Nothing may be fetched: a
    // listening socket on 127.0.0.1 stands in for the server and must see no connection.
    void aCrsLinkIsNeverFetched() {
        const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
        QVERIFY(server >= 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        QVERIFY(::bind(server, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 && ::listen(server, 4) == 0);
        socklen_t len = sizeof addr;
        ::getsockname(server, reinterpret_cast<sockaddr*>(&addr), &len);
        std::ifstream in(fixture("crs-link.geojson"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string from = "127.0.0.1:9/", to = "127.0.0.1:" + std::to_string(ntohs(addr.sin_port)) + "/";
        QVERIFY(text.find(from) != std::string::npos);
        text.replace(text.find(from), from.size(), to);
        const ObstacleImport r = importObstacles(write("link.geojson", text));
        const int client = ::accept(server, nullptr, nullptr);  // non-blocking: -1 when nothing connected
        if (client >= 0) ::close(client);
        ::close(server);
        QVERIFY2(client < 0, "the importer connected to the crs link's server");
        QVERIFY2(!r.ok && errorSays(r, "its CRS is given as a link (http://" + to), r.diagnostics.toString().c_str());
        QVERIFY(!importObstacles(fixture("crs-link.geojson")).ok);
        // A CRS typed for a CSV is never fetched or read from a file either.
        const std::string csv = write("utm.csv", "x,y,radius_m,height_m\n500000,1350000,1,5\n");
        const std::string wktFile = write("utm49.wkt", "PROJCS[\"WGS 84 / UTM zone 49N\",GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,"
                                                       "298.257223563]],PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]],"
                                                       "PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"latitude_of_origin\",0],"
                                                       "PARAMETER[\"central_meridian\",111],PARAMETER[\"scale_factor\",0.9996],"
                                                       "PARAMETER[\"false_easting\",500000],PARAMETER[\"false_northing\",0],UNIT[\"metre\",1]]");
        QVERIFY(importObstacles(csv, "EPSG:32649").ok);
        for (const std::string crs : {"http://127.0.0.1:" + std::to_string(ntohs(addr.sin_port)) + "/crs", wktFile})
            QVERIFY2(!importObstacles(csv, crs).ok, crs.c_str());
    }

    // GDAL's GeoJSON driver replaces a CRS it does not know by WGS 84 and goes on.
    void anUnknownCrsNameIsAnError() {
        const std::string p = fixture("unknown-crs.geojson");
        const ObstacleImport r = importObstacles(p);
        QVERIFY2(!r.ok && r.obstacles.empty(), r.diagnostics.toString().c_str());
        QVERIFY2(errorSays(r, "a CRS it does not know"), r.diagnostics.toString().c_str());
    }

    void controlCharactersAndNonUtf8InNamesAreRefused() {
        const ObstacleImport bell = importObstacles(fixture("control-character-name.csv"));
        QVERIFY2(!bell.ok && errorSays(bell, ":2: error: row 1: its name \"mast\\u0007\\u001B[2J\" cannot be kept: it holds the control character U+0007"),
                 bell.diagnostics.toString().c_str());
        // The message itself holds no control character: an escape sequence would act on the operator's terminal.
        for (char c : bell.diagnostics.toString()) QVERIFY(c == '\n' || static_cast<unsigned char>(c) >= 0x20);
        const ObstacleImport latin1 = importObstacles(fixture("not-utf8-name.csv"));  // the CLI's save once threw on it (exit 70)
        QVERIFY2(!latin1.ok && errorSays(latin1, "\"mast \\xFF\\xFE\" cannot be kept: byte 6 is not UTF-8 text"), latin1.diagnostics.toString().c_str());
        const ObstacleImport kind = importObstacles(write("kind.geojson", R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"name":"t1","kind":"tree\u001b","radius_m":1.2,"height_m":6},"geometry":{"type":"Point","coordinates":[109.1146,12.2332]}}]})"));
        QVERIFY2(!kind.ok && errorSays(kind, "/features/0: error: feature 1: its kind"), kind.diagnostics.toString().c_str());
        // No name column: a name is made from the kind, and a kind that is not UTF-8 is said once, as the kind's
        // (fuzz_obstacles_csv found the check reaching for the absent name column's definition: a null pointer).
        const ObstacleImport unnamed = importObstacles(write("unnamed.csv", "lon,lat,radius_m,height_m,kind\n109.1147,12.2333,0.3,9,p\xFFo\n"));
        QVERIFY2(!unnamed.ok && errorSays(unnamed, ":2: error: row 1: its kind \"p\\xFFo\" cannot be kept"), unnamed.diagnostics.toString().c_str());
        QVERIFY2(!errorSays(unnamed, "its name"), unnamed.diagnostics.toString().c_str());
        // Text beyond ASCII is kept.
        const ObstacleImport utf8 = importObstacles(write("utf8.csv", "name,lon,lat,radius_m,height_m\nc\xC3\xA2y xo\xC3\xA0i,109.1150,12.2334,0.5,3\n"));
        QVERIFY2(utf8.ok && utf8.obstacles.at(0).name == "c\xC3\xA2y xo\xC3\xA0i", utf8.diagnostics.toString().c_str());
    }

    // Given the workspace box, an obstacle that cannot touch it is an error naming the row; one whose disc reaches
    // into the box from outside is kept.
    void anObstacleOutsideTheBoxIsAnError() {
        const ImportBox box{{12.233106, 109.114506}, {12.233563, 109.11522}};
        const std::string far = fixture("outside-the-box.csv");
        const ObstacleImport r = importObstacles(far, "EPSG:4326", box);
        QVERIFY2(!r.ok && r.obstacles.empty(), r.diagnostics.toString().c_str());
        QVERIFY2(errorSays(r, far + ":2: error: row 1 (\"mast\") at 22.000000, 14.000000 is 9877 km outside the workspace box"),
                 r.diagnostics.toString().c_str());
        QVERIFY(importObstacles(far).ok);  // without a box (a new mission), nothing to compare with
        // 1 m east of the box's east edge with a 2 m radius: it reaches in.
        const std::string edge = write("edge.csv", "name,lon,lat,radius_m,height_m\nhedge,109.115229,12.2334,2,3\nbeyond,109.115300,12.2334,2,3\n");
        const ObstacleImport e = importObstacles(edge, "EPSG:4326", box);
        QVERIFY(!e.ok);
        QVERIFY2(errorSays(e, ":3: error: row 2 (\"beyond\")") && !errorSays(e, "hedge"), e.diagnostics.toString().c_str());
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
