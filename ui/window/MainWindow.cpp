#include "window/MainWindow.h"
#include "panels/ObstacleTableView.h"

#include "panels/FormationPanel.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "document/Autosave.h"
#include "document/RecentFiles.h"
#include "panels/ObstacleTableModel.h"
#include "panels/ProblemsPanel.h"
#include "panels/PlacesPanel.h"
#include "panels/SettingsPanel.h"
#include "charts/ConvergenceChart.h"
#include "planning/PlanController.h"
#include "planning/PlanSession.h"
#include "charts/ProfileView.h"
#include "dialogs/ExportDialog.h"
#include "panels/FlightPreview.h"
#include "view3d/ThreeDView.h"
#include "dialogs/ComparisonDialog.h"
#include "panels/TextCellDelegate.h"
#include "window/VerdictStatusBar.h"
#include "results/DroneResultsPanel.h"
#include "plan/DroneResults.h"
#include "text/PlanText.h"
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
#include <QCoreApplication>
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
#include <QScreen>
#include <QTimer>
#include <QUndoStack>
#include <QToolBar>
#include <QToolButton>
#include <QAbstractSpinBox>
#include <QKeyEvent>

// The icons are compiled into the ui library, a static one: referencing their initialiser keeps them linked in.
static void initIconResources() { Q_INIT_RESOURCE(resources); }

namespace fp {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), doc_(new MissionDocument(this)), recent_(new RecentFiles(this)), session_(new PlanSession(doc_, this)) {
    initIconResources();
    setObjectName("MainWindow");
    setWindowIcon(QIcon(":/icons/app.svg"));
    map_ = new MapView(doc_, this);
    setCentralWidget(map_);
    // The verdict first: the cursor readout gives way to a message that needs its room (VerdictStatusBar).
    auto* bar = new VerdictStatusBar;
    setStatusBar(bar);
    statusGeo_ = new QLabel;
    statusLocal_ = new QLabel;
    statusTerrain_ = new QLabel;
    for (QLabel* l : {statusGeo_, statusLocal_, statusTerrain_}) bar->addReadout(l);
    connect(map_, &MapView::cursorMoved, this, [this, bar](const GeoPoint& g, const QPointF& local, double terrain, bool known) {
        statusGeo_->setText(QString("%1, %2").arg(g.latDeg, 0, 'f', 7).arg(g.lonDeg, 0, 'f', 7));
        statusLocal_->setText(tr("E %1 m, N %2 m").arg(local.x(), 0, 'f', 1).arg(local.y(), 0, 'f', 1));
        statusTerrain_->setText(known ? tr("ground %1 m").arg(terrain, 0, 'f', 2) : tr("ground: draw the box"));
        bar->fit();
    });
    buildActions();
    buildDocks();
    wirePlanSession();
    buildViewMenu();
    defaultState_ = saveState();
    connect(doc_, &MissionDocument::fileChanged, this, &MainWindow::updateTitle);
    connect(doc_, &MissionDocument::changed, this, &MainWindow::updatePlanAction);
    connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(doc_, &MissionDocument::modifiedChanged, this, &MainWindow::updateTitle);  // a plan edit, a new plan
    autosave_ = new Autosave(doc_, this);
    connect(autosave_, &Autosave::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 10000);
    });
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    stateRestored_ = restoreState(s.value("window/state").toByteArray());
    // A first start: 1400 x 900, but never larger than the screen (a window the window manager then shrinks
    // takes the lost width out of the Obstacles panel).
    if (!s.contains("window/geometry"))
        resize(screen() ? QSize(1400, 900).boundedTo(screen()->availableGeometry().size()) : QSize(1400, 900));
    updateTitle();
    updatePlanAction();
    qApp->installEventFilter(this);
}

MainWindow::~MainWindow() = default;

void MainWindow::showEvent(QShowEvent* e) {
    QMainWindow::showEvent(e);
    if (shownOnce_) return;
    shownOnce_ = true;
    // After the window manager has given the window its size (the layout is only sized then).
    if (stateRestored_) return;
    QTimer::singleShot(0, this, &MainWindow::sizeObstacleDock);
    // The right-hand column's heights: Formation as tall as it needs (three drones in sight), the 3D view and
    // Results at their least, Mission settings the rest. Shared by their size hints instead, at 1280 x 800 the
    // settings showed three and a half rows (the take-off heading cut) and the formation one and a half drones.
    QTimer::singleShot(0, this, [this] {
        // Each group by its tab in front (Places before Mission settings, the 3D view or Results): a tab behind
        // keeps the size it had when last in front, and resizeDocks passes it over.
        auto front = [this](const char* name) {
            auto* d = findChild<QDockWidget*>(name);
            if (d)
                for (QDockWidget* t : tabifiedDockWidgets(d))
                    if (!t->visibleRegion().isEmpty()) d = t;
            return d;
        };
        auto* formation = findChild<QDockWidget*>("FormationDock");
        auto* settings = front("SettingsDock");
        auto* view3d = front("ThreeDDock");
        QList<QDockWidget*> column{formation, settings, view3d};
        for (QDockWidget* d : column)
            if (!d || d->isFloating() || dockWidgetArea(d) != Qt::RightDockWidgetArea) return;
        const int total = formation->height() + settings->height() + view3d->height();
        const int formationWant = formation->minimumSizeHint().height();
        const int view3dWant = view3d->minimumSizeHint().height();
        if (formationWant + view3dWant >= total) return;
        resizeDocks(column, {formationWant, total - formationWant - view3dWant, view3dWant}, Qt::Vertical);
        QTimer::singleShot(0, this, [this] { defaultState_ = saveState(); });
    });
}

void MainWindow::sizeObstacleDock() {
    obstacleFitPending_ = false;
    auto* d = findChild<QDockWidget*>("ObstaclesDock");
    if (autoObstacleWidth_ == -2) {  // a fit under way: fit again once it is applied
        obstacleFitPending_ = true;
        QTimer::singleShot(0, this, &MainWindow::sizeObstacleDock);
        return;
    }
    if (autoObstacleWidth_ >= 0 && d && d->width() != autoObstacleWidth_) return;  // the operator's width
    auto* beside = findChild<QDockWidget*>("ProblemsDock");  // the tabs beside it: problems, chart, profiles, flight
    if (!d || !beside || d->isFloating() || beside->isFloating() || dockWidgetArea(d) != Qt::BottomDockWidgetArea ||
        dockWidgetArea(beside) != Qt::BottomDockWidgetArea)
        return;
    // The tab in front of the group beside it (the others keep the width they had when last in front).
    auto* drones = findChild<QDockWidget*>("DroneResultsDock");
    const bool dronesInFront = drones && drones->property("inFront").toBool() && !drones->isFloating() && dockWidgetArea(drones) == Qt::BottomDockWidgetArea;
    if (dronesInFront) beside = drones;
    else
        for (QDockWidget* t : tabifiedDockWidgets(beside))
            if (!t->visibleRegion().isEmpty()) beside = t;
    // resizeDocks shares the room by the sizes' weights: give both, their sum the width they have now.
    const int both = d->width() + beside->width();
    int want = static_cast<ObstacleTableView*>(obstacleTable_)->widthForAllColumns() + (d->width() - d->widget()->width());
    // The Drones tab in front: its table gets every column (at 1280 x 800 Latitude and Longitude were 157 px past
    // its right edge), the Obstacles table what is left, at least its names and coordinates; the other tabs
    // give the Obstacles table its columns back.
    if (dronesInFront) {
        const int dronesWant = droneResults_->widthForAllColumns() + (drones->width() - drones->widget()->width());
        const int least = obstacleTable_->verticalHeader()->sizeHint().width() + 2 * obstacleTable_->frameWidth() +
                          obstacleTable_->columnViewportPosition(ObstacleTableModel::Longitude) + obstacleTable_->columnWidth(ObstacleTableModel::Longitude) +
                          (d->width() - d->widget()->width());
        want = std::max(std::min(want, both - dronesWant), std::min(want, least));
    }
    resizeDocks({d, beside}, {want, both - want}, Qt::Horizontal);
    // The layout applies the width on its next pass: note it then, as the width the panel was given.
    autoObstacleWidth_ = -2;
    QTimer::singleShot(0, this, [this, d, dronesInFront] {
        autoObstacleWidth_ = d->width();
        if (!dronesInFront) defaultState_ = saveState();
    });
}

void MainWindow::buildDocks() {
    auto dock = [&](const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    // The right-hand panels run the window's full height, the bottom ones sit under the map only: stacked above
    // the bottom panels they needed more height than a 1280x800 screen has, and were drawn over each other.
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    obstacleModel_ = new ObstacleTableModel(doc_, this);
    obstacleTable_ = new ObstacleTableView;
    obstacleTable_->setModel(obstacleModel_);
    obstacleTable_->setItemDelegate(new TextCellDelegate(obstacleTable_));
    obstacleTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    dock(tr("Obstacles"), obstacleTable_, Qt::BottomDockWidgetArea, "ObstaclesDock");
    connect(obstacleTable_->horizontalHeader(), &QHeaderView::sectionResized, this, [this] {
        if (!shownOnce_ || stateRestored_ || obstacleFitPending_) return;
        obstacleFitPending_ = true;  // one fit for all the columns a model reset resizes
        QTimer::singleShot(0, this, &MainWindow::sizeObstacleDock);
    });
    // Selection in sync both ways: map to table and table to map.
    connect(map_, &MapView::selectionChanged, this, [this](const QList<int>& rows) {
        QItemSelection sel;
        for (int r : rows) sel.select(obstacleModel_->index(r, 0), obstacleModel_->index(r, ObstacleTableModel::ColumnCount - 1));
        QSignalBlocker block(obstacleTable_->selectionModel());
        obstacleTable_->selectionModel()->select(sel, QItemSelectionModel::ClearAndSelect);
        if (!rows.isEmpty()) obstacleTable_->scrollTo(obstacleModel_->index(rows.first(), 0));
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
    settings_ = new SettingsPanel(doc_);  // its pages scroll on their own
    dock(tr("Mission settings"), settings_, Qt::RightDockWidgetArea, "SettingsDock");
    connect(settings_, &SettingsPanel::demRequested, this, &MainWindow::chooseDem);
    connect(settings_, &SettingsPanel::vehicleParamsRequested, this, &MainWindow::openVehicleParamsDialog);
    places_ = new PlacesPanel(doc_);
    QDockWidget* placesDock = dock(tr("Places"), places_, Qt::RightDockWidgetArea, "PlacesDock");
    tabifyDockWidget(placesDock, findChild<QDockWidget*>("SettingsDock"));
    placesDock->raise();
    connect(places_, &PlacesPanel::goToRequested, this, [this](const GeoPoint& g) { map_->goTo(g); });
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
        // A field of Mission settings: its tab opens and its control takes the focus.
        const QString control = problemControl(field);
        if (!control.isEmpty() && settings_->findChild<QWidget*>(control)) {
            raise("SettingsDock");
            settings_->showControl(control);
        } else if (field.startsWith("/takeoff")) map_->centreOn(m.takeoff);
        else if (field.startsWith("/landing")) map_->centreOn(m.landing);
        else if (field.startsWith("/workspace")) map_->fitMission();
        else if (field.startsWith("/formation") || field.startsWith("/uav_safe_radius")) raise("FormationDock");
        else if (!field.startsWith("/obstacles")) raise("SettingsDock");
    });
    chart_ = new ConvergenceChart;
    chart_->setMinimumSize(380, 240);
    QDockWidget* chartDock = dock(tr("Convergence"), chart_, Qt::BottomDockWidgetArea, "ConvergenceDock");
    // The chart shares the problems' place: a plan needs no problems, and the chart comes forward when planning.
    tabifyDockWidget(problemsDock, chartDock);
    problemsDock->raise();
    connect(plan_, &QAction::triggered, chartDock, &QDockWidget::raise);
    profiles_ = new ProfileView;
    profiles_->setMinimumSize(380, 240);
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
    threeD_->setMinimumSize(360, 200);  // the least it is given at 1280 x 800 (showEvent): the settings' rows need the room
    QDockWidget* threeDDock = dock(tr("3D view"), threeD_, Qt::RightDockWidgetArea, "ThreeDDock");
    tabifyDockWidget(findChild<QDockWidget*>("ResultsDock"), threeDDock);
    flight_ = new FlightPreview;
    tabifyDockWidget(chartDock, dock(tr("Flight"), flight_, Qt::BottomDockWidgetArea, "FlightDock"));
    problemsDock->raise();
    flight_->attach(map_, threeD_);
    // Drones: each drone's rows and totals; a row selected shows on the map and in the profile; a typed
    // waypoint or one dragged on the map is a plan edit; the endurance fields are mission settings.
    droneResults_ = new DroneResultsPanel;
    QDockWidget* dronesDock = dock(tr("Drones"), droneResults_, Qt::BottomDockWidgetArea, "DroneResultsDock");
    tabifyDockWidget(chartDock, dronesDock);
    problemsDock->raise();
    // In front, the Drones table takes the width its columns need from the Obstacles table (sizeObstacleDock);
    // again when a plan widens its columns.
    auto refit = [this] {
        if (!shownOnce_ || stateRestored_ || obstacleFitPending_) return;
        obstacleFitPending_ = true;
        QTimer::singleShot(0, this, &MainWindow::sizeObstacleDock);
    };
    connect(dronesDock, &QDockWidget::visibilityChanged, this, [dronesDock, refit](bool visible) {
        dronesDock->setProperty("inFront", visible);
        refit();
    });
    connect(droneResults_->table()->horizontalHeader(), &QHeaderView::sectionResized, this, [dronesDock, refit] {
        if (dronesDock->property("inFront").toBool()) refit();
    });
    connect(droneResults_, &DroneResultsPanel::rowSelected, this, [this](int drone, int point) {
        map_->setHighlight(drone, point);
        profiles_->setHighlight(drone, point);
    });
    connect(droneResults_, &DroneResultsPanel::rowEdited, this, &MainWindow::editDroneRow);
    connect(map_, &MapView::droneWaypointDragged, this, [this](int drone, int point, const Eigen::Vector2d& en, int gesture) {
        moveDroneWaypoint(drone, point, en, gesture);
    });
    connect(droneResults_, &DroneResultsPanel::batteryEdited, this, [this](std::optional<double> enduranceS, double reservePct) {
        Mission m = doc_->mission();
        if (m.flight.enduranceS == enduranceS && m.flight.batteryReservePct == reservePct) return;
        const auto plan = session_->currentPlan();
        m.flight.enduranceS = enduranceS;
        m.flight.batteryReservePct = reservePct;
        doc_->apply(m, tr("Set the battery's endurance"));
        // The same path judged again against the new battery at once (the flight does not change; the verdict may).
        session_->judgeAgain(plan, "Judged again for the battery set. ");
    });
    connect(doc_, &MissionDocument::changed, droneResults_, [this] {
        droneResults_->setBattery(doc_->mission().flight.enduranceS, doc_->mission().flight.batteryReservePct);
    });
    // The mission the window starts with too (no change announces it): the panel showed Reserve 0 % for its 20 %,
    // and an endurance typed then wrote that 0 into the mission.
    droneResults_->setBattery(doc_->mission().flight.enduranceS, doc_->mission().flight.batteryReservePct);
    connect(doc_, &MissionDocument::changed, flight_, [this] { flight_->setPlan(nullptr); });
    // The 3D view follows the mission and the plan.
    connect(doc_, &MissionDocument::changed, this, [this] { threeD_->show(doc_->mission(), doc_->workspace(), nullptr); });
    // The tile arrives from the imagery thread after Open or New: what to know about it then.
    connect(map_, &MapView::imageryChanged, this, [this] {
        if (!map_->imageryMessage().isEmpty()) statusBar()->showMessage(map_->imageryMessage(), 15000);
    });
    // Another mission: the last one's runs off the chart, its cursor coordinates off the status bar, its plan gone.
    connect(doc_, &MissionDocument::replaced, this, [this] {
        chart_->clearRuns();
        for (QLabel* l : {statusGeo_, statusLocal_, statusTerrain_}) l->clear();
    });
}

PlanController* MainWindow::planner() const { return session_->planner(); }
std::shared_ptr<const PlanResult> MainWindow::currentPlan() const { return session_->currentPlan(); }
void MainWindow::editPlan(const std::vector<Eigen::Vector3d>& centroid, int gesture, const QString& text) { session_->editPlan(centroid, gesture, text); }
bool MainWindow::editDroneRow(int drone, int seq, double latDeg, double lonDeg, double altM) { return session_->editDroneRow(drone, seq, latDeg, lonDeg, altM); }
void MainWindow::moveDroneWaypoint(int drone, int pathPoint, const Eigen::Vector2d& localM, int gesture) {
    session_->moveDroneWaypoint(drone, pathPoint, localM, gesture);
}
void MainWindow::planFromHereNow() { session_->planFromHere(); }
QString MainWindow::resultsText() const { return results_->text(); }

void MainWindow::wirePlanSession() {
    connect(session_->planner(), &PlanController::iteration, chart_, &ConvergenceChart::addReport);
    connect(map_, &MapView::centroidEdited, this, [this](const std::vector<Eigen::Vector3d>& c, int gesture) { session_->editPlan(c, gesture); });
    connect(session_, &PlanSession::planShown, this, &MainWindow::showPlan);
    connect(session_, &PlanSession::planCleared, this, &MainWindow::clearPlan);
    connect(session_, &PlanSession::planningStarted, this, &MainWindow::planningStarted);
    connect(session_, &PlanSession::planningFinished, this, &MainWindow::planningFinished);
    connect(session_, &PlanSession::planningCancelled, this, [this] { statusBar()->showMessage(tr("The mission changed: planning cancelled."), 8000); });
    connect(session_, &PlanSession::previewReady, this, [this](std::shared_ptr<const BestPathReport> best) {
        map_->setPreview(best);
        threeD_->showPreview(*best->workspace, best->path);
    });
    connect(session_, &PlanSession::resultsNote, results_, &QLabel::setText);
    connect(session_, &PlanSession::statusMessage, statusBar(), &QStatusBar::showMessage);
}

void MainWindow::planningStarted() {
    const Mission& m = doc_->mission();
    chart_->beginRun(QString("%1 seed %2").arg(QString::fromStdString(m.optimizer.algorithm)).arg(m.seed), m.optimizer.iterations);
    plan_->setEnabled(false);
    cancel_->setEnabled(true);
}

void MainWindow::planningFinished() {
    chart_->flush();
    cancel_->setEnabled(false);
    updatePlanAction();
}

void MainWindow::clearPlan(bool setAside) {
    export_->setEnabled(false);
    export_->setToolTip(tr("Export needs a plan: plan the mission first"));
    // The results describe a plan for the mission as it was: say so rather than show a verdict that no longer holds.
    if (planFromHere_) planFromHere_->setEnabled(false);
    if (setAside && !session_->isRunning()) {
        results_->setText(tr("<b>NO CURRENT PLAN</b><br>The mission changed after the last plan was made; the figures no longer apply. "
                             "Plan again (Ctrl+P), or Undo (Ctrl+Z) the change to have the plan back."));
        statusBar()->showMessage(tr("The mission changed: the plan is set aside. Undo (Ctrl+Z) brings it back."), 8000);
    }
    droneResults_->setPlan(nullptr);
    map_->setHighlight(-1, -1);
    profiles_->setHighlight(-1, -1);
}

void MainWindow::showPlan(std::shared_ptr<const PlanResult> r) {
    results_->setText(planResultsText(*r, ConvergenceChart::termsText(r->cost.terms)));
    // The status bar says what the drawing is: a cancelled run shows its best path so far, not a finished plan.
    statusBar()->showMessage(r->status == PlanStatus::Cancelled ? tr("Planning cancelled: the map shows the best path so far. %1").arg(appTerms(r->message))
                                                               : appTerms(r->message),
                             15000);
    if (r->status == PlanStatus::Invalid) return;
    droneResults_->setPlan(r);
    // Any plan can be refined from, edited or not, whatever its waypoint count (the planner may have raised the
    // mission's; planFromHereNow takes the plan's count as the mission's).
    planFromHere_->setEnabled(true);
    map_->setPlan(r);
    profiles_->setPlan(r);
    threeD_->show(doc_->mission(), r->workspace, r);
    flight_->setPlan(r);
    export_->setEnabled(true);
    export_->setToolTip(r->status == PlanStatus::ReadyToFly ? tr("Export one mission file per drone")
                        : r->status == PlanStatus::NotReady ? tr("The plan is not ready to fly: export needs an explicit override")
                                                            : tr("The plan is not safe: export needs an explicit override"));
}

void MainWindow::updateTitle() {
    const QString name = doc_->filePath().isEmpty() ? tr("untitled") : QFileInfo(doc_->filePath()).fileName();
    setWindowTitle(QString("%1[*] - Formation Planner").arg(name));
    setWindowModified(doc_->isModified());
}

void MainWindow::updatePlanAction() {
    const bool ok = doc_->isValid() && !(session_ && session_->isRunning());
    plan_->setEnabled(ok);
    QString reason;
    for (const auto& d : doc_->problems().items)
        if (d.isError()) {
            const ProblemText t = problemText(d, doc_->mission());
            reason = t.place.isEmpty() ? t.message : t.place + ": " + t.message;
            break;
        }
    plan_->setToolTip(ok ? tr("Plan the formation's path") : tr("Cannot plan: %1").arg(reason));
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    autosave_->discard();
    e->accept();
}

void MainWindow::showError(const QString& title, const QString& text) {
    lastError_ = text;
    if (quiet_) return;
    QMessageBox::warning(this, title, text);
}

} // namespace fp
