// The app's side of issue 29 (points 5 and 7): the vehicle's parameters taken from an operator's .param file
// (Mission > Vehicle parameters: one undoable edit, the plan made again for them, the same files as the command
// line's --vehicle-params; a bad file named by file and line, the mission untouched), the export's start time (a
// start too soon warned about, also once the clock has caught up with it; every file's start NAV_DELAY carrying
// it; the flight text that of the export as rescheduled, not of the plan), the export dialog's notes never drawn
// over its row preview, and the flown track's worst moment marked on the map. Offscreen; every run is bounded by
// its iterations and every wait by an event (the spies' timeouts are only a safety net).
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "dialogs/ExportDialog.h"
#include "planning/ExportScheduler.h"
#include "panels/FlightPreview.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "planning/PlanController.h"
#include "dialogs/VehicleParamsDialog.h"

#include "interop/WaypointsFile.h"
#include "mission/MissionJson.h"
#include "plan/FlightCheck.h"
#include "plan/PlanFolder.h"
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
#include <QSemaphore>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QThread>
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
        isolateAppSettings("tst_gui_flight");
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

    void aStartTooSoonIsWarnedAboutAsTheClockRuns() {
        PlanController c;
        QSignalSpy done(&c, &PlanController::finished);
        c.start(loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString()).mission);
        QVERIFY(done.wait(60000));
        // The dialog's clock, set by the test: 10:00:00 UTC.
        QDateTime now(QDate(2024, 5, 1), QTime(10, 0, 0), Qt::UTC);
        ExportDialog dialog(c.lastResult(), nullptr, [&] { return now; });
        dialog.waitForPreview();
        dialog.resize(900, 700);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        // A few minutes ahead on a whole minute, and no warning.
        QCOMPARE(dialog.startEdit()->time(), QTime(10, 5, 0));
        QVERIFY(!dialog.startTooSoon());
        QVERIFY2(!dialog.startText().contains("too soon"), qPrintable(dialog.startText()));
        QVERIFY(!dialog.startNote()->styleSheet().contains("#c02020"));
        const int needS = int(std::ceil(dialog.exported()->schedule.takeoffNeedS + kSwitchOnMarginS));
        QVERIFY2(dialog.startText().contains(QString("at least %1 s before the start").arg(needS)), qPrintable(dialog.startText()));
        // 30 s ahead: warned, in red, shown, with the earliest time it would not warn about.
        dialog.startEdit()->setTime(QTime(10, 0, 30));
        QVERIFY(dialog.startTooSoon());
        QVERIFY2(dialog.startText().startsWith("The start is 30 s from now: too soon."), qPrintable(dialog.startText()));
        const QString earliest = QTime(10, 0, 0).addSecs(needS + ExportDialog::kHandSwitchOnS).toString("HH:mm:ss");
        QVERIFY2(dialog.startText().contains("choose " + earliest + " or later"), qPrintable(dialog.startText()));
        QVERIFY(dialog.startNote()->isVisible());
        QVERIFY(dialog.startNote()->styleSheet().contains("#c02020"));
        // Exactly the lead it asks for: no warning; a second less: warned.
        dialog.startEdit()->setTime(QTime::fromString(earliest, "HH:mm:ss"));
        QVERIFY2(!dialog.startTooSoon(), qPrintable(dialog.startText()));
        dialog.startEdit()->setTime(QTime::fromString(earliest, "HH:mm:ss").addSecs(-1));
        QVERIFY(dialog.startTooSoon());
        // The dialog's default start, left open until the clock has caught up with it: its own clock's next tick
        // warns, with nothing touched.
        dialog.startEdit()->setTime(QTime(10, 5, 0));
        QVERIFY(!dialog.startTooSoon());
        now = now.addSecs(4 * 60 + 30);
        QVERIFY(!dialog.startTooSoon());  // not until the dialog reads its clock
        QVERIFY(dialog.startClock()->isActive());
        QSignalSpy tick(dialog.startClock(), &QTimer::timeout);
        dialog.startClock()->start(0);
        QVERIFY(tick.wait(5000));
        QVERIFY2(dialog.startTooSoon() && dialog.startText().startsWith("The start is 30 s from now"), qPrintable(dialog.startText()));
        // Passed: tomorrow's, and said so.
        now = now.addSecs(60);
        dialog.updateStartNote();
        QVERIFY2(dialog.startText().startsWith("The start is 24.0 h from now (a time already past today is tomorrow's)."), qPrintable(dialog.startText()));
    }

    void theExportCarriesTheChosenStartAndSaysItsOwnFlight() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(planIn(w));
        QTemporaryDir out;
        QString flightText, planText;
        QStringList previewRow;
        std::shared_ptr<const PlanResult> exported;
        bool sawDialog = false;
        // File > Export as the operator does it: the dialog (modal) given a start, another cruise speed and the
        // folder, then Export.
        QTimer::singleShot(0, this, [&] {
            auto* d = w.findChild<ExportDialog*>();
            if (!d) return;
            sawDialog = true;
            const FlightCheck base{w.currentPlan()->schedule, {}};
            planText = QString::fromStdString(flightSummary(base));
            d->startEdit()->setTime(QTime(13, 47, 9));
            d->speedBox()->setChecked(true);
            d->findChild<QDoubleSpinBox*>()->setValue(1.0);
            d->setFolder(out.path());
            d->waitForPreview();
            flightText = d->flightText();
            exported = d->exported();
            previewRow = row3(d->previewText());
            // No check in here may return before the dialog is closed: the modal loop would wait for ever.
            if (d->overrideBox()->isVisible()) d->overrideBox()->setChecked(true);
            if (d->exportButton()->isEnabled()) d->exportButton()->click();
            else d->reject();
        });
        w.exportAction()->trigger();
        QVERIFY(sawDialog);
        // The row preview carried the start, as the files do.
        QCOMPARE(previewRow.mid(0, 8), (QStringList{"3", "0", "3", "93", "-1.00000000", "13.00000000", "47.00000000", "9.00000000"}));
        // Every drone's file: the start's NAV_DELAY (93) waits for 13:47:09 UTC (param1 -1: a time of day).
        for (const char* f : {"UAV1.waypoints", "UAV2.waypoints", "UAV3.waypoints"}) {
            const QStringList r = row3(QString::fromUtf8(readAll(out.filePath(f))));
            QVERIFY2(r.size() >= 8, f);
            QCOMPARE(r[3], QString("93"));
            QCOMPARE(r[4].toDouble(), -1.0);
            QCOMPARE(r[5].toDouble(), 13.0);
            QCOMPARE(r[6].toDouble(), 47.0);
            QCOMPARE(r[7].toDouble(), 9.0);
        }
        // The flight text is the exported files' flight: the report written with them gives the same flight time,
        // at the speed chosen; and it is not the plan's own (2 m/s) flight.
        const QJsonObject report = QJsonDocument::fromJson(readAll(out.filePath("report.json"))).object();
        QCOMPARE(report["schedule"].toObject()["start_utc"].toString(), QString("13:47:09"));
        const double flownS = report["flight"].toObject()["mission_time_s"].toDouble();
        QVERIFY(flownS > 0);
        QVERIFY2(flightText.startsWith(QString("Flight %1 s (").arg(flownS, 0, 'f', 1)), qPrintable(flightText + " / " + QString::number(flownS)));
        QVERIFY2(flightText.contains("at 1.0 m/s"), qPrintable(flightText));
        QVERIFY(exported && std::abs(exported->schedule.metrics.missionTimeS - w.currentPlan()->schedule.metrics.missionTimeS) > 1.0);
        QVERIFY2(flightText != planText, qPrintable(planText));
    }

    // The flight is scheduled and the geofence chosen once per export (review of issue 33): the dialog's preview
    // made both, and File > Export writes them. Before, the preview's flight was scheduled again for the folder
    // typed and the override ticked, then once more by the export, and the fence chosen twice more.
    void theExportSchedulesTheFlightOnce() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(planIn(w));
        QTemporaryDir out;
        long long flightsInDialog = -1, fencesInDialog = -1;
        QString preview;
        bool sawDialog = false;
        const long long flights0 = flightChecksRun(), fences0 = exportFencesChosen();
        QTimer::singleShot(0, this, [&] {
            auto* d = w.findChild<ExportDialog*>();
            if (!d) return;
            sawDialog = true;
            // Neither the folder, the override nor the file shown changes the flight: no new schedule for them.
            d->setFolder(out.path());
            d->overrideBox()->setChecked(true);
            d->overrideBox()->setChecked(false);
            d->waitForPreview();
            flightsInDialog = flightChecksRun() - flights0;
            fencesInDialog = exportFencesChosen() - fences0;
            preview = d->previewText();
            if (d->exportButton()->isEnabled()) d->exportButton()->click();
            else d->reject();
        });
        w.exportAction()->trigger();
        QVERIFY(sawDialog);
        QCOMPARE(flightsInDialog, 1LL);
        QCOMPARE(fencesInDialog, 1LL);
        QVERIFY2(QFile::exists(out.filePath("UAV1.waypoints")), qPrintable(w.lastError()));
        QCOMPARE(flightChecksRun() - flights0, 1LL);  // the export wrote the preview's flight
        QCOMPARE(exportFencesChosen() - fences0, 1LL);
        QCOMPARE(QString::fromUtf8(readAll(out.filePath("UAV1.waypoints"))), preview);
        // Another cruise speed is another flight: scheduled once for it, and once more when it is back.
        ExportDialog dialog(w.currentPlan());
        const long long flights1 = flightChecksRun();
        dialog.speedBox()->setChecked(true);
        dialog.waitForPreview();
        dialog.findChild<QDoubleSpinBox*>()->setValue(1.5);
        dialog.waitForPreview();
        QCOMPARE(flightChecksRun() - flights1, 2LL);  // the box ticked (the plan's speed), then 1.5 m/s
        QVERIFY2(dialog.flightText().contains("at 1.5 m/s"), qPrintable(dialog.flightText()));
    }

    // The dialog's preview is flown on the scheduler's thread (issue 33: a walkthrough's probe timed out while
    // the GUI thread flew it): an option changed returns at once with the preview pending and Export waiting, the
    // GUI thread's events go on, and the preview arrives by the dialog's wait. A request made stale is not flown.
    void theExportPreviewIsFlownOffTheGuiThread() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(planIn(w));
        QTemporaryDir out;
        ExportDialog dialog(w.currentPlan());
        dialog.setFolder(out.path());
        QVERIFY(dialog.previewPending());
        dialog.waitForPreview();
        QVERIFY(!dialog.previewPending());
        QVERIFY(dialog.exportButton()->isEnabled());
        // The scheduler's thread held: what is asked now waits behind this.
        QSemaphore holding, release;
        auto* gate = new QObject;
        gate->moveToThread(dialog.scheduler()->workerThread());
        connect(dialog.scheduler()->workerThread(), &QThread::finished, gate, &QObject::deleteLater);
        QMetaObject::invokeMethod(gate, [&] { holding.release(); release.acquire(); }, Qt::QueuedConnection);
        holding.acquire();
        const long long flights0 = flightChecksRun();
        dialog.speedBox()->setChecked(true);
        dialog.findChild<QDoubleSpinBox*>()->setValue(1.0);
        QCOMPARE(flightChecksRun(), flights0);  // nothing flown on this thread
        QVERIFY(dialog.previewPending());
        QVERIFY(!dialog.exportButton()->isEnabled());
        QVERIFY2(dialog.flightText().startsWith("Flying the plan again"), qPrintable(dialog.flightText()));
        QCoreApplication::processEvents();
        QVERIFY(dialog.previewPending());
        release.release();
        dialog.waitForPreview();
        QVERIFY(!dialog.previewPending());
        QVERIFY2(dialog.flightText().startsWith("Flight ") && dialog.flightText().contains("at 1.0 m/s"), qPrintable(dialog.flightText()));
        QVERIFY(dialog.exportButton()->isEnabled() || dialog.overrideBox()->isVisibleTo(&dialog));
        QCOMPARE(dialog.exported()->flightOptions.cruiseSpeedMps, std::optional<double>(1.0));
        QCOMPARE(flightChecksRun() - flights0, 1LL);  // the box's request, made stale by the speed's, was skipped
    }

    void theExportNotesAreNeverDrawnOverTheRowPreview() {
        // A plan that is not ready to fly has the most text under the preview (the flight's breaks and the
        // verdict); at 1280x800 they were drawn over the rows.
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QTemporaryDir dir;
        QVERIFY(w.openVehicleParamsDialog()->loadFile(write(dir.filePath("speed.param"), "WPNAV_SPEED,600\n")));
        w.openVehicleParamsDialog()->close();
        QVERIFY(planIn(w));
        QCOMPARE(int(w.currentPlan()->status), int(PlanStatus::NotReady));
        ExportDialog dialog(w.currentPlan(), &w);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.waitForPreview();
        for (int width : {dialog.width(), 700, 900, 1200}) {
            dialog.resize(width, 400);  // shorter than it needs: it keeps the height its notes need
            QCoreApplication::processEvents();
            auto* preview = dialog.findChild<QPlainTextEdit*>("exportPreview");
            auto* flight = dialog.findChild<QLabel*>("exportFlight");
            auto* warning = dialog.findChild<QLabel*>("exportWarning");
            QVERIFY(preview && flight && warning && warning->isVisible());
            const QString at = QString("at %1 x %2").arg(dialog.width()).arg(dialog.height());
            QVERIFY2(flight->geometry().top() >= preview->geometry().bottom(), qPrintable(at));
            QVERIFY2(warning->geometry().top() >= flight->geometry().bottom(), qPrintable(at));
            QVERIFY2(dialog.overrideBox()->geometry().top() >= warning->geometry().bottom(), qPrintable(at));
            QVERIFY2(dialog.exportButton()->mapTo(&dialog, QPoint(0, 0)).y() >= dialog.overrideBox()->geometry().bottom(), qPrintable(at));
            for (QLabel* l : {flight, warning, dialog.startNote()})
                QVERIFY2(l->height() >= l->heightForWidth(l->width()), qPrintable(at + ": " + l->objectName()));
            QVERIFY2(preview->height() >= 140, qPrintable(at));
        }
    }

    void theWorstMomentIsTheNearestLimitInMetres() {
        // Three drones standing still; each case makes one measure the nearest its limit.
        const std::vector<FlownTrack> flights = {still("A", {0, 0, 5}), still("B", {2, 0, 5}), still("C", {0, 4, 5})};
        FlightMetrics f;
        f.separationPair = "A-B";
        f.minSeparationM = 2.0;
        f.separationRequiredM = 1.2;  // 0.8 m to spare
        f.minSeparationAtS = 3.0;
        f.formationErrorPair = "A-C";
        f.maxFormationErrorM = 0.05;  // 0.25 m of the 0.3 m tolerance left
        f.maxFormationErrorAtS = 4.0;
        f.hasObstacles = true;
        f.leastClearanceM = 0.4;
        f.leastClearanceAtS = 5.0;
        f.clearanceDrone = "C";
        f.clearanceObstacle = 6;
        f.clearanceWhereM = {0, 4};
        WorstMoment w = worstMoment(f, flights);
        QCOMPARE(int(w.kind), int(WorstMoment::Kind::Formation));
        QCOMPARE(w.clockS, 4.0);
        QVERIFY(std::abs(w.headroomM - 0.25) < 1e-12);
        QCOMPARE(w.whereM, Eigen::Vector2d(0, 2));  // the pair's midpoint
        QCOMPARE(w.drones, (std::vector<size_t>{0, 2}));
        // By ratios the separation (1.2 / 2.0 = 0.6 of its limit) would have been worse than the formation (0.05 /
        // 0.3 = 0.17), though the formation has 0.25 m left and the pair 0.8 m: metres compare like with like.
        f.leastClearanceM = 0.1;
        w = worstMoment(f, flights);
        QCOMPARE(int(w.kind), int(WorstMoment::Kind::Clearance));
        QCOMPARE(w.obstacle, 6);
        QCOMPARE(w.whereM, Eigen::Vector2d(0, 4));
        QCOMPARE(w.drones, std::vector<size_t>{2});
        QCOMPARE(w.clockS, 5.0);
        f.minSeparationM = 1.1;  // too close: broken, the worst
        w = worstMoment(f, flights);
        QCOMPARE(int(w.kind), int(WorstMoment::Kind::Separation));
        QVERIFY(w.headroomM < 0);
        QCOMPARE(w.whereM, Eigen::Vector2d(1, 0));
        QCOMPARE(w.clockS, 3.0);
        // A pair named with a dash in a drone's name is still found whole.
        std::vector<FlownTrack> dashed = {still("UAV-1", {0, 0, 5}), still("UAV-2", {2, 0, 5})};
        FlightMetrics g;
        g.separationPair = "UAV-1-UAV-2";
        g.minSeparationM = 2.0;
        g.separationRequiredM = 1.2;
        QCOMPARE(int(worstMoment(g, dashed).kind), int(WorstMoment::Kind::Separation));
        QCOMPARE(int(worstMoment(FlightMetrics{}, {}).kind), int(WorstMoment::Kind::None));
    }

    void theWorstMomentIsMarkedOnTheMap() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(planIn(w));
        FlightPreview* preview = w.flightPreview();
        const PlanResult& plan = *w.currentPlan();
        const WorstMoment& worst = preview->worstDetail();
        QVERIFY(worst.kind != WorstMoment::Kind::None);
        QGraphicsItem* mark = preview->worstMarker();
        QVERIFY(mark);
        QCOMPARE(mark->scene(), w.map()->scene());
        QVERIFY(mark->isVisible());
        // Where: the map's place of the worst moment's point, which is where the drones are at that moment.
        const Workspace& ws = *plan.workspace;
        QVERIFY(QLineF(mark->pos(), w.map()->sceneFromGeo(ws.frame.toGeo(worst.whereM))).length() < 1e-6);
        const auto& flights = plan.schedule.flights;
        Eigen::Vector2d expected(0, 0);
        for (size_t i : worst.drones) expected += flights[i].positionAt(worst.clockS).head<2>() / double(worst.drones.size());
        QVERIFY((expected - worst.whereM).norm() < 1e-9);
        // When: the Worst moment button goes there, and the drones' discs are then at the mark.
        preview->worstButton()->click();
        QVERIFY(std::abs(preview->timeS() - (worst.clockS - plan.schedule.metrics.firstSwitchOnS)) < 1e-9);
        QPointF discs(0, 0);
        const auto at = preview->mapMarkerPositions();
        for (size_t i : worst.drones) discs += at[i] / double(worst.drones.size());
        QVERIFY(QLineF(discs, mark->pos()).length() < 1e-6);
        // What: its tooltip, in the app's names, with the figures of the core's measure.
        const QString tip = mark->toolTip();
        QCOMPARE(tip, preview->worstText());
        QVERIFY2(tip.startsWith(QString("Worst moment, at %1 s (").arg(preview->worstMomentS(), 0, 'f', 1)), qPrintable(tip));
        for (size_t i : worst.drones) QVERIFY2(tip.contains(QString::fromStdString(flights[i].name)), qPrintable(tip));
        if (worst.kind == WorstMoment::Kind::Clearance) {
            // The clearance is the drone's distance beyond the obstacle's safety cylinder at that point.
            const Obstacle& o = ws.obstacles[size_t(worst.obstacle)];
            const double side = (worst.whereM - o.centerM).norm() - o.radiusM - ws.drones[worst.drones[0]].safeRadiusM;
            if (side >= 0) QVERIFY2(std::abs(side - plan.schedule.metrics.leastClearanceM) < 1e-9, qPrintable(QString::number(side)));
            const QString name = QString::fromStdString(w.document()->mission().obstacles[size_t(worst.obstacle)].name);
            QVERIFY2(tip.contains(name + "'s safety cylinder"), qPrintable(tip));
            QVERIFY2(tip.contains(QString::number(plan.schedule.metrics.leastClearanceM, 'f', 2) + " m"), qPrintable(tip));
        }
        QVERIFY(preview->worstButton()->toolTip().contains(tip));
        // Gone with the plan: an edit of the mission takes it off the map.
        ObstacleSpec o = w.document()->mission().obstacles[0];
        o.radiusM += 0.1;
        w.document()->setObstacle(0, o, "edit");
        QVERIFY(!preview->worstMarker());
        for (QGraphicsItem* item : w.map()->scene()->items()) QVERIFY(!item->toolTip().startsWith("Worst moment"));
    }
};

QTEST_MAIN(TestGuiFlight)
#include "tst_gui_flight.moc"
