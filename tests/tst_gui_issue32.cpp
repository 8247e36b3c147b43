// Issue 32's defects in the app, each on the real widgets, offscreen (the 3D view's entity tree, not its pixels:
// a Qt3DWindow cannot be made offscreen); the export dialog's layout again on a real X server.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "window/MainWindow.h"
#include "charts/ConvergenceChart.h"
#include "dialogs/ExportDialog.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "panels/PlacesPanel.h"
#include "planning/PlanController.h"
#include "text/ProblemText.h"
#include "view3d/SceneBuilder.h"
#include "view3d/ThreeDView.h"

#include "export/WaypointsWriter.h"
#include "mission/MissionJson.h"
#include "mission/Workspace.h"
#include "plan/Planner.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QTechnique>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QGraphicsItem>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace fp;

namespace {

QString sample() { return sourcePath("maps/orchard.mission.json"); }
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }

// Undo of the last step (the tests' drag).
void undo_(MainWindow& w) { w.document()->undoStack()->undo(); }

// The tooltips of the map's items that say something about a safety cylinder (the red legs').
QStringList cylinderTips(MapView* map) {
    QStringList tips;
    for (QGraphicsItem* i : map->scene()->items())
        if (i->toolTip().contains("safety cylinder")) tips << i->toolTip();
    return tips;
}

// The vertex positions of an entity's mesh, read back from its buffer as the renderer reads them.
std::vector<QVector3D> positions(const Qt3DCore::QEntity* e) {
    std::vector<QVector3D> out;
    auto* r = e ? e->findChild<Qt3DRender::QGeometryRenderer*>() : nullptr;
    if (!r || !r->geometry()) return out;
    for (auto* a : r->geometry()->attributes()) {
        if (a->name() != Qt3DCore::QAttribute::defaultPositionAttributeName()) continue;
        const QByteArray data = a->buffer()->data();
        const float* f = reinterpret_cast<const float*>(data.constData());
        for (uint i = 0; i < a->count() && 3 * (i + 1) * sizeof(float) <= size_t(data.size()); ++i) out.emplace_back(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    }
    return out;
}

// What the 3D view holds for the mission, as the renderer will draw it: every entity it would draw named, and for
// the obstacles' meshes each cylinder's foot and top. Empty when something is amiss, with why in problem.
struct SceneCheck {
    QStringList entities;       // the names of the enabled entities under the scene's root, depth first
    // Entities drawn without writing depth: what is drawn after them in the same place covers them, so how they
    // look depends on the order the renderer takes the entities in, which changes when entities are rebuilt.
    QStringList withoutDepth;
    int cylinders = 0;          // obstacles drawn, over both meshes
    double worstHeightErrorM = 0.0;  // the largest |drawn height - obstacle height| over the cylinders
    bool box = false;
};

bool writesNoDepth(const Qt3DCore::QEntity* e) {
    for (auto* m : e->componentsOfType<Qt3DRender::QMaterial>())
        if (m->effect())
            for (auto* t : m->effect()->techniques())
                for (auto* pass : t->renderPasses())
                    for (auto* state : pass->renderStates())
                        if (qobject_cast<Qt3DRender::QNoDepthMask*>(state) && state->isEnabled()) return true;  // a switched-off state is not applied
    return false;
}

void collect(const Qt3DCore::QEntity* e, SceneCheck& c) {
    for (QObject* o : e->children())
        if (auto* child = qobject_cast<Qt3DCore::QEntity*>(o); child && child->isEnabled()) {
            if (!child->objectName().isEmpty()) c.entities << child->objectName();
            if (writesNoDepth(child)) c.withoutDepth << child->objectName();
            collect(child, c);
        }
}

SceneCheck checkScene(ThreeDView* view, const Workspace& ws) {
    SceneCheck c;
    collect(view->sceneRoot(), c);
    std::vector<const Obstacle*> inspected, other;
    for (const Obstacle& o : ws.obstacles) (o.inspect ? inspected : other).push_back(&o);
    for (const auto& [name, list] : {std::pair{QString("obstacles inspected"), inspected}, std::pair{QString("obstacles other"), other}}) {
        const auto meshes = view->sceneRoot()->findChildren<Qt3DCore::QEntity*>(name);
        std::vector<QVector3D> v;
        for (auto* m : meshes)
            if (m->isEnabled()) v = positions(m);
        for (size_t k = 0; k < list.size() && (k + 1) * kCylinderVertices <= v.size(); ++k) {
            double lo = 1e9, hi = -1e9;
            for (int i = 0; i < kCylinderVertices; ++i) {
                lo = std::min(lo, double(v[k * kCylinderVertices + size_t(i)].y()));
                hi = std::max(hi, double(v[k * kCylinderVertices + size_t(i)].y()));
            }
            c.worstHeightErrorM = std::max(c.worstHeightErrorM, std::abs((hi - lo) - list[k]->heightM));
            ++c.cylinders;
        }
    }
    c.box = c.entities.contains("box");
    return c;
}

} // namespace

class TestGuiIssue32 : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_issue32");
    }

    // Defect 1: the verdict numbered obstacles from 0 ("obstacle 3") where the table and the map say "pole 35" or
    // "tree 2". A waypoint dragged onto tree 2: the results, the status bar and the red legs' tooltips name every
    // obstacle they blame by the mission's name for it, never by a number.
    void theMapTheTableAndTheVerdictNameOneObstacle() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        const auto planned = w.currentPlan();
        const Workspace& ws = *planned->workspace;
        QCOMPARE(QString::fromStdString(w.document()->mission().obstacles[1].name), QString("tree 2"));
        QStringList names;
        for (const ObstacleSpec& o : w.document()->mission().obstacles) names << QString::fromStdString(o.name);
        auto namesOne = [&](const QString& text) {
            for (const QString& n : names)
                if (text.contains(n + "'s safety cylinder")) return true;
            return false;
        };
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Select);
        const size_t j = planned->path.centroid.size() / 2;
        drag(map->viewport(), viewOf(map, ws, planned->path.centroid[j].head<2>()), viewOf(map, ws, ws.obstacles[1].centerM));
        QCOMPARE(int(w.currentPlan()->status), int(PlanStatus::Unsafe));
        const QRegularExpression index("obstacle [0-9]");
        QVERIFY2(namesOne(w.resultsText()) && !w.resultsText().contains(index), qPrintable(w.resultsText()));
        const QString status = w.statusBar()->currentMessage();
        QVERIFY2(namesOne(status) && !status.contains(index), qPrintable(status));
        const QStringList tips = cylinderTips(map);
        QVERIFY(!tips.isEmpty());
        for (const QString& t : tips) QVERIFY2(namesOne(t) && !t.contains(index), qPrintable(t));
    }

    // Defect 6: a waypoint drag could not be undone (Undo was disabled), a later mission edit threw the edited
    // plan away for good, and the edit's verdict blamed the optimiser ("No safe path found ... check that a
    // corridor exists"). Now the drag is an undo step, a mission edit sets the plan aside until Undo brings the
    // mission back, and the verdict speaks of the edit.
    void planEditsAreUndoStepsAndSurviveAMissionEditsUndo() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        const auto planned = w.currentPlan();
        const Workspace& ws = *planned->workspace;
        QUndoStack* undo = w.document()->undoStack();
        const int before = undo->index();
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Select);
        const size_t j = planned->path.centroid.size() / 2;
        drag(map->viewport(), viewOf(map, ws, planned->path.centroid[j].head<2>()), viewOf(map, ws, ws.obstacles[1].centerM));
        const auto edited = w.currentPlan();
        QVERIFY(edited && edited != planned);
        QCOMPARE(int(edited->status), int(PlanStatus::Unsafe));
        QVERIFY2(w.resultsText().contains("Edited by hand. The edited path is NOT safe") && !w.resultsText().contains("No safe path found") &&
                     !w.resultsText().contains("corridor"),
                 qPrintable(w.resultsText()));
        QVERIFY(undo->canUndo());
        QCOMPARE(undo->index(), before + 1);
        undo->undo();
        QCOMPARE(w.currentPlan(), planned);
        QCOMPARE(w.map()->violatingLegs(), 0);
        undo->redo();
        QCOMPARE(w.currentPlan(), edited);
        QVERIFY(w.resultsText().contains("The edited path is NOT safe"));
        // A mission edit after it: the plan is set aside, and Undo of the edit brings the edited plan back.
        Mission m = w.document()->mission();
        m.obstacles[0].heightM += 1.0;
        w.document()->apply(m, "taller tree 1");
        QVERIFY(!w.currentPlan());
        QVERIFY(!w.exportAction()->isEnabled());
        QVERIFY2(w.resultsText().contains("Undo"), qPrintable(w.resultsText()));
        undo->undo();
        QCOMPARE(w.currentPlan(), edited);
        QVERIFY(w.exportAction()->isEnabled());
        undo->undo();
        QCOMPARE(w.currentPlan(), planned);
        undo->redo();
        undo->redo();
        QVERIFY(!w.currentPlan());  // the taller tree again: no plan is for it
        // The export dialog's verdict of the edited plan speaks of the edit as well.
        undo->undo();
        ExportDialog dialog(w.currentPlan());
        dialog.waitForPreview();
        QVERIFY2(dialog.warningText().contains("The edited path is NOT safe") && !dialog.warningText().contains("corridor"),
                 qPrintable(dialog.warningText()));
    }

    // Defect 3: messages named fields the app does not have ("set takeoff_heading_deg", "add site_elevation_amsl_m",
    // "report.json lists them all" before anything was exported). Every message the app shows names a control it has.
    void messagesNameTheAppsControls() {
        const QRegularExpression fileName("\\b[a-z]+(?:_[a-z0-9]+)+\\b|--[a-z]|report\\.json");
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        // The take-off at the box's west edge: UAV2's spot is outside the box.
        Mission m = w.document()->mission();
        const LocalFrame f(m.workspaceSw);
        const Eigen::Vector2d t = f.toLocal(m.takeoff);
        m.takeoff = f.toGeo(Eigen::Vector2d(0.5, t.y()));
        w.document()->apply(m, "take-off at the edge");
        bool outside = false;
        for (const Diagnostic& d : w.document()->problems().items) {
            const QString line = problemText(d, w.document()->mission()).line();
            outside = outside || line.contains("outside the workspace box");
            QVERIFY2(!line.contains(fileName), qPrintable(line));
        }
        QVERIFY(outside);
        w.document()->undoStack()->undo();
        // A plan with many findings: the results list them all, in the app's words.
        QVERIFY(planIn(w));
        const auto planned = w.currentPlan();
        const Workspace& ws = *planned->workspace;
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Select);
        const size_t j = planned->path.centroid.size() / 2;
        drag(map->viewport(), viewOf(map, ws, planned->path.centroid[j].head<2>()), viewOf(map, ws, ws.obstacles[1].centerM));
        int shown = 0;
        for (const Finding& x : w.currentPlan()->verdict.findings)
            if (x.severity != FindingSeverity::Note) {
                ++shown;
                QVERIFY2(w.resultsText().contains(QString::fromStdString(x.message).toHtmlEscaped()), x.message.c_str());
            }
        QVERIFY(shown > 2);
        QVERIFY2(!w.resultsText().contains(fileName), qPrintable(w.resultsText()));
        QVERIFY2(!w.statusBar()->currentMessage().contains(fileName), qPrintable(w.statusBar()->currentMessage()));
        // The export's absolute frame on a terrain without a datum: refused, naming the app's Site elevation.
        undo_(w);
        ExportDialog dialog(w.currentPlan());
        dialog.frameBox()->setCurrentIndex(int(AltitudeFrame::Absolute));
        dialog.waitForPreview();
        QVERIFY2(dialog.frameNoteText().contains("Site elevation in Mission settings") && !dialog.frameNoteText().contains(fileName),
                 qPrintable(dialog.frameNoteText()));
        for (const QString& text : {dialog.flightText(), dialog.warningText()}) QVERIFY2(!text.contains(fileName), qPrintable(text));
    }

    // Defect 4: Mission settings said "(amsl)" of a DEM that states no datum and of flat ground, and the absolute
    // frame was refused for want of a datum no panel could set. The label says what is known; Site elevation sets it.
    void theDatumIsSaidAsItIsAndCanBeSet() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        auto* label = w.findChild<QLabel*>("terrainLabel");
        auto* site = w.findChild<QDoubleSpinBox*>("siteElevation");
        QVERIFY(label && site);
        QVERIFY2(!label->text().contains("amsl") && label->text().contains("no sea-level datum"), qPrintable(label->text()));
        QVERIFY(site->isEnabled());
        QCOMPARE(site->text(), QString("not stated"));
        // A DEM that states no datum, and flat ground: no datum either. (The DEM copied: GDAL leaves an .aux.xml.)
        QTemporaryDir dir;
        const QString dem = dir.filePath("dem.tif");
        QVERIFY(QFile::copy(sourcePath("maps/orchard-dem.tif"), dem));
        QVERIFY(w.setDemFile(dem));
        QVERIFY2(!label->text().contains("amsl") && label->text().contains("no sea-level datum"), qPrintable(label->text()));
        w.document()->undoStack()->undo();
        Mission flat = w.document()->mission();
        flat.terrain.kind = TerrainSpec::Kind::Flat;
        w.document()->apply(flat, "flat");
        QVERIFY2(!label->text().contains("amsl") && label->text().contains("no sea-level datum"), qPrintable(label->text()));
        w.document()->undoStack()->undo();
        // The site elevation, typed: one undo step, the label and the export's absolute frame follow.
        const int steps = w.document()->undoStack()->index();
        site->setValue(12.0);
        emit site->editingFinished();
        QCOMPARE(w.document()->undoStack()->index(), steps + 1);
        QVERIFY(w.document()->mission().siteElevationAmslM && *w.document()->mission().siteElevationAmslM == 12.0);
        QVERIFY2(label->text().contains("site elevation"), qPrintable(label->text()));
        QVERIFY(planIn(w));
        ExportDialog dialog(w.currentPlan());
        dialog.frameBox()->setCurrentIndex(int(AltitudeFrame::Absolute));
        dialog.waitForPreview();
        QVERIFY2(dialog.frameNoteText().startsWith("Absolute altitudes from the mission's site elevation, 12.000 m above sea level at take-off (Site elevation, Mission settings)"),
                 qPrintable(dialog.frameNoteText()));
        // Back to "not stated" with the spin box's lowest value.
        site->setValue(site->minimum());
        emit site->editingFinished();
        QVERIFY(!w.document()->mission().siteElevationAmslM);
    }

    // Defect 8, the chart: the legend said "gepso seed 1" of every run and kept the runs of the mission before an
    // Open; the best cost's axis went below 0 when the best fell close to it.
    void theChartTellsRunsApartStaysAtOrAboveZeroAndStartsAfreshOnOpen() {
        ConvergenceChart chart;
        auto report = [](int it, double cost) {
            IterationReport r;
            r.iteration = it;
            r.evaluations = it * 10;
            r.best.feasible = true;
            r.best.collisionFree = true;
            r.best.total = cost;
            r.meanFitness = 10 * cost;
            return r;
        };
        for (double last : {40.0, 55.0}) {
            chart.beginRun("gepso seed 1", 20);
            for (int it = 1; it <= 20; ++it) chart.addReport(report(it, it == 20 ? last : 1000.0 - 45.0 * it));
            chart.flush();
        }
        QVERIFY2(chart.yAxisMin() >= 0.0, qPrintable(QString::number(chart.yAxisMin())));
        const QStringList legend = chart.legendEntries();
        QCOMPARE(legend.size(), 2);
        QVERIFY2(legend[0] != legend[1] && legend[0].contains("best 40.00") && legend[1].contains("best 55.00"), qPrintable(legend.join(" | ")));
        // In the window: Open another mission, and the runs of this one go.
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        QCOMPARE(w.chart()->runCount(), 1);
        QVERIFY(w.openFile(sample()));
        QCOMPARE(w.chart()->runCount(), 0);
    }

    // Defect 8: the status bar kept the last mission's cursor coordinates after New and Open.
    void theStatusBarForgetsTheLastMissionsCoordinates() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        w.map()->fitMission();
        QMouseEvent move(QEvent::MouseMove, QPointF(w.map()->viewport()->rect().center()), QPointF(w.map()->viewport()->mapToGlobal(w.map()->viewport()->rect().center())),
                         Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(w.map()->viewport(), &move);
        auto coordinates = [&] {
            QStringList texts;
            for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
                if (l->text().contains(QRegularExpression("^-?[0-9]+\\.[0-9]{7}, ")) || l->text().startsWith("E ")) texts << l->text();
            return texts;
        };
        QVERIFY2(!coordinates().isEmpty(), "the cursor's coordinates are shown");
        w.document()->newMission();
        QVERIFY2(coordinates().isEmpty(), qPrintable(coordinates().join(" | ")));
        QApplication::sendEvent(w.map()->viewport(), &move);
        QVERIFY(w.openFile(sample()));
        QVERIFY2(coordinates().isEmpty(), qPrintable(coordinates().join(" | ")));
    }

    // Defect 8: a new obstacle copied the file's last row (the sample's is a shed: danger 1.5, not inspected,
    // radius 3.4848) rather than the last one placed; with none placed yet, an ordinary tree.
    void aNewObstacleIsLikeTheLastOnePlaced() {
        MainWindow w;
        QVERIFY(showWindow(w, sample()));
        MapView* map = w.map();
        map->fitMission();
        const Mission& before = w.document()->mission();
        const ObstacleSpec fileLast = before.obstacles.back();
        const GeoPoint c{0.5 * (before.workspaceSw.latDeg + before.workspaceNe.latDeg), 0.5 * (before.workspaceSw.lonDeg + before.workspaceNe.lonDeg)};
        const ObstacleSpec first = map->newObstacleAt(c);
        QVERIFY2(first.kind == "tree" && first.inspect && first.danger == 1.0 && first.radiusM == 1.5, first.kind.c_str());
        QVERIFY(first.radiusM != fileLast.radiusM);
        // One placed with the tool, and dragged to 2.5 m: the next is like it.
        map->setTool(MapView::Tool::Obstacle);
        const QPoint at = map->mapFromScene(map->sceneFromGeo(c));
        const GeoPoint east{c.latDeg, c.lonDeg + 2.5 / (111320.0 * std::cos(c.latDeg * M_PI / 180.0))};  // 2.5 m east
        drag(map->viewport(), at, map->mapFromScene(map->sceneFromGeo(east)));
        const ObstacleSpec placed = w.document()->mission().obstacles.back();
        QVERIFY(std::abs(placed.radiusM - 2.5) < 0.3);
        const ObstacleSpec next = map->newObstacleAt(c);
        QCOMPARE(next.radiusM, placed.radiusM);
        QCOMPARE(next.kind, placed.kind);
        // Another mission: nothing placed in it yet.
        QVERIFY(w.openFile(small()));
        QCOMPARE(map->newObstacleAt(c).radiusM, 1.5);
    }

    // Defect 8: the recovery prompt did not say which file the unsaved work was on.
    void theRecoveryPromptNamesTheFile() {
        QTemporaryDir dir;
        const QString file = dir.filePath("orchard-copy.mission.json");
        QVERIFY(QFile::copy(sample(), file));
        {
            MainWindow w;
            QVERIFY(showWindow(w, file));
            Mission m = w.document()->mission();
            m.waypoints += 1;
            w.document()->apply(m, "one more waypoint");
            w.autosaveNow();
        }
        MainWindow again;
        const QString q = again.recoveryQuestion();
        QVERIFY2(q.contains("orchard-copy.mission.json") && q.contains(QDir::toNativeSeparators(dir.path())), qPrintable(q));
        QFile::remove(MainWindow::autosavePath());
    }

    // Defect 8: a new, empty mission listed only the box among its problems; it lacks the take-off and landing too.
    void aNewMissionListsAllItLacks() {
        MainWindow w;
        QVERIFY(showWindow(w));
        w.document()->newMission();
        QStringList lines;
        for (const Diagnostic& d : w.document()->problems().items)
            if (d.isError()) lines << problemText(d, w.document()->mission()).line();
        const QString all = lines.join("\n");
        QVERIFY2(all.contains("no workspace box yet") && all.contains("no take-off yet") && all.contains("no landing yet"), qPrintable(all));
    }

    // Defect 8: Go to centred the map and left no mark of where the typed position is.
    void goToLeavesAMark() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        const Mission& m = w.document()->mission();
        const GeoPoint g = LocalFrame(m.workspaceSw).toGeo(Eigen::Vector2d(20, 15));
        auto marks = [&] {
            QList<QGraphicsItem*> found;
            for (QGraphicsItem* i : w.map()->scene()->items())
                if (i->data(0).toString() == "goto") found << i;
            return found;
        };
        QVERIFY(marks().isEmpty());
        typeInto(w.places()->goToField(), QString("%1, %2").arg(g.latDeg, 0, 'f', 8).arg(g.lonDeg, 0, 'f', 8));
        QTest::keyClick(w.places()->goToField(), Qt::Key_Return);
        QCOMPARE(marks().size(), 1);
        const QPointF at = marks().front()->pos(), want = w.map()->sceneFromGeo(g);
        QVERIFY2(std::hypot(at.x() - want.x(), at.y() - want.y()) < 0.05, qPrintable(QString("%1,%2 vs %3,%4").arg(at.x()).arg(at.y()).arg(want.x()).arg(want.y())));  // typed to 8 decimals
        QVERIFY(marks().front()->toolTip().startsWith("Go to: "));
        // It stays through edits, and goes with the mission.
        Mission edited = m;
        edited.waypoints += 1;
        w.document()->apply(edited, "one more waypoint");
        QCOMPARE(marks().size(), 1);
        w.document()->newMission();
        QVERIFY(marks().isEmpty());
    }

    // Defect 5: after retyping the landing the cylinders were drawn as stubs, back after Ctrl+Z; on the real tile
    // they vanished after a resize. The cylinders were see-through without writing depth, so the terrain covered
    // them whenever the renderer drew it after them, an order that changes as entities are rebuilt or a frame is
    // redrawn. The scene after each edit holds one mission (the terrain, every obstacle at its height, the box),
    // and every entity of it writes depth: it looks the same in any order.
    void theThreeDSceneKeepsItsObstaclesAfterEdits() {
        MainWindow w;
        QVERIFY(showWindow(w, sample()));
        MissionDocument* doc = w.document();
        const int n = int(doc->mission().obstacles.size());
        auto expectWhole = [&](const char* when) {
            const SceneCheck c = checkScene(w.threeD(), *doc->workspace());
            QVERIFY2(c.entities.count("mission") == 1, qPrintable(QString("%1: %2").arg(when, c.entities.join(", "))));
            QVERIFY2(c.entities.count("terrain") == 1, qPrintable(QString("%1: %2").arg(when, c.entities.join(", "))));
            QVERIFY2(c.box, qPrintable(QString("%1: no box in %2").arg(when, c.entities.join(", "))));
            QVERIFY2(c.cylinders == n, qPrintable(QString("%1: %2 of %3 obstacles").arg(when).arg(c.cylinders).arg(n)));
            QVERIFY2(c.worstHeightErrorM < 1e-3, qPrintable(QString("%1: a cylinder %2 m off its height").arg(when).arg(c.worstHeightErrorM)));
            QVERIFY2(c.withoutDepth.isEmpty(), qPrintable(QString("%1: drawn without depth, so covered by what is drawn after: %2").arg(when, c.withoutDepth.join(", "))));
        };
        expectWhole("opened");
        QLineEdit* landing = w.places()->field(PlacesPanel::Place::Landing);
        const GeoPoint l = doc->mission().landing;
        typeInto(landing, QString("%1, %2").arg(l.latDeg + 5e-7, 0, 'f', 8).arg(l.lonDeg, 0, 'f', 8));
        QVERIFY(doc->undoStack()->canUndo());
        expectWhole("the landing retyped");
        doc->undoStack()->undo();
        expectWhole("undone");
        doc->undoStack()->redo();
        expectWhole("redone");
    }

    // Item 12: a .plan's geofence holds what ArduCopter's fence store does (the box and 20 circles); the export
    // dialog says how many obstacles that leaves out and how far the nearest of them is, as the CLI does, and the
    // export's report.json says the same. A scene the fence holds whole says nothing.
    void theExportSaysWhatTheGeofenceLeavesOut() {
        {
            MainWindow w;
            QVERIFY(showWindow(w, small()));
            QVERIFY(planIn(w));
            ExportDialog dialog(w.currentPlan());
            dialog.waitForPreview();
            QVERIFY2(dialog.fenceNoteText().isEmpty(), qPrintable(dialog.fenceNoteText()));
        }
        MainWindow w;
        QVERIFY(showWindow(w, sample()));
        QVERIFY(planIn(w));
        ExportDialog dialog(w.currentPlan());
        dialog.waitForPreview();
        const QString note = dialog.fenceNoteText();
        QVERIFY2(note.startsWith("Geofence: 16 of 36 exclusion circles left out; the nearest is ") && note.contains(" m from any drone's path"),
                 qPrintable(note));
        QVERIFY2(note.contains("does not reach a left-out one without leaving its path by more than"), qPrintable(note));
        QTemporaryDir dir;
        QVERIFY(w.exportPlanTo(dir.path(), dialog.overrideUnsafe(), dialog.options()));
        QFile report(dir.filePath("report.json"));
        QVERIFY(report.open(QIODevice::ReadOnly));
        const QJsonObject fence = QJsonDocument::fromJson(report.readAll()).object()["geofence"].toObject();
        QCOMPARE(fence["note"].toString(), note);
        QCOMPARE(fence["exclusion_circles"].toInt(), 20);
        QFile plan(dir.filePath("UAV1.plan"));
        QVERIFY(plan.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(plan.readAll()).object()["geoFence"].toObject()["circles"].toArray().size(), 20);
    }
};

QTEST_MAIN(TestGuiIssue32)
#include "tst_gui_issue32.moc"
