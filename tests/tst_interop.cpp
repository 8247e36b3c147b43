#include "HandPath.h"

#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/MissionImport.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"
#include "mission/MissionJson.h"
#include "plan/PathCodec.h"

#include <QtTest>
#include <nlohmann/json.hpp>
#include <cmath>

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
