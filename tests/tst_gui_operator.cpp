// What an operator expects of the app (issue 13), on the real widgets, offscreen: typed and pasted coordinates,
// Go to, a new mission from an image, imagery set from the app, zoom buttons, the right-click menu, the ruler,
// obstacles like the last one, the View menu bringing panels back, the user guide under Help.
#include "TestPaths.h"
#include "GuiTestWindow.h"
#include "TestRasters.h"

#include "dialogs/ComparisonDialog.h"
#include "dialogs/ExportDialog.h"
#include "dialogs/FetchImageryDialog.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "document/RasterChoice.h"
#include "panels/ObstacleTableModel.h"
#include "panels/PlacesPanel.h"
#include "planning/PlanController.h"
#include "panels/ProblemsPanel.h"

#include "geo/LocalFrame.h"
#include "mission/MissionJson.h"
#include "mission/Workspace.h"
#include "raster/GeoRaster.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTabBar>
#include <QTableView>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolButton>
#include <QtTest>

using namespace fp;

namespace {
double metres(const GeoPoint& a, const GeoPoint& b) { return LocalFrame(a).toLocal(b).norm(); }
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }
QAction* actionNamed(QMenu* m, const QString& startsWith) {
    for (QAction* a : m->actions())
        if (a->text().startsWith(startsWith)) return a;
    return nullptr;
}
// A 3-band aerial image 200 m x 120 m in UTM 49N over the fixture's orchard, 0.5 m pixels.
std::string writeAerial(const QString& dir) {
    const std::string tif = (dir + "/aerial.tif").toStdString();
    GDALAllRegister();
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(tif.c_str(), 400, 240, 3, GDT_Byte, nullptr);
    double gt[6] = {294840.0, 0.5, 0, 1353240.0, 0, -0.5};
    ds->SetGeoTransform(gt);
    OGRSpatialReference utm;
    utm.importFromEPSG(32649);
    ds->SetSpatialRef(&utm);
    std::vector<GByte> px(400 * 240);
    for (int b = 1; b <= 3; ++b) {
        for (int i = 0; i < 400 * 240; ++i) px[size_t(i)] = GByte(b == 2 ? 140 : 70 + (i % 400) / 8);
        if (ds->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, 400, 240, px.data(), 400, 240, GDT_Byte, 0, 0, nullptr) != CE_None) return {};
    }
    GDALClose(ds);
    return tif;
}
// Every control an operator can change or press under root that has no tooltip, named by its class, object
// name and text (a label's buddy text or the button's own). Qt's own parts of a control (a spin box's line edit, a
// scroll bar, a dock's title buttons, a table's corner button) are not the operator's and are left out; a table's
// column headers count, each needing a tooltip from its model.
QStringList bareControls(QWidget* root) {
    QStringList bare;
    auto name = [](QWidget* w) {
        QString text;
        if (auto* b = qobject_cast<QAbstractButton*>(w)) text = b->text();
        return QString("%1 \"%2\" %3").arg(w->metaObject()->className(), w->objectName(), text);
    };
    for (QWidget* w : root->findChildren<QWidget*>()) {
        QWidget* parent = w->parentWidget();
        const bool qtPart = qobject_cast<QAbstractSpinBox*>(parent) || qobject_cast<QComboBox*>(parent) || qobject_cast<QTabBar*>(parent) ||
                            qobject_cast<QDockWidget*>(parent) && qobject_cast<QAbstractButton*>(w) ||
                            qobject_cast<QAbstractItemView*>(parent) && qobject_cast<QAbstractButton*>(w) ||
                            qobject_cast<QScrollBar*>(w) || qobject_cast<QTabBar*>(w) || w->inherits("QDockWidgetTitleButton") ||
                            w->inherits("QToolBarExtension") || (parent && parent->inherits("QAbstractItemView") && !qobject_cast<QAbstractButton*>(w) && w->objectName() == "qt_scrollarea_viewport");
        if (qtPart) continue;
        const bool control = qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QLineEdit*>(w) || qobject_cast<QComboBox*>(w) ||
                             qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractSlider*>(w) || qobject_cast<QPlainTextEdit*>(w);
        if (control && w->toolTip().trimmed().isEmpty()) bare << name(w);
        if (auto* view = qobject_cast<QTableView*>(w); view && view->model())
            for (int c = 0; c < view->model()->columnCount(); ++c)
                if (view->model()->headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString().trimmed().isEmpty())
                    bare << QString("%1 \"%2\" column \"%3\"").arg(w->metaObject()->className(), w->objectName(),
                                                                    view->model()->headerData(c, Qt::Horizontal).toString());
    }
    return bare;
}
} // namespace

class TestGuiOperator : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_operator");
        QVERIFY2(requestedLocaleProblem().isEmpty(), qPrintable(requestedLocaleProblem()));
        QSettings().clear();
    }

    // A table cell takes "2.5" always and "2,5" where the user's locale writes a comma; a group separator is never
    // read as one ("1,500" in en_US is refused, not 1500). Files stay in the C locale (tst_locale).
    void tableNumbersAreTypedTheUsersWay() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MissionDocument* doc = w.document();
        QAbstractItemModel* model = w.obstacleTable()->model();
        const QModelIndex radius = model->index(0, ObstacleTableModel::Radius);
        const QLocale before;
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QVERIFY(model->setData(radius, QString("2,5")));
        QCOMPARE(doc->mission().obstacles[0].radiusM, 2.5);
        QVERIFY(model->setData(radius, QString("2.25")));
        QCOMPARE(doc->mission().obstacles[0].radiusM, 2.25);
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
        QVERIFY(!model->setData(radius, QString("1,500")));
        QCOMPARE(doc->mission().obstacles[0].radiusM, 2.25);
        QVERIFY(!model->setData(radius, QString("2,5")));
        QLocale::setDefault(before);
    }

    void placesAreTypedAndPasted() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MissionDocument* doc = w.document();
        PlacesPanel* places = w.places();
        QLineEdit* takeoff = places->field(PlacesPanel::Place::Takeoff);
        QCOMPARE(takeoff->text(), QString("12.23319400, 109.11455700"));  // 8 decimals
        // Left as it was: nothing changes, no undo step.
        const int steps = doc->undoStack()->count();
        takeoff->setFocus();
        QTest::keyClick(takeoff, Qt::Key_Return);
        QCOMPARE(doc->undoStack()->count(), steps);
        // Pasted from another map.
        typeInto(takeoff, "12.23321234, 109.11460987");
        QCOMPARE(doc->mission().takeoff.latDeg, 12.23321234);
        QCOMPARE(doc->mission().takeoff.lonDeg, 109.11460987);
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        // With hemisphere letters, into the landing.
        typeInto(places->field(PlacesPanel::Place::Landing), "12.2334 N 109.1151 E");
        QCOMPARE(doc->mission().landing.latDeg, 12.2334);
        QCOMPARE(doc->mission().landing.lonDeg, 109.1151);
        // Not a place: refused with the reason, the mission unchanged.
        const std::string before = missionToJsonText(doc->mission());
        typeInto(takeoff, "12.2332");
        QCOMPARE(missionToJsonText(doc->mission()), before);
        QVERIFY2(takeoff->toolTip().contains("two numbers"), qPrintable(takeoff->toolTip()));
        // The box's corner, typed.
        typeInto(places->field(PlacesPanel::Place::BoxNorthEast), "12.2336, 109.1153");
        QCOMPARE(doc->mission().workspaceNe.latDeg, 12.2336);
        QCOMPARE(doc->mission().workspaceNe.lonDeg, 109.1153);
        // The map moved them too: the take-off's marker is where the typed position is.
        QVERIFY(metres(w.map()->geoFromScene(w.map()->sceneFromGeo(doc->mission().takeoff)), {12.23321234, 109.11460987}) < 0.01);
    }

    void goToCentresTheMap() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        map->fitMission();
        map->zoomIn();
        const GeoPoint target{12.2334, 109.1150};
        typeInto(w.places()->goToField(), "12.2334, 109.1150");
        const GeoPoint centre = map->geoFromScene(map->mapToScene(map->viewport()->rect().center()));
        QVERIFY2(metres(centre, target) < 1.0, qPrintable(QString::number(metres(centre, target))));
    }

    void aNewMissionStartsFromAnImage() {
        QTemporaryDir dir;
        const std::string tif = writeAerial(dir.path());
        QVERIFY(!tif.empty());
        MainWindow w;
        QVERIFY(showWindow(w));
        // Empty: the map and the problems say how to start.
        QVERIFY(w.map()->startHint().contains("New mission from image"));
        QVERIFY(w.newMissionFromImage(QString::fromStdString(tif)));
        const Mission& m = w.document()->mission();
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QVERIFY(m.workspaceSw.latDeg < m.workspaceNe.latDeg && m.workspaceSw.lonDeg < m.workspaceNe.lonDeg);
        // The box is the image's extent (200 m x 120 m; the inner lat/lon rectangle of a UTM image is a little less).
        const Eigen::Vector2d ne = LocalFrame(m.workspaceSw).toLocal(m.workspaceNe);
        QVERIFY2(ne.x() > 195 && ne.x() <= 200.5 && ne.y() > 115 && ne.y() <= 120.5, qPrintable(QString("%1 x %2 m").arg(ne.x()).arg(ne.y())));
        // The map shows it: the box's corners are in view.
        const QRect vp = w.map()->viewport()->rect();
        QVERIFY(vp.contains(w.map()->mapFromScene(w.map()->sceneFromGeo(m.workspaceSw))));
        QVERIFY(vp.contains(w.map()->mapFromScene(w.map()->sceneFromGeo(m.workspaceNe))));
        QVERIFY(w.windowTitle().startsWith("untitled"));
        // What is left to do is said in the app's words.
        auto* panel = w.findChild<ProblemsPanel*>();
        QString all;
        for (int i = 0; i < panel->count(); ++i) all += panel->item(i)->text() + "\n";
        QVERIFY2(all.contains("there is no take-off yet") && all.contains("Take-off tool (T)"), qPrintable(all));
        // A file that is not a raster is refused with its name.
        QVERIFY(!w.newMissionFromImage(sourcePath("tests/fixtures/small.mission.json")));
        QVERIFY(w.lastError().contains("small.mission.json"));
    }

    void theRealTileMakesAMission() {
        const QString osbs = sharedPath("maps/OSBS_029.tif");
        REQUIRE_SHARED_FILE(osbs);
        MainWindow w;
        QVERIFY(showWindow(w));
        QVERIFY2(w.newMissionFromImage(osbs), qPrintable(w.lastError()));
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        const Mission& m = w.document()->mission();
        QVERIFY(m.workspaceSw.latDeg < m.workspaceNe.latDeg);
    }

    void imageryIsSetFromTheApp() {
        QTemporaryDir dir;
        const std::string tif = writeAerial(dir.path());
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        w.map()->waitForImagery();
        QVERIFY(!w.map()->hasImagery());
        QVERIFY(w.setImageryFile(QString::fromStdString(tif)));
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QCOMPARE(QString::fromStdString(w.document()->mission().imageryFile), QFileInfo(QString::fromStdString(tif)).absoluteFilePath());
        w.document()->undoStack()->undo();
        QVERIFY(w.document()->mission().imageryFile.empty());
    }

    // A DEM and an image in formats a mission cannot name (an Erdas .img, an ENVI image): the app names a GeoTIFF
    // copy beside each, so the saved mission opens again. Before, both worked until the mission was saved and
    // reopened, when the file was refused ("a raster a mission names is opened only as GeoTIFF, ...").
    void aRasterAMissionCannotNameIsUsedThroughAGeoTiffCopyAndReopens() {
        QTemporaryDir dir;
        GDALAllRegister();
        GDALDataset* source = static_cast<GDALDataset*>(GDALOpen(sourcePath("maps/orchard-dem.tif").toUtf8().constData(), GA_ReadOnly));
        QVERIFY(source);
        const std::string img = (dir.path() + "/survey-dem.img").toStdString();
        GDALDataset* hfa = GetGDALDriverManager()->GetDriverByName("HFA")->CreateCopy(img.c_str(), source, FALSE, nullptr, nullptr, nullptr);
        GDALClose(source);
        QVERIFY(hfa);
        GDALClose(hfa);
        const std::string aerial = writeAerial(dir.path());
        const std::string envi = (dir.path() + "/aerial.dat").toStdString();
        GDALDataset* tif = static_cast<GDALDataset*>(GDALOpen(aerial.c_str(), GA_ReadOnly));
        GDALDataset* grid = GetGDALDriverManager()->GetDriverByName("ENVI")->CreateCopy(envi.c_str(), tif, FALSE, nullptr, nullptr, nullptr);
        GDALClose(tif);
        QVERIFY(grid);
        GDALClose(grid);
        {   // What the mission would have named is refused when the mission names it.
            Diagnostics d;
            QVERIFY(!GeoRaster::open(img, d, RasterOrigin::NamedByMission));
        }
        const QString saved = dir.path() + "/survey.mission.json";
        {
            MainWindow w;
            QVERIFY(showWindow(w, sourcePath("maps/orchard.mission.json")));
            QVERIFY2(w.setDemFile(QString::fromStdString(img)), qPrintable(w.lastError()));
            QCOMPARE(QString::fromStdString(w.document()->mission().terrain.demFile), dir.path() + "/survey-dem.tif");
            QVERIFY2(w.lastNotice().contains("survey-dem.img") && w.lastNotice().contains("GeoTIFF copy"), qPrintable(w.lastNotice()));
            QVERIFY2(w.setImageryFile(QString::fromStdString(envi)), qPrintable(w.lastError()));
            QCOMPARE(QString::fromStdString(w.document()->mission().imageryFile), dir.path() + "/aerial-2.tif");  // aerial.tif was taken
            QVERIFY(QFileInfo(dir.path() + "/aerial.tif").exists());
            QVERIFY(w.saveTo(saved));
        }
        MainWindow again;
        QVERIFY(showWindow(again));
        QVERIFY2(again.openFile(saved), qPrintable(again.lastError()));
        again.map()->waitForImagery();
        QVERIFY(again.map()->hasImagery());
        Diagnostics d;
        QVERIFY2(GeoRaster::open(again.document()->mission().terrain.demFile, d, RasterOrigin::NamedByMission), d.toString().c_str());
        // No temporary file of the copies is left beside them.
        QCOMPARE(QDir(dir.path()).entryList(QStringList{".*.XXXXXX", ".survey*", ".aerial*"}, QDir::Files | QDir::Hidden).size(), 0);
    }

    // A VRT over 10.8 GB of (sparse) pixels is not copied: the app uses it as it is and says the mission cannot
    // name it, with the gdal_translate that cuts the area out.
    void aRasterTooLargeToCopyIsUsedAsItIsWithAWarning() {
        QTemporaryDir dir;
        const std::string tif = (dir.path() + "/huge.tif").toStdString();
        const std::string vrt = (dir.path() + "/huge.vrt").toStdString();
        QVERIFY(writeSparseUtmTiff(tif, 60000, 60000, 3));
        GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(tif.c_str(), GA_ReadOnly));
        QVERIFY(ds);
        GDALDataset* v = GetGDALDriverManager()->GetDriverByName("VRT")->CreateCopy(vrt.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
        if (v) GDALClose(v);  // before its source, which it holds
        GDALClose(ds);
        QVERIFY(v);
        // The choice alone: the window drawing 10.8 GB of sparse tiles at the decode budget took 12 s (what the
        // window does with a choice is aRasterAMissionCannotNameIsUsedThroughAGeoTiffCopyAndReopens's).
        const RasterChoice choice = chooseNameableRaster(QString::fromStdString(vrt), QString::fromStdString(vrt), nullptr);
        QCOMPARE(choice.gdalPath, QString::fromStdString(vrt));
        QVERIFY(choice.copyPath.isEmpty() && choice.error.isEmpty());
        QVERIFY2(choice.warning.contains("cannot name it") && choice.warning.contains("gdal_translate -projwin_srs"),
                 qPrintable(choice.warning));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);  // no copy begun
    }

    void aHugeImageWithoutOverviewsIsDrawnAndTheOperatorHearsWhyItLooksCoarse() {
        // 20,000 x 20,000 RGB whose tiles are never written (SPARSE_OK: kilobytes on disk, 1.2 GB decoded). Before
        // the decode budget (issue 15) the map's first picture read every pixel of it, and said nothing.
        QTemporaryDir dir;
        const std::string tif = (dir.path() + "/survey.tif").toStdString();
        QVERIFY(writeSparseUtmTiff(tif, 20000, 20000, 3));
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(w.setImageryFile(QString::fromStdString(tif)));
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QVERIFY2(w.statusBar()->currentMessage().contains("no overviews") && w.statusBar()->currentMessage().contains("gdaladdo"),
                 qPrintable(w.statusBar()->currentMessage()));
    }

    void zoomButtonsZoomAboutTheCentre() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        map->fitMission();
        const QPointF centre = map->mapToScene(map->viewport()->rect().center());
        const double scale = map->transform().m11();
        auto* plus = map->findChild<QToolButton*>("zoomIn");
        QVERIFY(plus && plus->isVisible());
        QTest::mouseClick(plus, Qt::LeftButton);
        QVERIFY(std::abs(map->transform().m11() / scale - 1.5) < 1e-6);
        QVERIFY(QLineF(map->mapToScene(map->viewport()->rect().center()), centre).length() * map->transform().m11() < 1.5);
        QTest::mouseClick(map->findChild<QToolButton*>("zoomOut"), Qt::LeftButton);
        QVERIFY(std::abs(map->transform().m11() / scale - 1.0) < 1e-6);
    }

    void theRightClickMenuActsWhereItWasOpened() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        MissionDocument* doc = w.document();
        map->fitMission();
        // Over empty ground: take-off here.
        const GeoPoint spot = LocalFrame(doc->mission().workspaceSw).toGeo(Eigen::Vector2d(6, 30));
        const QPoint at = map->mapFromScene(map->sceneFromGeo(spot));
        std::unique_ptr<QMenu> menu(map->contextMenuAt(at));
        QVERIFY(actionNamed(menu.get(), "Set take-off here"));
        QVERIFY(!actionNamed(menu.get(), "Delete obstacle"));
        actionNamed(menu.get(), "Set take-off here")->trigger();
        QVERIFY2(metres(doc->mission().takeoff, spot) < 0.5, qPrintable(QString::number(metres(doc->mission().takeoff, spot))));
        // Over an obstacle: delete it.
        const size_t n = doc->mission().obstacles.size();
        const std::string name = doc->mission().obstacles[1].name;
        menu.reset(map->contextMenuAt(map->mapFromScene(map->sceneFromGeo(doc->mission().obstacles[1].center))));
        QAction* del = actionNamed(menu.get(), "Delete obstacle");
        QVERIFY(del && del->text().contains(QString::fromStdString(name)));
        del->trigger();
        QCOMPARE(doc->mission().obstacles.size(), n - 1);
        // Add one here: none placed yet in this mission, so an ordinary tree (issue 32: not the file's last row).
        menu.reset(map->contextMenuAt(at));
        actionNamed(menu.get(), "Add obstacle here")->trigger();
        QCOMPARE(doc->mission().obstacles.size(), n);
        QCOMPARE(doc->mission().obstacles.back().heightM, 6.0);
    }

    void aNewObstacleIsLikeTheLastOne() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MissionDocument* doc = w.document();
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Obstacle);
        const GeoPoint sw = doc->mission().workspaceSw;
        // One placed, then typed in as a tall pole-like obstacle (issue 32: the last one placed, not the file's last row).
        click(map->viewport(), map->mapFromScene(map->sceneFromGeo(LocalFrame(sw).toGeo(Eigen::Vector2d(4, 30)))));
        Mission m = doc->mission();
        m.obstacles.back().heightM = 9.5;
        m.obstacles.back().radiusM = 2.25;
        m.obstacles.back().inspect = false;
        doc->apply(m, "a tall pole-like last obstacle");
        const QPoint at = map->mapFromScene(map->sceneFromGeo(LocalFrame(sw).toGeo(Eigen::Vector2d(4, 45))));
        click(map->viewport(), at);
        const ObstacleSpec& o = doc->mission().obstacles.back();
        QCOMPARE(doc->mission().obstacles.size(), m.obstacles.size() + 1);
        QCOMPARE(o.heightM, 9.5);
        QCOMPARE(o.radiusM, 2.25);
        QVERIFY(!o.inspect);
    }

    void theRulerMeasuresDistanceAndBearing() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        MapView* map = w.map();
        map->fitMission();
        const GeoPoint sw = w.document()->mission().workspaceSw;
        const GeoPoint a = LocalFrame(sw).toGeo(Eigen::Vector2d(10, 10)), b = LocalFrame(sw).toGeo(Eigen::Vector2d(40, 50));
        map->setTool(MapView::Tool::Ruler);
        click(map->viewport(), map->mapFromScene(map->sceneFromGeo(a)));
        click(map->viewport(), map->mapFromScene(map->sceneFromGeo(b)));
        // 30 m east and 40 m north: 50 m at 36.9 degrees (to the pixel the clicks land on: about 0.2 m here).
        const QString text = map->rulerText();
        const double d = text.section(' ', 0, 0).toDouble();
        QVERIFY2(std::abs(d - 50.0) < 0.6, qPrintable(text));
        const double bearing = text.section("bearing ", 1).section(QChar(0xb0), 0, 0).toDouble();
        QVERIFY2(std::abs(bearing - 36.87) < 1.0, qPrintable(text));
    }

    void thePlanIsEditedOnTheMapAndJudgedAtOnce() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(done.wait(60000));
        const auto planned = w.currentPlan();
        QVERIFY(planned);
        QCOMPARE(int(planned->status), int(PlanStatus::ReadyToFly));
        MapView* map = w.map();
        map->fitMission();
        map->setTool(MapView::Tool::Select);
        const Workspace& ws = *planned->workspace;
        auto viewOf = [&](const Eigen::Vector2d& en) { return map->mapFromScene(map->sceneFromGeo(ws.frame.toGeo(en))); };
        const size_t j = planned->path.centroid.size() / 2;
        const QPoint at = viewOf(planned->path.centroid[j].head<2>());
        QCOMPARE(map->waypointAt(at), int(j));
        // Dragged onto a tree: unsafe at once, said in the results, drawn red, not exported by default.
        drag(map->viewport(), at, viewOf(ws.obstacles[0].centerM));
        auto edited = w.currentPlan();
        QVERIFY(edited != planned);
        QCOMPARE(int(edited->status), int(PlanStatus::Unsafe));
        QVERIFY2(w.resultsText().contains("UNSAFE") && w.resultsText().contains("Edited by hand"), qPrintable(w.resultsText()));
        QVERIFY(map->violatingLegs() > 0);
        QTemporaryDir dir;
        QVERIFY(!w.exportPlanTo(dir.path(), false, noonStart()));
        // Dragged back: ready to fly again, and that path is what is exported.
        drag(map->viewport(), viewOf(ws.obstacles[0].centerM), at);
        edited = w.currentPlan();
        QCOMPARE(int(edited->status), int(PlanStatus::ReadyToFly));
        QVERIFY2(w.exportPlanTo(dir.path(), false, noonStart()), qPrintable(w.lastError()));
        // Delete a waypoint, insert one, from the right-click menu.
        const size_t n = edited->path.centroid.size();
        std::unique_ptr<QMenu> menu(map->contextMenuAt(viewOf(edited->path.centroid[2].head<2>())));
        QAction* del = actionNamed(menu.get(), "Delete waypoint");
        QVERIFY(del);
        del->trigger();
        QCOMPARE(w.currentPlan()->path.centroid.size(), n - 1);
        const auto& c = w.currentPlan()->path.centroid;
        menu.reset(map->contextMenuAt(viewOf(0.5 * (c[3].head<2>() + c[4].head<2>()))));
        QAction* ins = actionNamed(menu.get(), "Insert a waypoint here");
        QVERIFY(ins);
        ins->trigger();
        QCOMPARE(w.currentPlan()->path.centroid.size(), n);
        QCOMPARE(w.currentPlan()->path.drones[0].size(), n);
        // Plan from here: the swarm starts from the edited path; the result is at least as good as it.
        const double editedCost = w.currentPlan()->cost.fitness();
        QVERIFY(w.planFromHereAction()->isEnabled());
        w.planFromHereAction()->trigger();
        QVERIFY(done.wait(60000));
        QVERIFY(w.currentPlan());
        QVERIFY2(w.currentPlan()->cost.fitness() <= editedCost + 0.06, qPrintable(QString("%1 > %2").arg(w.currentPlan()->cost.fitness()).arg(editedCost)));
    }

    // The planner may raise the mission's waypoint count (the ground's curvature, the route's corners): such a plan
    // can be refined from too, and refining it takes the plan's count as the mission's.
    void aPlanWithMoreWaypointsThanTheMissionCanBeRefined() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        Mission m = w.document()->mission();
        m.waypoints = 2;
        w.document()->apply(m, "two waypoints");
        QSignalSpy done(w.planner(), &PlanController::finished);
        w.planAction()->trigger();
        QVERIFY(done.wait(60000));
        const auto planned = w.currentPlan();
        QVERIFY(planned);
        const int free = int(planned->path.centroid.size()) - 2;
        QVERIFY2(free > 2, qPrintable(QString::number(free)));
        QVERIFY(w.planFromHereAction()->isEnabled());
        w.planFromHereAction()->trigger();
        QVERIFY(done.wait(60000));
        QCOMPARE(w.document()->mission().waypoints, free);
        QVERIFY(w.currentPlan() && w.currentPlan() != planned);
        QVERIFY2(w.currentPlan()->cost.fitness() <= planned->cost.fitness() + 1e-9,
                 qPrintable(QString("%1 > %2").arg(w.currentPlan()->cost.fitness()).arg(planned->cost.fitness())));
    }

    void theViewMenuBringsPanelsBack() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        auto* problems = w.findChild<QDockWidget*>("ProblemsDock");
        auto* places = w.findChild<QDockWidget*>("PlacesDock");
        QVERIFY(problems && places);
        problems->close();
        places->setFloating(true);
        QVERIFY(!problems->isVisible());
        // Each panel has its toggle in View.
        QMenu* view = nullptr;
        for (QMenu* m : w.findChildren<QMenu*>())
            if (m->title() == "&View") view = m;
        QVERIFY(view);
        QVERIFY(view->actions().contains(problems->toggleViewAction()));
        auto* reset = w.findChild<QAction*>("restoreLayout");
        QVERIFY(reset);
        reset->trigger();
        QVERIFY(!places->isFloating());
        QTRY_VERIFY(problems->isVisible() || !problems->isHidden());
        QVERIFY(!problems->isHidden());
    }

    void helpOpensTheUserGuide() {
        MainWindow w;
        QVERIFY(showWindow(w));
        QVERIFY2(QFileInfo::exists(MainWindow::userGuidePath()), qPrintable(MainWindow::userGuidePath()));
        w.showUserGuide();
        auto* text = w.findChild<QTextBrowser*>("UserGuideText");
        QVERIFY(text);
        const QString guide = text->toPlainText();
        for (const char* part : {"Set up", "Plan", "Read the result", "Export", "Fly"}) QVERIFY2(guide.contains(part), part);
        QVERIFY(!guide.contains("## "));  // rendered as Markdown, not shown as source
    }

    void settingsSayWhatTheyDo() {
        MainWindow w;
        QVERIFY(showWindow(w));
        auto* pull = w.findChild<QWidget*>("w3");
        QVERIFY(pull);
        QVERIFY2(pull->toolTip().contains("How hard the swarm is pulled to its best") && pull->toolTip().contains("omega_3"), qPrintable(pull->toolTip()));
        auto* altMin = w.findChild<QWidget*>("altitudeBandMin");
        QVERIFY(altMin->toolTip().contains("z_min"));
    }
    void everyControlSaysWhatItDoes() {
        // Each panel of the window, and each dialog, has a tooltip on every field, box, button and column:
        // a new bare one fails here.
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QStringList bare;
        const auto docks = w.findChildren<QDockWidget*>();
        QVERIFY(docks.size() >= 8);
        for (QDockWidget* d : docks)
            for (const QString& b : bareControls(d)) bare << d->windowTitle() + ": " + b;
        ComparisonDialog compare(w.document()->mission(), &w);
        for (const QString& b : bareControls(&compare)) bare << "Compare optimisers: " + b;
        FetchImageryDialog fetch(w.document()->mission(), QString(), {}, &w);
        for (const QString& b : bareControls(&fetch)) bare << "Fetch imagery: " + b;
        // A short plan, for the export dialog.
        Mission m = w.document()->mission();
        m.optimizer.iterations = 3;
        m.optimizer.particles = 8;
        w.document()->apply(m, "short");
        w.planAction()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(w.planner()->lastResult() && !w.cancelAction()->isEnabled(), 120000);
        ExportDialog exportDialog(w.planner()->lastResult(), &w);
        exportDialog.waitForPreview();
        for (const QString& b : bareControls(&exportDialog)) bare << "Export: " + b;
        // The optimisers' lists say what each one is.
        for (QComboBox* box : w.findChildren<QComboBox*>() + compare.findChildren<QComboBox*>())
            if (box->findText("cmaes") >= 0)
                for (int i = 0; i < box->count(); ++i)
                    if (box->itemData(i, Qt::ToolTipRole).toString().isEmpty()) bare << "the optimiser list's item " + box->itemText(i);
        for (const QString& b : bare) qWarning("no tooltip: %s", qPrintable(b));
        QVERIFY2(bare.isEmpty(), qPrintable(QString("%1 controls without a tooltip (listed above)").arg(bare.size())));
    }
};

QTEST_MAIN(TestGuiOperator)
#include "tst_gui_operator.moc"
