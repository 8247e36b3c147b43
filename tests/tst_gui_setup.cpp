// The operator's first minutes, clicked through on the real widgets: draw a box, place three obstacles and resize
// one, set the offsets, undo twice, redo once, save, reopen, and compare. Runs offscreen (no Qt3D here).
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "panels/FormationPanel.h"
#include "window/MainWindow.h"
#include <QListWidget>
#include <QDockWidget>
#include "panels/ProblemsPanel.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "imagery/ImageryLoader.h"

#include "geo/LocalFrame.h"
#include "mission/MissionJson.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QAction>
#include <QMenu>
#include <QSettings>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace fp;

namespace {
double metres(const GeoPoint& a, const GeoPoint& b) { return LocalFrame(a).toLocal(b).norm(); }
} // namespace

class TestGuiSetup : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_setup");
    }

    void theToolbarHasItsIcons() {
        // The icons are compiled in and drawn by Qt's SVG icon engine (libqt6svg6): each must render pixels.
        MainWindow w;
        int drawn = 0;
        for (QAction* a : w.findChildren<QAction*>()) {
            if (a->icon().isNull()) continue;
            const QImage img = a->icon().pixmap(20, 20).toImage().convertToFormat(QImage::Format_ARGB32);
            int opaque = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) opaque += qAlpha(img.pixel(x, y)) > 100;
            QVERIFY2(opaque > 10, qPrintable(a->text() + " has an empty icon"));
            ++drawn;
        }
        QVERIFY2(drawn >= 12, qPrintable(QString("%1 actions with icons").arg(drawn)));  // file, undo/redo, tools, plan, cancel, export
        QVERIFY(!w.planAction()->icon().isNull());
        QVERIFY(!w.windowIcon().isNull());
    }

    void setUpAMissionByHand() {
        MainWindow w;
        QVERIFY(showWindow(w));
        MapView* map = w.map();
        MissionDocument* doc = w.document();
        QWidget* vp = map->viewport();
        map->resetTransform();
        map->scale(6, 6);  // 6 px a metre
        map->centerOn(40, -25);
        auto at = [&](double e, double n) { return map->mapFromScene(QPointF(e, -n)); };

        // Invalid until there is a box: Plan is off and says why.
        QVERIFY(!w.planAction()->isEnabled());
        QVERIFY(w.planAction()->toolTip().contains("Cannot plan"));

        // 1. The workspace box, by dragging.
        map->setTool(MapView::Tool::Box);
        drag(vp, at(0, 0), at(80, 50));
        const Mission afterBox = doc->mission();
        QVERIFY(afterBox.workspaceSw.latDeg < afterBox.workspaceNe.latDeg);
        const GeoPoint expectSw = map->geoFromScene(map->mapToScene(at(0, 0))), expectNe = map->geoFromScene(map->mapToScene(at(80, 50)));
        QVERIFY(metres(afterBox.workspaceSw, expectSw) < 0.2);
        QVERIFY(metres(afterBox.workspaceNe, expectNe) < 0.2);

        // Take-off and landing.
        map->setTool(MapView::Tool::Takeoff);
        click(vp, at(8, 8));
        map->setTool(MapView::Tool::Landing);
        click(vp, at(72, 42));

        // 2. Three obstacles, clicked; then the second one's edge dragged out from 1.5 m to about 3 m.
        map->setTool(MapView::Tool::Obstacle);
        click(vp, at(25, 25));
        click(vp, at(40, 20));
        click(vp, at(55, 30));
        QCOMPARE(doc->mission().obstacles.size(), size_t(3));
        QCOMPARE(doc->mission().obstacles[1].radiusM, 1.5);
        map->setTool(MapView::Tool::Select);
        drag(vp, at(41.5, 20), at(43, 20));
        QVERIFY2(std::abs(doc->mission().obstacles[1].radiusM - 3.0) < 0.25, qPrintable(QString::number(doc->mission().obstacles[1].radiusM)));
        const double resized = doc->mission().obstacles[1].radiusM;
        // The table follows the map.
        QCOMPARE(w.obstacleTable()->model()->rowCount(), 3);
        QCOMPARE(w.obstacleTable()->model()->index(1, 3).data().toDouble(), resized);

        // 3. The offsets: the head drone 3 m forward instead of 2, typed into the formation table.
        QTableWidget* drones = w.formationPanel()->table();
        drones->item(0, 2)->setText("3");
        QCOMPARE(doc->mission().drones[0].offsetM.y(), 3.0);
        QVERIFY(doc->isValid());
        QVERIFY(w.planAction()->isEnabled());
        QVERIFY(w.isWindowModified());

        // 4. Undo twice (the offsets, then the resize), redo once (the resize).
        doc->undoStack()->undo();
        QCOMPARE(doc->mission().drones[0].offsetM.y(), 2.0);
        doc->undoStack()->undo();
        QCOMPARE(doc->mission().obstacles[1].radiusM, 1.5);
        doc->undoStack()->redo();
        QCOMPARE(doc->mission().obstacles[1].radiusM, resized);
        QCOMPARE(drones->item(0, 2)->text(), QString("2"));

        // 5. Save, reopen in a fresh window, compare.
        QTemporaryDir dir;
        const QString path = dir.filePath("hand.mission.json");
        QVERIFY(w.saveTo(path));
        QVERIFY(!w.isWindowModified());
        const Mission saved = doc->mission();
        MainWindow again;
        again.setQuiet(true);
        QVERIFY2(again.openFile(path), qPrintable(again.lastError()));
        const Mission& m = again.document()->mission();
        QCOMPARE(m.obstacles.size(), size_t(3));
        QVERIFY(metres(m.workspaceSw, saved.workspaceSw) < 0.01 && metres(m.workspaceNe, saved.workspaceNe) < 0.01);
        QVERIFY(metres(m.takeoff, saved.takeoff) < 0.01 && metres(m.landing, saved.landing) < 0.01);
        for (size_t k = 0; k < 3; ++k) {
            QVERIFY(metres(m.obstacles[k].center, saved.obstacles[k].center) < 0.01);
            QCOMPARE(m.obstacles[k].radiusM, saved.obstacles[k].radiusM);
        }
        QCOMPARE(m.obstacles[1].radiusM, resized);
        QCOMPARE(m.drones[0].offsetM.y(), 2.0);
        QVERIFY(metres(m.obstacles[0].center, map->geoFromScene(map->mapToScene(at(25, 25)))) < 0.2);
    }

    void selectDeleteAndTableEdits() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        MissionDocument* doc = w.document();
        const size_t n = doc->mission().obstacles.size();
        // Select two in the map (click, Ctrl+click), delete with the key, undo brings them back.
        MapView* map = w.map();
        map->fitMission();
        const QPoint a = map->mapFromScene(map->sceneFromGeo(doc->mission().obstacles[0].center));
        const QPoint b = map->mapFromScene(map->sceneFromGeo(doc->mission().obstacles[1].center));
        click(map->viewport(), a);
        send(map->viewport(), QEvent::MouseButtonPress, b, Qt::LeftButton, Qt::ControlModifier);
        send(map->viewport(), QEvent::MouseButtonRelease, b, Qt::NoButton, Qt::ControlModifier);
        QCOMPARE(map->selectedObstacles(), QList<int>({0, 1}));
        QCOMPARE(w.obstacleTable()->selectionModel()->selectedRows().size(), 2);
        QTest::keyClick(map, Qt::Key_Delete);
        QCOMPARE(doc->mission().obstacles.size(), n - 2);
        doc->undoStack()->undo();
        QCOMPARE(doc->mission().obstacles.size(), n);
        // An edit in the table is an undoable step and a problem shows when it is wrong.
        QAbstractItemModel* model = w.obstacleTable()->model();
        QVERIFY(model->setData(model->index(0, 3), -2.0, Qt::EditRole));
        QVERIFY(!doc->isValid());
        QVERIFY(!w.planAction()->isEnabled());
        QVERIFY2(w.planAction()->toolTip().contains("Radius m"), qPrintable(w.planAction()->toolTip()));
        doc->undoStack()->undo();
        QVERIFY(doc->isValid());
        QVERIFY(!model->setData(model->index(0, 3), "wide", Qt::EditRole));  // not a number: refused
    }

    void badFilesDoNotDestroyTheCurrentMission() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("tests/fixtures/small.mission.json")));
        const std::string before = missionToJsonText(w.document()->mission());
        QVERIFY(!w.openFile(sourcePath("tests/fixtures/bad/truncated.json")));
        QVERIFY(w.lastError().contains("truncated.json"));
        QVERIFY(w.lastError().contains("line"));
        QCOMPARE(missionToJsonText(w.document()->mission()), before);
        // A file with only semantic problems opens, with the problems listed, so it can be fixed here.
        QVERIFY(w.openFile(sourcePath("tests/fixtures/bad/negative_radius.json")));
        QVERIFY(!w.document()->isValid());
    }

    void clickingAProblemTakesTheOperatorToIt() {
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("tests/fixtures/small.mission.json")));
        // Take-off 30 m east of the box: a problem on /takeoff.
        Mission m = w.document()->mission();
        m.takeoff = LocalFrame(m.workspaceNe).toGeo(Eigen::Vector2d(30, 0));
        w.document()->apply(m, "take-off out of the box");
        QVERIFY(!w.document()->isValid());
        auto* panel = w.findChild<ProblemsPanel*>();
        QVERIFY(panel);
        QListWidgetItem* takeoff = nullptr;
        for (int i = 0; i < panel->count(); ++i)
            if (panel->item(i)->data(Qt::UserRole).toString() == "/takeoff") takeoff = panel->item(i);
        QVERIFY2(takeoff, "no problem names /takeoff");
        // Look elsewhere first, zoomed in, so the click has something to do.
        MapView* map = w.map();
        map->scale(4, 4);
        map->centerOn(map->sceneFromGeo(m.workspaceSw));
        w.findChild<QDockWidget*>("ProblemsDock")->raise();
        QTest::qWait(50);
        const QRect r = panel->visualItemRect(takeoff);
        QTest::mouseClick(panel->viewport(), Qt::LeftButton, {}, r.center());
        const GeoPoint centre = map->geoFromScene(map->mapToScene(map->viewport()->rect().center()));
        QVERIFY2(metres(centre, m.takeoff) < 1.0, qPrintable(QString("the map's centre is %1 m from the take-off").arg(metres(centre, m.takeoff))));
    }

    void autosaveKeepsUnsavedWork() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("tests/fixtures/small.mission.json")));
        QFile::remove(MainWindow::autosavePath());
        w.autosaveNow();
        QVERIFY(!QFileInfo::exists(MainWindow::autosavePath()));  // nothing unsaved, nothing written
        ObstacleSpec o = w.document()->mission().obstacles[0];
        o.radiusM = 2.5;
        w.document()->setObstacle(0, o, "edit");
        w.autosaveNow();
        QVERIFY(QFileInfo::exists(MainWindow::autosavePath()));
        const MissionLoad back = loadMissionFile(MainWindow::autosavePath().toStdString());
        QVERIFY2(back.parsed, back.errorString().c_str());
        QCOMPARE(back.mission.obstacles[0].radiusM, 2.5);
        QTemporaryDir dir;
        QVERIFY(w.saveTo(dir.filePath("m.json")));
        QVERIFY(!QFileInfo::exists(MainWindow::autosavePath()));  // a save supersedes it
    }

    void openRecentListsTheLastEightNewestFirst() {
        QSettings().remove("recentFiles");
        MainWindow w;
        w.setQuiet(true);
        QTemporaryDir dir;
        QStringList saved;
        for (int i = 0; i < 10; ++i) {
            const QString path = dir.filePath(QString("m%1.mission.json").arg(i));
            QVERIFY2(w.saveAs(path), qPrintable(w.lastError()));
            saved.prepend(QFileInfo(path).absoluteFilePath());
        }
        QVERIFY(w.openFile(saved.at(5)));  // opened again: to the top, not twice
        QMenu* menu = w.findChild<QMenu*>("recentMenu");
        QVERIFY(menu);
        QStringList shown;
        for (QAction* a : menu->actions()) shown << a->toolTip();
        QCOMPARE(shown.size(), 8);
        QCOMPARE(shown.at(0), saved.at(5));
        QCOMPARE(shown.at(1), saved.at(0));
        QCOMPARE(shown.count(saved.at(5)), 1);
        QVERIFY(!shown.contains(saved.at(9)));  // the oldest went
        QCOMPARE(w.fileDialogFolder(), QFileInfo(saved.at(5)).absolutePath());
    }

    void importObstaclesIsOneUndoableStep() {
        MainWindow w;
        w.setQuiet(true);
        QVERIFY(w.openFile(sourcePath("tests/fixtures/small.mission.json")));
        const size_t n = w.document()->mission().obstacles.size();
        QTemporaryDir dir;
        QFile csv(dir.filePath("t.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        csv.write("lon,lat,radius_m,height_m\n109.11490,12.23330,1.2,6\n109.11495,12.23335,oops,6\n");
        csv.close();
        const QString summary = w.importObstaclesFrom(csv.fileName(), "EPSG:4326");
        QVERIFY2(summary.contains("Imported 1 obstacles") && summary.contains("row 2 left out"), qPrintable(summary));
        QCOMPARE(w.document()->mission().obstacles.size(), n + 1);
        w.document()->undoStack()->undo();
        QCOMPARE(w.document()->mission().obstacles.size(), n);
    }

    void largeTilesDrawADetailLayerWhenZoomedIn() {
        // A 5000 x 5000 px tile at 2 cm: the whole-tile picture is capped (about 2.4 cm a pixel), so zoomed in
        // the view draws the visible part again at the tile's own resolution.
        QTemporaryDir dir;
        const std::string tif = dir.filePath("big.tif").toStdString();
        {
            GDALAllRegister();
            GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
            char** co = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
            co = CSLSetNameValue(co, "TILED", "YES");
            GDALDataset* ds = gtiff->Create(tif.c_str(), 5000, 5000, 1, GDT_Byte, co);
            CSLDestroy(co);
            double gt[6] = {294880.0, 0.02, 0, 1353150.0, 0, -0.02};
            ds->SetGeoTransform(gt);
            OGRSpatialReference utm;
            utm.importFromEPSG(32649);
            ds->SetSpatialRef(&utm);
            std::vector<GByte> row(5000);
            bool written = true;
            for (int y = 0; y < 5000; ++y) {
                for (int x = 0; x < 5000; ++x) row[size_t(x)] = GByte((x / 50 + y / 50) % 2 ? 200 : 60);
                written = written && ds->GetRasterBand(1)->RasterIO(GF_Write, 0, y, 5000, 1, row.data(), 5000, 1, GDT_Byte, 0, 0, nullptr) == CE_None;
            }
            QVERIFY(written);
            GDALClose(ds);
        }
        Mission m = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString()).mission;
        m.imageryFile = tif;
        QTemporaryDir missionDir;
        const QString path = missionDir.filePath("big.mission.json");
        std::string err;
        QVERIFY(saveMissionFile(m, path.toStdString(), &err));
        MainWindow w;
        w.setQuiet(true);
        w.resize(1000, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile(path));
        // Open returned before the 25-megapixel tile was warped: that is the imagery thread's work, and its
        // result reaches the map only through the event loop, which has not run since.
        QVERIFY(w.map()->imageryLoading());
        QVERIFY(!w.map()->hasImagery());
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QVERIFY(!w.map()->imageryLoading());
        w.map()->resetTransform();
        w.map()->scale(1, 1);  // 1 px a metre: the capped picture suffices
        w.map()->updateDetailNow();
        w.map()->waitForImagery();
        QCOMPARE(w.map()->detailResolutionM(), 0.0);
        w.map()->scale(100, 100);  // 1 cm a pixel: finer than the tile
        w.map()->centerOn(30, -30);
        w.map()->updateDetailNow();
        w.map()->waitForImagery();
        QVERIFY2(std::abs(w.map()->detailResolutionM() - 0.02) < 1e-3, qPrintable(QString::number(w.map()->detailResolutionM())));
    }

    void aLaterTileReplacesOneStillBeingWarped() {
        // Two tiles asked for one after the other (Open, then Open again before the first arrived): only the
        // second is drawn, and a tile asked for and then cleared (New) never arrives.
        QTemporaryDir dir;
        auto writeTile = [&](const char* name, double eastM) {
            const std::string tif = dir.filePath(name).toStdString();
            GDALAllRegister();
            GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(tif.c_str(), 200, 100, 1, GDT_Byte, nullptr);
            double gt[6] = {eastM, 0.1, 0, 1353150.0, 0, -0.1};
            ds->SetGeoTransform(gt);
            OGRSpatialReference utm;
            utm.importFromEPSG(32649);
            ds->SetSpatialRef(&utm);
            std::vector<GByte> pixels(200 * 100, 128);
            const bool ok = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 200, 100, pixels.data(), 200, 100, GDT_Byte, 0, 0, nullptr) == CE_None;
            GDALClose(ds);
            return ok ? QString::fromStdString(tif) : QString();
        };
        const QString first = writeTile("first.tif", 294880.0), second = writeTile("second.tif", 295880.0);
        QVERIFY(!first.isEmpty() && !second.isEmpty());
        const LocalFrame frame(GeoPoint{12.2, 109.1});
        ImageryLoader loader;
        QSignalSpy drawn(&loader, &ImageryLoader::overviewReady);
        loader.load(first, frame);
        loader.load(second, frame);
        loader.waitUntilIdle();
        QCOMPARE(drawn.count(), 1);
        const QRectF rect = drawn.at(0).at(1).toRectF();
        // 200 px of 0.1 m, give or take the reprojection into the local frame.
        QVERIFY2(std::abs(rect.width() - 20.0) < 0.5, qPrintable(QString::number(rect.width())));
        // The second tile is 1 km east of the first: its rectangle is the one drawn.
        ImageryLoader alone;
        QSignalSpy firstOnly(&alone, &ImageryLoader::overviewReady);
        alone.load(first, frame);
        alone.waitUntilIdle();
        QCOMPARE(firstOnly.count(), 1);
        QVERIFY2(rect.left() - firstOnly.at(0).at(1).toRectF().left() > 900, qPrintable(QString::number(rect.left())));
        alone.load(second, frame);
        alone.clear();
        alone.waitUntilIdle();
        QCOMPARE(firstOnly.count(), 1);
        QVERIFY(!alone.busy());
    }

    void windowShowsTheTileAndTheItems() {
        // Rendered pixels: the sample's tile under the map, the box's yellow outline, an obstacle's ring.
        MainWindow w;
        QVERIFY(showWindow(w, sourcePath("maps/orchard.mission.json")));
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        w.map()->fitMission();
        QCoreApplication::processEvents();
        const QImage shot = w.map()->viewport()->grab().toImage();
        if (qEnvironmentVariableIsSet("FP_SCREENSHOT_DIR")) shot.save(qEnvironmentVariable("FP_SCREENSHOT_DIR") + "/map.png");
        int tile = 0, yellow = 0;
        for (int y = 0; y < shot.height(); ++y)
            for (int x = 0; x < shot.width(); ++x) {
                const QColor c = shot.pixelColor(x, y);
                if (c.red() > 200 && c.green() > 180 && c.blue() < 90) ++yellow;
                if (c.green() > c.blue() + 10 && c.green() > 60 && c.red() < 200) ++tile;  // grass, soil, crowns
            }
        QVERIFY2(tile > shot.width() * shot.height() / 3, qPrintable(QString("tile pixels %1").arg(tile)));
        QVERIFY2(yellow > 50, qPrintable(QString("box pixels %1").arg(yellow)));
        // A tree's crown (green) at the first obstacle's centre.
        const QPoint c = w.map()->mapFromScene(w.map()->sceneFromGeo(w.document()->mission().obstacles[0].center));
        const QColor crown = shot.pixelColor(c);
        QVERIFY2(crown.green() > crown.red() && crown.green() > crown.blue(), qPrintable(crown.name()));
    }
};

QTEST_MAIN(TestGuiSetup)
#include "tst_gui_setup.moc"
