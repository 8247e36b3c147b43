// Planning inside the app: the worker thread's signals, cancel, results on the map, and export identical to the
// command line's for the same seed. Offscreen; every run is bounded by its iterations (the spies' timeouts are
// only a safety net).
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "charts/ConvergenceChart.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "planning/PlanController.h"
#include "charts/ProfileView.h"
#include "dialogs/ExportDialog.h"
#include "panels/FlightPreview.h"
#include <QPushButton>
#include <QSlider>
#include <QToolButton>
#include "view3d/SceneBuilder.h"
#include "dialogs/ComparisonDialog.h"

#include "study/Study.h"
#include "study/StudyReport.h"
#include <QHeaderView>
#include <QTableWidget>
#include "view3d/ThreeDView.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QGeometryRenderer>
#include <QScreen>

#include <QCheckBox>
#include <QLabel>
#include <QComboBox>
#include <QDockWidget>
#include <QPushButton>

#include "mission/MissionJson.h"

#include <QAction>
#include <QProcess>
#include <QSemaphore>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QXmlStreamReader>
#include <QtTest>

using namespace fp;

namespace {
Mission fixture(const char* rel) {
    const MissionLoad l = loadMissionFile(sourcePath(rel).toStdString());
    if (!l.ok) qFatal("%s", l.errorString().c_str());
    return l.mission;
}
// The vertex positions of an entity's geometry, read back from its buffer as the renderer would.
Qt3DCore::QAttribute* positionAttribute(Qt3DCore::QEntity* e) {
    auto* r = e ? e->findChild<Qt3DRender::QGeometryRenderer*>() : nullptr;
    if (!r || !r->geometry()) return nullptr;
    for (auto* a : r->geometry()->attributes())
        if (a->name() == Qt3DCore::QAttribute::defaultPositionAttributeName()) return a;
    return nullptr;
}
int vertexCount(Qt3DCore::QEntity* e) {
    auto* a = positionAttribute(e);
    return a ? int(a->count()) : -1;
}
std::vector<QVector3D> positions(Qt3DCore::QEntity* e) {
    std::vector<QVector3D> out;
    auto* a = positionAttribute(e);
    if (!a) return out;
    const QByteArray data = a->buffer()->data();
    const float* f = reinterpret_cast<const float*>(data.constData());
    for (uint i = 0; i < a->count(); ++i) out.emplace_back(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    return out;
}

QByteArray readAll(const QString& p) {
    QFile f(p);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
}
} // namespace

class TestGuiPlan : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_plan");
        QVERIFY2(requestedLocaleProblem().isEmpty(), qPrintable(requestedLocaleProblem()));
    }

    void workerSignalsArriveInOrderAndTheBestNeverRises() {
        PlanController c;
        QList<IterationReport> reports;
        connect(&c, &PlanController::iteration, this, [&](const IterationReport& r) { reports << r; });
        QSignalSpy done(&c, &PlanController::finished);
        Mission m = fixture("tests/fixtures/small.mission.json");
        c.start(m);
        QVERIFY(c.isRunning());
        QVERIFY(done.wait(60000));
        QVERIFY(!c.isRunning());
        QCOMPARE(reports.size(), m.optimizer.iterations + 1);
        for (int i = 1; i < reports.size(); ++i) {
            QCOMPARE(reports[i].iteration, i);
            QVERIFY(reports[i].best.fitness() <= reports[i - 1].best.fitness());
        }
        QCOMPARE(int(c.lastResult()->status), int(PlanStatus::ReadyToFly));
    }

    void cancelStopsWithinAnIterationAndKeepsTheBest() {
        PlanController c;
        int seen = 0;
        connect(&c, &PlanController::iteration, this, [&](const IterationReport&) {
            if (++seen == 3) c.cancel();
        });
        QSignalSpy done(&c, &PlanController::finished);
        Mission m = fixture("maps/orchard.mission.json");
        m.optimizer.iterations = 100000;  // it would run for minutes if cancel did not work
        c.start(m);
        QVERIFY(done.wait(60000));
        const auto r = c.lastResult();
        QCOMPARE(int(r->status), int(PlanStatus::Cancelled));
        // The optimiser checks the flag before every iteration (tst_planner tests "within one iteration" on the
        // worker's own thread); here the iteration signals reach the GUI thread queued, so on a loaded machine the
        // worker is a few ~1 ms iterations ahead when the cancel is made: bounded far below the 100,000 asked for.
        QVERIFY2(r->optimizer.iterations >= 2 && r->optimizer.iterations < 1000, qPrintable(QString::number(r->optimizer.iterations)));
        QCOMPARE(r->path.centroid.size(), size_t(m.waypoints + 2));
    }

    // Issue 30, point 2: an edit's cancel made after Plan, before the worker has begun the run, is kept (the
    // worker used to clear the flag as it began). The worker thread is held on a job queued ahead of the run, so
    // the cancel certainly comes first; and that run's cancel does not stop the next run.
    void aCancelBeforeTheWorkerBeginsIsKept() {
        PlanController c;
        QSemaphore holding, release;
        auto* gate = new QObject;  // a job on the worker's thread, queued before the run's request
        gate->moveToThread(c.workerThread());
        connect(c.workerThread(), &QThread::finished, gate, &QObject::deleteLater);
        QMetaObject::invokeMethod(gate, [&] { holding.release(); release.acquire(); }, Qt::QueuedConnection);
        holding.acquire();
        QSignalSpy done(&c, &PlanController::finished);
        QList<IterationReport> reports;
        connect(&c, &PlanController::iteration, this, [&](const IterationReport& r) { reports << r; });
        Mission m = fixture("maps/orchard.mission.json");
        m.optimizer.iterations = 100000;  // minutes, if the cancel were lost
        c.start(m);
        c.cancel();
        release.release();
        QVERIFY(done.wait(60000));
        QCOMPARE(int(c.lastResult()->status), int(PlanStatus::Cancelled));
        QCOMPARE(c.lastResult()->optimizer.iterations, 0);
        QVERIFY2(reports.size() <= 1, qPrintable(QString::number(reports.size())));
        // The next run has a token of its own: it runs its whole budget.
        Mission next = fixture("tests/fixtures/small.mission.json");
        reports.clear();
        c.start(next);
        QVERIFY(done.wait(60000));
        QCOMPARE(int(c.lastResult()->status), int(PlanStatus::ReadyToFly));
        QCOMPARE(reports.size(), next.optimizer.iterations + 1);
    }

    void appPlansShowsAndExportsWhatTheCommandLineWrites() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(w.planAction()->isEnabled());
        QVERIFY(!w.exportAction()->isEnabled());
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(!w.planAction()->isEnabled());  // one run at a time
        QVERIFY(w.cancelAction()->isEnabled());
        QVERIFY(done.wait(60000));
        QVERIFY(w.planAction()->isEnabled());
        QVERIFY(w.exportAction()->isEnabled());
        QVERIFY2(w.resultsText().contains(">READY TO FLY<"), qPrintable(w.resultsText()));
        QCOMPARE(w.map()->violatingLegs(), 0);
        QCOMPARE(w.chart()->pointCount(), w.document()->mission().optimizer.iterations + 1);
        QCOMPARE(w.profiles()->seriesCount(), 3 + 2);  // three drones, the band and the ground
        // The ground plane: every obstacle's footprint, the three drones and the centroid.
        QCOMPARE(w.profiles()->groundSeriesCount(), 1 + 3 + 1);  // box, drones, centroid
        QCOMPARE(w.profiles()->footprintCount(), int(w.document()->mission().obstacles.size()));
        {
            // The ground plane is a map: one scale on both axes whatever the dock's shape (fitting it from
            // inside Qt Charts' layout once recursed without end when the tab was shown).
            // As the operator gets there: the plan drawn while the dock is behind another tab, then the dock
            // raised and the H. 6 tab chosen.
            w.resize(1400, 900);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            ProfileView& v = *w.profiles();
            w.findChild<QDockWidget*>("ProfilesDock")->raise();
            v.showGroundPlane();
            auto sameScale = [&] {
                const auto [mx, my] = v.groundMetresPerPixel();
                return mx > 0 && std::abs(mx - my) < 0.05 * mx;
            };
            QTRY_VERIFY_WITH_TIMEOUT(sameScale(), 5000);
            w.findChild<QDockWidget*>("ProfilesDock")->setFloating(true);
            w.findChild<QDockWidget*>("ProfilesDock")->resize(500, 500);  // another shape refits
            QTRY_VERIFY_WITH_TIMEOUT(sameScale(), 5000);
            w.findChild<QDockWidget*>("ProfilesDock")->setFloating(false);
        }
        if (qEnvironmentVariableIsSet("FP_SCREENSHOT_DIR")) {
            w.profiles()->resize(900, 400);
            w.profiles()->grab().save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/profiles.png");
            w.chart()->resize(900, 400);
            w.chart()->grab().save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/convergence.png");
        }
        QTemporaryDir app, cli;
        QVERIFY(w.exportPlanTo(app.path(), false, noonStart()));
        QProcess p;
        p.start(QStringLiteral(FP_CLI), {"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", cli.path(), "--quiet", "--start-utc", "12:00:00"});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        for (const char* f : {"UAV1.waypoints", "UAV2.waypoints", "UAV3.waypoints", "UAV1.plan", "plan.kml", "vehicle.param"}) {
            QVERIFY2(!readAll(app.filePath(f)).isEmpty(), f);
            QVERIFY2(readAll(app.filePath(f)) == readAll(cli.filePath(f)), f);
        }
        {
            // Export puts its files in the folder as one change, as the CLI's plan does (io/FolderTransaction.h): a
            // file an earlier plan's manifest lists and this export does not write goes with it (it would be flown
            // as part of this plan), the operator's own files stay, and nothing is left beside the folder.
            QTemporaryDir parent;
            const QString out = parent.filePath("export");
            QVERIFY(QDir().mkpath(out));
            auto put = [](const QString& path, const QByteArray& text) {
                QFile f(path);
                QVERIFY(f.open(QIODevice::WriteOnly));
                f.write(text);
            };
            put(out + "/UAV9.waypoints", "QGC WPL 110\n");
            put(out + "/MANIFEST.txt", "# an earlier plan\nUAV9.waypoints\t12\n");
            put(out + "/notes.txt", "the operator's own file\n");
            QVERIFY2(w.exportPlanTo(out, false, noonStart()), qPrintable(w.lastError()));
            // The same files as the command line's plan (plan/PlanFolder.h): report.json, so that `simulate` reads an
            // export's folder too, and vehicle.param, the parameters the plan assumes.
            const QStringList expected = {"MANIFEST.txt", "UAV1.plan", "UAV1.waypoints", "UAV2.plan", "UAV2.waypoints",
                                          "UAV3.plan", "UAV3.waypoints", "convergence.csv", "notes.txt", "plan.kml",
                                          "report.json", "vehicle.param"};
            QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden, QDir::Name), expected);
            QCOMPARE(QDir(parent.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), QStringList{"export"});
            QVERIFY2(w.statusBar()->currentMessage().contains("removed UAV9.waypoints"), qPrintable(w.statusBar()->currentMessage()));
            for (const char* f : {"UAV1.waypoints", "UAV3.plan", "plan.kml"}) QVERIFY2(readAll(out + "/" + f) == readAll(cli.filePath(f)), f);
            QCOMPARE(readAll(out + "/notes.txt"), QByteArray("the operator's own file\n"));
            // A read-only folder is refused before anything is touched, and says so.
            QFile::remove(out + "/plan.kml");
            QVERIFY(QFile::setPermissions(out, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
            w.setQuiet(true);
            const bool exported = w.exportPlanTo(out, false, noonStart());
            QFile::setPermissions(out, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
            QVERIFY(!exported);
            QVERIFY2(w.lastError().contains("read-only"), qPrintable(w.lastError()));
            QVERIFY(!QFile::exists(out + "/plan.kml"));
        }
        // The flight preview: the schedule's flight under a slider; the drones on the map where the flight
        // model puts them; the worst moment one click away; play advances time.
        FlightPreview* preview = w.flightPreview();
        QVERIFY(preview->durationS() > 10);
        QCOMPARE(preview->durationS(), w.planner()->lastResult()->schedule.metrics.missionTimeS);
        QVERIFY(preview->plottedPoints() > 100);
        QVERIFY(preview->slider()->isEnabled());
        preview->slider()->setValue(preview->slider()->maximum() / 2);
        const double mid = preview->timeS();
        QVERIFY(std::abs(mid - preview->durationS() / 2) < 0.1);
        const auto& flights = w.planner()->lastResult()->schedule.flights;
        const auto markers = preview->mapMarkerPositions();
        QCOMPARE(markers.size(), flights.size());
        // The preview's time counts from the first drone's switch-on (the flights' clock is the time of day).
        const double clock0 = w.planner()->lastResult()->schedule.metrics.firstSwitchOnS;
        for (size_t i = 0; i < flights.size(); ++i) {
            const auto p = flights[i].positionAt(clock0 + mid);
            const QPointF expected = w.map()->sceneFromGeo(w.planner()->lastResult()->workspace->frame.toGeo(p.head<2>()));
            QVERIFY(QLineF(markers[i], expected).length() < 1e-6);
        }
        QCOMPARE(preview->markers3d(), flights.size());  // spheres in the 3D scene (built offscreen too)
        preview->worstButton()->click();
        QCOMPARE(preview->timeS(), std::clamp(preview->worstMomentS(), 0.0, preview->durationS()));
        QVERIFY(preview->readout().contains("least separation"));
        preview->setTimeS(0);
        preview->playButton()->click();
        QVERIFY(preview->playing());
        QTRY_VERIFY_WITH_TIMEOUT(preview->timeS() > 0, 5000);
        preview->playButton()->click();
        QVERIFY(!preview->playing());
        // 1x, 4x and 16x: a tick of the play timer moves the flight on by that many times its interval.
        QCOMPARE(preview->speedBox()->count(), 3);
        for (double rate : {1.0, 4.0, 16.0}) {
            preview->speedBox()->setCurrentIndex(preview->speedBox()->findData(rate));
            QCOMPARE(preview->playbackRate(), rate);
            preview->setTimeS(1.0);
            preview->playOneTick();
            QVERIFY2(std::abs(preview->timeS() - (1.0 + rate * FlightPreview::kTickS)) < 1e-9, qPrintable(QString::number(preview->timeS())));
        }
        // The export dialog previews exactly what it writes, in the chosen frame and with the speed.
        ExportDialog dialog(w.planner()->lastResult());
        dialog.frameBox()->setCurrentIndex(1);
        dialog.speedBox()->setChecked(true);
        dialog.waitForPreview();
        QVERIFY(dialog.previewText().contains("\t178\t"));           // DO_CHANGE_SPEED
        // One before every NAV_WAYPOINT (the leg's own speed) but home's row and the slot over the take-off spot, the
        // start's NAV_DELAY after the slot, and the flight's time and the model's verdict shown.
        QCOMPARE(dialog.previewText().count("\t178\t"), dialog.previewText().count("\t16\t") - 2);
        QVERIFY(dialog.previewText().contains("\t93\t-1.00000000\t"));
        QVERIFY2(dialog.flightText().startsWith("Flight "), qPrintable(dialog.flightText()));
        QVERIFY(dialog.flightText().contains("formation within"));
        dialog.setFolder(app.path() + "/abs");
        // The small mission states no height above sea level: the absolute frame is refused, and says why.
        QVERIFY(!dialog.exportButton()->isEnabled());
        QVERIFY2(dialog.frameNoteText().contains("Site elevation in Mission settings"), qPrintable(dialog.frameNoteText()));  // the app's control (issue 32)
        QDir().mkpath(dialog.folder());
        w.setQuiet(true);
        QVERIFY(!w.exportPlanTo(dialog.folder(), false, dialog.options()));
        QVERIFY(QDir(dialog.folder()).entryList({"*.waypoints"}).isEmpty());
        // Frame 10: allowed, with QGroundControl's reading of it and the .plan to use there.
        dialog.frameBox()->setCurrentIndex(2);
        dialog.waitForPreview();
        QVERIFY(dialog.previewText().contains("\t0\t10\t16\t"));   // above-terrain rows
        QVERIFY(dialog.previewText().contains("\t178\t"));           // DO_CHANGE_SPEED
        QVERIFY2(dialog.frameNoteText().contains("QGroundControl") && dialog.frameNoteText().contains(".plan"), qPrintable(dialog.frameNoteText()));
        QVERIFY(dialog.exportButton()->isEnabled());
        QVERIFY(!dialog.overrideBox()->isVisible());
        QVERIFY(w.exportPlanTo(dialog.folder(), false, dialog.options()));
        QCOMPARE(QString::fromUtf8(readAll(dialog.folder() + "/UAV1.waypoints")), dialog.previewText());
        // The chart exports.
        QString err;
        QVERIFY(w.chart()->exportCsv(app.filePath("curve.csv"), &err));
        QVERIFY(w.chart()->exportImage(app.filePath("curve.png"), &err));
        QVERIFY(w.chart()->exportImage(app.filePath("curve.svg"), &err));
        QVERIFY(readAll(app.filePath("curve.csv")).count('\n') == w.chart()->pointCount() + 1);
        QVERIFY(readAll(app.filePath("curve.svg")).contains("<svg"));
        // Any edit invalidates the plan: no export of a plan for another mission.
        ObstacleSpec o = w.document()->mission().obstacles[0];
        o.radiusM += 0.1;
        w.document()->setObstacle(0, o, "edit");
        QVERIFY(!w.exportAction()->isEnabled());
    }

    void unsafePlansAreNotExportedWithoutAnOverride() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("tests/fixtures/wall.mission.json")));
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(done.wait(60000));
        QVERIFY(w.resultsText().contains("UNSAFE"));
        QVERIFY(w.map()->violatingLegs() > 0);
        QTemporaryDir dir;
        QVERIFY(!w.exportPlanTo(dir.path(), false, noonStart()));
        QVERIFY2(w.lastError().startsWith("No safe path found") && w.lastError().contains("explicit override"), qPrintable(w.lastError()));
        QVERIFY(QDir(dir.path()).entryList({"*.waypoints"}).isEmpty());
        QVERIFY(w.exportPlanTo(dir.path(), true, noonStart()));
        ExportDialog dialog(w.planner()->lastResult());
        dialog.setFolder(dir.path());
        dialog.waitForPreview();
        QVERIFY(!dialog.exportButton()->isEnabled());  // refused until the override is ticked
        dialog.overrideBox()->setChecked(true);
        QVERIFY(dialog.exportButton()->isEnabled());
    }

    void outOfBandPlansSayWhyAndNeedTheSameOverride() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("tests/fixtures/low-wall.mission.json")));
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(done.wait(60000));
        QVERIFY2(w.resultsText().contains("COLLISION-FREE BUT NOT READY TO FLY"), qPrintable(w.resultsText()));
        QVERIFY2(w.statusBar()->currentMessage().contains("above the altitude band"), qPrintable(w.statusBar()->currentMessage()));
        QTemporaryDir dir;
        QVERIFY(!w.exportPlanTo(dir.path(), false, noonStart()));
        QVERIFY2(w.lastError().startsWith("Collision-free but NOT ready to fly: "), qPrintable(w.lastError()));
        QCOMPARE(w.lastError().count("ready to fly", Qt::CaseInsensitive), 1);  // said once (issue 32: it was said twice)
        QVERIFY(QDir(dir.path()).entryList({"*.waypoints"}).isEmpty());
        ExportDialog dialog(w.planner()->lastResult());
        dialog.setFolder(dir.path());
        dialog.waitForPreview();
        QVERIFY2(dialog.warningText().startsWith("Collision-free but NOT ready to fly: "), qPrintable(dialog.warningText()));
        QCOMPARE(dialog.warningText().count("NOT ready to fly"), 1);  // said once (issue 32: it was doubled)
        QVERIFY(dialog.warningText().contains("above the altitude band"));
        QVERIFY(!dialog.exportButton()->isEnabled());
        dialog.overrideBox()->setChecked(true);
        QVERIFY(dialog.exportButton()->isEnabled());
        QVERIFY(w.exportPlanTo(dir.path(), true, noonStart()));
        QCOMPARE(QDir(dir.path()).entryList({"*.waypoints"}).size(), 3);
    }

    void sceneBuilderMakesTheExpectedEntities() {
        // Offscreen: the entity tree only, no Qt3DWindow (it would crash without a display).
        PlanController c;
        QSignalSpy done(&c, &PlanController::finished);
        c.start(fixture("tests/fixtures/small.mission.json"));
        QVERIFY(done.wait(60000));
        const auto plan = c.lastResult();
        Qt3DCore::QEntity root;
        QImage tile(64, 64, QImage::Format_RGBA8888);
        tile.fill(Qt::green);
        const SceneContent content = buildScene(&root, *plan->workspace, plan.get(), tile);
        QVERIFY(content.terrain && content.textured);
        QCOMPARE(content.obstacles, int(plan->workspace->obstacles.size()));
        QCOMPARE(content.paths, 1 + int(plan->path.drones.size()));
        QCOMPARE(content.triangles, int(plan->path.centroid.size()));
        auto named = [&](const QString& n) { return root.findChild<Qt3DCore::QEntity*>(n, Qt::FindDirectChildrenOnly); };
        QVERIFY(named("terrain"));
        QVERIFY(named("box"));
        QVERIFY(named("paths"));
        QVERIFY(named("triangles"));
        // The geometry is batched: one entity for the paths, one for the triangles, one per obstacle kind.
        const auto obstacles = plan->workspace->obstacles;
        std::vector<const Obstacle*> inspected;
        for (const Obstacle& o : obstacles) if (o.inspect) inspected.push_back(&o);
        QVERIFY(!inspected.empty());
        QCOMPARE(vertexCount(named("paths")), 2 * int(plan->path.drones.size() + 1) * int(plan->path.centroid.size() - 1));
        QCOMPARE(vertexCount(named("triangles")), 2 * int(plan->path.drones.size()) * int(plan->path.centroid.size()));
        QCOMPARE(vertexCount(named("obstacles inspected")), kCylinderVertices * int(inspected.size()));
        // The first inspected obstacle's cylinder has its radius and height and stands on the ground: its vertices
        // lie at most its radius from its centre (the rim exactly) and span from its foot to its top.
        const std::vector<QVector3D> v = positions(named("obstacles inspected"));
        const Obstacle& o = *inspected.front();
        double rimMax = 0, yMin = 1e9, yMax = -1e9;
        for (int k = 0; k < kCylinderVertices; ++k) {
            const QVector3D& p = v[size_t(k)];
            rimMax = std::max(rimMax, std::hypot(double(p.x()) - o.centerM.x(), -double(p.z()) - o.centerM.y()));
            yMin = std::min(yMin, double(p.y()));
            yMax = std::max(yMax, double(p.y()));
        }
        QVERIFY2(std::abs(rimMax - o.radiusM) < 1e-3, qPrintable(QString("rim %1 m, radius %2 m").arg(rimMax).arg(o.radiusM)));
        QVERIFY(std::abs(yMax - o.topM) < 1e-3);
        QVERIFY(std::abs(yMin - (o.topM - o.heightM)) < 1e-3);
        // The centroid's first leg starts at the plan's first point (toScene: y up, z = -north).
        const std::vector<QVector3D> p = positions(named("paths"));
        QVERIFY(std::abs(double(p[0].x()) - plan->path.centroid[0].x()) < 1e-3);
        QVERIFY(std::abs(double(p[0].y()) - plan->path.centroid[0].z()) < 1e-3);
        QVERIFY(std::abs(-double(p[0].z()) - plan->path.centroid[0].y()) < 1e-3);
        // Without a plan: the terrain, obstacles and box only.
        Qt3DCore::QEntity bare;
        const SceneContent noPlan = buildScene(&bare, *plan->workspace, nullptr, QImage());
        QCOMPARE(noPlan.paths, 0);
        QVERIFY(!noPlan.textured);
    }

    void threeDViewSaysWhyWhenItCannotRender() {
        if (QGuiApplication::platformName() != "offscreen") QSKIP("only meaningful without a display");
        ThreeDView v;
        QVERIFY(!v.rendering());
        QVERIFY(v.message().contains("OpenGL"));
        // The message is what it shows, in place of a 3D window.
        auto* label = v.findChild<QLabel*>();
        QVERIFY(label);
        QCOMPARE(label->text(), v.message());
        QVERIFY(v.findChildren<QWidget*>().size() == 1);
        // The scene is still built (a mission and its plan), and emptied when there is no workspace.
        const Mission m = fixture("tests/fixtures/small.mission.json");
        const auto plan = std::make_shared<const PlanResult>(planMission(m));
        QVERIFY(plan->workspace);
        v.show(m, plan->workspace, plan);
        QVERIFY(!v.rendering());
        auto direct = [&](const char* name) { return v.sceneRoot()->findChild<Qt3DCore::QEntity*>(name, Qt::FindDirectChildrenOnly); };
        QVERIFY(direct("mission"));
        QVERIFY(direct("plan"));
        QVERIFY(direct("mission")->findChild<Qt3DCore::QEntity*>("terrain"));
        v.show(m, nullptr, nullptr);
        QVERIFY(!direct("mission"));
        QVERIFY(!direct("plan"));
        QCOMPARE(label->text(), v.message());
    }

    void threeDViewRendersTerrainAndPaths() {
        // Pixels only on a real X server (ctest runs this under Xvfb with the xcb platform).
        if (QGuiApplication::platformName() != "xcb") {
            // Offscreen there are no pixels to look at (ctest's tst_gui_plan_xvfb runs this under Xvfb); here the
            // view must fall back to its message rather than make a window.
            QVERIFY(!ThreeDView().rendering());
            return;
        }
        PlanController c;
        QSignalSpy done(&c, &PlanController::finished);
        Mission m = fixture("maps/orchard.mission.json");
        c.start(m);
        QVERIFY(done.wait(60000));
        ThreeDView v;
        QVERIFY(v.rendering());
        v.resize(800, 500);
        v.QWidget::show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        Diagnostics d;
        v.show(m, c.lastResult()->workspace, c.lastResult());
        auto coloured = [&] {
            const QImage shot = v.screen()->grabWindow(0, v.mapToGlobal(QPoint(0, 0)).x(), v.mapToGlobal(QPoint(0, 0)).y(), v.width(), v.height()).toImage();
            if (qEnvironmentVariableIsSet("FP_SCREENSHOT_DIR")) shot.save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/threed.png");
            int terrain = 0, yellow = 0;
            for (int y = 0; y < shot.height(); y += 2)
                for (int x = 0; x < shot.width(); x += 2) {
                    const QColor p = shot.pixelColor(x, y);
                    if (p.green() > 60 && p.green() > p.blue() + 10) ++terrain;
                    if (p.red() > 200 && p.green() > 150 && p.blue() < 100) ++yellow;
                }
            return terrain > 2000 && yellow > 20;
        };
        QTRY_VERIFY_WITH_TIMEOUT(coloured(), 10000);
    }

    void comparisonDialogRunsTheStudy() {
        ComparisonDialog dialog(fixture("tests/fixtures/small.mission.json"));
        dialog.setRuns(2);
        dialog.setAlgorithms({"gepso", "pso", "tlbo"});
        QSignalSpy done(&dialog, &ComparisonDialog::finished);
        dialog.start();
        QVERIFY(dialog.isRunning());
        QVERIFY(done.wait(120000));
        QVERIFY(dialog.result() && dialog.result()->ok);
        QCOMPARE(dialog.summaryTable()->rowCount(), 3);
        QCOMPARE(dialog.summaryTable()->item(0, 0)->text(), QString("gepso"));
        // The same numbers as the study itself.
        const auto summary = studySummary(*dialog.result());
        QCOMPARE(dialog.summaryTable()->item(1, 1)->text(), QString::number(summary[1].mean, 'f', 2));
    }

    // Cancel stops a study that would run for many minutes (50 runs of 2,000 rounds each) at its next round, and a
    // dialog closed during a study waits for that, not for the study: neither hangs or crashes.
    void aComparisonIsCancelledAndItsDialogClosedWhileRunning() {
        const Mission small = fixture("tests/fixtures/small.mission.json");
        ComparisonDialog dialog(small);
        dialog.setRuns(50);
        dialog.setBudget(2000);
        dialog.setAlgorithms({"gepso"});
        QSignalSpy done(&dialog, &ComparisonDialog::finished);
        QVERIFY(dialog.start());
        QVERIFY(!dialog.start());  // one study at a time
        QPushButton* cancel = nullptr;
        for (QPushButton* b : dialog.findChildren<QPushButton*>())
            if (b->text() == "Cancel") cancel = b;
        QVERIFY(cancel && cancel->isEnabled());
        cancel->click();
        QVERIFY(done.wait(120000));
        QVERIFY(!dialog.isRunning());
        QVERIFY(dialog.result());
        QVERIFY(dialog.result()->cancelled);
        auto* closing = new ComparisonDialog(small);
        closing->setRuns(50);
        closing->setBudget(2000);
        closing->setAlgorithms({"gepso"});
        QVERIFY(closing->start());
        delete closing;
    }

    void comparisonDialogComparesReadingsOfOneAlgorithm() {
        ComparisonDialog dialog(fixture("tests/fixtures/small.mission.json"));
        dialog.setRuns(2);
        // Two readings of GEPSO side by side, as the CLI's tokens; the first is the p-values' reference.
        dialog.setAlgorithms({"gepso+inertia=constant", "gepso"});
        QString err;
        QCOMPARE(dialog.algorithmTokens(&err), QStringList({"gepso+inertia=constant", "gepso"}));
        QSignalSpy done(&dialog, &ComparisonDialog::finished);
        QVERIFY(dialog.start());
        QVERIFY(done.wait(120000));
        QVERIFY(dialog.result() && dialog.result()->ok);
        QCOMPARE(dialog.summaryTable()->rowCount(), 2);
        QCOMPARE(dialog.summaryTable()->item(0, 0)->text(), QString("gepso+inertia=constant"));
        QCOMPARE(dialog.summaryTable()->item(0, 6)->text(), QString("-"));
        // The same study the command line runs for those tokens: the same means.
        StudySpec spec;
        spec.algorithms = {"gepso+inertia=constant", "gepso"};
        spec.runs = 2;
        const auto direct = studySummary(runStudy(fixture("tests/fixtures/small.mission.json"), spec), "gepso+inertia=constant");
        QCOMPARE(dialog.summaryTable()->item(0, 1)->text(), QString::number(direct[0].mean, 'f', 2));
        QCOMPARE(dialog.summaryTable()->item(1, 1)->text(), QString::number(direct[1].mean, 'f', 2));
    }

    // Issue 32 item 13: Save results writes what `compare --out` writes for the same study (its own writers), and the
    // chart as PNG and SVG. Two runs of 5 iterations each: bounded by the budget, not the clock.
    void comparisonResultsAreSavedAsTheCommandLineWritesThem() {
        ComparisonDialog dialog(fixture("tests/fixtures/small.mission.json"));
        dialog.show();
        dialog.setRuns(2);
        dialog.setBudget(5);
        dialog.setAlgorithms({"gepso", "pso"});
        QTemporaryDir app, cli;
        QString err;
        QVERIFY(!dialog.saveResults(app.path(), &err));  // nothing to save before a run, and it says so
        QVERIFY2(err.contains("Run"), qPrintable(err));
        QSignalSpy done(&dialog, &ComparisonDialog::finished);
        QVERIFY(dialog.start());
        QVERIFY(done.wait(120000));
        QVERIFY(dialog.result() && dialog.result()->ok);
        QVERIFY2(dialog.saveResults(app.filePath("saved"), &err), qPrintable(err));
        QProcess p;
        p.start(QStringLiteral(FP_CLI), {"compare", sourcePath("tests/fixtures/small.mission.json"), "--out", cli.path(), "--quiet",
                                         "--runs", "2", "--iterations", "5", "--algorithms", "gepso,pso"});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        // curves.csv byte for byte; summary.csv's header and every row but the last column, the wall time.
        QCOMPARE(readAll(app.filePath("saved/curves.csv")), readAll(cli.filePath("curves.csv")));
        const QList<QByteArray> mine = readAll(app.filePath("saved/summary.csv")).split('\n');
        const QList<QByteArray> theirs = readAll(cli.filePath("summary.csv")).split('\n');
        QCOMPARE(mine.size(), 4);  // header, gepso, pso, and the empty piece after the last newline
        QCOMPARE(mine.size(), theirs.size());
        QCOMPARE(mine[0], theirs[0]);
        QVERIFY(mine[0].endsWith(",wall_time_s"));
        for (int r = 1; r < mine.size(); ++r)
            QCOMPARE(mine[r].left(mine[r].lastIndexOf(',')), theirs[r].left(theirs[r].lastIndexOf(',')));
        QVERIFY(mine[1].startsWith("gepso,2,") && mine[2].startsWith("pso,2,"));
        QVERIFY(!readAll(app.filePath("saved/summary.md")).isEmpty());
        // The chart: a PNG that loads, and an SVG that is XML and carries the chart's title.
        QImage png(app.filePath("saved/convergence.png"));
        QVERIFY(!png.isNull());
        QVERIFY(png.width() >= 300 && png.height() >= 150);
        const QByteArray svg = readAll(app.filePath("saved/convergence.svg"));
        QXmlStreamReader xml(svg);
        bool sawSvg = false, sawTitle = false;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("svg")) sawSvg = true;
            if (xml.isStartElement() && xml.name() == QLatin1String("title")) sawTitle = xml.readElementText() == dialog.chartTitle();
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(sawSvg);
        QVERIFY(dialog.chartTitle().contains("2 runs"));
        QVERIFY(sawTitle);
        // No temporary file is left beside them (the writes are atomic: written aside, then renamed).
        QCOMPARE(QDir(app.filePath("saved")).entryList(QDir::Files).size(), 5);
    }

    // Under Xvfb: the comparison dialog, after a run, fits a 1280 x 800 screen with its Save results button in
    // sight; FP_SCREENSHOT_DIR gets it for the user guide.
    void comparisonDialogFitsAt1280x800() {
        ComparisonDialog dialog(fixture("tests/fixtures/small.mission.json"));
        dialog.setRuns(3);
        dialog.setBudget(20);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QSignalSpy done(&dialog, &ComparisonDialog::finished);
        QVERIFY(dialog.start());
        QVERIFY(done.wait(120000));
        QVERIFY2(dialog.minimumSizeHint().height() <= 800 - 60, qPrintable(QString::number(dialog.minimumSizeHint().height())));  // a title bar and a panel still fit
        QVERIFY(dialog.minimumSizeHint().width() <= 1280);
        dialog.resize(dialog.width(), std::min(dialog.height(), 740));
        QApplication::processEvents();
        auto* save = dialog.findChild<QPushButton*>("saveComparison");
        QVERIFY(save && save->isEnabled() && save->isVisible());
        QVERIFY(dialog.rect().contains(save->geometry().translated(save->parentWidget()->mapTo(&dialog, QPoint(0, 0)))));
        QVERIFY(dialog.width() <= 1280 && dialog.height() <= 800 - 60);
        // Every header of the summary whole ("Settles at round" was cut at the dialog's smallest width).
        QHeaderView* header = dialog.summaryTable()->horizontalHeader();
        for (int c = 0; c < header->count(); ++c)
            QVERIFY2(header->sectionSize(c) >= header->sectionSizeHint(c),
                     qPrintable(dialog.summaryTable()->horizontalHeaderItem(c)->text() + QString(": %1 of %2 px").arg(header->sectionSize(c)).arg(header->sectionSizeHint(c))));
        const QString shots = qEnvironmentVariable("FP_SCREENSHOT_DIR");
        if (!shots.isEmpty()) {
            dialog.move(0, 0);
            QTest::qWait(200);
            QCOMPARE(QProcess::execute("import", {"-window", "root", shots + "/comparison-dialog.png"}), 0);
        }
    }

    void comparisonDialogRefusesABadParameterAndSaysWhich() {
        ComparisonDialog dialog(fixture("tests/fixtures/small.mission.json"));
        dialog.setAlgorithms({"pso", "gepso+inertai=constant"});
        QVERIFY(!dialog.start());
        QVERIFY(!dialog.isRunning());
        QVERIFY2(dialog.errorText().contains("Row 2") && dialog.errorText().contains("inertai") &&
                     dialog.errorText().contains("known: ") && dialog.errorText().contains("inertia"),
                 qPrintable(dialog.errorText()));
        dialog.setAlgorithms({"gepso+psi=-3"});
        QVERIFY(!dialog.start());
        QVERIFY2(dialog.errorText().contains("psi"), qPrintable(dialog.errorText()));
        dialog.setAlgorithms({"tlbo", "tlbo"});
        QVERIFY(!dialog.start());
        QVERIFY2(dialog.errorText().contains("repeats"), qPrintable(dialog.errorText()));
    }

    void theBestPathSoFarShowsWhilePlanning() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("maps/orchard.mission.json")));
        Mission m = w.document()->mission();
        m.optimizer.iterations = 100000;  // long enough to look at it mid-run; cancelled below
        w.document()->apply(m, "long run");
        QSignalSpy best(w.planner(), &PlanController::bestPath);
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(best.wait(60000));
        const auto first = best.first().first().value<std::shared_ptr<const BestPathReport>>();
        QVERIFY(first && first->workspace);
        QCOMPARE(first->path.centroid.size(), size_t(m.waypoints + 2));
        // Drawn on the next preview tick: on the map, and in the 3D scene in place of a plan.
        QTRY_VERIFY_WITH_TIMEOUT(w.map()->showsPreview(), 10000);
        auto direct = [&](const char* name) { return w.threeD()->sceneRoot()->findChild<Qt3DCore::QEntity*>(name, Qt::FindDirectChildrenOnly); };
        QVERIFY(direct("preview"));
        QVERIFY(w.planner()->isRunning());
        w.cancelAction()->trigger();
        QVERIFY(done.wait(60000));
        // The result replaces the preview everywhere, and says it is the best so far of a cancelled run.
        QVERIFY(w.resultsText().contains("CANCELLED"));
        QVERIFY2(w.statusBar()->currentMessage().contains("best path so far"), qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(!w.map()->showsPreview());
        QVERIFY(direct("plan"));
        QVERIFY(!direct("preview"));
    }

    // Editing cancels the run, and no best-so-far path of the old mission is drawn over the edited one, not even
    // one already on its way when the edit was made. The preview's timer is fired at once (no wait for its
    // 250 ms tick that a slow machine could outlast), and one such path is replayed through the planner's signal.
    void editingDuringARunCancelsIt() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("maps/orchard.mission.json")));
        Mission m = w.document()->mission();
        m.optimizer.iterations = 100000;
        w.document()->apply(m, "long run");
        auto* tick = w.findChild<QTimer*>("previewTimer");
        QVERIFY(tick);
        auto fireTick = [&] {  // the preview's next tick, now; false if it did not fire
            if (!tick->isActive()) return true;
            tick->start(0);
            return QTest::qWaitFor([&] { return !tick->isActive(); });
        };
        QSignalSpy best(w.planner(), &PlanController::bestPath);
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(best.wait(60000));
        const auto stale = best.last().first().value<std::shared_ptr<const BestPathReport>>();
        QVERIFY(stale && stale->workspace);
        // Before the edit a best path is drawn on the tick: what the checks below would see if it were not stopped.
        QVERIFY(fireTick());
        QTRY_VERIFY_WITH_TIMEOUT(w.map()->showsPreview(), 10000);
        ObstacleSpec o = w.document()->mission().obstacles[0];
        o.heightM += 1;
        w.document()->setObstacle(0, o, "edit during the run");
        QVERIFY(!w.map()->showsPreview());
        emit w.planner()->bestPath(stale);  // made before the edit, arriving after it
        QVERIFY(fireTick());
        QVERIFY(!w.map()->showsPreview());
        QVERIFY(done.wait(60000));
        emit w.planner()->bestPath(stale);
        QVERIFY(fireTick());
        QVERIFY(!w.map()->showsPreview());
        QCOMPARE(int(w.planner()->lastResult()->status), int(PlanStatus::Cancelled));
        QVERIFY(w.resultsText().contains("changed"));
        QVERIFY(!w.exportAction()->isEnabled());
    }
};

QTEST_MAIN(TestGuiPlan)
#include "tst_gui_plan.moc"
