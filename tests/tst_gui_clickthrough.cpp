// The operator's whole job on the real tile, on a real X server (Xvfb): a new mission from
// ../shared/maps/OSBS_029.tif (40 m of pines in Florida), the take-off and landing typed into Places, five
// obstacles clicked on tree crowns, a line formation, Plan, a waypoint dragged, Export (the files checked by
// tools/check_mission_files.py with QGroundControl's rules), Save and reopen. With FP_SCREENSHOT_DIR set it
// writes screenshots (guide-*.png). The user guide's pictures come from the same job done from outside the app
// with xdotool (tools/clickthrough.sh). Skips without the shared tile or without X.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "dialogs/ExportDialog.h"
#include "panels/FormationPanel.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "panels/PlacesPanel.h"
#include "planning/PlanController.h"

#include "geo/CoordinateText.h"
#include "geo/LocalFrame.h"
#include "mission/MissionJson.h"
#include "mission/Workspace.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QProcess>
#include <QScreen>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace fp;

namespace {
// A drag with the display painting between steps (what the screenshots show).
void slowDrag(QWidget* w, QPoint from, QPoint to) {
    send(w, QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int i = 1; i <= 8; ++i) {
        send(w, QEvent::MouseMove, from + (to - from) * i / 8, Qt::LeftButton);
        QTest::qWait(20);
    }
    send(w, QEvent::MouseButtonRelease, to, Qt::NoButton);
}
// The screen as the operator sees it (the 3D view too, which a widget's grab() leaves black).
void shot(QWidget& w, const char* name) {
    if (auto* window = qobject_cast<MainWindow*>(&w)) window->map()->waitForImagery();
    QTest::qWait(300);
    if (!qEnvironmentVariableIsSet("FP_SCREENSHOT_DIR")) return;
    w.screen()->grabWindow(w.winId(), 0, 0, w.width(), w.height()).save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/guide-" + name + ".png");
}
} // namespace

class TestGuiClickthrough : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_clickthrough");
    }

    void aMissionOverTheRealTileFromStartToFlight() {
        if (QGuiApplication::platformName() != "xcb") QSKIP("needs a real X server (xvfb-run, QT_QPA_PLATFORM=xcb)");
        const QString tile = sharedPath("maps/OSBS_029.tif");
        REQUIRE_SHARED_FILE(tile);
        MainWindow w;
        w.setQuiet(true);
        w.resize(1500, 950);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        shot(w, "empty");

        // 1. File > New mission from image.
        QVERIFY2(w.newMissionFromImage(tile), qPrintable(w.lastError()));
        MissionDocument* doc = w.document();
        MapView* map = w.map();
        map->waitForImagery();
        QVERIFY(map->hasImagery());
        const GeoPoint sw = doc->mission().workspaceSw;
        const LocalFrame frame(sw);
        shot(w, "new-from-image");

        // 2. Take-off and landing typed into Places (west and east of the stand).
        auto at = [&](double e, double n) { return QString::fromStdString(formatLatLon(frame.toGeo(Eigen::Vector2d(e, n)))); };
        typeInto(w.places()->field(PlacesPanel::Place::Takeoff), at(4, 20));
        typeInto(w.places()->field(PlacesPanel::Place::Landing), at(36, 20));
        QVERIFY(LocalFrame(doc->mission().takeoff).toLocal(frame.toGeo(Eigen::Vector2d(4, 20))).norm() < 0.01);

        // 3. Five obstacles clicked on crowns (metres east, north of the image's south-west corner), 1.2 m radius:
        // the first is set in the table, the next four follow it.
        map->fitMission();
        QTest::qWait(100);
        map->setTool(MapView::Tool::Obstacle);
        const Eigen::Vector2d crowns[5] = {{6.8, 30.8}, {17.5, 22.0}, {24.0, 17.5}, {30.0, 29.0}, {10.0, 11.0}};
        auto viewAt = [&](const Eigen::Vector2d& en) { return map->mapFromScene(map->sceneFromGeo(frame.toGeo(en))); };
        click(map->viewport(), viewAt(crowns[0]));
        ObstacleSpec first = doc->mission().obstacles.back();
        first.radiusM = 1.2;
        first.heightM = 8.0;
        doc->setObstacle(0, first, "first crown");
        for (int k = 1; k < 5; ++k) click(map->viewport(), viewAt(crowns[k]));
        map->setTool(MapView::Tool::Select);
        QCOMPARE(doc->mission().obstacles.size(), size_t(5));
        QCOMPARE(doc->mission().obstacles[4].radiusM, 1.2);
        QCOMPARE(doc->mission().obstacles[4].heightM, 8.0);
        shot(w, "obstacles");

        // 4. A line formation, chosen from the Shape list.
        auto* shape = w.formationPanel()->findChild<QComboBox*>("formationPreset");
        shape->setFocus();
        shape->setCurrentIndex(1);
        emit shape->activated(1);
        QCOMPARE(shape->currentText(), QString("Line abreast"));
        QCOMPARE(doc->mission().drones[0].offsetM.x(), -3.0);
        QVERIFY2(doc->isValid(), qPrintable(QString::fromStdString(doc->problems().toString())));

        // 5. Plan.
        QSignalSpy done(w.planner(), &PlanController::finished);
        QVERIFY(w.planAction()->isEnabled());
        w.planAction()->trigger();
        QVERIFY(done.wait(120000));
        QVERIFY(w.currentPlan());
        const auto planned = w.currentPlan();
        w.findChild<QDockWidget*>("ResultsDock")->raise();
        shot(w, "planned");

        // 6. A waypoint dragged 1.5 m north; the verdict follows.
        const auto& c = planned->path.centroid;
        const size_t j = c.size() / 2;
        const Workspace& ws = *planned->workspace;
        auto viewOfLocal = [&](const Eigen::Vector2d& en) { return map->mapFromScene(map->sceneFromGeo(ws.frame.toGeo(en))); };
        const QPoint from = viewOfLocal(c[j].head<2>());
        QCOMPARE(map->waypointAt(from), int(j));
        slowDrag(map->viewport(), from, viewOfLocal(c[j].head<2>() + Eigen::Vector2d(0, 1.5)));
        QVERIFY(w.currentPlan() != planned);
        QVERIFY(w.resultsText().contains("Edited by hand"));
        shot(w, "edited");

        // 7. Export (the dialog as the operator sees it, then the files), checked by QGroundControl's rules.
        QTemporaryDir dir;
        const QString out = dir.filePath("plan-output");
        QDir().mkpath(out);
        {
            ExportDialog dialog(w.currentPlan(), &w);
            dialog.setFolder(out);
            dialog.show();
            QVERIFY(QTest::qWaitForWindowExposed(&dialog));
            dialog.waitForPreview();
            QTest::qWait(200);
            if (qEnvironmentVariableIsSet("FP_SCREENSHOT_DIR"))
                dialog.screen()->grabWindow(dialog.winId()).save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/guide-export.png");
        }
        const bool ready = w.currentPlan()->status == PlanStatus::ReadyToFly;
        QVERIFY2(w.exportPlanTo(out, !ready, noonStart()), qPrintable(w.lastError()));
        QStringList files;
        for (const char* d : {"UAV1", "UAV2", "UAV3"}) files << out + "/" + d + ".waypoints" << out + "/" + d + ".plan";
        QProcess check;
        check.start("python3", QStringList{sourcePath("tools/check_mission_files.py"), "--reader", "qgc"} + files);
        QVERIFY(check.waitForFinished(60000));
        QVERIFY2(check.exitCode() == 0, check.readAllStandardOutput().constData());

        // 8. Save, reopen: the same mission.
        QVERIFY(w.saveAs(dir.filePath("osbs")));
        MainWindow again;
        again.setQuiet(true);
        QVERIFY(again.openFile(dir.filePath("osbs.mission.json")));
        QCOMPARE(missionToJsonText(again.document()->mission()), missionToJsonText(doc->mission()));
        again.map()->waitForImagery();
        QVERIFY(again.map()->hasImagery());
        qInfo("verdict: %s", w.currentPlan()->message.c_str());
    }
};

QTEST_MAIN(TestGuiClickthrough)
#include "tst_gui_clickthrough.moc"
