// Issue 32 items 10 and 11 in the app: the Drones panel shows the core's per-drone rows and totals
// (plan/DroneResults.h), a row selected shows on the map and in the profile, a drone's waypoint typed in the table
// or dragged on the map is one undo step that keeps the formation rigid, the edited plan is saved with the mission
// and comes back on Open, a plan marks the mission modified, and the endurance set in the panel judges the battery.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "charts/ProfileView.h"
#include "document/MissionDocument.h"
#include "map/MapView.h"
#include "planning/PlanController.h"
#include "results/DroneResultsPanel.h"
#include "window/MainWindow.h"

#include "mission/MissionJson.h"
#include "mission/Workspace.h"
#include "plan/DroneResults.h"
#include "plan/Planner.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGraphicsItem>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace fp;

namespace {

QString small() { return sourcePath("tests/fixtures/small.mission.json"); }

// The table's row of a drone's path point.
int rowOfPoint(const DroneRowsModel* m, int pathPoint) {
    for (size_t k = 0; k < m->rows().size(); ++k)
        if (m->rows()[k].pathPoint == pathPoint) return int(k);
    return -1;
}

} // namespace

class TestGuiResults : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { isolateAppSettings("tst_gui_results"); }

    void init() {
        const QString problem = requestedLocaleProblem();
        if (!problem.isEmpty()) QFAIL(qPrintable(problem));
    }

    // Every cell is the core's number for that row, in the user's locale; selecting a row rings the drone's
    // waypoint on the map and marks it on its height profile.
    void theTableShowsTheCoresRowsAndASelectedRowShowsOnTheMapAndProfile() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        const auto plan = w.currentPlan();
        const auto core = droneResults(*plan);
        DroneResultsPanel* panel = w.droneResults();
        QCOMPARE(panel->results().size(), core.size());
        const QLocale l;
        for (int d = 0; d < int(core.size()); ++d) {
            panel->setDrone(d);
            const DroneRowsModel* m = panel->model();
            QCOMPARE(m->rowCount(), int(core[size_t(d)].rows.size()));
            for (int k = 0; k < m->rowCount(); ++k) {
                const DroneResultRow& r = core[size_t(d)].rows[size_t(k)];
                auto cell = [&](int c) { return m->data(m->index(k, c), Qt::DisplayRole).toString(); };
                QCOMPARE(cell(DroneRowsModel::Command), QString::fromStdString(r.commandName));
                if (r.hasPosition) {
                    QCOMPARE(cell(DroneRowsModel::Latitude), l.toString(r.latDeg, 'f', 8));
                    QCOMPARE(cell(DroneRowsModel::Altitude), l.toString(r.altM, 'f', 2));
                }
                if (std::isfinite(r.reachedS)) QCOMPARE(cell(DroneRowsModel::Time), l.toString(r.reachedS, 'f', 1));
                if (std::isfinite(r.legClearanceM)) QCOMPARE(cell(DroneRowsModel::Clearance), l.toString(r.legClearanceM, 'f', 2));
                if (std::isfinite(r.speedMps)) QCOMPARE(cell(DroneRowsModel::Speed), l.toString(r.speedMps, 'f', 2));
            }
            QVERIFY2(panel->summaryText().contains(l.toString(core[size_t(d)].flightTimeS, 'f', 1)) &&
                         panel->summaryText().contains(QString::fromStdString(core[size_t(d)].name)),
                     qPrintable(panel->summaryText()));
        }
        // Select UAV2's third waypoint: the map rings it, the profile marks it at its height.
        panel->setDrone(1);
        const int row = rowOfPoint(panel->model(), 3);
        QVERIFY(row >= 0);
        panel->table()->selectRow(row);
        QCOMPARE(w.map()->highlight(), std::make_pair(1, 3));
        const Workspace& ws = *plan->workspace;
        const QPointF at = w.map()->sceneFromGeo(ws.frame.toGeo(Eigen::Vector2d(plan->path.drones[1][3].head<2>())));
        bool ringed = false;
        for (QGraphicsItem* i : w.map()->scene()->items())
            ringed = ringed || (i->data(0).toString() == "highlight" && QLineF(i->pos(), at).length() < 1e-6);
        QVERIFY(ringed);
        const QPointF mark = w.profiles()->highlightedPoint();
        QCOMPARE(mark.y(), plan->path.drones[1][3].z());
        double along = 0;
        for (size_t j = 0; j < 3; ++j) along += (plan->path.drones[1][j + 1] - plan->path.drones[1][j]).head<2>().norm();
        QCOMPARE(mark.x(), along);
    }

    // A plan edit (typed in the table) is one undo step and marks the mission modified; Undo brings the plan as it
    // was (the same object), Redo the edit; Save writes it with the mission, Open brings it back judged again, and
    // the reopened mission is not modified. Typed as the user's locale writes numbers.
    void aDronesRowTypedIsUndoableSavedAndReopened() {
        QTemporaryDir dir;
        const QString path = dir.filePath("edited.mission.json");
        QVERIFY(QFile::copy(small(), path));
        MainWindow w;
        QVERIFY(showWindow(w, path));
        QVERIFY(!w.document()->isModified());
        QVERIFY(planIn(w));
        QVERIFY2(w.document()->isModified() && w.isWindowModified(), "a new plan is not in the file yet");
        QVERIFY(w.saveTo(path));
        QVERIFY(!w.document()->isModified() && !w.isWindowModified());
        const auto planned = w.currentPlan();
        QUndoStack* undo = w.document()->undoStack();
        const int before = undo->index();
        DroneResultsPanel* panel = w.droneResults();
        panel->setDrone(2);
        DroneRowsModel* m = panel->model();
        const int row = rowOfPoint(m, 4);
        QVERIFY(row >= 0 && m->rows()[size_t(row)].editable);
        const DroneResultRow original = m->rows()[size_t(row)];
        const double lat = original.latDeg + 0.000006;  // about 0.66 m north
        const QModelIndex cell = m->index(row, DroneRowsModel::Latitude);
        QVERIFY(m->flags(cell) & Qt::ItemIsEditable);
        QVERIFY(m->setData(cell, QLocale().toString(lat, 'f', 8), Qt::EditRole));
        const auto edited = w.currentPlan();
        QVERIFY(edited && edited != planned && edited->editedByHand);
        QCOMPARE(undo->index(), before + 1);
        QVERIFY(w.document()->isModified() && w.isWindowModified());
        // UAV3's waypoint is where it was typed; the formation's waypoint moved with it, the formation kept its shape.
        const Workspace& ws = *edited->workspace;
        const Eigen::Vector2d want = ws.frame.toLocal({lat, original.lonDeg});
        QVERIFY((edited->path.drones[2][4].head<2>() - want).norm() < 2e-3);
        QVERIFY((edited->path.centroid[4] - planned->path.centroid[4]).head<2>().norm() > 0.5);
        for (size_t a = 0; a < 3; ++a)
            for (size_t b = a + 1; b < 3; ++b)
                QVERIFY(std::abs((edited->path.drones[a][4] - edited->path.drones[b][4]).head<2>().norm() -
                                 (planned->path.drones[a][4] - planned->path.drones[b][4]).head<2>().norm()) < 1e-9);
        QCOMPARE(panel->model()->rows()[size_t(row)].latDeg, edited->schedule.items[2][size_t(row)].latDeg);
        undo->undo();
        QCOMPARE(w.currentPlan(), planned);
        QVERIFY(!w.document()->isModified());  // back to what the file holds
        undo->redo();
        QCOMPARE(w.currentPlan(), edited);
        QVERIFY(w.document()->isModified());
        QVERIFY(w.saveTo(path));
        const MissionLoad file = loadMissionFile(path.toStdString());
        QVERIFY(file.ok && file.mission.plan && file.mission.plan->editedByHand);
        MainWindow again;
        QVERIFY(showWindow(again, path));
        const auto back = again.currentPlan();
        QVERIFY(back && back->editedByHand);
        QVERIFY2(QString::fromStdString(back->message).startsWith("Edited by hand"), back->message.c_str());
        QCOMPARE(back->path.centroid.size(), edited->path.centroid.size());
        for (size_t j = 0; j < back->path.centroid.size(); ++j) QVERIFY((back->path.centroid[j] - edited->path.centroid[j]).norm() < 1e-6);
        QCOMPARE(int(back->status), int(edited->status));
        QVERIFY(!again.document()->isModified() && !again.isWindowModified());
        QVERIFY(again.exportAction()->isEnabled());
        // Results does not say "0 evaluations in 0.00 s" of a plan that came with the mission (the walkthrough on
        // the real tile): it says so; the session's own plan keeps its count.
        QVERIFY2(again.resultsText().contains("Not optimised in this session: the plan came with the mission") &&
                     !again.resultsText().contains("0 evaluations"),
                 qPrintable(again.resultsText()));
        QVERIFY2(w.resultsText().contains(QString("%1 evaluations in").arg(edited->evaluations)), qPrintable(w.resultsText()));
    }

    // A drone's waypoint dragged on the map with Select: one undo step for the drag, the drone where it was put.
    void aDronesWaypointDraggedOnTheMapIsOneStep() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        const auto planned = w.currentPlan();
        const Workspace& ws = *planned->workspace;
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Select);
        const Eigen::Vector2d from = planned->path.drones[0][2].head<2>();
        const Eigen::Vector2d to = from + Eigen::Vector2d(0.0, 1.0);
        QCOMPARE(map->droneWaypointAt(viewOf(map, ws, from)), std::make_pair(0, 2));
        const int before = w.document()->undoStack()->index();
        drag(map->viewport(), viewOf(map, ws, from), viewOf(map, ws, to));
        const auto edited = w.currentPlan();
        QVERIFY(edited && edited != planned && edited->editedByHand);
        QCOMPARE(w.document()->undoStack()->index(), before + 1);
        // within a pixel of where it was dropped (the view's pixels are a few centimetres here)
        const double metresPerPixel = 1.0 / std::abs(map->transform().m11());
        QVERIFY((edited->path.drones[0][2].head<2>() - to).norm() < 2 * metresPerPixel);
        QVERIFY(std::abs(edited->path.drones[0][2].z() - planned->path.drones[0][2].z()) < 1e-4);  // the drone keeps its height
        w.document()->undoStack()->undo();
        QCOMPARE(w.currentPlan(), planned);
    }

    // The endurance typed in the panel is a mission setting (one undo step) and judges the plan's battery at once:
    // one minute is too short for the small mission's flight.
    void aShortEnduranceMakesThePlanNotReady() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        QVERIFY(w.currentPlan()->status == PlanStatus::ReadyToFly);
        DroneResultsPanel* panel = w.droneResults();
        QVERIFY(panel->summaryText().contains("set the endurance"));
        panel->enduranceField()->setValue(1.0);
        emit panel->enduranceField()->editingFinished();
        QCOMPARE(w.document()->mission().flight.enduranceS, std::optional<double>(60.0));
        const auto judged = w.currentPlan();
        QVERIFY(judged);
        QCOMPARE(int(judged->status), int(PlanStatus::NotReady));
        bool named = false;
        for (const Finding& f : judged->verdict.findings) named = named || (f.kind == "endurance" && f.message.find("UAV1 flies") == 0);
        QVERIFY(named);
        QVERIFY2(panel->summaryText().contains("NOT enough"), qPrintable(panel->summaryText()));
        QVERIFY2(w.resultsText().contains("endurance of 60 s") && w.resultsText().contains("(Endurance min and Reserve %, Drones)") &&
                     !w.resultsText().contains("flight.endurance_s"),
                 qPrintable(w.resultsText()));
        w.document()->undoStack()->undo();
        QVERIFY(!w.document()->mission().flight.enduranceS);
        QCOMPARE(panel->enduranceField()->value(), 0.0);
    }
};

QTEST_MAIN(TestGuiResults)
#include "tst_gui_results.moc"
