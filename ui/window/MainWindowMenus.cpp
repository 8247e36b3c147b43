// The main window's menus, toolbar and shortcuts (the app's Ctrl shortcuts win over a text field's).
#include "window/MainWindow.h"
#include "document/RecentFiles.h"

#include "panels/FormationPanel.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "panels/ObstacleTableModel.h"
#include "panels/ProblemsPanel.h"
#include "panels/PlacesPanel.h"
#include "panels/SettingsPanel.h"
#include "charts/ConvergenceChart.h"
#include "planning/PlanController.h"
#include "charts/ProfileView.h"
#include "dialogs/ExportDialog.h"
#include "planning/PlanSession.h"
#include "view3d/ThreeDView.h"
#include "dialogs/ComparisonDialog.h"
#include "dialogs/VehicleParamsDialog.h"
#include "panels/TextCellDelegate.h"
#include "text/ProblemText.h"

#include "io/AtomicFile.h"
#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"

#include "mission/MissionJson.h"
#include "interop/ObstacleImport.h"
#include "terrain/DemTerrain.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QIcon>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QAbstractSpinBox>
#include <QKeyEvent>



namespace fp {

bool MainWindow::eventFilter(QObject* watched, QEvent* e) {
    // A text field claims Ctrl+Z (its own undo), Ctrl+E (end of line) and others before the window's actions
    // see them. The app's own Ctrl shortcuts win wherever the focus is in this window; typing not yet committed
    // is committed first, so Undo takes it back as one step.
    if (e->type() == QEvent::ShortcutOverride && watched == QApplication::focusWidget() && isAncestorOf(QApplication::focusWidget())) {
        auto* k = static_cast<QKeyEvent*>(e);
        if (k->modifiers() & Qt::ControlModifier) {
            const QKeySequence pressed(k->keyCombination());
            for (QAction* a : findChildren<QAction*>()) {
                if (!a->isEnabled() || !a->shortcuts().contains(pressed)) continue;
                QWidget* w = QApplication::focusWidget();
                auto* spin = qobject_cast<QAbstractSpinBox*>(w) ? qobject_cast<QAbstractSpinBox*>(w) : qobject_cast<QAbstractSpinBox*>(w->parentWidget());
                if (spin) emit spin->editingFinished();
                e->ignore();
                return true;
            }
        }
    }
    return QMainWindow::eventFilter(watched, e);
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("MainToolBar");
    auto icon = [](const char* name) { return QIcon(QString(":/icons/%1.svg").arg(name)); };
    auto add = [&](QMenu* menu, const QString& text, QKeySequence key, auto slot, const char* iconName = nullptr) {
        QAction* a = iconName ? menu->addAction(icon(iconName), text) : menu->addAction(text);
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->setIconSize(QSize(20, 20));
    bar->addAction(add(file, tr("&New"), QKeySequence::New, [this] { if (maybeSave()) doc_->newMission(); }, "new"));
    bar->addAction(add(file, tr("&Open..."), QKeySequence::Open, [this] {
        if (!maybeSave()) return;
        const QString p = QFileDialog::getOpenFileName(this, tr("Open mission"), fileDialogFolder(), tr("Missions and scenes (*.json)"));
        if (!p.isEmpty()) openFile(p);
    }, "open"));
    add(file, tr("New mission from &image..."), QKeySequence("Ctrl+Shift+N"), [this] {
        if (!maybeSave()) return;
        const QString p = QFileDialog::getOpenFileName(this, tr("New mission from an image"), fileDialogFolder(),
                                                       tr("Georeferenced images (*.tif *.tiff *.jp2 *.png *.jpg *.mbtiles *.xml *.vrt);;All files (*)"));
        if (!p.isEmpty()) newMissionFromImage(p);
    });
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->setObjectName("recentMenu");
    rebuildRecentMenu();
    connect(recent_, &RecentFiles::changed, this, &MainWindow::rebuildRecentMenu);
    bar->addAction(add(file, tr("&Save"), QKeySequence::Save, [this] {
        if (doc_->filePath().isEmpty() || doc_->mission().fromScene) {
            const QString p = askSavePath(tr("Save mission"));
            if (!p.isEmpty()) saveAs(p);
        } else {
            saveTo(doc_->filePath());
        }
    }, "save"));
    QAction* saveAsAction = add(file, tr("Save &As..."), QKeySequence::SaveAs, [this] {
        const QString p = askSavePath(tr("Save mission as"));
        if (!p.isEmpty()) saveAs(p);
    });
    // Qt's standard Save As key is bound only on some desktops (none on a bare X11 session): Ctrl+Shift+S there.
    if (saveAsAction->shortcut().isEmpty()) saveAsAction->setShortcut(QKeySequence("Ctrl+Shift+S"));
    file->addSeparator();
    add(file, tr("&Import obstacles..."), QKeySequence("Ctrl+I"), [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Import obstacles"), fileDialogFolder(), tr("Points (*.csv *.geojson *.json)"));
        if (p.isEmpty()) return;
        QString crs = "EPSG:4326";
        if (p.endsWith(".csv", Qt::CaseInsensitive)) {
            bool ok = false;
            crs = QInputDialog::getText(this, tr("Coordinate system"), tr("CRS of the CSV's coordinates (an EPSG code or any CRS GDAL knows):"),
                                        QLineEdit::Normal, crs, &ok);
            if (!ok) return;
        }
        importObstaclesFrom(p, crs);
    });
    file->addSeparator();
    export_ = file->addAction(icon("export"), tr("&Export..."));
    export_->setShortcut(QKeySequence("Ctrl+E"));
    export_->setEnabled(false);
    export_->setToolTip(tr("Export needs a plan: plan the mission first"));
    connect(export_, &QAction::triggered, this, [this] {
        ExportDialog dialog(session_->currentPlan(), this);
        dialog.setFolder(exportFolder());
        if (dialog.exec() != QDialog::Accepted) return;
        QDir().mkpath(dialog.folder());
        dialog.waitForPreview();  // Export waits for it; this only makes sure
        // The plan as the dialog scheduled it for its preview: the flight is scheduled once per export.
        exportPlanTo(dialog.folder(), dialog.overrideUnsafe(), dialog.scheduled());
    });
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); });

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    // This platform's redo (Ctrl+Shift+Z here) and Ctrl+Y, as Mission Planner and Windows programs redo.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y))) redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
    redo->setShortcuts(redoKeys);
    redo->setObjectName("redoAction");
    undo->setIcon(icon("undo"));
    redo->setIcon(icon("redo"));
    edit->addAction(undo);
    edit->addAction(redo);
    bar->addAction(undo);
    bar->addAction(redo);
    // Their text names the step ("Undo Move obstacle") and changes with every edit: icon-only, the text in the
    // tooltip, so the buttons after them stay where the operator's hand expects them.
    for (QAction* a : {undo, redo})
        if (auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a))) b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    QAction* del = add(edit, tr("&Delete selected obstacles"), QKeySequence::Delete, [this] { map_->deleteSelection(); });
    del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    bar->addSeparator();

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    auto* group = new QActionGroup(this);
    struct ToolDef { const char* text; MapView::Tool tool; const char* key; const char* tip; const char* icon; };
    const ToolDef defs[] = {{"Select", MapView::Tool::Select, "S", "Select, move (drag), resize (drag the edge); Ctrl+click adds, Shift+drag selects an area; drag empty ground to pan", "select"},
                            {"Workspace box", MapView::Tool::Box, "B", "Drag to draw the workspace box; drag its corners with Select to edit it", "box"},
                            {"Obstacle", MapView::Tool::Obstacle, "O", "Click to place a cylinder obstacle; drag on to set its radius", "obstacle"},
                            {"Take-off", MapView::Tool::Takeoff, "T", "Click or drag to place the take-off", "takeoff"},
                            {"Landing", MapView::Tool::Landing, "L", "Click or drag to place the landing", "landing"},
                            {"Ruler", MapView::Tool::Ruler, "R", "Click, then click again: the distance and bearing between the two", "ruler"}};
    for (const ToolDef& d : defs) {
        QAction* a = tools->addAction(icon(d.icon), tr(d.text));
        a->setCheckable(true);
        a->setShortcut(QKeySequence(d.key));
        a->setToolTip(tr(d.tip));
        a->setObjectName(QString("tool-") + d.text);
        group->addAction(a);
        bar->addAction(a);
        const MapView::Tool t = d.tool;
        connect(a, &QAction::triggered, this, [this, t] { map_->setTool(t); });
        if (t == MapView::Tool::Select) a->setChecked(true);
    }
    tools->addSeparator();
    add(tools, tr("&Fit mission"), QKeySequence("F"), [this] { map_->fitMission(); });
    QAction* zoomIn = add(tools, tr("Zoom &in"), QKeySequence("+"), [this] { map_->zoomIn(); });
    zoomIn->setShortcuts({QKeySequence("+"), QKeySequence("="), QKeySequence::ZoomIn});
    QAction* zoomOut = add(tools, tr("Zoom &out"), QKeySequence("-"), [this] { map_->zoomOut(); });
    zoomOut->setShortcuts({QKeySequence("-"), QKeySequence::ZoomOut});
    add(tools, tr("&Go to position..."), QKeySequence("Ctrl+G"), [this] {
        if (auto* d = findChild<QDockWidget*>("PlacesDock")) {
            d->show();
            d->raise();
        }
        places_->goToField()->setFocus();
        places_->goToField()->selectAll();
    });
    bar->addSeparator();
    plan_ = new QAction(icon("plan"), tr("&Plan"), this);
    plan_->setShortcut(QKeySequence("Ctrl+P"));
    connect(plan_, &QAction::triggered, session_, [this] { session_->start(); });
    cancel_ = new QAction(icon("cancel"), tr("&Cancel planning"), this);
    cancel_->setShortcut(QKeySequence("Ctrl+."));
    cancel_->setEnabled(false);
    connect(cancel_, &QAction::triggered, session_, &PlanSession::cancel);
    QMenu* planMenu = menuBar()->addMenu(tr("&Mission"));
    planMenu->addAction(plan_);
    planMenu->addAction(cancel_);
    planFromHere_ = planMenu->addAction(tr("Plan from &here"));
    planFromHere_->setToolTip(tr("Plan again, starting the swarm from the path as you edited it on the map"));
    planFromHere_->setEnabled(false);
    connect(planFromHere_, &QAction::triggered, this, &MainWindow::planFromHereNow);
    planMenu->addAction(export_);
    planMenu->addSeparator();
    add(planMenu, tr("Set &imagery..."), QKeySequence(), [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Set imagery"), fileDialogFolder(),
                                                       tr("Georeferenced images (*.tif *.tiff *.jp2 *.png *.jpg *.mbtiles *.xml *.vrt);;All files (*)"));
        if (!p.isEmpty()) setImageryFile(p);
    });
    QAction* fetch = add(planMenu, tr("&Fetch imagery..."), QKeySequence(), [this] { openFetchImageryDialog(); });
    fetch->setObjectName("fetchImagery");
    fetch->setToolTip(tr("Fetch a base map from your tile server for the workspace box (the command line's fetch-tiles)"));
    add(planMenu, tr("Set &DEM..."), QKeySequence(), [this] { chooseDem(); });
    QAction* vehicle = add(planMenu, tr("&Vehicle parameters..."), QKeySequence(), [this] { openVehicleParamsDialog(); });
    vehicle->setObjectName("vehicleParams");
    vehicle->setToolTip(tr("The ArduCopter parameters the plan assumes; load the drones' own from a saved .param file"));
    planMenu->addSeparator();
    QAction* compare = planMenu->addAction(tr("Compare &optimisers..."));
    connect(compare, &QAction::triggered, this, [this] {
        if (!doc_->isValid()) {
            showError(tr("Compare"), tr("The mission has problems; fix them first (see Problems)."));
            return;
        }
        auto* dialog = new ComparisonDialog(doc_->mission(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();
    });
    bar->addAction(plan_);
    bar->addAction(cancel_);
    bar->addAction(export_);

    // View: every panel can be brought back, and the layout a new user gets restored.
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    add(help, tr("&User guide"), QKeySequence::HelpContents, [this] { showUserGuide(); });
    add(help, tr("&About Formation Planner"), QKeySequence(), [this] {
        QMessageBox::about(this, tr("About Formation Planner"),
                           tr("Formation Planner: paths for a formation of drones inspecting an orchard (GEPSO and its peers), "
                              "exported as one Mission Planner file per drone. The user guide is under Help."));
    });
}

VehicleParamsDialog* MainWindow::openVehicleParamsDialog() {
    if (!vehicleParams_) {
        vehicleParams_ = new VehicleParamsDialog(doc_, this);
        vehicleParams_->setAttribute(Qt::WA_DeleteOnClose);
    }
    vehicleParams_->show();
    vehicleParams_->raise();
    vehicleParams_->activateWindow();
    return vehicleParams_;
}

void MainWindow::buildViewMenu() {
    viewMenu_->clear();
    for (QDockWidget* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
    if (auto* bar = findChild<QToolBar*>("MainToolBar")) viewMenu_->addAction(bar->toggleViewAction());
    viewMenu_->addSeparator();
    QAction* reset = viewMenu_->addAction(tr("&Restore the default layout"));
    reset->setObjectName("restoreLayout");
    connect(reset, &QAction::triggered, this, &MainWindow::restoreDefaultLayout);
}

void MainWindow::restoreDefaultLayout() {
    restoreState(defaultState_);
    stateRestored_ = false;  // the default layout: the Obstacles panel follows its columns again
    autoObstacleWidth_ = -1;
    QTimer::singleShot(0, this, &MainWindow::sizeObstacleDock);
    for (QDockWidget* d : findChildren<QDockWidget*>())
        if (d->isFloating()) d->setFloating(false);
}

} // namespace fp
