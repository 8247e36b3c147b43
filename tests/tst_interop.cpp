#include "HandPath.h"

#include "export/WaypointsWriter.h"
#include "geometry/SegmentCircle.h"
#include "interop/FenceSelection.h"
#include "interop/Kml.h"
#include "interop/MissionImport.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "mission/MissionJson.h"
#include "plan/PathCodec.h"
#include "study/SceneGenerator.h"

#include <QtTest>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>

using namespace fp;

namespace {
WaypointsRead readShared(const char* name) { return readWaypointsFile(sharedPath(QString("interop/") + name).toStdString()); }
// The rows of tests/fixtures/<folder>/EXPECTED.tsv: a fixture's file name and what its error must name.
std::vector<std::pair<QString, QString>> expectedRows(const QString& folder) {
    std::vector<std::pair<QString, QString>> rows;
    QFile m(sourcePath("tests/fixtures/" + folder + "/EXPECTED.tsv"));
    if (!m.open(QIODevice::ReadOnly | QIODevice::Text)) qFatal("no EXPECTED.tsv in tests/fixtures/%s", qPrintable(folder));
    while (!m.atEnd()) {
        const QString l = QString::fromUtf8(m.readLine()).trimmed();
        if (!l.isEmpty() && !l.startsWith('#')) rows.emplace_back(l.section('\t', 0, 0), l.section('\t', 1, 1));
    }
    return rows;
}
PlanRead readPlanFixture(const QString& relative) {
    QFile f(sourcePath("tests/fixtures/" + relative));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return readQgcPlanText(f.readAll().toStdString(), relative.toStdString());
}
bool hasWarning(const Diagnostics& d, const std::string& field, const std::string& text) {
    for (const auto& i : d.items)
        if (!i.isError() && i.field == field && i.message.find(text) != std::string::npos) return true;
    return false;
}
bool hasWarningAtLine(const Diagnostics& d, int line, const std::string& text) {
    for (const auto& i : d.items)
        if (!i.isError() && i.line == line && i.message.find(text) != std::string::npos) return true;
    return false;
}
} // namespace

class TestInterop : public QObject {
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

    void arduPilotCanGpsMissionCrlf() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("ardupilot_CANGPSCopterMission_copter_mission.txt");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(13));
        QVERIFY(r.hasHome);
        QCOMPARE(r.items[0].latDeg, -35.362881);
        QCOMPARE(r.items[0].altM, 582.0);
        QCOMPARE(r.items[1].command, int(mav::NavTakeoff));
        QCOMPARE(r.items[1].frame, int(mav::GlobalRelativeAlt));
        QCOMPARE(r.items[1].altM, 20.0);
        QCOMPARE(r.items[3].command, int(mav::ConditionYaw));
        QCOMPARE(r.items[3].param1, 640.0);
        QCOMPARE(r.items[3].param2, 20.0);
        QCOMPARE(r.items[4].command, int(mav::NavLoiterTime));
        QCOMPARE(r.items[4].param1, 5.0);
        QCOMPARE(r.items[10].command, int(mav::DoJump));
        QCOMPARE(r.items[12].command, int(mav::NavReturnToLaunch));
        // What a plan cannot represent is said, with its line.
        QVERIFY(hasWarningAtLine(r.diagnostics, 5, "CONDITION_YAW"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 12, "DO_JUMP"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 6, "loiter"));
    }

    void arduPilotChangeSpeedLf() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("ardupilot_Copter_DO_CHANGE_SPEED_mission.txt");
        QVERIFY(r.ok);
        QCOMPARE(r.items[3].command, int(mav::DoChangeSpeed));
        QCOMPARE(r.items[3].frame, int(mav::GlobalAbsolute));
        QCOMPARE(r.items[3].param1, 1.0);
        QCOMPARE(r.items[3].param2, 15.0);
        QCOMPARE(r.items[4].latDeg, -35.360174);
        QCOMPARE(r.items[4].altM, 14.0);
        QVERIFY(!r.items[0].current);
    }

    void arduPilotTakeoffAltHomeAtZero() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("ardupilot_TakeoffAlt_copter_takeoff.txt");
        QVERIFY(r.ok);
        QVERIFY(!r.hasHome);
        QCOMPARE(r.items.size(), size_t(3));
        QCOMPARE(r.items[1].altM, -10.0);
        QVERIFY(hasWarningAtLine(r.diagnostics, 2, "home row is at 0, 0"));
    }

    void missionPlannerLoiterTurns() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("ardupilot_LoiterTurns_copter_loiterturns_mission.txt");
        QVERIFY(r.ok);
        QCOMPARE(r.items[3].command, int(mav::NavLoiterTurns));
        QCOMPARE(r.items[3].param1, 2.0);
        QCOMPARE(r.items[3].param3, 5.0);
        QCOMPARE(r.items[3].latDeg, -35.3624998);
        QCOMPARE(r.items.back().command, int(mav::NavLand));
    }

    void onlyAHomeRow() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("ardupilot_MISSION_CHECKSUM_justhome.txt");
        QVERIFY(r.ok);
        QCOMPARE(r.items.size(), size_t(1));
        QCOMPARE(r.items[0].altM, 650.0);
    }

    void olderMissionPlannerSixDecimals() {
        REQUIRE_SHARED();
        const WaypointsRead r = readShared("qgc_UnitTest_MissionPlanner.waypoints");
        QVERIFY(r.ok);
        QCOMPARE(r.items.size(), size_t(6));
        QCOMPARE(r.items[0].altM, 5.21);
        QCOMPARE(r.items[5].latDeg, 47.660459);
        QCOMPARE(r.items[5].lonDeg, -122.105538);
        QCOMPARE(r.items[5].altM, 100.0);
    }

    void qgroundControlPlan() {
        REQUIRE_SHARED();
        QFile f(sharedPath("interop/mavsdk_qgroundcontrol_sample.plan"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const PlanRead r = readQgcPlanText(f.readAll().toStdString(), "sample.plan");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(7));  // home and six simple items
        QCOMPARE(r.items[0].latDeg, 47.3977507);
        QVERIFY(std::abs(r.items[0].altM - 488.931) < 1e-3);
        QCOMPARE(r.items[1].command, int(mav::NavTakeoff));
        QCOMPARE(r.items[1].param1, 15.0);
        QCOMPARE(r.items[1].altM, 50.0);
        QCOMPARE(r.items[3].command, int(mav::ImageStartCapture));
        QCOMPARE(r.items[3].frame, int(mav::Mission));
        QCOMPARE(r.items[4].latDeg, 47.39827377);
        QCOMPARE(r.items[6].command, int(mav::NavReturnToLaunch));
    }

    void lenientInput() {
        // Spaces instead of TABs, comments, blank lines, CRLF, no home row.
        const std::string text = "QGC WPL 110\r\n# written by hand\r\n\r\n1 0 3 16 0 0 0 0 12.2332 109.1146 5.0 1\r\n2 0 3 21 0 0 0 0 12.2334 109.1151 0 1\r\n";
        const WaypointsRead r = readWaypointsText(text, "hand.txt");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(2));
        QCOMPARE(r.items[0].line, 4);
        QCOMPARE(r.items[1].latDeg, 12.2334);
        QVERIFY(!r.hasHome);
        bool warned = false;
        for (const auto& d : r.diagnostics.items) warned = warned || d.message.find("no home row") != std::string::npos;
        QVERIFY(warned);
    }

    void malformedFilesNameTheLine_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        for (const auto& [file, line] : expectedRows("interop-bad")) QTest::newRow(qPrintable(file)) << file << line.toInt();
    }

    void malformedFilesNameTheLine() {
        QFETCH(QString, file);
        QFETCH(int, line);
        const std::string path = sourcePath("tests/fixtures/interop-bad/" + file).toStdString();
        const WaypointsRead r = readWaypointsFile(path);
        QVERIFY(!r.ok);
        const std::string text = r.diagnostics.toString();
        QVERIFY2(text.find(path) != std::string::npos, text.c_str());
        if (line > 0) QVERIFY2(text.find(path + ":" + std::to_string(line) + ":") != std::string::npos, text.c_str());
        QVERIFY2(text.find("Fix:") != std::string::npos, text.c_str());
    }

    void roundTripWaypoints() {
        for (auto frame : {AltitudeFrame::RelativeToHome, AltitudeFrame::Absolute, AltitudeFrame::AboveTerrain}) {
            WaypointsOptions opt;
            opt.frame = frame;
            opt.cruiseSpeedMps = 4.0;
            for (size_t drone = 0; drone < path_.drones.size(); ++drone) {
                const auto items = droneMissionItems(*ws_, path_, drone, opt);
                const WaypointsRead back = readWaypointsText(formatWaypoints(items), "rt.waypoints");
                QVERIFY2(back.ok, back.diagnostics.toString().c_str());
                QCOMPARE(back.items.size(), items.size());
                for (size_t i = 0; i < items.size(); ++i) {
                    QCOMPARE(back.items[i].command, items[i].command);
                    QCOMPARE(back.items[i].frame, items[i].frame);
                    QVERIFY(std::abs(back.items[i].altM - items[i].altM) < 1e-5);
                }
                // The flown points come back to 1 cm, whatever the frame.
                const ImportedPath p = missionItemsToPath(*ws_, back.items);
                const auto& d = path_.drones[drone];
                QCOMPARE(p.points.size(), d.size() + 2);  // take-off over home, the slot, the path, land
                for (size_t j = 1; j < d.size(); ++j) QVERIFY2((p.points[j + 1] - d[j]).norm() < 0.01, qPrintable(QString::number((p.points[j + 1] - d[j]).norm())));
            }
        }
    }

    void roundTripPlan() {
        const auto items = droneMissionItems(*ws_, path_, 1);
        const std::string text = qgcPlanText(*ws_, items, 1);
        const PlanRead back = readQgcPlanText(text, "rt.plan");
        QVERIFY2(back.ok, back.diagnostics.toString().c_str());
        QCOMPARE(back.items.size(), items.size());
        for (size_t i = 0; i < items.size(); ++i) {
            QCOMPARE(back.items[i].command, items[i].command);
            QVERIFY(std::abs(back.items[i].latDeg - items[i].latDeg) < 1e-9);
            QVERIFY(std::abs(back.items[i].lonDeg - items[i].lonDeg) < 1e-9);
            QVERIFY(std::abs(back.items[i].altM - items[i].altM) < 1e-9);
        }
        QCOMPARE(back.fencePolygons, 1);
        QCOMPARE(back.fenceCircles, int(ws_->obstacles.size()));
        QVERIFY(text.find("\"fileType\": \"Plan\"") != std::string::npos);
    }

    void badPlans() {
        QVERIFY(!readQgcPlanText("{\"fileType\": \"Mission\"}", "x.plan").ok);
        QVERIFY(!readQgcPlanText("{\"fileType\": \"Plan\", \"version\": 1}", "x.plan").ok);
        QVERIFY(!readQgcPlanText("{\"fileType\": \"Plan\", \"version\": 1, \"mission\": {\"version\": 2, \"items\": [{\"type\": \"SimpleItem\", \"command\": 16, \"frame\": 3, \"params\": [0, 0]}]}}", "x.plan").ok);
        const PlanRead complex = readQgcPlanText("{\"fileType\": \"Plan\", \"version\": 1, \"mission\": {\"version\": 2, \"plannedHomePosition\": [1, 2, 3], \"items\": [{\"type\": \"ComplexItem\", \"complexItemType\": \"survey\"}]}}", "x.plan");
        QVERIFY(complex.ok);
        QVERIFY(complex.diagnostics.toString().find("survey") != std::string::npos);
        QVERIFY(!readQgcPlanText("{ not json", "x.plan").ok);
    }

    // #15: type errors named by their field, never an exception; off-Earth homes refused before any conversion.
    void malformedPlansNameTheField_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("field");
        for (const auto& [file, field] : expectedRows("plan-bad")) QTest::newRow(qPrintable(file)) << file << field;
    }

    void malformedPlansNameTheField() {
        QFETCH(QString, file);
        QFETCH(QString, field);
        const PlanRead r = readPlanFixture("plan-bad/" + file);
        QVERIFY(!r.ok);
        bool named = false;
        for (const auto& d : r.diagnostics.items) named = named || (d.isError() && d.field == field.toStdString() && !d.fix.empty());
        QVERIFY2(named, r.diagnostics.toString().c_str());
    }

    // QGroundControl's older item forms (MissionItem::_convertJsonV2ToV3: 4 params and a coordinate), as its
    // own SectionTest.plan has them, read like the 7-param form, with the same notes as a .waypoints file.
    void planWithCoordinateForm() {
        const PlanRead r = readPlanFixture("interop-cases/coordinate_form.plan");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(5));
        QCOMPARE(r.items[1].command, int(mav::NavTakeoff));
        QCOMPARE(r.items[2].latDeg, 12.2334);
        QCOMPARE(r.items[2].lonDeg, 109.1149);
        QCOMPARE(r.items[2].altM, 5.0);
        QCOMPARE(r.items[2].param4, 0.0);  // null yaw: unset
        QCOMPARE(r.items[3].command, 205);
        QCOMPARE(r.items[3].altM, 2.0);
        QVERIFY(hasWarning(r.diagnostics, "/mission/items/3", "flown as a point"));   // the spline
        QVERIFY(hasWarning(r.diagnostics, "/mission/items/2", "has no position"));    // the mount control
    }

    void planCalculatedAboveTerrain() {
        const PlanRead r = readPlanFixture("interop-cases/calc_above_terrain.plan");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(4));
        QCOMPARE(r.items[1].frame, int(mav::GlobalTerrainAlt));  // Altitude 5 above terrain, no AMSL saved
        QCOMPARE(r.items[1].altM, 5.0);
        QVERIFY(std::isnan(r.items[2].altM));                    // null Altitude: no height, not 0 m AMSL
        QVERIFY(hasWarning(r.diagnostics, "/mission/items/1", "no height"));
        QCOMPARE(r.items[3].frame, int(mav::GlobalAbsolute));    // AMSL computed and saved: used as it is
        QCOMPARE(r.items[3].altM, 6.5);
        const ImportedPath p = missionItemsToPath(*ws_, r.items);
        QCOMPARE(p.points.size(), size_t(2));                    // the item without a height is left out, with a note
        bool noted = false;
        for (const auto& n : p.notes) noted = noted || n.find("no altitude") != std::string::npos;
        QVERIFY(noted);
        for (const auto& q : p.points) QVERIFY(q.allFinite());
    }

    // Commands and their locations from MAVLink's own definitions, not a hand-written list.
    void locationsFromMavlinkDefinitions() {
        QVERIFY(commandIsDestination(94));    // NAV_PAYLOAD_PLACE
        QVERIFY(commandHasPosition(201) && !commandIsDestination(201));  // DO_SET_ROI: a location, not flown to
        QVERIFY(!commandHasPosition(178));    // DO_CHANGE_SPEED
        QCOMPARE(commandName(94), std::string("NAV_PAYLOAD_PLACE (94)"));
        QCOMPARE(commandName(5100), std::string("NAV_RALLY_POINT (5100)"));
        QVERIFY(commandName(40123).find("40123") != std::string::npos && !isKnownCommand(40123));
        const WaypointsRead r = readWaypointsFile(sourcePath("tests/fixtures/interop-cases/location_commands.waypoints").toStdString());
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QVERIFY(hasWarningAtLine(r.diagnostics, 4, "NAV_PAYLOAD_PLACE (94) is flown as a point"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 5, "command 40123"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 7, "does not fly to"));
        QVERIFY(hasWarning(r.diagnostics, "", "km from home"));
        const ImportedPath p = missionItemsToPath(*ws_, r.items);
        // take-off, payload place, the far waypoint, land: the ROI and the unknown command are not flown
        QCOMPARE(p.points.size(), size_t(4));
        QCOMPARE(p.lines[1], 4);
    }

    // #14: an arc waypoint (36, MAVLink's development dialect) and a payload place (94) carry their positions;
    // the arc is named as a development-dialect command ArduPilot may not fly, and neither is "has no position".
    void arcWaypointAndPayloadPlaceHavePositions() {
        QVERIFY(commandHasPosition(mav::NavArcWaypoint) && commandIsDestination(mav::NavArcWaypoint));
        QVERIFY(isDevelopmentCommand(mav::NavArcWaypoint) && !isDevelopmentCommand(mav::NavPayloadPlace));
        QCOMPARE(commandName(36), std::string("NAV_ARC_WAYPOINT (36, development dialect)"));
        const WaypointsRead r = readWaypointsFile(sourcePath("tests/fixtures/interop-cases/arc_and_payload.waypoints").toStdString());
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.items.size(), size_t(5));
        QCOMPARE(r.items[2].command, 36);
        QCOMPARE(r.items[2].latDeg, 12.23345678);
        QCOMPARE(r.items[2].lonDeg, 109.11493456);
        QCOMPARE(r.items[2].altM, 5.5);
        QCOMPARE(r.items[2].param1, 90.0);
        QCOMPARE(r.items[3].command, 94);
        QCOMPARE(r.items[3].latDeg, 12.2335);
        QCOMPARE(r.items[3].lonDeg, 109.1150);
        QCOMPARE(r.items[3].altM, 5.0);
        QVERIFY(hasWarningAtLine(r.diagnostics, 4, "NAV_ARC_WAYPOINT (36, development dialect) is a command of MAVLink's development dialect"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 4, "ArduPilot may not fly it"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 4, "the arc of 90 degrees into it is drawn as a straight leg"));
        QVERIFY(hasWarningAtLine(r.diagnostics, 5, "NAV_PAYLOAD_PLACE (94) is flown as a point"));
        QVERIFY(!hasWarningAtLine(r.diagnostics, 5, "development dialect"));
        QVERIFY(!hasWarning(r.diagnostics, "", "has no position"));
        QVERIFY(!hasWarning(r.diagnostics, "", "do not know it"));
        const ImportedPath p = missionItemsToPath(*ws_, r.items);
        // take-off, the arc's end point, the payload place, land: all four flown, in file order
        QCOMPARE(p.points.size(), size_t(4));
        QCOMPARE(p.lines[1], 4);
        QCOMPARE(p.lines[2], 5);
        for (const auto& n : p.notes) QVERIFY2(n.find("no position") == std::string::npos, n.c_str());
        const Eigen::Vector2d arcEnd = ws_->frame.toLocal({12.23345678, 109.11493456});
        QVERIFY((p.points[1].head<2>() - arcEnd).norm() < 1e-6);
    }

    void rowZeroThatIsNotHome() {
        const WaypointsRead r = readWaypointsFile(sourcePath("tests/fixtures/interop-cases/row0_takeoff.txt").toStdString());
        QVERIFY(r.ok);
        QVERIFY(hasWarning(r.diagnostics, "", "row 0 is NAV_TAKEOFF (22), not a home row"));
        // The exports' own row 0 is a home row: no such warning.
        const auto items = droneMissionItems(*ws_, path_, 0);
        const WaypointsRead own = readWaypointsText(formatWaypoints(items), "own.waypoints");
        QVERIFY(!hasWarning(own.diagnostics, "", "not a home row"));
        QVERIFY(!hasWarning(own.diagnostics, "", "km from home"));
    }

    // Mission Planner's typed reading (MissionFile.cs: int cruiseSpeed, int hoverSpeed, List<double> params in
    // older versions) takes the .plan: integers in the header, no null among the params, a fractional speed
    // only in the DO_CHANGE_SPEED item.
    void planHeaderIsWholeNumbers() {
        WaypointsOptions opt;
        opt.cruiseSpeedMps = 4.5;
        const auto items = droneMissionItems(*ws_, path_, 0, opt);
        PlanExportOptions popt;
        popt.cruiseSpeedMps = 4.5;
        const auto plan = nlohmann::json::parse(qgcPlanText(*ws_, items, 0, popt));
        QVERIFY(plan["mission"]["cruiseSpeed"].is_number_integer());
        QVERIFY(plan["mission"]["hoverSpeed"].is_number_integer());
        bool speedItem = false;
        for (const auto& it : plan["mission"]["items"]) {
            for (const auto& v : it["params"]) QVERIFY(v.is_number());
            if (it["command"] == 178) speedItem = it["params"][1].get<double>() == 4.5;
        }
        QVERIFY(speedItem);
    }

    // Issue 32 item 12: ArduCopter's fence store (AC_PolyFence_loader, StorageManager; docs/interop.md): 4 bytes
    // of header, 2 + 8 a vertex for the polygon, 13 a circle, the end marker; the item count at most storage / 8.
    void fenceCapacityIsArduCoptersStore() {
        const FenceCapacity common;  // a board with 8 to 15 KB of storage
        QCOMPARE(common.storageBytes, 304);
        QCOMPARE(common.maxItems(), 38);
        QCOMPARE(fenceBytes(kBoxFenceVertices, 0), 4 + 34 + 1);
        QCOMPARE(fenceCircleLimit(common, kBoxFenceVertices), size_t(20));
        QVERIFY(fenceBytes(kBoxFenceVertices, 20) <= 304);
        QVERIFY(fenceBytes(kBoxFenceVertices, 21) > 304);
        const FenceCapacity large{560};  // 16 KB or more
        QCOMPARE(large.maxItems(), 70);
        QCOMPARE(fenceCircleLimit(large, kBoxFenceVertices), size_t(40));
        QVERIFY(fenceBytes(kBoxFenceVertices, 40) <= 560 && fenceBytes(kBoxFenceVertices, 41) > 560);
        // The item count binds where circles are small in bytes beside a big store: 1,000 bytes hold 76 circles
        // by bytes but 125 - 4 = 121 items; a polygon too big for the store leaves no room at all.
        QCOMPARE(fenceCircleLimit(FenceCapacity{1000}, kBoxFenceVertices), size_t(73));
        QCOMPARE(fenceCircleLimit(FenceCapacity{40}, kBoxFenceVertices), size_t(0));
        QCOMPARE(fenceCircleLimit(FenceCapacity{304}, 40), size_t(0));
    }

    // More obstacles than the fence holds: exactly the limit kept, the nearest to any path (to the circle's edge),
    // how many were left out and how far the nearest of those is.
    void fenceKeepsTheNearestCircles() {
        Workspace ws = *ws_;
        ws.obstacles.clear();
        // Two paths: a straight line along y = 0 and a short one far off along y = 200.
        const std::vector<std::vector<Eigen::Vector2d>> paths = {{{0, 0}, {50, 0}, {100, 0}}, {{0, 200}, {10, 200}}};
        // 50 obstacles at known edge distances (0.5, 1.0 .. 25 m), their radii 0.3 .. 1.2 m, in a shuffled order,
        // on either side of the first path, plus one beside the second path 0.75 m from it.
        std::vector<double> edge;
        for (int k = 0; k < 50; ++k) edge.push_back(0.5 * (k + 1));
        std::vector<int> order(50);
        std::iota(order.begin(), order.end(), 0);
        for (int k = 0; k < 50; ++k) std::swap(order[size_t(k)], order[size_t((k * 37 + 11) % 50)]);
        for (int i : order) {
            Obstacle o;
            o.radiusM = 0.3 + 0.3 * (i % 4);
            const double side = (i % 2) ? 1.0 : -1.0;
            o.centerM = Eigen::Vector2d(2.0 * i + 1.0, side * (edge[size_t(i)] + o.radiusM));
            o.name = "at " + std::to_string(edge[size_t(i)]);
            ws.obstacles.push_back(o);
        }
        Obstacle far;
        far.radiusM = 0.5;
        far.centerM = Eigen::Vector2d(5, 200 + 0.75 + 0.5);
        far.name = "beside the second path";
        ws.obstacles.push_back(far);
        // One the path crosses: nearest of all (0), and one past the first path's end, 3 m from its end point.
        Obstacle crossed;
        crossed.radiusM = 1.0;
        crossed.centerM = Eigen::Vector2d(60, 0.2);
        crossed.name = "crossed";
        ws.obstacles.push_back(crossed);
        Obstacle beyond;
        beyond.radiusM = 1.0;
        beyond.centerM = Eigen::Vector2d(104, 0);
        beyond.name = "beyond the end";
        ws.obstacles.push_back(beyond);

        const FenceSelection s = selectFenceCircles(ws, paths, 20);
        QCOMPARE(s.kept.size(), size_t(20));
        QCOMPARE(s.keptDistanceM.size(), size_t(20));
        QCOMPARE(s.obstacles, size_t(53));
        QCOMPARE(s.leftOut, size_t(33));
        QVERIFY(std::is_sorted(s.kept.begin(), s.kept.end()));
        // The nearest 20 edges: the crossed one (0), 0.5 .. 8.5 m from the first path (17 of them), the one
        // beside the second path (0.75) and the one beyond the end (3 m): 9.0 m is the nearest left out.
        std::vector<double> expect = {0.0, 0.75, 3.0};
        for (int k = 0; k < 17; ++k) expect.push_back(edge[size_t(k)]);
        std::vector<double> got = s.keptDistanceM;
        std::sort(got.begin(), got.end());
        std::sort(expect.begin(), expect.end());
        for (size_t k = 0; k < 20; ++k) QVERIFY2(std::abs(got[k] - expect[k]) < 1e-9, qPrintable(QString("%1: %2 vs %3").arg(k).arg(got[k]).arg(expect[k])));
        for (const char* name : {"crossed", "beside the second path", "beyond the end"}) {
            bool kept = false;
            for (size_t k : s.kept) kept = kept || ws.obstacles[k].name == name;
            QVERIFY2(kept, name);
        }
        QVERIFY(std::abs(s.nearestLeftOutM - 9.0) < 1e-9);
        QCOMPARE(ws.obstacles[s.nearestLeftOut].name, std::string("at ") + std::to_string(9.0));
        QCOMPARE(fenceLeftOutNote(s), std::string("33 of 53 exclusion circles left out; the nearest is 9.00 m from any drone's path"));
        // The .plan holds exactly the box and those circles, at their own centres and radii.
        PlanExportOptions popt;
        popt.exclusionCircles = s.kept;
        const auto items = droneMissionItems(ws, path_, 0);
        const std::string text = qgcPlanText(ws, items, 0, popt);
        const PlanRead back = readQgcPlanText(text, "fence.plan");
        QVERIFY2(back.ok, back.diagnostics.toString().c_str());
        QCOMPARE(back.fencePolygons, 1);
        QCOMPARE(back.fenceCircles, 20);
        const auto plan = nlohmann::json::parse(text);
        for (size_t i = 0; i < s.kept.size(); ++i) {
            const auto& c = plan["geoFence"]["circles"][i];
            const GeoPoint g = ws.frame.toGeo(ws.obstacles[s.kept[i]].centerM);
            QVERIFY(std::abs(c["circle"]["center"][0].get<double>() - g.latDeg) < 1e-8);
            QVERIFY(std::abs(c["circle"]["center"][1].get<double>() - g.lonDeg) < 1e-8);
            QCOMPARE(c["circle"]["radius"].get<double>(), ws.obstacles[s.kept[i]].radiusM);
            QCOMPARE(c["inclusion"].get<bool>(), false);
        }
        // A flown track counts as a path: one that swings out to an obstacle 20 m off keeps it.
        auto swung = paths;
        swung.push_back({{80, 0}, {80, -20.0}});
        const FenceSelection t = selectFenceCircles(ws, swung, 20);
        QCOMPARE(t.kept.size(), size_t(20));
        bool near = false;
        for (size_t k : t.kept) near = near || (std::abs(ws.obstacles[k].centerM.x() - 80) < 3 && ws.obstacles[k].centerM.y() < 0);
        QVERIFY(near);
    }

    // A scene the fence holds whole: every obstacle kept in its order, nothing said.
    void fenceKeepsASmallSceneWhole() {
        const auto paths = fencePaths(*ws_, path_, {});
        QCOMPARE(paths.size(), ws_->drones.size());
        QCOMPARE(paths[0].size(), path_.drones[0].size() + 2);
        const FenceSelection s = selectFenceCircles(*ws_, paths, fenceCircleLimit(FenceCapacity{}, kBoxFenceVertices));
        QCOMPARE(s.kept.size(), ws_->obstacles.size());
        for (size_t k = 0; k < s.kept.size(); ++k) QCOMPARE(s.kept[k], k);
        QVERIFY(s.all());
        QCOMPARE(s.leftOut, size_t(0));
        QVERIFY(std::isnan(s.nearestLeftOutM));
        QVERIFY(fenceLeftOutNote(s).empty());
        // The .plan with that selection is the .plan with every obstacle, byte for byte.
        PlanExportOptions popt;
        popt.exclusionCircles = s.kept;
        const auto items = droneMissionItems(*ws_, path_, 1);
        QCOMPARE(qgcPlanText(*ws_, items, 1, popt), qgcPlanText(*ws_, items, 1));
        KmlOptions kopt;
        kopt.drawn = s;
        kopt.fence = s.kept;
        QCOMPARE(kmlText(*ws_, path_, "small", kopt), kmlText(*ws_, path_, "small"));
    }

    // The 20,000-tree block (docs/performance.md): a .plan per drone held to what the store takes, a KML of a
    // thousand trees. Before, every tree was a circle: 6.4 MB a .plan and a 28 MB KML.
    void theBlocksExportFitsTheAutopilot() {
        Diagnostics d;
        const auto ws = buildWorkspace(makeOrchardBlockMission(20000, 1), d);
        QVERIFY2(ws, d.toString().c_str());
        QCOMPARE(ws->obstacles.size(), size_t(20000));
        // A path from the take-off to the landing through the block (it may cross trees: only the files' sizes are asked).
        PathProblem problem(ws, 3);
        std::vector<Eigen::Vector3d> w;
        for (int k = 1; k <= 3; ++k) {
            const Eigen::Vector2d p = ws->takeoffM + (ws->landingM - ws->takeoffM) * (k / 4.0);
            w.emplace_back(p.x(), p.y(), ws->terrain->heightM(p.x(), p.y()) + ws->cruiseHeightAboveGroundM());
        }
        FormationPath path;
        problem.decode(problem.encode(w).data(), path);
        const auto paths = fencePaths(*ws, path, {});
        const FenceSelection fence = selectFenceCircles(*ws, paths, fenceCircleLimit(FenceCapacity{}, kBoxFenceVertices));
        QCOMPARE(fence.kept.size(), size_t(20));
        QCOMPARE(fence.leftOut, size_t(19980));
        QVERIFY(std::isfinite(fence.nearestLeftOutM));
        for (double dk : fence.keptDistanceM) QVERIFY(dk <= fence.nearestLeftOutM);
        size_t planBytes = 0;
        for (size_t i = 0; i < ws->drones.size(); ++i) {
            PlanExportOptions popt;
            popt.exclusionCircles = fence.kept;
            const std::string text = qgcPlanText(*ws, droneMissionItems(*ws, path, i), i, popt);
            const PlanRead back = readQgcPlanText(text, "block.plan");
            QVERIFY2(back.ok, back.diagnostics.toString().c_str());
            QCOMPARE(back.fenceCircles, 20);
            planBytes = std::max(planBytes, text.size());
        }
        QVERIFY2(planBytes < 32 * 1024, qPrintable(QString::number(planBytes)));
        const FenceSelection drawn = selectFenceCircles(*ws, paths, kKmlObstacleLimit);
        KmlOptions kopt;
        kopt.drawn = drawn;
        kopt.fence = fence.kept;
        const std::string kml = kmlText(*ws, path, "block", kopt);
        QVERIFY2(kml.size() < 2 * 1024 * 1024, qPrintable(QString::number(kml.size())));
        int placemarks = 0;
        for (size_t at = kml.find("<Placemark>"); at != std::string::npos; at = kml.find("<Placemark>", at + 1)) ++placemarks;
        QCOMPARE(placemarks, int(ws->drones.size() + 2 + kKmlObstacleLimit));
        QVERIFY(kml.find("Obstacles in the geofence") != std::string::npos);
        QVERIFY(kml.find("19000 of 20000 obstacles left out") != std::string::npos);
        // Every circle kept by the fence is drawn: the fence's nearest are among the drawing's nearest.
        for (size_t k : fence.kept) QVERIFY(std::binary_search(drawn.kept.begin(), drawn.kept.end(), k));
    }

    // An export's .plan fence and plan.kml's obstacles come from one ranking of the obstacles (PlanFolder's
    // exportFence; once two passes, each with its own segment tree): each selection is what a ranking of its own
    // depth gives, and what measuring every obstacle and sorting gives.
    void oneRankingGivesTheFenceAndTheKml() {
        Diagnostics d;
        const auto ws = buildWorkspace(makeOrchardBlockMission(3000, 2), d);
        QVERIFY2(ws, d.toString().c_str());
        FormationPath path;
        PathProblem problem(ws, 3);
        std::vector<Eigen::Vector3d> w;
        for (int k = 1; k <= 3; ++k) {
            const Eigen::Vector2d p = ws->takeoffM + (ws->landingM - ws->takeoffM) * (k / 4.0) + Eigen::Vector2d(0, k == 2 ? 7.0 : 0.0);
            w.emplace_back(p.x(), p.y(), ws->terrain->heightM(p.x(), p.y()) + ws->cruiseHeightAboveGroundM());
        }
        problem.decode(problem.encode(w).data(), path);
        const auto paths = fencePaths(*ws, path, {});
        const size_t fenceLimit = fenceCircleLimit(FenceCapacity{}, kBoxFenceVertices);
        const FenceRanking ranking = rankFenceCircles(*ws, paths, kKmlObstacleLimit + 1);
        QCOMPARE(ranking.nearest.size(), kKmlObstacleLimit + 1);
        // Every obstacle measured, sorted by (edge distance, index): the ranking is its head.
        std::vector<std::pair<double, size_t>> all;
        for (size_t k = 0; k < ws->obstacles.size(); ++k) {
            double best = std::numeric_limits<double>::infinity();
            for (const auto& p : paths)
                for (size_t j = 1; j < p.size(); ++j) best = std::min(best, pointSegmentDistance(ws->obstacles[k].centerM, p[j - 1], p[j]));
            all.emplace_back(best - ws->obstacles[k].radiusM, k);
        }
        std::sort(all.begin(), all.end());
        for (size_t i = 0; i < ranking.nearest.size(); ++i) QCOMPARE(ranking.nearest[i], all[i]);
        for (const size_t limit : {fenceLimit, kKmlObstacleLimit}) {
            const FenceSelection shared = selectFenceCircles(ranking, limit);
            const FenceSelection own = selectFenceCircles(*ws, paths, limit);  // a ranking as deep as it needs
            QCOMPARE(shared.kept, own.kept);
            QCOMPARE(shared.keptDistanceM, own.keptDistanceM);
            QCOMPARE(shared.nearestLeftOut, own.nearestLeftOut);
            QCOMPARE(shared.nearestLeftOutM, own.nearestLeftOutM);
            QCOMPARE(shared.leftOut, ws->obstacles.size() - limit);
            QCOMPARE(shared.nearestLeftOut, all[limit].second);
            std::vector<size_t> head;
            for (size_t i = 0; i < limit; ++i) head.push_back(all[i].second);
            std::sort(head.begin(), head.end());
            QCOMPARE(shared.kept, head);
        }
        // Fewer obstacles than the kml draws: every one of them ranked, the fence's the head.
        Workspace few = *ws;
        few.obstacles.resize(300);
        const FenceRanking small = rankFenceCircles(few, paths, kKmlObstacleLimit + 1);
        QCOMPARE(small.nearest.size(), size_t(300));
        QVERIFY(selectFenceCircles(small, kKmlObstacleLimit).all());
        QCOMPARE(selectFenceCircles(small, fenceLimit).kept, selectFenceCircles(few, paths, fenceLimit).kept);
        // No path: the first ones, as before.
        const FenceRanking none = rankFenceCircles(*ws, {}, kKmlObstacleLimit + 1);
        QVERIFY(none.noPath);
        const FenceSelection first = selectFenceCircles(none, fenceLimit);
        QCOMPARE(first.kept.size(), fenceLimit);
        QCOMPARE(first.kept.back(), fenceLimit - 1);
        QVERIFY(std::isnan(first.nearestLeftOutM));
    }

    void kmlHasEveryDroneInThreeDimensions() {
        const std::string k = kmlText(*ws_, path_, "small & test");
        QVERIFY(k.rfind("<?xml", 0) == 0);
        QVERIFY(k.find("small &amp; test") != std::string::npos);
        int placemarks = 0;
        for (size_t at = k.find("<Placemark>"); at != std::string::npos; at = k.find("<Placemark>", at + 1)) ++placemarks;
        QCOMPARE(placemarks, int(ws_->drones.size() + 2 + ws_->obstacles.size()));
        QVERIFY(k.find("<altitudeMode>absolute</altitudeMode>") != std::string::npos);
        QCOMPARE(k.find("<Placemark>"), k.find("<Placemark><name>UAV1</name>"));
    }
};

QTEST_APPLESS_MAIN(TestInterop)
#include "tst_interop.moc"
