#include "MainWindow.h"

#include "FormationPanel.h"
#include "MapView.h"
#include "MissionDocument.h"
#include "ObstacleTableModel.h"
#include "ProblemsPanel.h"
#include "SettingsPanel.h"
#include "ConvergenceChart.h"
#include "PlanController.h"
#include "ProfileView.h"
#include "ExportDialog.h"
#include "FlightPreview.h"
#include "ThreeDView.h"
#include "ComparisonDialog.h"

#include "export/AtomicFile.h"
#include "export/WaypointsWriter.h"
#include "interop/Kml.h"
#include "interop/QgcPlan.h"
#include "interop/WaypointsFile.h"

#include "mission/MissionJson.h"
#include "mission/ObstacleImport.h"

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

// The icons are compiled into the ui library, a static one: referencing their initialiser keeps them linked in.
static void initIconResources() { Q_INIT_RESOURCE(resources); }

namespace fp {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), doc_(new MissionDocument(this)) {
    initIconResources();
    setObjectName("MainWindow");
    setWindowIcon(QIcon(":/icons/app.svg"));
    map_ = new MapView(doc_, this);
    setCentralWidget(map_);
    statusGeo_ = new QLabel;
    statusLocal_ = new QLabel;
    statusTerrain_ = new QLabel;
    statusBar()->addPermanentWidget(statusGeo_);
    statusBar()->addPermanentWidget(statusLocal_);
    statusBar()->addPermanentWidget(statusTerrain_);
    connect(map_, &MapView::cursorMoved, this, [this](const GeoPoint& g, const QPointF& local, double terrain, bool known) {
        statusGeo_->setText(QString("%1, %2").arg(g.latDeg, 0, 'f', 7).arg(g.lonDeg, 0, 'f', 7));
        statusLocal_->setText(tr("E %1 m, N %2 m").arg(local.x(), 0, 'f', 1).arg(local.y(), 0, 'f', 1));
        statusTerrain_->setText(known ? tr("ground %1 m").arg(terrain, 0, 'f', 2) : tr("ground: draw the box"));
    });
    buildActions();
    buildDocks();
    connect(doc_, &MissionDocument::fileChanged, this, &MainWindow::updateTitle);
    connect(doc_, &MissionDocument::changed, this, &MainWindow::updatePlanAction);
    connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    autosaveTimer_ = new QTimer(this);
    autosaveTimer_->setInterval(60 * 1000);
    connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);
    autosaveTimer_->start();
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
    if (!s.contains("window/geometry")) resize(1400, 900);
    updateTitle();
    updatePlanAction();
}

MainWindow::~MainWindow() = default;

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
        const QString p = QFileDialog::getOpenFileName(this, tr("Open mission"), QString(), tr("Missions and scenes (*.json)"));
        if (!p.isEmpty()) openFile(p);
    }, "open"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    bar->addAction(add(file, tr("&Save"), QKeySequence::Save, [this] {
        if (doc_->filePath().isEmpty() || doc_->mission().fromScene) {
            const QString p = QFileDialog::getSaveFileName(this, tr("Save mission"), QString(), tr("Missions (*.json)"));
            if (!p.isEmpty()) saveTo(p);
        } else {
            saveTo(doc_->filePath());
        }
    }, "save"));
    add(file, tr("Save &As..."), QKeySequence::SaveAs, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Save mission as"), doc_->filePath(), tr("Missions (*.json)"));
        if (!p.isEmpty()) saveTo(p);
    });
    file->addSeparator();
    add(file, tr("&Import obstacles..."), QKeySequence("Ctrl+I"), [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Import obstacles"), QString(), tr("Points (*.csv *.geojson *.json)"));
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
        ExportDialog dialog(planner_->lastResult(), this);
        dialog.setFolder(doc_->filePath().isEmpty() ? QDir::currentPath() : QFileInfo(doc_->filePath()).absolutePath() + "/plan-output");
        if (dialog.exec() != QDialog::Accepted) return;
        QDir().mkpath(dialog.folder());
        exportPlanTo(dialog.folder(), dialog.overrideUnsafe(), dialog.options());
    });
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); });

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    undo->setIcon(icon("undo"));
    redo->setIcon(icon("redo"));
    edit->addAction(undo);
    edit->addAction(redo);
    bar->addAction(undo);
    bar->addAction(redo);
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
                            {"Landing", MapView::Tool::Landing, "L", "Click or drag to place the landing", "landing"}};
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
    bar->addSeparator();
    plan_ = new QAction(icon("plan"), tr("&Plan"), this);
    plan_->setShortcut(QKeySequence("Ctrl+P"));
    connect(plan_, &QAction::triggered, this, &MainWindow::startPlan);
    cancel_ = new QAction(icon("cancel"), tr("&Cancel planning"), this);
    cancel_->setShortcut(QKeySequence("Ctrl+."));
    cancel_->setEnabled(false);
    connect(cancel_, &QAction::triggered, this, [this] { planner_->cancel(); });
    QMenu* planMenu = menuBar()->addMenu(tr("&Mission"));
    planMenu->addAction(plan_);
    planMenu->addAction(cancel_);
    planMenu->addAction(export_);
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
}

void MainWindow::buildDocks() {
    auto dock = [&](const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    obstacleModel_ = new ObstacleTableModel(doc_, this);
    obstacleTable_ = new QTableView;
    obstacleTable_->setModel(obstacleModel_);
    obstacleTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    obstacleTable_->horizontalHeader()->setStretchLastSection(true);
    dock(tr("Obstacles"), obstacleTable_, Qt::BottomDockWidgetArea, "ObstaclesDock");
    // Selection in sync both ways: map to table and table to map.
    connect(map_, &MapView::selectionChanged, this, [this](const QList<int>& rows) {
        QItemSelection sel;
        for (int r : rows) sel.select(obstacleModel_->index(r, 0), obstacleModel_->index(r, ObstacleTableModel::ColumnCount - 1));
        QSignalBlocker block(obstacleTable_->selectionModel());
        obstacleTable_->selectionModel()->select(sel, QItemSelectionModel::ClearAndSelect);
        obstacleTable_->viewport()->update();
    });
    connect(obstacleModel_, &QAbstractItemModel::modelReset, this, [this] {
        // The model resets on every edit; keep the table showing the map's selection.
        emit map_->selectionChanged(map_->selectedObstacles());
    });
    connect(obstacleTable_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        QList<int> rows;
        for (const QModelIndex& i : obstacleTable_->selectionModel()->selectedRows()) rows << i.row();
        map_->setSelectedObstacles(rows);
    });
    formation_ = new FormationPanel(doc_);
    dock(tr("Formation"), formation_, Qt::RightDockWidgetArea, "FormationDock");
    settings_ = new SettingsPanel(doc_);
    // Many fields: scroll rather than make the window taller than the screen.
    auto* scroll = new QScrollArea;
    scroll->setWidget(settings_);
    scroll->setWidgetResizable(true);
    dock(tr("Mission settings"), scroll, Qt::RightDockWidgetArea, "SettingsDock");
    problems_ = new ProblemsPanel(doc_);
    QDockWidget* problemsDock = dock(tr("Problems"), problems_, Qt::BottomDockWidgetArea, "ProblemsDock");
    connect(problems_, &ProblemsPanel::obstacleActivated, this, [this](int i) { map_->setSelectedObstacles({i}); });
    connect(problems_, &ProblemsPanel::fieldActivated, this, [this](const QString& field) {
        auto raise = [this](const char* dockName) {
            if (auto* d = findChild<QDockWidget*>(dockName)) {
                d->show();
                d->raise();
            }
        };
        const Mission& m = doc_->mission();
        if (field.startsWith("/takeoff")) map_->centreOn(m.takeoff);
        else if (field.startsWith("/landing")) map_->centreOn(m.landing);
        else if (field.startsWith("/workspace")) map_->fitMission();
        else if (field.startsWith("/formation") || field.startsWith("/uav_safe_radius")) raise("FormationDock");
        else if (!field.startsWith("/obstacles")) raise("SettingsDock");
    });
    chart_ = new ConvergenceChart;
    chart_->setMinimumSize(420, 240);
    QDockWidget* chartDock = dock(tr("Convergence"), chart_, Qt::BottomDockWidgetArea, "ConvergenceDock");
    // The chart shares the problems' place: a plan needs no problems, and the chart comes forward when planning.
    tabifyDockWidget(problemsDock, chartDock);
    problemsDock->raise();
    connect(plan_, &QAction::triggered, chartDock, &QDockWidget::raise);
    profiles_ = new ProfileView;
    profiles_->setMinimumSize(420, 240);
    tabifyDockWidget(chartDock, dock(tr("Profiles"), profiles_, Qt::BottomDockWidgetArea, "ProfilesDock"));
    problemsDock->raise();
    results_ = new QLabel(tr("No plan yet."));
    results_->setWordWrap(true);
    results_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    results_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    results_->setContentsMargins(6, 6, 6, 6);
    // In a scroll area: a long message stays readable in a short dock, and a new text re-lays out the scroll
    // area's contents only, not the whole window (a main-window layout pass costs up to 15 ms under Xvfb).
    auto* resultsScroll = new QScrollArea;
    resultsScroll->setWidget(results_);
    resultsScroll->setWidgetResizable(true);
    resultsScroll->setFrameShape(QFrame::NoFrame);
    dock(tr("Results"), resultsScroll, Qt::RightDockWidgetArea, "ResultsDock");
    threeD_ = new ThreeDView;
    threeD_->setMinimumSize(360, 260);
    QDockWidget* threeDDock = dock(tr("3D view"), threeD_, Qt::RightDockWidgetArea, "ThreeDDock");
    tabifyDockWidget(findChild<QDockWidget*>("ResultsDock"), threeDDock);
    flight_ = new FlightPreview;
    tabifyDockWidget(chartDock, dock(tr("Flight"), flight_, Qt::BottomDockWidgetArea, "FlightDock"));
    problemsDock->raise();
    flight_->attach(map_, threeD_);
    connect(doc_, &MissionDocument::changed, flight_, [this] { flight_->setPlan(nullptr); });
    // The 3D view follows the mission and the plan.
    connect(doc_, &MissionDocument::changed, this, [this] { threeD_->show(doc_->mission(), doc_->workspace(), nullptr); });
    planner_ = new PlanController(this);
    connect(planner_, &PlanController::iteration, chart_, &ConvergenceChart::addReport);
    connect(planner_, &PlanController::finished, this, &MainWindow::planFinished);
    previewTimer_ = new QTimer(this);
    previewTimer_->setSingleShot(true);
    previewTimer_->setInterval(250);
    connect(previewTimer_, &QTimer::timeout, this, &MainWindow::showPendingPreview);
    connect(planner_, &PlanController::bestPath, this, [this](std::shared_ptr<const BestPathReport> b) {
        if (!previewsWanted_) return;  // the run was cancelled by an edit: its paths no longer fit the mission
        pendingPreview_ = std::move(b);
        if (!previewTimer_->isActive()) previewTimer_->start();
    });
    // Editing the mission while it is being planned cancels the run: the result would not be for this mission.
    connect(doc_, &MissionDocument::changed, this, [this] {
        if (planner_->isRunning()) {
            previewsWanted_ = false;
            previewTimer_->stop();
            pendingPreview_.reset();
            planner_->cancel();
            statusBar()->showMessage(tr("The mission changed: planning cancelled."), 8000);
        }
        export_->setEnabled(false);
        export_->setToolTip(tr("Export needs a plan: plan the mission first"));
    });
}

void MainWindow::startPlan() {
    if (!doc_->isValid() || planner_->isRunning()) return;
    plannedMission_ = missionToJsonText(doc_->mission());
    chart_->beginRun(QString("%1 seed %2").arg(QString::fromStdString(doc_->mission().optimizer.algorithm)).arg(doc_->mission().seed),
                     doc_->mission().optimizer.iterations);
    plan_->setEnabled(false);
    cancel_->setEnabled(true);
    results_->setText(tr("Planning..."));
    previewsWanted_ = true;
    planner_->start(doc_->mission());
}

QString MainWindow::resultsText() const { return results_->text(); }

void MainWindow::showPendingPreview() {
    if (!pendingPreview_ || !planner_->isRunning() || !pendingPreview_->workspace) return;
    map_->setPreview(pendingPreview_);
    threeD_->showPreview(*pendingPreview_->workspace, pendingPreview_->path);
    pendingPreview_.reset();
}

void MainWindow::planFinished() {
    previewTimer_->stop();
    pendingPreview_.reset();
    chart_->flush();
    cancel_->setEnabled(false);
    updatePlanAction();
    auto r = planner_->lastResult();
    if (!r) return;
    if (missionToJsonText(doc_->mission()) != plannedMission_) {
        results_->setText(tr("The mission changed while planning; plan again."));
        return;
    }
    const AuditResult& a = r->audit;
    const CostBreakdown& c = r->cost;
    // The verdict's headline in the colour of its level: green ready, amber not ready, red unsafe.
    const char* colour = r->status == PlanStatus::ReadyToFly ? "#1a7f1a" : r->status == PlanStatus::NotReady ? "#b06000" : "#c02020";
    results_->setText(tr("<b><font color=\"%16\">%1</font></b><br>%2<br><br>Cost %3: range %4, safe %5, altitude %6, mission %7<br>"
                         "Centroid path %8 m (horizontal %9 m)<br>Least clearance %10 m<br>Height above terrain %11 .. %12 m%13<br>"
                         "%14 evaluations in %15 s")
                          .arg(QString(headline(r->status)).toUpper(), QString::fromStdString(r->message).toHtmlEscaped())
                          .arg(c.total, 0, 'f', 3).arg(c.range, 0, 'f', 2).arg(c.safe, 0, 'f', 2).arg(c.alt, 0, 'f', 2).arg(c.mission, 0, 'f', 2)
                          .arg(a.centroidLengthM, 0, 'f', 2).arg(a.centroidHorizontalLengthM, 0, 'f', 2).arg(a.minClearanceM, 0, 'f', 3)
                          .arg(a.minHeightAboveTerrainM, 0, 'f', 2).arg(a.maxHeightAboveTerrainM, 0, 'f', 2)
                          .arg(a.heightsInBand ? QString() : tr(" (outside the band)")).arg(r->evaluations).arg(r->wallTimeS, 0, 'f', 2).arg(QString(colour)));
    // The status bar says what the drawing is: a cancelled run shows its best path so far, not a finished plan.
    statusBar()->showMessage(r->status == PlanStatus::Cancelled ? tr("Planning cancelled: the map shows the best path so far. %1").arg(QString::fromStdString(r->message))
                                                               : QString::fromStdString(r->message),
                             15000);
    if (r->status == PlanStatus::Invalid) return;
    map_->setPlan(r);
    profiles_->setPlan(r);
    threeD_->show(doc_->mission(), r->workspace, r);
    flight_->setPlan(r);
    export_->setEnabled(true);
    export_->setToolTip(r->status == PlanStatus::ReadyToFly ? tr("Export one mission file per drone")
                        : r->status == PlanStatus::NotReady ? tr("The plan is not ready to fly: export needs an explicit override")
                                                            : tr("The plan is not safe: export needs an explicit override"));
}

bool MainWindow::exportPlanTo(const QString& dir, bool overrideUnsafe, const WaypointsOptions& options) {
    auto r = planner_->lastResult();
    if (!r || !r->workspace || r->status == PlanStatus::Invalid) {
        showError(tr("Export"), tr("There is no plan to export."));
        return false;
    }
    if (r->status != PlanStatus::ReadyToFly && !overrideUnsafe) {
        showError(tr("Export"), (r->status == PlanStatus::NotReady ? tr("The plan is not ready to fly (%1); it is exported only with an explicit override.")
                                                                    : tr("The plan is not safe (%1); it is exported only with an explicit override."))
                                    .arg(QString::fromStdString(r->message)));
        return false;
    }
    if (options.frame == AltitudeFrame::Absolute && !absoluteFrameProblem(*r->workspace).empty()) {
        showError(tr("Export"), QString::fromStdString(absoluteFrameProblem(*r->workspace)));
        return false;
    }
    std::string err;
    // Each leg's speed from the plan's schedule, or from one made again at the dialog's cruise speed.
    const FlightSchedule schedule = options.cruiseSpeedMps ? checkFlightAt(*r->workspace, r->path, *options.cruiseSpeedMps).schedule : r->schedule;
    const double cruise = options.cruiseSpeedMps.value_or(r->workspace->flight.cruiseSpeedMps);
    for (size_t i = 0; i < r->workspace->drones.size(); ++i) {
        WaypointsOptions droneOptions = options;
        if (i < schedule.drones.size()) droneOptions.legSpeedsMps = schedule.drones[i].legSpeedMps;
        const auto items = droneMissionItems(*r->workspace, r->path, i, droneOptions);
        const QString base = dir + "/" + QString::fromStdString(waypointsFileName(r->workspace->drones[i].name, ""));
        if (!writeFileAtomically((base + ".waypoints").toStdString(), formatWaypoints(items), &err) ||
            !writeFileAtomically((base + ".plan").toStdString(), qgcPlanText(*r->workspace, items, i, {cruise, 3.0}), &err)) {
            showError(tr("Export"), QString::fromStdString(err));
            return false;
        }
    }
    if (!writeFileAtomically((dir + "/plan.kml").toStdString(), kmlText(*r->workspace, r->path, doc_->mission().name), &err)) {
        showError(tr("Export"), QString::fromStdString(err));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1 drones' missions to %2").arg(r->workspace->drones.size()).arg(dir), 8000);
    return true;
}

QString MainWindow::importObstaclesFrom(const QString& path, const QString& crs) {
    const ObstacleImport r = importObstacles(path.toStdString(), crs.toStdString());
    const QString report = QString::fromStdString(r.diagnostics.toString()).trimmed();
    if (!r.ok) {
        showError(tr("Cannot import %1").arg(QFileInfo(path).fileName()), report);
        return report;
    }
    Mission m = doc_->mission();
    m.obstacles.insert(m.obstacles.end(), r.obstacles.begin(), r.obstacles.end());
    if (!r.obstacles.empty()) doc_->apply(m, tr("Import %1 obstacles").arg(r.obstacles.size()));
    const QString summary = tr("Imported %1 obstacles from %2.").arg(r.obstacles.size()).arg(QFileInfo(path).fileName());
    if (!report.isEmpty()) {
        // Rows that were left out are shown, never dropped silently.
        lastError_ = report;
        if (!quiet_) QMessageBox::information(this, tr("Import"), summary + "\n\n" + tr("Left out:") + "\n" + report);
    } else {
        statusBar()->showMessage(summary, 8000);
    }
    return summary + (report.isEmpty() ? QString() : "\n" + report);
}

void MainWindow::updateTitle() {
    const QString name = doc_->filePath().isEmpty() ? tr("untitled") : QFileInfo(doc_->filePath()).fileName();
    setWindowTitle(QString("%1[*] - Formation Planner").arg(name));
    setWindowModified(doc_->isModified());
}

void MainWindow::updatePlanAction() {
    const bool ok = doc_->isValid() && !(planner_ && planner_->isRunning());
    plan_->setEnabled(ok);
    QString reason;
    for (const auto& d : doc_->problems().items)
        if (d.isError()) {
            reason = QString::fromStdString((d.field.empty() ? std::string() : d.field + ": ") + d.message);
            break;
        }
    plan_->setToolTip(ok ? tr("Plan the formation's path") : tr("Cannot plan: %1").arg(reason));
}

bool MainWindow::openFile(const QString& path) {
    QString error;
    if (!doc_->load(path, &error)) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecent(QFileInfo(path).absoluteFilePath());
    if (!map_->imageryError().isEmpty()) statusBar()->showMessage(map_->imageryError(), 15000);
    return true;
}

bool MainWindow::saveTo(const QString& path) {
    QString error;
    if (!doc_->save(path, &error)) {
        showError(tr("Cannot save"), error);
        return false;
    }
    QFile::remove(autosavePath());
    addRecent(QFileInfo(path).absoluteFilePath());
    return true;
}

void MainWindow::addRecent(const QString& path) {
    QSettings s;
    QStringList recent = s.value("recentFiles").toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 8) recent.removeLast();
    s.setValue("recentFiles", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    for (const QString& p : QSettings().value("recentFiles").toStringList()) {
        QAction* a = recentMenu_->addAction(QFileInfo(p).fileName());
        a->setToolTip(p);
        connect(a, &QAction::triggered, this, [this, p] { if (maybeSave()) openFile(p); });
    }
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified() || quiet_) return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"), tr("The mission has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) {
        if (doc_->filePath().isEmpty() || doc_->mission().fromScene) {
            const QString p = QFileDialog::getSaveFileName(this, tr("Save mission"), QString(), tr("Missions (*.json)"));
            return !p.isEmpty() && saveTo(p);
        }
        return saveTo(doc_->filePath());
    }
    return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    QFile::remove(autosavePath());
    e->accept();
}

void MainWindow::showError(const QString& title, const QString& text) {
    lastError_ = text;
    if (quiet_) return;
    QMessageBox::warning(this, title, text);
}

QString MainWindow::autosavePath() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return dir + "/autosave.mission.json";
}

void MainWindow::autosaveNow() { autosave(); }

void MainWindow::autosave() {
    if (!doc_->isModified()) return;
    std::string err;
    // Map paths are written absolute (the autosave lives elsewhere), so a restored mission finds its DEM and tile.
    if (!saveMissionFile(doc_->mission(), autosavePath().toStdString(), &err)) statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(err)), 10000);
}

void MainWindow::offerAutosave() {
    const QFileInfo a(autosavePath());
    if (!a.exists()) return;
    const auto answer = QMessageBox::question(this, tr("Recover unsaved work"),
                                              tr("Formation Planner did not close cleanly. Restore the mission autosaved at %1?")
                                                  .arg(a.lastModified().toString(Qt::TextDate)));
    if (answer == QMessageBox::Yes) {
        QString error;
        if (doc_->load(a.filePath(), &error)) {
            // It is not the user's file: make Save ask where it goes.
            Mission m = doc_->mission();
            doc_->newMission();
            doc_->apply(m, tr("Restore autosave"));
        } else {
            showError(tr("Cannot restore"), error);
        }
    } else {
        QFile::remove(a.filePath());
    }
}

} // namespace fp
