// The defects an operator hit in the app (issue 13), each on the real widgets, offscreen: a cell opened and
// closed changes nothing, the wheel zooms about the cursor, a restored autosave is drawn and keeps its name, the
// app's shortcuts work from a text field, one gesture is one undo step, and so on. Plans here are the small
// fixture's (bounded by its iterations).
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "charts/ConvergenceChart.h"
#include "dialogs/ExportDialog.h"
#include "panels/FormationPanel.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "panels/ObstacleTableModel.h"
#include "planning/PlanController.h"
#include "panels/ProblemsPanel.h"

#include "geo/LocalFrame.h"
#include "mission/MissionJson.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QHeaderView>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QRegularExpression>
#include <QScreen>
#include <QtTest>

using namespace fp;

namespace {
double metres(const GeoPoint& a, const GeoPoint& b) { return LocalFrame(a).toLocal(b).norm(); }
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }

// Warnings Qt prints while a block runs (closeEditor and the like).
// Counts a widget's paint events. Widgets paint and flush to the window in one pass of the event loop, so once the
// count has risen a grab of the screen shows that paint (no fixed wait that a slow machine could outlast).
struct PaintCounter : QObject {
    int paints = 0;
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return false;
    }
};

bool planAndWait(MainWindow& w) {
    QSignalSpy done(w.planner(), &PlanController::finished);
    w.planAction()->trigger();
    return done.wait(60000);
}
} // namespace

class TestGuiDefects : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_defects");
    }

    // 1 and 12: a latitude opened in the table and closed with Enter keeps all its decimals; 8 can be typed;
    // and no edit prints closeEditor warnings.
    void aCellOpenedAndClosedChangesNothing() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MissionDocument* doc = w.document();
        Mission m = doc->mission();
        m.obstacles[2].center.latDeg = 12.23314997;
        doc->apply(m, "set");
        const int steps = doc->undoStack()->count();
        QTableView* t = w.obstacleTable();
        const QModelIndex lat = t->model()->index(2, ObstacleTableModel::Latitude);
        QtWarnings messages;
        t->setFocus();
        t->setCurrentIndex(lat);
        // Whatever the editor is, it has the focus: Enter commits it.
        auto open = [&](const QModelIndex& i) {
            QCoreApplication::processEvents();
            t->edit(i);
            QCoreApplication::processEvents();
            return QApplication::focusWidget();
        };
        QWidget* editor = open(lat);
        QVERIFY(editor && editor != t);
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();  // the delegate commits on the next turn of the event loop
        QCOMPARE(doc->mission().obstacles[2].center.latDeg, 12.23314997);
        QCOMPARE(doc->undoStack()->count(), steps);
        QCOMPARE(t->model()->index(2, ObstacleTableModel::Latitude).data().toString(), QString("12.23314997"));
        // Eight decimals typed are eight decimals kept.
        editor = open(lat);
        QVERIFY(editor && editor != t);
        QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(editor, "12.23456789");
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();  // the delegate commits on the next turn of the event loop
        QVERIFY2(std::abs(doc->mission().obstacles[2].center.latDeg - 12.23456789) < 1e-10,
                 qPrintable(QString::number(doc->mission().obstacles[2].center.latDeg, 'f', 10)));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        // A radius edited the same way.
        const QModelIndex radius = t->model()->index(1, ObstacleTableModel::Radius);
        const double r = doc->mission().obstacles[1].radiusM;
        t->setCurrentIndex(radius);
        editor = open(radius);
        QVERIFY(editor && editor != t);
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();  // the delegate commits on the next turn of the event loop
        QCOMPARE(doc->mission().obstacles[1].radiusM, r);
        for (const QString& msg : messages.messages) QVERIFY2(!msg.contains("closeEditor"), qPrintable(msg));
    }

    // 2: a restored autosave keeps its file's name, is drawn where it is, and Fit shows it.
    void aRestoredAutosaveIsDrawnAndKeepsItsName() {
        QTemporaryDir dir;
        const QString path = dir.filePath("osbs.mission.json");
        QVERIFY(QFile::copy(small(), path));
        {
            MainWindow a;
            a.setQuiet(true);
            QVERIFY(a.openFile(path));
            ObstacleSpec o = a.document()->mission().obstacles[0];
            o.radiusM = 2.5;
            a.document()->setObstacle(0, o, "edit");
            a.autosaveNow();
        }  // a crash: no close event, the autosave stays
        QVERIFY(QFileInfo::exists(MainWindow::autosavePath()));
        MainWindow b;
        QVERIFY(showWindow(b));
        QVERIFY(b.restoreAutosave());
        QVERIFY2(b.windowTitle().contains("osbs.mission.json"), qPrintable(b.windowTitle()));
        QVERIFY(b.isWindowModified());
        QCOMPARE(b.document()->mission().obstacles[0].radiusM, 2.5);
        MapView* map = b.map();
        map->fitMission();
        const Mission& m = b.document()->mission();
        const QRect vp = map->viewport()->rect();
        QVERIFY2(vp.contains(map->mapFromScene(map->sceneFromGeo(m.workspaceSw))), "the box's south-west corner is off the map");
        QVERIFY2(vp.contains(map->mapFromScene(map->sceneFromGeo(m.workspaceNe))), "the box's north-east corner is off the map");
        // The cursor in the middle of the map reads a place inside the box, a few tens of metres from its corner.
        const GeoPoint centre = map->geoFromScene(map->mapToScene(vp.center()));
        QVERIFY2(metres(m.workspaceSw, centre) < 80, qPrintable(QString::number(metres(m.workspaceSw, centre))));
        // Undo goes back to the file as saved.
        b.document()->undoStack()->undo();
        QCOMPARE(b.document()->mission().obstacles[0].radiusM, loadMissionFile(path.toStdString()).mission.obstacles[0].radiusM);
    }

    // 3: the wheel zooms about the cursor.
    void theWheelZoomsAboutTheCursor() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        map->fitMission();
        QWidget* vp = map->viewport();
        const QPoint at(vp->width() / 5, vp->height() / 4);
        send(vp, QEvent::MouseMove, at, Qt::NoButton);
        const QPointF before = map->mapToScene(at);
        const double scale = map->transform().m11();
        QWheelEvent e(QPointF(at), vp->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(vp, &e);
        QVERIFY(map->transform().m11() > scale * 1.1);
        const QPointF after = map->mapToScene(at);
        const double movedPx = QLineF(before, after).length() * map->transform().m11();
        QVERIFY2(movedPx < 1.5, qPrintable(QString("the point under the cursor moved %1 px").arg(movedPx)));
    }

    // 4: Ctrl+Z and Ctrl+E work while a text field has the focus.
    void shortcutsWorkFromATextField() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        auto* altMin = w.findChild<QDoubleSpinBox*>("altitudeBandMin");
        QVERIFY(altMin);
        const double before = w.document()->mission().altitudeBandM.minM;
        QUndoStack* undo = w.document()->undoStack();
        const int stepsBefore = undo->index();
        QVERIFY(undo->isClean() && !w.isWindowModified());
        altMin->setFocus();
        altMin->selectAll();
        QTest::keyClicks(altMin, "3.25");
        QTest::keyClick(altMin, Qt::Key_Return);
        QCOMPARE(w.document()->mission().altitudeBandM.minM, 3.25);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document()->mission().altitudeBandM.minM, before);
        QCOMPARE(altMin->value(), before);
        // Typed but not yet committed: Ctrl+Z takes the typing back as one step, the field shows the old value.
        altMin->selectAll();
        QTest::keyClicks(altMin, "3.5");
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document()->mission().altitudeBandM.minM, before);
        QCOMPARE(altMin->value(), before);
        QCOMPARE(altMin->cleanText(), altMin->textFromValue(before));  // shown, not only held (value() ignores typing)
        // Back where it started: the committed step undone, the typing taken back without a step of its own (and
        // without undoing one more), the document clean again.
        QCOMPARE(undo->index(), stepsBefore);
        QCOMPARE(undo->count(), stepsBefore + 1);  // the committed edit, to redo
        QVERIFY(undo->isClean());
        QVERIFY(!w.isWindowModified());
        // Ctrl+E opens Export with the focus in the field.
        QVERIFY(planAndWait(w));
        QVERIFY(w.exportAction()->isEnabled());
        altMin->setFocus();
        QSignalSpy exported(w.exportAction(), &QAction::triggered);
        QTimer::singleShot(0, [] { if (QWidget* d = QApplication::activeModalWidget()) d->close(); });
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_E, Qt::ControlModifier);
        QCOMPARE(exported.count(), 1);
    }

    // 5: the chart's axes are the current run's, and runs can be cleared.
    void theChartFollowsTheCurrentRun() {
        ConvergenceChart chart;
        auto report = [](int i, double best) {
            IterationReport r;
            r.iteration = i;
            r.evaluations = i * 10;
            r.best.total = best;
            r.best.terms.add("range", best);
            r.best.feasible = true;
            r.meanFitness = best * 3;
            return r;
        };
        chart.beginRun("long", 1500);
        for (int i = 0; i <= 1500; ++i) chart.addReport(report(i, 200.0 - i * 0.05));
        chart.flush();
        QCOMPARE(chart.xAxisMax(), 1500.0);
        // One run: no legend (the axes' titles name the curves), so the mean axis keeps its labels' width.
        QVERIFY2(chart.legendEntries().isEmpty(), qPrintable(chart.legendEntries().join(", ")));
        // The text under it: three lines, each within the dock's width (a wrapped paragraph lost its first and last
        // lines to the label's fixed height at the click-through's 1280 x 800).
        chart.resize(410, 240);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.flush();
        const QStringList lines = chart.termsShown().split('\n');
        QCOMPARE(lines.size(), int(ConvergenceChart::kTermsLines));
        QVERIFY2(lines[0].startsWith("Iteration 1500 of 1500"), qPrintable(lines[0]));
        for (const QString& line : lines)
            QVERIFY2(chart.fontMetrics().horizontalAdvance(line) <= chart.width(), qPrintable(line));
        chart.beginRun("short", 100);
        for (int i = 0; i <= 100; ++i) chart.addReport(report(i, 90.0 - i * 0.01));
        chart.flush();
        QVERIFY2(chart.xAxisMax() <= 110, qPrintable(QString::number(chart.xAxisMax())));
        QVERIFY2(chart.yAxisMin() > 80, qPrintable(QString::number(chart.yAxisMin())));
        QCOMPARE(chart.runCount(), 2);
        // A best that does not move: a span of a thousandth of it each side (applyNiceNumbers may widen it), not a
        // millionth (seen live on the sample at 10,000 iterations: ticks 77.869676 .. 77.869679).
        chart.beginRun("flat", 100);
        for (int i = 0; i <= 100; ++i) chart.addReport(report(i, 77.869677));
        chart.flush();
        QVERIFY2(chart.yAxisMax() - chart.yAxisMin() >= 2 * 1e-3 * 77.869677 - 1e-9 && chart.yAxisMin() < 77.869677 && chart.yAxisMax() > 77.869677,
                 qPrintable(QString("%1 .. %2").arg(chart.yAxisMin(), 0, 'g', 10).arg(chart.yAxisMax(), 0, 'g', 10)));
        chart.clearRuns();
        chart.beginRun("long", 1500);
        chart.beginRun("short", 100);
        // Two runs: one entry each, the run's name, no mean lines.
        QCOMPARE(chart.legendEntries(), QStringList({"1. long", "2. short"}));
        chart.clearRuns();
        QVERIFY(chart.legendEntries().isEmpty());
        QCOMPARE(chart.runCount(), 0);
        QCOMPARE(chart.pointCount(), 0);
    }

    // 6: the results panel says when the plan it shows no longer belongs to the mission; a blocked plan's cost
    // is the chart's best.
    void theResultsPanelIsNeverStale() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planAndWait(w));
        QVERIFY2(w.resultsText().contains("READY TO FLY"), qPrintable(w.resultsText()));
        // 12: clearance reads as what it is.
        QVERIFY2(w.resultsText().contains("beyond the safe radius"), qPrintable(w.resultsText()));
        Mission m = w.document()->mission();
        m.terrain.kind = TerrainSpec::Kind::Flat;
        w.document()->apply(m, "flat terrain");
        QVERIFY(!w.exportAction()->isEnabled());
        QVERIFY2(!w.resultsText().contains("READY TO FLY"), qPrintable(w.resultsText()));
        QVERIFY2(w.resultsText().contains("plan again", Qt::CaseInsensitive), qPrintable(w.resultsText()));

        MainWindow b;
        QVERIFY(showWindow(b, sourcePath("tests/fixtures/wall.mission.json")));
        QVERIFY(planAndWait(b));
        QVERIFY(b.resultsText().contains("UNSAFE"));
        const double best = b.planner()->lastResult()->cost.rankedValue();
        QVERIFY2(b.resultsText().contains(QString::number(best, 'f', 3)), qPrintable(b.resultsText() + " / " + QString::number(best, 'f', 3)));
    }

    // 7: every problem at once, named as the app shows it; a new mission is told how to start.
    void everyProblemShowsAtOnceInTheAppsWords() {
        MainWindow w;
        w.setQuiet(true);
        auto* panel = w.findChild<ProblemsPanel*>();
        QVERIFY(panel);
        auto texts = [&] {
            QStringList l;
            for (int i = 0; i < panel->count(); ++i) l << panel->item(i)->text();
            return l;
        };
        QVERIFY2(texts().join("\n").contains("draw the workspace box (B)"), qPrintable(texts().join("\n")));
        QVERIFY(!texts().join("\n").contains("inverted"));
        QVERIFY(w.openFile(small()));
        Mission m = w.document()->mission();
        std::swap(m.altitudeBandM.minM, m.altitudeBandM.maxM);  // an inverted band
        m.takeoff = m.obstacles[0].center;                      // and a take-off inside an obstacle
        w.document()->apply(m, "two problems");
        const QString all = texts().join("\n");
        QVERIFY2(all.contains("Altitude band"), qPrintable(all));
        QVERIFY2(all.contains("Take-off (tool T)") && all.contains("inside obstacle"), qPrintable(all));
        const QRegularExpression pointer("(^|\\s)/[a-z_]+(/|\\b)");
        for (const QString& t : texts()) {
            QVERIFY2(!pointer.match(t).hasMatch(), qPrintable("a JSON pointer in: " + t));
            QVERIFY2(!t.contains("heading"), qPrintable("a field no panel has in: " + t));
        }
        // An obstacle's problem names the obstacle and the column.
        m = w.document()->mission();
        m.obstacles[1].radiusM = -1;
        w.document()->apply(m, "bad radius");
        const QString name = QString::fromStdString(m.obstacles[1].name);
        QVERIFY2(texts().join("\n").contains(QString("obstacle \"%1\", Radius m").arg(name)), qPrintable(texts().join("\n")));
        QVERIFY2(w.planAction()->toolTip().contains("Altitude band") || w.planAction()->toolTip().contains("Take-off"), qPrintable(w.planAction()->toolTip()));
    }

    // 11: an RGB image is refused as a DEM when it is chosen, with the reason.
    void anImageIsNotTakenAsADem() {
        QTemporaryDir dir;
        const std::string tif = dir.filePath("aerial.tif").toStdString();
        {
            GDALAllRegister();
            GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(tif.c_str(), 64, 64, 3, GDT_Byte, nullptr);
            double gt[6] = {109.1144, 0.00002, 0, 12.2337, 0, -0.00002};
            ds->SetGeoTransform(gt);
            OGRSpatialReference wgs;
            wgs.importFromEPSG(4326);
            wgs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
            ds->SetSpatialRef(&wgs);
            std::vector<GByte> px(64 * 64, 120);
            for (int b = 1; b <= 3; ++b) QVERIFY(ds->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, 64, 64, px.data(), 64, 64, GDT_Byte, 0, 0, nullptr) == CE_None);
            GDALClose(ds);
        }
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(small()));
        const std::string before = missionToJsonText(w.document()->mission());
        QVERIFY(!w.setDemFile(QString::fromStdString(tif)));
        QVERIFY2(w.lastError().contains("3 bands") && w.lastError().contains("aerial.tif"), qPrintable(w.lastError()));
        QCOMPARE(missionToJsonText(w.document()->mission()), before);
        // The sample's own DEM is taken.
        QVERIFY2(w.setDemFile(sourcePath("maps/orchard-dem.tif")), qPrintable(w.lastError()));
        QCOMPARE(int(w.document()->mission().terrain.kind), int(TerrainSpec::Kind::Dem));
    }

    // 8: Save As adds the extension the Open dialog looks for.
    void saveAsAddsTheExtension() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(small()));
        QTemporaryDir dir;
        QVERIFY(w.saveAs(dir.filePath("osbs")));
        QVERIFY(QFileInfo::exists(dir.filePath("osbs.mission.json")));
        QVERIFY(!QFileInfo::exists(dir.filePath("osbs")));
        QVERIFY(w.document()->filePath().endsWith("osbs.mission.json"));
        QVERIFY(w.saveAs(dir.filePath("other.json")));  // a .json name is kept as typed
        QVERIFY(QFileInfo::exists(dir.filePath("other.json")));
    }

    // 9: the toolbar's buttons stay where they are as the Undo text changes.
    void theToolbarDoesNotJump() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        auto* bar = w.findChild<QToolBar*>("MainToolBar");
        QVERIFY(bar);
        // The first tool after Undo and Redo (the toolbar may overflow at this width; this one is always shown).
        QAction* select = w.findChild<QAction*>("tool-Select");
        QVERIFY(select);
        QWidget* plan = bar->widgetForAction(select);
        QVERIFY(plan && plan->isVisible());
        QCoreApplication::processEvents();
        const int x0 = plan->x();
        ObstacleSpec o = w.document()->mission().obstacles[0];
        o.radiusM += 0.5;
        w.document()->setObstacle(0, o, "Edit obstacle with a long name for the undo button");
        QCoreApplication::processEvents();
        QCOMPARE(plan->x(), x0);
        w.document()->undoStack()->undo();
        QCoreApplication::processEvents();
        QCOMPARE(plan->x(), x0);
    }

    // 9: the scale bar stays one bar in its corner while the map pans (pixels as the X server has them: a
    // widget's grab() repaints it whole and would not show what scrolling left behind). Under Xvfb only.
    void theScaleBarStaysPutWhilePanning() {
        if (QGuiApplication::platformName() != "xcb") QSKIP("needs the pixels of a real X server (run under xvfb-run with QT_QPA_PLATFORM=xcb)");
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        QWidget* vp = map->viewport();
        PaintCounter painted;
        vp->installEventFilter(&painted);
        map->fitMission();
        vp->update();
        QTRY_VERIFY(painted.paints > 0);
        // The bar's corner of the map: near-white pixels there are the bar and its label (the grid is dark).
        auto whiteInCorner = [&] {
            const QImage img = w.screen()->grabWindow(w.winId()).toImage();
            const QPoint o = vp->mapTo(&w, QPoint(0, 0));
            int n = 0;
            for (int y = vp->height() - 60; y < vp->height(); ++y)
                for (int x = 0; x < 320; ++x) {
                    const QColor c = img.pixelColor(o.x() + x, o.y() + y);
                    n += c.red() > 200 && c.green() > 200 && c.blue() > 200;
                }
            return n;
        };
        const int before = whiteInCorner();
        QVERIFY2(before > 30, qPrintable(QString::number(before)));
        // Pan with the middle button, 12 steps of 6 px to the right and up, painting between steps.
        QPoint at(vp->width() / 2, vp->height() / 2);
        auto mouse = [&](QEvent::Type t, QPoint p, Qt::MouseButton b, Qt::MouseButtons bs) {
            QMouseEvent e(t, QPointF(p), vp->mapToGlobal(QPointF(p)), b, bs, Qt::NoModifier);
            QCoreApplication::sendEvent(vp, &e);
        };
        mouse(QEvent::MouseButtonPress, at, Qt::MiddleButton, Qt::MiddleButton);
        for (int i = 0; i < 12; ++i) {
            at += QPoint(6, -3);
            const int paintsBefore = painted.paints;
            mouse(QEvent::MouseMove, at, Qt::NoButton, Qt::MiddleButton);
            QTRY_VERIFY(painted.paints > paintsBefore);  // the scrolled view painted, step by step
        }
        mouse(QEvent::MouseButtonRelease, at, Qt::MiddleButton, Qt::NoButton);
        QCoreApplication::processEvents();
        // Seen in issue 30: under Xvfb with Qt 6.4 each of these steps repaints the whole viewport (818 x 417), the
        // view scrolling no pixels, so this catches the smear only where the view does scroll its pixels.
        const int after = whiteInCorner();
        QVERIFY2(std::abs(after - before) <= before / 10, qPrintable(QString("white pixels in the corner %1 before, %2 after panning").arg(before).arg(after)));
    }

    // 10: placing an obstacle by click-and-drag is one undo step.
    void placingAnObstacleIsOneStep() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        map->fitMission();
        const size_t n = w.document()->mission().obstacles.size();
        const int steps = w.document()->undoStack()->count();
        map->setTool(MapView::Tool::Obstacle);
        const QPoint c = map->mapFromScene(map->sceneFromGeo(w.document()->mission().takeoff)) + QPoint(60, -40);
        drag(map->viewport(), c, c + QPoint(25, 0));
        QCOMPARE(w.document()->mission().obstacles.size(), n + 1);
        QVERIFY(w.document()->mission().obstacles.back().radiusM > 1.6);
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);
        w.document()->undoStack()->undo();
        QCOMPARE(w.document()->mission().obstacles.size(), n);
    }

    // 12: the table scrolls to an obstacle selected on the map.
    void selectingOnTheMapScrollsTheTable() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("maps/orchard.mission.json")));
        QTableView* t = w.obstacleTable();
        const int last = t->model()->rowCount() - 1;
        QVERIFY(last > 20);
        t->scrollToTop();
        QCoreApplication::processEvents();
        QVERIFY(!t->viewport()->rect().intersects(t->visualRect(t->model()->index(last, 0))));
        w.map()->setSelectedObstacles({last});
        QCoreApplication::processEvents();
        QVERIFY(t->viewport()->rect().intersects(t->visualRect(t->model()->index(last, 0))));
    }

    // 12: the formation preset says what the offsets are.
    void thePresetNamesTheOffsets() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(small()));
        auto* presets = w.formationPanel()->findChild<QComboBox*>("formationPreset");
        QVERIFY(presets);
        QCOMPARE(presets->currentText(), QString("Paper's triangle"));
        w.formationPanel()->applyPreset("Line abreast");
        QCOMPARE(presets->currentText(), QString("Line abreast"));
        auto drones = w.document()->mission().drones;
        drones[0].offsetM.x() = -4;
        w.document()->setDrones(drones);
        QCOMPARE(presets->currentText(), QString("Custom"));
    }

    // 12: Open starts in the mission's folder; the export folder is remembered.
    // Found by the xdotool click-through (tools/clickthrough.sh) on a 1280x800 screen, the window maximised by
    // the window manager: the right-hand panels (Formation, Places, Results / 3D view) need more height than the
    // bottom panels leave them, so Places was drawn over Formation and the 3D view over the chart. On a laptop's
    // 1280x800 every panel gets its own place: the window's minimum fits, and no two panels shown overlap.
    void thePanelsFitA1280x800Screen() {
        QSettings().clear();
        MainWindow w;
        w.setQuiet(true);
        QVERIFY2(w.minimumSizeHint().height() <= 800 && w.minimumSizeHint().width() <= 1280,
                 qPrintable(QString("the window needs %1 x %2").arg(w.minimumSizeHint().width()).arg(w.minimumSizeHint().height())));
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCoreApplication::processEvents();
        QCOMPARE(w.size(), QSize(1280, 800));
        QList<QDockWidget*> shown;
        for (QDockWidget* d : w.findChildren<QDockWidget*>())
            if (d->isVisible() && !d->visibleRegion().isEmpty()) shown << d;
        QVERIFY(shown.size() >= 5);
        for (QDockWidget* d : shown) {
            QVERIFY2(d->widget()->height() >= d->widget()->minimumSizeHint().height() - 1,
                     qPrintable(d->objectName() + " is squeezed below its minimum height"));
            QVERIFY2(!d->geometry().intersects(w.centralWidget()->geometry()), qPrintable(d->objectName() + " covers the map"));
            for (QDockWidget* e : shown)
                QVERIFY2(d == e || !d->geometry().intersects(e->geometry()), qPrintable(d->objectName() + " overlaps " + e->objectName()));
        }
    }

    // The window at a laptop's 1280 x 800 (the click-through's screen), shown.
    static bool showAtLaptopSize(MainWindow& w) {
        w.setQuiet(true);
        w.resize(1280, 800);
        w.show();
        return QTest::qWaitForWindowExposed(&w);
    }

    // Seen in the click-through's screenshots: at 1280 x 800 the Formation table's headers were clipped ("orward m",
    // "afe radius"); each header now fits its column.
    void theFormationHeadersFitAt1280x800() {
        QSettings().clear();  // the default layout (before the window reads the settings)
        MainWindow w;
        QVERIFY(showAtLaptopSize(w));
        QVERIFY(w.openFile(small()));
        QCoreApplication::processEvents();
        auto* t = w.formationPanel()->findChild<QTableWidget*>("formationTable");
        QVERIFY(t);
        for (int c = 0; c < t->columnCount(); ++c)
            QVERIFY2(t->horizontalHeader()->sectionSize(c) >= t->horizontalHeader()->sectionSizeHint(c) - 1,
                     qPrintable(QString("%1: %2 px for %3").arg(t->horizontalHeaderItem(c)->text()).arg(t->horizontalHeader()->sectionSize(c)).arg(t->horizontalHeader()->sectionSizeHint(c))));
    }

    // Found by the click-through: at 1280 x 800 the Obstacles panel showed only the Name column (a resizeDocks at
    // construction did nothing); now all its columns show, sized to their contents, and Restore the default layout
    // gives that width back.
    void theObstaclesPanelShowsAllItsColumnsAt1280x800() {
        QSettings().clear();  // the default layout (before the window reads the settings)
        MainWindow w;
        QVERIFY(showAtLaptopSize(w));
        // Shown empty, then filled (the click-through's new mission from an image, then obstacles placed): the
        // panel follows its columns as they widen.
        QVERIFY(w.openFile(small()));
        QTableView* t = w.obstacleTable();
        auto allShown = [t] { return t->horizontalHeader()->length() <= t->viewport()->width(); };
        QTRY_VERIFY2(allShown(), qPrintable(QString("columns %1 px in %2 px").arg(t->horizontalHeader()->length()).arg(t->viewport()->width())));
        for (int c = 0; c < t->model()->columnCount(); ++c) {
            // Each column as wide as its header and its widest cell (a coordinate's 8 decimals in full).
            QCOMPARE(t->horizontalHeader()->sectionResizeMode(c), QHeaderView::ResizeToContents);
            QVERIFY(t->columnWidth(c) >= t->horizontalHeader()->sectionSizeHint(c) - 1);
            for (int r = 0; r < t->model()->rowCount(); ++r)
                QVERIFY(t->columnWidth(c) >= t->fontMetrics().horizontalAdvance(t->model()->index(r, c).data().toString()));
        }
        auto* dock = w.findChild<QDockWidget*>("ObstaclesDock");
        const int width = dock->width();
        w.resizeDocks({dock}, {80}, Qt::Horizontal);
        QCoreApplication::processEvents();
        QVERIFY(!allShown());
        w.findChild<QAction*>("restoreLayout")->trigger();
        QTRY_VERIFY(allShown());
        QCOMPARE(dock->width(), width);
    }

    // Found by the click-through: on a desktop whose key bindings give QKeySequence::SaveAs no key (a bare X11
    // session, the offscreen platform), Save As had none; Ctrl+Shift+S there.
    void saveAsHasAKeyOnEveryDesktop() {
        MainWindow w;
        QAction* saveAs = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == "Save &As...") saveAs = a;
        QVERIFY(saveAs);
        QVERIFY(!saveAs->shortcut().isEmpty());
        if (QKeySequence(QKeySequence::SaveAs).isEmpty()) QCOMPARE(saveAs->shortcut(), QKeySequence("Ctrl+Shift+S"));
    }

    void dialogsStartWhereTheOperatorWas() {
        QTemporaryDir dir;
        const QString path = dir.filePath("m.mission.json");
        QVERIFY(QFile::copy(small(), path));
        MainWindow w;
        QVERIFY(showWindow(w, path));
        QCOMPARE(QDir(w.fileDialogFolder()).absolutePath(), QDir(dir.path()).absolutePath());
        QVERIFY(planAndWait(w));
        QVERIFY(QDir().mkpath(dir.filePath("out/there")));
        QVERIFY(w.exportPlanTo(dir.filePath("out/there"), false, noonStart()));
        QCOMPARE(w.exportFolder(), dir.filePath("out/there"));
    }
};

QTEST_MAIN(TestGuiDefects)
#include "tst_gui_defects.moc"
