// Issue 32 item 9: every setting of the mission in the app. Each field Validation can report maps to a control the
// window shows; each new control changes its field as one undoable step, typed as the locale writes numbers, and
// the saved mission keeps it. Offscreen.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "dialogs/VehicleParamsDialog.h"
#include "document/MissionDocument.h"
#include "panels/ProblemsPanel.h"
#include "panels/SettingsPanel.h"
#include "text/ProblemText.h"
#include "window/MainWindow.h"

#include "mission/MissionJson.h"
#include "mission/Validation.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFormLayout>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTabWidget>
#include <QTableWidget>
#include <QWheelEvent>
#include <QtTest>

#include <nlohmann/json.hpp>
#include <functional>
#include <set>

using namespace fp;

namespace {
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }

Mission smallMission() {
    const MissionLoad l = loadMissionFile(small().toStdString());
    if (!l.ok) qFatal("%s", l.errorString().c_str());
    return l.mission;
}

// Types text into a spin box as an operator does and presses Enter: the box commits on editing finished.
void typeNumber(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

// A number as the user's locale writes it ("1,5" in de_DE), so the comma-decimal runs type what their operators do.
QString localised(double v) { return QLocale().toString(v, 'f', 2).remove(QLocale().groupSeparator()); }
// A value as the parameter table shows it: as many digits as it has, no group separators.
QString shown(double v) {
    QLocale l;
    l.setNumberOptions(QLocale::OmitGroupSeparator);
    return l.toString(v, 'g', 7);
}
} // namespace

class TestGuiSettings : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_settings");
        QVERIFY2(requestedLocaleProblem().isEmpty(), qPrintable(requestedLocaleProblem()));
    }

    // Every field a problem can name maps to a control the window has: the fields come from Validation itself (one
    // mission broken a way at a time), and every field literal in its source, so a new check without a control fails.
    void everyFieldValidationReportsHasAControl() {
        const Mission good = smallMission();
        std::vector<std::function<void(Mission&)>> breaks = {
            [](Mission& m) { m.maxHeightM = 1e9; },
            [](Mission& m) { m.takeoffHeadingDeg = 1000; m.landingHeadingDeg = -1000; },
            [](Mission& m) { m.altitudeBandM = {-1, 1e9}; m.inspectionBandM = {-1, 1e9}; },
            [](Mission& m) { m.altitudeBandM = {5, 4}; m.inspectionBandM = {3, 3}; },
            [](Mission& m) { m.inspectionBandM = {2000, 3000}; },
            [](Mission& m) { m.waypoints = 0; m.optimizer.particles = 1; m.optimizer.iterations = 0; m.optimizer.threads = -1; },
            [](Mission& m) { m.waypoints = 1000; m.optimizer.particles = 1000000; m.optimizer.iterations = 100000000; m.optimizer.threads = 5000; },
            [](Mission& m) { m.optimizer.algorithm = "nope"; },
            [](Mission& m) { m.optimizer.paramsJson = "{\"psi\": -3}"; },
            [](Mission& m) { m.flight.cruiseSpeedMps = 1000; m.flight.maxHeadingChangeDeg = 0; m.flight.separationMarginM = 100; },
            [](Mission& m) {
                for (const VehicleParamInfo& info : vehicleParamTable()) m.flight.vehicle.*info.member = info.maxSi * 10 + 1e6;
            },
            [](Mission& m) {
                m.weights.range = m.weights.safe = m.weights.alt = m.weights.mission = m.weights.turn = -1;
                m.weights.unsafePenalty = m.weights.safetyMarginM = -1;
            },
            [](Mission& m) {
                m.weights.range = m.weights.safe = m.weights.alt = m.weights.mission = m.weights.turn = 1e7;
                m.weights.unsafePenalty = 1e10;
                m.weights.safetyMarginM = 1000;
            },
            [](Mission& m) { m.terrain.datumAmslM = 1e6; m.terrain.geoidUndulationM = 1e3; m.terrain.flatElevationM = 1e6; },
            [](Mission& m) {
                m.terrain.kind = TerrainSpec::Kind::SlopeHill;
                m.terrain.slopeHill.baseM = 1e6; m.terrain.slopeHill.slopeEast = 100; m.terrain.slopeHill.slopeNorth = 100;
                m.terrain.slopeHill.hillM = 1e6; m.terrain.slopeHill.hillEastM = 1e9; m.terrain.slopeHill.hillNorthM = 1e9;
                m.terrain.slopeHill.hillSigmaM = -1;
            },
            [](Mission& m) { m.terrain.kind = TerrainSpec::Kind::SlopeHill; m.terrain.slopeHill.hillSigmaM = 1e9; },
            [](Mission& m) {
                m.terrain.kind = TerrainSpec::Kind::Grid;
                m.terrain.grid.originEastM = 1e9; m.terrain.grid.originNorthM = 1e9; m.terrain.grid.spacingM = 0;
                m.terrain.grid.heightsM = {1e6};
            },
            [](Mission& m) { m.reference = ReferenceLengths{1e9, 1e9, 1e9}; },
            [](Mission& m) {
                m.obstacles.at(0).radiusM = -1; m.obstacles.at(0).heightM = -1; m.obstacles.at(0).danger = -1;
                m.obstacles.at(1).radiusM = 1e9; m.obstacles.at(1).heightM = 1e9; m.obstacles.at(1).danger = 1e9;
                m.obstacles.at(2).center.latDeg += 1.0;
            },
            [](Mission& m) { m.obstacles.at(0).center = m.takeoff; m.obstacles.at(0).radiusM = 3; },
            [](Mission& m) { m.drones.at(0).safeRadiusM = -1; m.drones.at(1).safeRadiusM = 1e9; m.drones.at(2).offsetM = {1e6, 0, 0}; },
            [](Mission& m) { m.drones.at(1).name = m.drones.at(0).name; m.drones.at(1).offsetM = m.drones.at(0).offsetM; },
            [](Mission& m) { m.drones.clear(); },
            [](Mission& m) { std::swap(m.workspaceSw, m.workspaceNe); },
            [](Mission& m) { m.workspaceSw.latDeg = -100; m.workspaceNe.lonDeg = 200; m.takeoff.latDeg = 100; m.landing.lonDeg = 200; },
            [](Mission& m) { m.workspaceNe.latDeg = m.workspaceSw.latDeg + 1.0; },
            [](Mission& m) { m.workspaceNe.latDeg = m.workspaceSw.latDeg + 1e-6; },
            [](Mission& m) { m.takeoff.latDeg += 1.0; m.landing.latDeg -= 1.0; },
            [](Mission& m) {
                // The take-off at the box's west edge: a drone's own spot is outside it.
                m.takeoff.lonDeg = m.workspaceSw.lonDeg + 1e-7;
                m.landing.lonDeg = m.workspaceNe.lonDeg - 1e-7;
            },
            [](Mission& m) { m.workspaceSw = {}; m.workspaceNe = {}; m.takeoff = {}; m.landing = {}; },
        };
        std::set<std::string> fields;
        for (const auto& b : breaks) {
            Mission m = good;
            b(m);
            Diagnostics d;
            validateMission(m, "m.json", d);
            for (const Diagnostic& x : d.items) fields.insert(x.field);
        }
        // A scene file names the formation by its own fields.
        {
            Mission m = good;
            m.fromScene = true;
            m.drones.at(0).safeRadiusM = -1;
            m.drones.at(1).offsetM = {1e6, 0, 0};
            Diagnostics d;
            validateMission(m, "s.json", d);
            for (const Diagnostic& x : d.items) fields.insert(x.field);
        }
        // Every field literal of Validation's source ("/flight/" and the like: the prefixes it composes fields from).
        QFile source(sourcePath("planner/mission/Validation.cpp"));
        QVERIFY(source.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(source.readAll());
        // Not a suffix appended to another ("/obstacles/" + i + "/danger"): those are found by the breaks above.
        static const QRegularExpression literal("(?<!\\+ )\"(/[a-z_]+(?:/[a-z_]+)*)/?\"");
        int literals = 0;
        for (auto it = literal.globalMatch(text); it.hasNext(); ++literals) fields.insert(it.next().captured(1).toStdString());
        QVERIFY(literals > 30);
        // What must be among them, so a break that stops breaking is noticed.
        for (const char* f : {"/flight/cruise_speed_mps", "/flight/max_heading_change_deg", "/flight/separation_margin_m", "/takeoff_heading_deg",
                              "/landing_heading_deg", "/optimizer/threads", "/optimizer/params", "/cost_weights/unsafe_penalty",
                              "/cost_weights/safety_margin_m", "/cost_weights/turn", "/terrain/geoid_undulation_m", "/terrain/datum_amsl_m", "/reference/formation_disc_m",
                              "/flight/vehicle_params/WPNAV_SPEED", "/obstacles/0/radius_m", "/formation/drones/2/offset_m/0", "/uav_safe_radius_m"})
            QVERIFY2(fields.count(f), f);
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QStringList missing;
        for (const std::string& f : fields) {
            const QString field = QString::fromStdString(f);
            const QString control = problemControl(field);
            QWidget* widget = control.isEmpty() ? nullptr : w.findChild<QWidget*>(control);
            if (!widget) missing << field + " -> " + (control.isEmpty() ? "(no control)" : control + " (not in the window)");
            // The Problems panel names it as the app does, never by its JSON pointer.
            Diagnostic d;
            d.field = f;
            d.message = "x";
            const QString place = problemText(d, w.document()->mission()).place;
            if (place.startsWith('/')) missing << field + " is named by its pointer";
        }
        QVERIFY2(missing.isEmpty(), qPrintable(missing.join('\n')));
        QVERIFY(fields.size() > 60);
    }

    // Each new control: set it as an operator does, the mission's field changes in one undo step, undo restores it,
    // and a saved and reopened mission keeps it. Numbers typed as the locale writes them (run under de_DE, vi_VN too).
    void eachSettingIsOneUndoableEditAndIsSaved() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        auto* panel = w.findChild<SettingsPanel*>();
        QVERIFY(panel);
        MissionDocument* doc = w.document();
        QUndoStack* undo = doc->undoStack();
        struct NumberCase { const char* control; double value; std::function<double(const Mission&)> field; };
        const std::vector<NumberCase> numbers = {
            {"cruiseSpeed", 1.5, [](const Mission& m) { return m.flight.cruiseSpeedMps; }},
            {"maxHeadingChange", 40.5, [](const Mission& m) { return m.flight.maxHeadingChangeDeg; }},
            {"separationMargin", 0.35, [](const Mission& m) { return m.flight.separationMarginM; }},
            {"takeoffHeading", 90.5, [](const Mission& m) { return m.takeoffHeadingDeg.value_or(-999); }},
            {"landingHeading", 270.5, [](const Mission& m) { return m.landingHeadingDeg.value_or(-999); }},
            {"unsafePenalty", 500.5, [](const Mission& m) { return m.weights.unsafePenalty; }},
            {"safetyMargin", 0.12, [](const Mission& m) { return m.weights.safetyMarginM; }},
            {"costRange", 1.25, [](const Mission& m) { return m.weights.range; }},
            {"costTurn", 0.1, [](const Mission& m) { return m.weights.turn; }},
            {"inspectionMax", 3.75, [](const Mission& m) { return m.inspectionBandM.maxM; }},
            {"referenceStraight", 123.45, [](const Mission& m) { return m.reference ? m.reference->straightM : 0.0; }},
            {"seed", 12345, [](const Mission& m) { return double(m.seed); }},
        };
        for (const NumberCase& c : numbers) {
            auto* box = w.findChild<QDoubleSpinBox*>(c.control);
            QVERIFY2(box, c.control);
            QVERIFY2(box->toolTip().contains("mission file: "), c.control);  // names its field
            panel->showControl(c.control);
            QVERIFY2(box->isVisibleTo(&w), c.control);
            const double before = c.field(doc->mission());
            const int steps = undo->index();
            typeNumber(box, c.value == std::floor(c.value) ? QString::number(qint64(c.value)) : localised(c.value));
            QCOMPARE(undo->index(), steps + 1);
            // Edit > Undo names the field by its label, not by a name of the code's.
            const auto* form = qobject_cast<QFormLayout*>(box->parentWidget()->layout());
            const auto* label = form ? qobject_cast<QLabel*>(form->labelForField(box)) : nullptr;
            QVERIFY2(label && undo->undoText() == "Change " + label->text(), qPrintable(undo->undoText()));
            QVERIFY2(std::abs(c.field(doc->mission()) - c.value) < 1e-9, c.control);
            undo->undo();
            QVERIFY2(std::abs(c.field(doc->mission()) - before) < 1e-9, c.control);
            QVERIFY2(std::abs(box->value() - (box->specialValueText().isEmpty() || before > -999 ? before : box->minimum())) < 1e-9, c.control);
            undo->redo();
            QVERIFY2(std::abs(c.field(doc->mission()) - c.value) < 1e-9, c.control);
        }
        // The point is read in every locale too, never as a group separator (1.5, not 15).
        {
            auto* cruise = w.findChild<QDoubleSpinBox*>("cruiseSpeed");
            typeNumber(cruise, "1.75");
            QCOMPARE(doc->mission().flight.cruiseSpeedMps, 1.75);
        }
        // Integers and choices.
        auto* threads = w.findChild<QSpinBox*>("threads");
        QVERIFY(threads);
        typeNumber(threads, "2");
        QCOMPARE(doc->mission().optimizer.threads, 2);
        auto* follow = w.findChild<QCheckBox*>("heightsFollowTerrain");
        const bool followBefore = doc->mission().heightsFollowTerrain;
        follow->click();
        QCOMPARE(doc->mission().heightsFollowTerrain, !followBefore);
        auto* route = w.findChild<QCheckBox*>("seedRoute");
        const bool routeBefore = doc->mission().seedRoute;
        route->click();
        QCOMPARE(doc->mission().seedRoute, !routeBefore);
        auto* band = w.findChild<QComboBox*>("altitudeBandReading");
        band->setCurrentIndex(1);
        emit band->activated(1);
        QVERIFY(!doc->mission().weights.altitudeBandIsConstraint);
        // The datum: the absolute frame's sea level, from the app. Ellipsoidal heights need the geoid's undulation.
        auto* datum = w.findChild<QComboBox*>("verticalDatum");
        auto* geoid = w.findChild<QDoubleSpinBox*>("geoidUndulation");
        QVERIFY(datum && geoid && !geoid->isEnabled());
        const int steps = undo->index();
        datum->setCurrentIndex(datum->findData("ellipsoid"));
        emit datum->activated(datum->currentIndex());
        QCOMPARE(undo->index(), steps + 1);
        QVERIFY(doc->mission().terrain.datumStated && doc->mission().terrain.verticalDatum == "ellipsoid");
        QVERIFY(geoid->isEnabled());
        typeNumber(geoid, localised(-21.5));
        QCOMPARE(doc->mission().terrain.geoidUndulationM, -21.5);
        QVERIFY(!w.findChild<QDoubleSpinBox*>("siteElevation")->isEnabled());  // one or the other, as the file takes
        // The algorithm and its own parameters; a wrong key is refused, naming the field and the keys it knows.
        auto* algorithm = w.findChild<QComboBox*>("algorithm");
        auto* params = w.findChild<QLineEdit*>("optimizerParams");
        QVERIFY(algorithm && params);
        algorithm->setCurrentText("pso");
        emit algorithm->activated(algorithm->currentIndex());
        QCOMPARE(doc->mission().optimizer.algorithm, std::string("pso"));
        QVERIFY(!w.findChild<QWidget*>("gepsoParameters")->isVisibleTo(panel));
        const int before = undo->index();
        typeInto(params, "inertai=constant");
        QCOMPARE(undo->index(), before);
        QVERIFY2(panel->paramsError().contains("Algorithm parameters") && panel->paramsError().contains("inertia"), qPrintable(panel->paramsError()));
        typeInto(params, "inertia=constant, c1=1.7");
        QVERIFY2(panel->paramsError().isEmpty(), qPrintable(panel->paramsError()));
        QCOMPARE(undo->index(), before + 1);
        const nlohmann::json p = nlohmann::json::parse(doc->mission().optimizer.paramsJson);
        QCOMPARE(p["c1"].get<double>(), 1.7);
        QCOMPARE(p["inertia"].get<std::string>(), std::string("constant"));
        QVERIFY(doc->isValid());
        // Saved and opened again: every value kept.
        QTemporaryDir dir;
        const QString path = dir.filePath("settings.mission.json");
        QString err;
        QVERIFY2(doc->save(path, &err), qPrintable(err));
        const Mission saved = doc->mission();
        MissionDocument again;
        QVERIFY2(again.load(path, &err), qPrintable(err));
        const Mission& m = again.mission();
        for (const NumberCase& c : numbers) QVERIFY2(std::abs(c.field(m) - c.field(saved)) < 1e-9, c.control);
        QCOMPARE(m.flight.cruiseSpeedMps, 1.75);
        QCOMPARE(m.optimizer.threads, 2);
        QCOMPARE(m.heightsFollowTerrain, !followBefore);
        QCOMPARE(m.seedRoute, !routeBefore);
        QVERIFY(!m.weights.altitudeBandIsConstraint);
        QVERIFY(m.terrain.datumStated && m.terrain.verticalDatum == "ellipsoid");
        QCOMPARE(m.terrain.geoidUndulationM, -21.5);
        QCOMPARE(m.optimizer.algorithm, std::string("pso"));
        QCOMPARE(m.optimizer.paramsJson, saved.optimizer.paramsJson);
        // A heading back to its default: the lowest value, shown as its special text, and the field leaves the file.
        auto* heading = w.findChild<QDoubleSpinBox*>("takeoffHeading");
        heading->setValue(heading->minimum());
        emit heading->editingFinished();
        QVERIFY(!doc->mission().takeoffHeadingDeg);
        QCOMPARE(heading->text(), QString("towards the landing"));
    }

    // Mission > Vehicle parameters shows every parameter the flight model assumes, and a value typed into its Value
    // cell (ArduPilot's unit, the locale's decimal mark) is one undoable edit; one ArduCopter refuses is not taken.
    void aVehicleParameterIsTypedInItsTable() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MissionDocument* doc = w.document();
        VehicleParamsDialog dialog(doc, &w);
        QCOMPARE(dialog.table()->rowCount(), int(vehicleParamTable().size()));
        QVERIFY(dialog.loadButton()->text().contains(".param"));  // the file picker
        int speedRow = -1, tcRow = -1;
        for (int r = 0; r < dialog.table()->rowCount(); ++r) {
            const QString name = dialog.table()->item(r, VehicleParamsDialog::Name)->text();
            if (name == "WPNAV_SPEED") speedRow = r;
            if (name == "ATC_INPUT_TC") tcRow = r;
            QVERIFY2(!dialog.table()->item(r, VehicleParamsDialog::Value)->text().isEmpty(), qPrintable(name));
            QVERIFY(!(dialog.table()->item(r, VehicleParamsDialog::Name)->flags() & Qt::ItemIsEditable));
            QVERIFY(dialog.table()->item(r, VehicleParamsDialog::Value)->flags() & Qt::ItemIsEditable);
        }
        QVERIFY(speedRow >= 0 && tcRow >= 0);
        const VehicleParams before = doc->mission().flight.vehicle;
        const int steps = doc->undoStack()->index();
        // Through the cell, as a double-click and typing do: the edit lands after the signal.
        dialog.table()->item(speedRow, VehicleParamsDialog::Value)->setText("750");
        QTRY_COMPARE(doc->mission().flight.vehicle.wpnavSpeedMps, 7.5);
        QCOMPARE(doc->undoStack()->index(), steps + 1);
        QVERIFY(dialog.setValue(tcRow, localised(0.12)));
        QCOMPARE(doc->mission().flight.vehicle.atcInputTcS, 0.12);
        QCOMPARE(dialog.table()->item(tcRow, VehicleParamsDialog::Value)->text(), shown(0.12));
        QVERIFY(!dialog.setValue(speedRow, "99999999"));
        QVERIFY(dialog.messageIsError());
        QVERIFY2(dialog.message().contains("WPNAV_SPEED") && dialog.message().contains("Fix:"), qPrintable(dialog.message()));
        QVERIFY(!dialog.setValue(speedRow, "fast"));
        QCOMPARE(doc->mission().flight.vehicle.wpnavSpeedMps, 7.5);
        QCOMPARE(doc->undoStack()->index(), steps + 2);
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QCOMPARE(doc->mission().flight.vehicle.wpnavSpeedMps, before.wpnavSpeedMps);
        QCOMPARE(doc->mission().flight.vehicle.atcInputTcS, before.atcInputTcS);
        QCOMPARE(dialog.table()->item(speedRow, VehicleParamsDialog::Value)->text(), shown(before.wpnavSpeedMps * 100));
        // Saved and opened again, the typed value stays.
        doc->undoStack()->redo();
        QTemporaryDir dir;
        QString err;
        QVERIFY2(doc->save(dir.filePath("v.mission.json"), &err), qPrintable(err));
        MissionDocument again;
        QVERIFY2(again.load(dir.filePath("v.mission.json"), &err), qPrintable(err));
        QCOMPARE(again.mission().flight.vehicle.wpnavSpeedMps, 7.5);
    }

    // The settings are in tabs so they fit the dock at 1280 x 800: one page at a time, each named.
    // The wheel scrolls Mission settings' pages and the Drones panel: a field it passes over without the focus keeps
    // its value and the mission is not edited (the walkthrough on the real tile scrolled the Flight page and the
    // Take-off heading turned to -360).
    void theWheelDoesNotEditAFieldWithoutTheFocus() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        const std::string before = missionToJsonText(w.document()->mission());
        const int steps = w.document()->undoStack()->count();
        auto wheel = [](QWidget* c) {
            c->clearFocus();
            QVERIFY(!c->hasFocus());
            for (const int dy : {120, -120, 120}) {
                QWheelEvent e(QPointF(5, 5), c->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, dy), Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
                QApplication::sendEvent(c, &e);
            }
        };
        for (const char* name : {"takeoffHeading", "cruiseSpeed", "enduranceMin", "reservePct"}) {
            auto* box = w.findChild<QDoubleSpinBox*>(name);
            QVERIFY2(box, name);
            const double v = box->value();
            wheel(box);
            QVERIFY2(box->value() == v, name);
            QCOMPARE(box->focusPolicy(), Qt::StrongFocus);
        }
        for (const char* name : {"verticalDatum", "algorithm"}) {
            auto* list = w.findChild<QComboBox*>(name);
            QVERIFY2(list, name);
            const int i = list->currentIndex();
            wheel(list);
            QVERIFY2(list->currentIndex() == i, name);
        }
        auto* particles = w.findChild<QSpinBox*>("particles");
        QVERIFY(particles);
        const int n = particles->value();
        wheel(particles);
        QCOMPARE(particles->value(), n);
        QCOMPARE(w.document()->undoStack()->count(), steps);
        QCOMPARE(missionToJsonText(w.document()->mission()), before);
    }

    // Redo takes Ctrl+Shift+Z and Ctrl+Y (Mission Planner's); Ctrl+Y did nothing in the walkthrough.
    void redoTakesCtrlYToo() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        auto* redo = w.findChild<QAction*>("redoAction");
        QVERIFY(redo);
        QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
        QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    }

    // The window's first, untitled mission: the Drones panel shows its battery reserve (20 %), not 0, and an
    // endurance typed keeps that reserve (the walkthrough found Reserve 0 % after starting the app).
    void theFirstMissionsReserveIsShown() {
        MainWindow w;
        QVERIFY(showWindow(w));
        auto* reserve = w.findChild<QDoubleSpinBox*>("reservePct");
        auto* endurance = w.findChild<QDoubleSpinBox*>("enduranceMin");
        QVERIFY(reserve && endurance);
        QCOMPARE(reserve->value(), w.document()->mission().flight.batteryReservePct);
        QCOMPARE(reserve->value(), 20.0);
        typeNumber(endurance, "12");
        QCOMPARE(w.document()->mission().flight.enduranceS.value_or(0), 720.0);
        QCOMPARE(w.document()->mission().flight.batteryReservePct, 20.0);
    }

    void theSettingsAreInPagesThatFit() {
        MainWindow w;
        w.setQuiet(true);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile(small()));
        auto* panel = w.findChild<SettingsPanel*>();
        QTabWidget* pages = panel->pages();
        QCOMPARE(pages->count(), 5);
        for (int i = 0; i < pages->count(); ++i) QVERIFY(!pages->tabText(i).isEmpty() && !pages->tabToolTip(i).isEmpty());
        // A problem's control is brought into view: its page opens.
        panel->showControl("cruiseSpeed");
        QCOMPARE(pages->currentWidget()->objectName(), QString("flightPage"));
        panel->showControl("threads");
        QCOMPARE(pages->currentWidget()->objectName(), QString("optimiserPage"));
        // Clicking a problem in the Problems panel opens the tab of the control it names.
        Mission m = w.document()->mission();
        m.flight.cruiseSpeedMps = 1000;
        w.document()->apply(m, "too fast");
        auto* problems = w.findChild<ProblemsPanel*>();
        QListWidgetItem* fast = nullptr;
        for (int i = 0; i < problems->count(); ++i)
            if (problems->item(i)->text().startsWith("Cruise speed (Mission settings)")) fast = problems->item(i);
        QVERIFY(fast);
        emit problems->itemClicked(fast);
        QCOMPARE(pages->currentWidget()->objectName(), QString("flightPage"));
        QVERIFY(w.findChild<QWidget*>("cruiseSpeed")->isVisibleTo(&w));
    }

    // Under Xvfb: at 1280 x 800 every page of Mission settings shows its labels whole and its fields at least as
    // wide as they ask; FP_SCREENSHOT_DIR gets the Flight page as the user guide shows it.
    void everyPageIsReadableAt1280x800() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        w.setQuiet(true);
        w.resize(1280, 800);
        w.move(0, 0);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile(sourcePath("maps/orchard.mission.json")));
        auto* dock = w.findChild<QDockWidget*>("SettingsDock");
        QVERIFY(dock);
        dock->raise();
        auto* panel = w.findChild<SettingsPanel*>();
        QTabWidget* pages = panel->pages();
        QStringList cut;
        for (int i = 0; i < pages->count(); ++i) {
            pages->setCurrentIndex(i);
            QTest::qWait(50);  // the layout settles through the event loop
            QApplication::processEvents();
            for (QWidget* c : pages->widget(i)->findChildren<QWidget*>()) {
                if (!c->isVisible() || c->inherits("QGroupBox")) continue;
                const auto* label = qobject_cast<QLabel*>(c);
                if (label && label->wordWrap()) continue;  // wraps to its width
                if (label || qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QComboBox*>(c) || qobject_cast<QCheckBox*>(c) ||
                    qobject_cast<QPushButton*>(c))
                    if (c->width() < c->minimumSizeHint().width())
                        cut << pages->tabText(i) + ": " + (label ? label->text() : c->objectName()) +
                                   QString(" %1 px of %2").arg(c->width()).arg(c->minimumSizeHint().width());
            }
        }
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
        const QString shots = qEnvironmentVariable("FP_SCREENSHOT_DIR");
        if (!shots.isEmpty()) {
            // As an operator makes room for the settings: Results and the 3D view closed (View brings them back).
            for (const char* other : {"ThreeDDock", "ResultsDock"}) w.findChild<QDockWidget*>(other)->close();
            pages->setCurrentIndex(pages->indexOf(w.findChild<QWidget*>("flightPage")));
            QTest::qWait(200);
            QCOMPARE(QProcess::execute("import", {"-window", "root", shots + "/settings-flight.png"}), 0);
            pages->setCurrentIndex(pages->indexOf(w.findChild<QWidget*>("optimiserPage")));
            QTest::qWait(200);
            QCOMPARE(QProcess::execute("import", {"-window", "root", shots + "/settings-optimiser.png"}), 0);
        }
    }
};

QTEST_MAIN(TestGuiSettings)
#include "tst_gui_settings.moc"
