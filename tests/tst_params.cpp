// The vehicle's parameters: an operator's saved parameter list (Mission Planner's .param, QGroundControl's
// .params) read and applied to the flight model, bad files refused naming the line, and the plan's own
// vehicle.param written so that every reader takes it and reading it back gives the same values.
#include "TestPaths.h"

#include "interop/ParamFile.h"
#include "mission/MissionJson.h"
#include "mission/VehicleParams.h"

#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>

using namespace fp;

namespace {
std::string fixture(const char* name) { return sourcePath(QString("tests/fixtures/params/") + name).toStdString(); }
bool given(const VehicleParams& p, const char* name) { return std::find(p.fromFile.begin(), p.fromFile.end(), name) != p.fromFile.end(); }
} // namespace

class TestParams : public QObject {
    Q_OBJECT
private slots:
    // Mission Planner's full list: the model's parameters taken in SI units (cm/s to m/s), the others ignored.
    void missionPlannersListIsRead() {
        const ParamFileRead f = readParamFile(fixture("copter45.param"));
        QVERIFY2(f.ok, f.diagnostics.toString().c_str());
        QCOMPARE(f.values.at("WPNAV_SPEED"), 800.0);
        QCOMPARE(f.lines.at("WPNAV_SPEED"), 20);
        VehicleParams p;
        Diagnostics d;
        QVERIFY2(applyParamFile(f, "copter45.param", p, d), d.toString().c_str());
        QCOMPARE(p.wpnavSpeedMps, 8.0);
        QCOMPARE(p.wpnavJerkMps3, 2.0);
        QCOMPARE(p.wpnavRadiusM, 1.5);
        QCOMPARE(p.landAltLowM, 10.0);
        QCOMPARE(p.atcAccelRMaxDegS2, 1100.0);
        QCOMPARE(p.fromFile.size(), vehicleParamTable().size());  // a 4.5 list has every one the model uses
        // The jerk and snap follow: WPNAV_JERK 2 doubles the jerk; the snap keeps the ramp at twice ATC_INPUT_TC.
        QCOMPARE(scurveJerkMps3(p), 2.0);
        QVERIFY(std::abs(2.0 * M_PI / (2.0 * scurveSnapMps4(p)) - 0.3) < 1e-12);
    }

    // QGroundControl's rows (vehicle, component, name, value, type); a 4.3 list has no WPNAV_ACCEL_C: not given.
    void qgroundcontrolsListIsRead() {
        const ParamFileRead f = readParamFile(fixture("qgc-copter43.params"));
        QVERIFY2(f.ok, f.diagnostics.toString().c_str());
        VehicleParams p;
        Diagnostics d;
        QVERIFY(applyParamFile(f, "qgc-copter43.params", p, d));
        QCOMPARE(p.wpnavSpeedMps, 5.0);
        QVERIFY(given(p, "WPNAV_SPEED"));
        QVERIFY(!given(p, "WPNAV_ACCEL_C"));
        QCOMPARE(p.wpnavAccelCMps2, VehicleParams{}.wpnavAccelCMps2);
    }

    void badFilesAreRefusedNamingTheLine_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("says");
        QTest::addColumn<int>("line");
        QTest::newRow("a value not a number") << "bad_value.param" << "WPNAV_JERK's value \"fast\" is not a number" << 2;
        QTest::newRow("a value out of range") << "out_of_range.param" << "WPNAV_SPEED is 5000; ArduCopter takes 10 to 2000" << 1;
        QTest::newRow("no parameters") << "no_parameters.param" << "holds no parameters" << 0;
        QTest::newRow("not a parameter line") << "not_a_parameter.param" << "is not NAME,VALUE" << 2;
        QTest::newRow("no such file") << "missing.param" << "no such file" << 0;
    }
    void badFilesAreRefusedNamingTheLine() {
        QFETCH(QString, file);
        QFETCH(QString, says);
        QFETCH(int, line);
        const std::string path = fixture(file.toUtf8().constData());
        const ParamFileRead f = readParamFile(path);
        VehicleParams p;
        const VehicleParams before = p;
        Diagnostics d = f.diagnostics;
        QVERIFY(!applyParamFile(f, path, p, d));
        const QString text = QString::fromStdString(d.toString());
        QVERIFY2(text.contains(says), qPrintable(text));
        QVERIFY2(text.contains(file), qPrintable(text));
        bool atLine = line == 0;
        for (const auto& item : d.items) atLine = atLine || item.line == line;
        QVERIFY2(atLine, qPrintable(text));
        // A refused value changes nothing.
        QCOMPARE(p.wpnavSpeedMps, before.wpnavSpeedMps);
    }

    // The plan's vehicle.param: '#' header lines and NAME,VALUE rows only (Mission Planner's reader takes exactly
    // two fields a row), in ArduPilot's units; read back it gives the same parameters, all of them.
    void thePlansParameterFileReadsBack() {
        VehicleParams p;
        p.wpnavJerkMps3 = 2.5;
        p.atcInputTcS = 0.1;
        p.fromFile = {"WPNAV_JERK"};
        const std::string text = paramFileText(p, "made for a test\nsecond line");
        QVERIFY(text.rfind("# made for a test\n# second line\n", 0) == 0);
        for (const auto& line : QString::fromStdString(text).split('\n', Qt::SkipEmptyParts))
            QVERIFY2(line.startsWith('#') || line.split(',').size() == 2, qPrintable(line));
        QVERIFY(text.find("WPNAV_SPEED,1000\n") != std::string::npos);
        QVERIFY(text.find("WPNAV_JERK,2.5\n") != std::string::npos);
        QVERIFY(text.find("ATC_INPUT_TC,0.1\n") != std::string::npos);
        QVERIFY(text.find(kFlightModelFirmware) != std::string::npos);
        const ParamFileRead back = readParamFileText(text, "vehicle.param");
        QVERIFY2(back.ok, back.diagnostics.toString().c_str());
        VehicleParams q;
        Diagnostics d;
        QVERIFY(applyParamFile(back, "vehicle.param", q, d));
        for (const auto& info : vehicleParamTable()) QCOMPARE(q.*info.member, p.*info.member);
    }

    // In a mission file: flight.vehicle_params in ArduPilot's names and units; the older SI keys still read.
    void theMissionKeepsTheVehiclesParameters() {
        Mission m;
        m.flight.vehicle.wpnavJerkMps3 = 2.0;
        m.flight.vehicle.fromFile = {"WPNAV_JERK", "WPNAV_SPEED"};
        const std::string text = missionToJsonText(m);
        QVERIFY2(text.find("\"vehicle_params\"") != std::string::npos, text.c_str());
        QVERIFY(text.find("\"WPNAV_JERK\": 2") != std::string::npos);
        QVERIFY(text.find("\"WPNAV_SPEED\": 1000") != std::string::npos);  // given by a file: kept though the default
        QVERIFY(text.find("\"PSC_JERK_Z\"") == std::string::npos);         // a default nobody gave: not written
        const MissionLoad l = loadMissionText(text, "m.json", "");
        QCOMPARE(l.mission.flight.vehicle.wpnavJerkMps3, 2.0);
        QVERIFY(given(l.mission.flight.vehicle, "WPNAV_SPEED"));
        QFile sample(sourcePath("maps/orchard.mission.json"));
        QVERIFY(sample.open(QIODevice::ReadOnly));
        nlohmann::json j = nlohmann::json::parse(sample.readAll().toStdString());
        j["flight"] = {{"max_speed_mps", 6}, {"waypoint_radius_m", 1}};
        const MissionLoad old = loadMissionText(j.dump(), "old.json", sourcePath("maps").toStdString());
        QVERIFY2(old.ok, old.errorString().c_str());
        QCOMPARE(old.mission.flight.vehicle.wpnavSpeedMps, 6.0);
        QCOMPARE(old.mission.flight.vehicle.wpnavRadiusM, 1.0);
        QVERIFY(old.mission.flight.vehicle.fromFile.empty());
    }

    // Values the mission gives are the mission's: not a vehicle's file that lacks the rest. Saved and read again,
    // an older mission's SI keys (written back as vehicle_params) stay so, and a loaded file stays a file, its
    // name and the names it gave kept, so the verdict is the same after a save and a reopen.
    void aSaveAndReopenKeepsWhereTheValuesCameFrom() {
        QFile sample(sourcePath("maps/orchard.mission.json"));
        QVERIFY(sample.open(QIODevice::ReadOnly));
        nlohmann::json j = nlohmann::json::parse(sample.readAll().toStdString());
        j["flight"] = {{"max_speed_mps", 8}};
        const MissionLoad old = loadMissionText(j.dump(), "old.json", sourcePath("maps").toStdString());
        QVERIFY2(old.ok, old.errorString().c_str());
        const std::string saved = missionToJsonText(old.mission);
        QVERIFY2(saved.find("\"WPNAV_SPEED\": 800") != std::string::npos, saved.c_str());
        QVERIFY(saved.find("vehicle_params_file") == std::string::npos);
        const MissionLoad reopened = loadMissionText(saved, "old.json", sourcePath("maps").toStdString());
        QVERIFY2(reopened.ok, reopened.errorString().c_str());
        QCOMPARE(reopened.mission.flight.vehicle.wpnavSpeedMps, 8.0);
        QVERIFY(reopened.mission.flight.vehicle.fromFile.empty());

        Mission m = old.mission;
        Diagnostics d;
        QVERIFY(applyParamFile(readParamFile(fixture("copter45.param")), fixture("copter45.param"), m.flight.vehicle, d));
        QCOMPARE(m.flight.vehicle.fromFileName, std::string("copter45.param"));
        const MissionLoad again = loadMissionText(missionToJsonText(m), "m.json", sourcePath("maps").toStdString());
        QVERIFY2(again.ok, again.errorString().c_str());
        QCOMPARE(again.mission.flight.vehicle.fromFileName, std::string("copter45.param"));
        auto sorted = [](std::vector<std::string> v) { std::sort(v.begin(), v.end()); return v; };
        QCOMPARE(sorted(again.mission.flight.vehicle.fromFile), sorted(m.flight.vehicle.fromFile));
    }
};

QTEST_GUILESS_MAIN(TestParams)
#include "tst_params.moc"
