#include "HandPath.h"

#include "io/AtomicFile.h"
#include "export/WaypointsWriter.h"
#include "mission/MissionJson.h"
#include "plan/PathCodec.h"

#include <QtTest>
#include <QTemporaryDir>
#include <regex>

using namespace fp;

namespace {
std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t i = 0; i < s.size(); ++i)
        if (s[i] == '\n') { out.push_back(s.substr(start, i - start)); start = i + 1; }
    if (start < s.size()) out.push_back(s.substr(start));
    return out;
}
std::vector<std::string> fields(const std::string& row) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t i = 0; i <= row.size(); ++i)
        if (i == row.size() || row[i] == '\t') { out.push_back(row.substr(start, i - start)); start = i + 1; }
    return out;
}
} // namespace

class TestExport : public QObject {
    Q_OBJECT
    std::shared_ptr<const Workspace> ws_;
    FormationPath path_;

private slots:
    void initTestCase() {
        const HandPath hand;
        QVERIFY(hand.ok);
        ws_ = hand.workspace;
        path_ = hand.path;
    }

    void strictQgcWpl110() {
        for (auto frame : {AltitudeFrame::RelativeToHome, AltitudeFrame::Absolute, AltitudeFrame::AboveTerrain}) {
            WaypointsOptions opt;
            opt.frame = frame;
            const std::string text = waypointsText(*ws_, path_, 1, opt);
            QVERIFY(text.find('\r') == std::string::npos);
            QVERIFY(text.back() == '\n');
            const auto rows = lines(text);
            QCOMPARE(rows[0], std::string("QGC WPL 110"));
            const std::regex integer("-?[0-9]+"), decimal8("-?[0-9]+\\.[0-9]{8}"), number("-?[0-9]+\\.[0-9]+");
            for (size_t i = 1; i < rows.size(); ++i) {
                QVERIFY2(!rows[i].empty(), "no blank lines");
                const auto f = fields(rows[i]);
                QCOMPARE(f.size(), size_t(12));
                for (int c : {0, 1, 2, 3, 11}) QVERIFY2(std::regex_match(f[size_t(c)], integer), rows[i].c_str());
                for (int c : {8, 9}) QVERIFY2(std::regex_match(f[size_t(c)], decimal8), rows[i].c_str());
                for (int c : {4, 5, 6, 7, 10}) QVERIFY(std::regex_match(f[size_t(c)], number));
                QCOMPARE(std::stoi(f[0]), int(i - 1));
            }
            // Home, take-off, the slot (the take-off spot at its height), 3 free waypoints and the point above
            // landing, land.
            QCOMPARE(rows.size(), size_t(1 + 1 + 1 + 1 + 3 + 1 + 1));
            const auto home = fields(rows[1]);
            QCOMPARE(home[1], std::string("1"));
            QCOMPARE(home[2], std::string("0"));  // home is absolute (AMSL)
            QCOMPARE(std::stoi(fields(rows[2])[3]), int(mav::NavTakeoff));
            QCOMPARE(std::stoi(fields(rows[3])[3]), int(mav::NavWaypoint));
            QCOMPARE(fields(rows[3])[8], home[8]);  // the slot is over home
            QCOMPARE(fields(rows[3])[9], home[9]);
            QCOMPARE(fields(rows[3])[10], fields(rows[2])[10]);  // at the take-off's height
            QCOMPARE(std::stoi(fields(rows[4])[3]), int(mav::NavWaypoint));
            QCOMPARE(std::stoi(fields(rows.back())[3]), int(mav::NavLand));
            const int expectFrame = frame == AltitudeFrame::RelativeToHome ? 3 : frame == AltitudeFrame::Absolute ? 0 : 10;
            QCOMPARE(std::stoi(fields(rows[4])[2]), expectFrame);
        }
    }

    void positionsAreTheDronesOwn() {
        const auto rows = lines(waypointsText(*ws_, path_, 0));
        // Row for free waypoint 1 (file row 4, after the slot) is drone 0's position there, to 8 decimals (about 1 mm).
        const auto f = fields(rows[4]);
        const GeoPoint g = ws_->frame.toGeo(path_.drones[0][1].head<2>());
        QVERIFY(std::abs(std::stod(f[8]) - g.latDeg) < 1e-8);
        QVERIFY(std::abs(std::stod(f[9]) - g.lonDeg) < 1e-8);
        // Relative altitude: height above the drone's own home ground.
        const Eigen::Vector2d home = droneGroundSpot(*ws_, 0, true);
        QVERIFY(std::abs(std::stod(f[10]) - (path_.drones[0][1].z() - ws_->terrain->heightM(home.x(), home.y()))) < 1e-6);
        // Land is at the drone's own landing spot.
        const auto land = fields(rows.back());
        const GeoPoint spot = ws_->frame.toGeo(droneGroundSpot(*ws_, 0, false));
        QVERIFY(std::abs(std::stod(land[8]) - spot.latDeg) < 1e-8);
        // Each drone has its own home row.
        QVERIFY(lines(waypointsText(*ws_, path_, 1))[1] != rows[1]);
    }

    void cruiseSpeedAddsDoChangeSpeed() {
        WaypointsOptions opt;
        opt.cruiseSpeedMps = 3.5;
        const auto rows = lines(waypointsText(*ws_, path_, 2, opt));
        const auto f = fields(rows[4]);  // after home, take-off and the slot
        QCOMPARE(std::stoi(f[3]), int(mav::DoChangeSpeed));
        QCOMPARE(std::stod(f[5]), 3.5);
    }

    // The synchronised start: after the slot a NAV_DELAY (93) with param1 -1 and the UTC hour, minute and second,
    // before any DO_CHANGE_SPEED (ArduCopter 4.2-4.4 lose one given straight after a TAKEOFF: issue 21080).
    void theStartIsANavDelayToItsTimeOfDay() {
        WaypointsOptions opt;
        opt.startSecondOfDay = 9 * 3600 + 5 * 60 + 7;
        opt.cruiseSpeedMps = 2.0;
        const auto rows = lines(waypointsText(*ws_, path_, 0, opt));
        const auto slot = fields(rows[3]);
        const auto delay = fields(rows[4]);
        QCOMPARE(std::stoi(slot[3]), int(mav::NavWaypoint));
        QCOMPARE(std::stoi(delay[3]), int(mav::NavDelay));
        QCOMPARE(std::stod(delay[4]), -1.0);
        QCOMPARE(std::stod(delay[5]), 9.0);
        QCOMPARE(std::stod(delay[6]), 5.0);
        QCOMPARE(std::stod(delay[7]), 7.0);
        QCOMPARE(std::stoi(fields(rows[5])[3]), int(mav::DoChangeSpeed));
        // A stop: after its waypoint a NAV_DELAY to its second of the minute only (hour and minute -1).
        opt.stops = {{2, 70}};
        const auto withStop = lines(waypointsText(*ws_, path_, 0, opt));
        QCOMPARE(withStop.size(), rows.size() + 1);
        const auto stop = fields(withStop[8]);  // the second free waypoint's row is 7 (home, take-off, slot, delay, speed, wp1, wp2)
        QCOMPARE(std::stoi(fields(withStop[7])[3]), int(mav::NavWaypoint));
        QCOMPARE(std::stoi(stop[3]), int(mav::NavDelay));
        QCOMPARE(std::stod(stop[5]), -1.0);
        QCOMPARE(std::stod(stop[6]), -1.0);
        QCOMPARE(std::stod(stop[7]), double((7 + 70) % 60));
    }

    void fileNamesFromDroneNames() {
        QCOMPARE(waypointsFileName("UAV1"), std::string("UAV1.waypoints"));
        QCOMPARE(waypointsFileName("left/wing 2"), std::string("left_wing_2.waypoints"));
        QCOMPARE(waypointsFileName(""), std::string("drone.waypoints"));
    }

    void atomicWriteReplacesWhole() {
        QTemporaryDir dir;
        const std::string p = dir.filePath("a.waypoints").toStdString();
        std::string err;
        QVERIFY(writeFileAtomically(p, "first\n", &err));
        QVERIFY(writeFileAtomically(p, "second\n", &err));
        QFile f(QString::fromStdString(p));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("second\n"));
        QVERIFY(!writeFileAtomically("/proc/definitely/not/here", "x", &err));
        QVERIFY(!err.empty());
    }
};

QTEST_APPLESS_MAIN(TestExport)
#include "tst_export.moc"
