// The app's side of issue 29 (points 5 and 7): the vehicle's parameters taken from an operator's .param file
// (Mission > Vehicle parameters: one undoable edit, the plan made again for them, the same files as the command
// line's --vehicle-params; a bad file named by file and line, the mission untouched). Offscreen; every run is
// bounded by its iterations and every wait by an event (the spies' timeouts are only a safety net).
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "ExportDialog.h"
#include "FlightPreview.h"
#include "MainWindow.h"
#include "MapView.h"
#include "MissionDocument.h"
#include "PlanController.h"
#include "VehicleParamsDialog.h"

#include "interop/WaypointsFile.h"
#include "mission/MissionJson.h"
#include "plan/Planner.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimeEdit>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

using namespace fp;

namespace {

QByteArray readAll(const QString& p) {
    QFile f(p);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
}

QString write(const QString& path, const QByteArray& text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write(text);
    return path;
}

// A vehicle's full parameter list as Mission Planner saves it (Config > Full Parameter List > Save to file): a
// note, parameters the flight model does not use, and every one it does, the drones' own speed and time constant.
QByteArray droneParamFile() {
    QByteArray t = "#NOTE: 01/05/2024 10:00:00 Frame : QUAD\nSYSID_THISMAV,1\n";
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        double v = VehicleParams{}.*info.member / info.fileToSi;
        if (QByteArray(info.name) == "WPNAV_SPEED") v = 500;
        if (QByteArray(info.name) == "ATC_INPUT_TC") v = 0.1;
        t += QByteArray(info.name) + "," + QByteArray::number(v, 'g', 7) + "\n";
    }
    return t + "SERIAL0_BAUD,115\n";
}

int rowOf(QTableWidget* t, const char* name) {
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, VehicleParamsDialog::Name)->text() == QLatin1String(name)) return r;
    return -1;
}
QString cell(QTableWidget* t, const char* name, int column) {
    const int r = rowOf(t, name);
    return r < 0 ? QString("(no row %1)").arg(name) : t->item(r, column)->text();
}

bool planIn(MainWindow& w) {
    QSignalSpy done(w.planner(), &PlanController::finished);
    w.planAction()->trigger();
    return done.wait(60000) && w.currentPlan();
}

// Row 3 of a .waypoints file (home 0, TAKEOFF 1, the slot 2, the start's NAV_DELAY 3), split at the tabs.
QStringList row3(const QString& waypointsText) {
    const QStringList lines = waypointsText.split('\n');
    return lines.size() > 4 ? lines[4].split('\t') : QStringList();
}

// A track standing still at p from t0 to t1 (the pure worst-moment cases).
FlownTrack still(const char* name, Eigen::Vector3d p, double t0 = 0.0, double t1 = 10.0) {
    FlownTrack f;
    f.name = name;
    f.startS = t0;
    f.dtS = 0.5;
    f.groundM = p;
    for (double t = t0; t <= t1 + 1e-9; t += f.dtS) f.positionsM.push_back(p);
    return f;
}

} // namespace

class TestGuiFlight : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("FormationPlannerTest");
        QCoreApplication::setApplicationName("tst_gui_flight");
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY2(requestedLocaleProblem().isEmpty(), qPrintable(requestedLocaleProblem()));
    }

    void everyParameterHasItsArduPilotUnit() {
        // The table's unit column is split out of the core's one-line meanings: a wording that no longer splits
        // would show an empty or wrong unit.
        const QStringList units = {"cm/s", "cm/s/s", "m/s/s/s", "cm", "s", "cdeg/s/s", "deg/s"};
        QCOMPARE(int(vehicleParamTable().size()), 19);
        for (const VehicleParamInfo& info : vehicleParamTable()) {
            const VehicleParamText t = vehicleParamText(info);
            QVERIFY2(units.contains(t.unit), info.name);
            QVERIFY2(!t.what.isEmpty() && !t.what.contains(','), info.name);
        }
        QCOMPARE(vehicleParamText(*findVehicleParam("WPNAV_ACCEL_C")).note, QString("0: 2 x WPNAV_ACCEL"));
        QCOMPARE(vehicleParamText(*findVehicleParam("WPNAV_SPEED")).unit, QString("cm/s"));
    }

    void aParamFileIsOneUndoableEditAndThePlanIsMadeForIt() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(planIn(w));
        QVERIFY(w.exportAction()->isEnabled());
        QTemporaryDir dir;
        const QString file = write(dir.filePath("drone.param"), droneParamFile());
        VehicleParamsDialog* d = w.openVehicleParamsDialog();
        QVERIFY(d && d->isVisible());
        QCOMPARE(w.openVehicleParamsDialog(), d);  // one at a time
        QTableWidget* t = d->table();
        QCOMPARE(t->rowCount(), int(vehicleParamTable().size()));
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Value), QString("1000"));
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Source), QString("ArduCopter's default"));
        QVERIFY(!d->defaultsButton()->isEnabled());  // nothing to go back from

        QUndoStack* undo = w.document()->undoStack();
        const int steps = undo->count();
        QVERIFY2(d->loadFile(file), qPrintable(d->message()));
        QCOMPARE(undo->count(), steps + 1);
        QVERIFY2(undo->undoText().contains("drone.param"), qPrintable(undo->undoText()));
        const VehicleParams& v = w.document()->mission().flight.vehicle;
        QCOMPARE(v.wpnavSpeedMps, 5.0);
        QCOMPARE(v.atcInputTcS, 0.1);
        QCOMPARE(v.fromFile.size(), vehicleParamTable().size());
        // An edit of the mission like any other: the plan no longer applies.
        QVERIFY(!w.exportAction()->isEnabled());
        QVERIFY(!w.currentPlan());
        QVERIFY2(w.resultsText().contains("NO CURRENT PLAN"), qPrintable(w.resultsText()));
        // The table: ArduPilot's name, its value in ArduPilot's unit (the user's decimal mark), the unit, the source.
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Value), QString("500"));
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Unit), QString("cm/s"));
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Source), QString("vehicle's file"));
        QCOMPARE(cell(t, "ATC_INPUT_TC", VehicleParamsDialog::Value), QLocale().toString(0.1));
        QCOMPARE(cell(t, "ATC_INPUT_TC", VehicleParamsDialog::Unit), QString("s"));
        QVERIFY2(d->message().startsWith("Loaded 19 of the plan's 19 parameters from drone.param"), qPrintable(d->message()));
        QVERIFY2(d->message().contains("its 2 other parameters"), qPrintable(d->message()));
        QVERIFY2(d->message().contains("Plan again (Ctrl+P)"), qPrintable(d->message()));  // a control the app shows
        QVERIFY(!d->messageIsError());
        QVERIFY2(d->summary().contains("19 from the vehicle's file"), qPrintable(d->summary()));
        auto* source = w.findChild<QLabel*>("vehicleParamsSource");  // Mission settings says where they come from
        QVERIFY(source);
        QCOMPARE(source->text(), QString("19 from the vehicle's file"));
        // The same file again changes nothing and records no step.
        QVERIFY(d->loadFile(file));
        QCOMPARE(undo->count(), steps + 1);
        QVERIFY2(d->message().contains("nothing changed"), qPrintable(d->message()));

        // Undo and redo, from the window: the table follows.
        undo->undo();
        QCOMPARE(w.document()->mission().flight.vehicle.wpnavSpeedMps, 10.0);
        QVERIFY(w.document()->mission().flight.vehicle.fromFile.empty());
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Value), QString("1000"));
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Source), QString("ArduCopter's default"));
        QCOMPARE(source->text(), QString("ArduCopter's defaults"));
        undo->redo();
        QCOMPARE(w.document()->mission().flight.vehicle.wpnavSpeedMps, 5.0);
        QCOMPARE(cell(t, "WPNAV_SPEED", VehicleParamsDialog::Source), QString("vehicle's file"));

        // Planned again, the export is made for the vehicle's values: the command line's plan with the same file
        // writes the same files byte for byte.
        QVERIFY(planIn(w));
        QTemporaryDir app, cli;
        QVERIFY2(w.exportPlanTo(app.path(), w.currentPlan()->status != PlanStatus::ReadyToFly, noonStart()), qPrintable(w.lastError()));
        const QString param = QString::fromUtf8(readAll(app.filePath("vehicle.param")));
        QVERIFY2(param.contains("\nWPNAV_SPEED,500\n") && param.contains("\nATC_INPUT_TC,0.1\n"), qPrintable(param));
        QVERIFY2(param.contains("# WPNAV_SPEED: waypoint horizontal speed, cm/s (from the vehicle's file)"), qPrintable(param));
        QProcess p;
        QStringList args = {"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", cli.path(), "--quiet",
                            "--start-utc", "12:00:00", "--vehicle-params", file};
        if (w.currentPlan()->status != PlanStatus::ReadyToFly) args << "--allow-out-of-band";
        p.start(QStringLiteral(FP_CLI), args);
        QVERIFY(p.waitForFinished(120000));
        for (const char* f : {"UAV1.waypoints", "UAV2.waypoints", "UAV3.waypoints", "vehicle.param"}) {
            QVERIFY2(!readAll(app.filePath(f)).isEmpty(), f);
            QVERIFY2(readAll(app.filePath(f)) == readAll(cli.filePath(f)), f);
        }

        // Back to ArduCopter's defaults: one step, the plan invalidated again, the button then disabled.
        QVERIFY(w.exportAction()->isEnabled());
        d->defaultsButton()->click();
        QCOMPARE(undo->count(), steps + 2);
        QCOMPARE(missionToJsonText(w.document()->mission()).find("vehicle_params"), std::string::npos);
        QVERIFY(w.document()->mission().flight.vehicle.fromFile.empty());
        QCOMPARE(w.document()->mission().flight.vehicle.wpnavSpeedMps, VehicleParams{}.wpnavSpeedMps);
        QCOMPARE(w.document()->mission().flight.vehicle.atcInputTcS, VehicleParams{}.atcInputTcS);
        QVERIFY(!w.exportAction()->isEnabled());
        QVERIFY(!d->defaultsButton()->isEnabled());
        QCOMPARE(cell(t, "ATC_INPUT_TC", VehicleParamsDialog::Source), QString("ArduCopter's default"));
    }

    void aBadParamFileIsNamedByFileAndLineAndTheMissionStaysAsItWas() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QTemporaryDir dir;
        VehicleParamsDialog* d = w.openVehicleParamsDialog();
        // A good file first: a bad one after it must not undo it either.
        QVERIFY(d->loadFile(write(dir.filePath("good.param"), "WPNAV_SPEED,700\n")));
        const std::string before = missionToJsonText(w.document()->mission());
        const int steps = w.document()->undoStack()->count();
        auto* shown = d->findChild<QLabel*>("vehicleParamsMessage");
        QVERIFY(shown);
        struct Case {
            const char* file;
            QByteArray text;
            const char* says;  // where the message points
            const char* what;
        };
        const Case cases[] = {
            {"range.param", "# saved\nWPNAV_SPEED,500\nWPNAV_ACCEL,9999\n", "range.param:3:", "WPNAV_ACCEL is 9999; ArduCopter takes 50 to 500"},
            {"word.param", "WPNAV_SPEED,500\nWPNAV_JERK,fast\n", "word.param:2:", "WPNAV_JERK's value \"fast\" is not a number"},
            {"shape.param", "WPNAV_SPEED,500\n\nnot a parameter line\n", "shape.param:3:", "is not NAME,VALUE"},
        };
        for (const Case& c : cases) {
            const QString path = write(dir.filePath(c.file), c.text);
            QVERIFY2(!d->loadFile(path), c.file);
            QVERIFY2(d->messageIsError(), c.file);
            QVERIFY2(d->message().contains(c.says), qPrintable(d->message()));
            QVERIFY2(d->message().contains(c.what), qPrintable(d->message()));
            QVERIFY2(d->message().contains(QString("%1 was not loaded; the mission is unchanged").arg(c.file)), qPrintable(d->message()));
            QVERIFY(shown->isVisible());
            QCOMPARE(shown->text(), d->message());
            QCOMPARE(missionToJsonText(w.document()->mission()), before);
            QCOMPARE(w.document()->undoStack()->count(), steps);
        }
        QVERIFY(!d->loadFile(dir.filePath("missing.param")));
        QVERIFY2(d->message().contains("missing.param"), qPrintable(d->message()));
        QCOMPARE(missionToJsonText(w.document()->mission()), before);
        QCOMPARE(w.document()->mission().flight.vehicle.wpnavSpeedMps, 7.0);
    }

    void aPartialFileIsReplacedByTheNextAndNamedInTheVerdict() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QTemporaryDir dir;
        VehicleParamsDialog* d = w.openVehicleParamsDialog();
        QVERIFY(d->loadFile(write(dir.filePath("speed.param"), "WPNAV_SPEED,600\n")));
        QVERIFY2(d->message().contains("Loaded 1 of the plan's 19 parameters from speed.param."), qPrintable(d->message()));
        QVERIFY2(d->message().contains("It lacks WPNAV_SPEED_UP, ") && d->message().contains("TKOFF_SLEW_TIME:"), qPrintable(d->message()));
        QVERIFY2(d->message().contains("Load .param file..."), qPrintable(d->message()));  // the button's own words
        QVERIFY(d->loadButton()->text() == "Load .param file...");
        // What the dialog says of the verdict holds: the plan is not ready to fly, and says which it lacks.
        QVERIFY(planIn(w));
        QVERIFY2(w.resultsText().contains("NOT READY TO FLY"), qPrintable(w.resultsText()));
        QVERIFY2(w.resultsText().contains("parameter file lacks WPNAV_SPEED_UP"), qPrintable(w.resultsText()));
        // The next vehicle's file replaces this one's values: a parameter it does not give is the default again.
        QVERIFY(d->loadFile(write(dir.filePath("tc.param"), "ATC_INPUT_TC,0.12\n")));
        const VehicleParams& v = w.document()->mission().flight.vehicle;
        QCOMPARE(v.wpnavSpeedMps, VehicleParams{}.wpnavSpeedMps);
        QCOMPARE(v.atcInputTcS, 0.12);
        QCOMPARE(v.fromFile, std::vector<std::string>{"ATC_INPUT_TC"});
        QCOMPARE(cell(d->table(), "WPNAV_SPEED", VehicleParamsDialog::Source), QString("ArduCopter's default"));
        QCOMPARE(cell(d->table(), "ATC_INPUT_TC", VehicleParamsDialog::Source), QString("vehicle's file"));
    }

};

QTEST_MAIN(TestGuiFlight)
#include "tst_gui_flight.moc"
