#pragma once

#include "export/WaypointsWriter.h"
#include "plan/FlightCheck.h"

#include <QMainWindow>
#include <QPointer>

#include <Eigen/Core>
#include <vector>

class QAction;
#include <memory>

class QLabel;
class QMenu;
class QTableView;
class QTimer;

namespace fp {

struct RasterChoice;
class MissionDocument;
class MapView;
class ObstacleTableModel;
class FormationPanel;
class ProblemsPanel;
class SettingsPanel;
class PlanController;
class PlanSession;
class ConvergenceChart;
class ProfileView;
class ThreeDView;
class FlightPreview;
class PlacesPanel;
class Autosave;
class RecentFiles;
class DroneResultsPanel;
class FetchImageryDialog;
class VehicleParamsDialog;
struct BestPathReport;
struct PlanResult;
struct ScheduledExport;

// The operator's window: the map in the middle, the mission's parts in dockable panels, the menus and tools, and
// the wiring between them and the document. Recent files (document/RecentFiles) and the autosave
// (document/Autosave) are their own classes; the window asks the operator. The layout persists (QSettings).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openFile(const QString& path);   // says why in a message box on failure
    bool saveTo(const QString& path);
    // Save As with the name the operator typed: a name without .json gets .mission.json.
    bool saveAs(const QString& typed);
    // Where Open, Save As and Import start: the mission's folder, else the last one used.
    QString fileDialogFolder() const;
    // The folder Export offers: the last one exported to, else the mission's plan-output.
    QString exportFolder() const;
    MissionDocument* document() const { return doc_; }
    MapView* map() const { return map_; }
    QTableView* obstacleTable() const { return obstacleTable_; }
    FormationPanel* formationPanel() const { return formation_; }
    QAction* planAction() const { return plan_; }
    QAction* cancelAction() const { return cancel_; }
    QAction* exportAction() const { return export_; }
    PlanController* planner() const;
    PlanSession* session() const { return session_; }
    ConvergenceChart* chart() const { return chart_; }
    ProfileView* profiles() const { return profiles_; }
    ThreeDView* threeD() const { return threeD_; }
    FlightPreview* flightPreview() const { return flight_; }
    QString resultsText() const;
    // The plan shown and exported: the last run's, or that path as the operator edited it on the map.
    std::shared_ptr<const PlanResult> currentPlan() const;
    // The plan's edits, as the map and the Drones table make them (PlanSession: one undo step each).
    void editPlan(const std::vector<Eigen::Vector3d>& centroid, int gesture = -1, const QString& text = QString());
    bool editDroneRow(int drone, int seq, double latDeg, double lonDeg, double altM);
    void moveDroneWaypoint(int drone, int pathPoint, const Eigen::Vector2d& localM, int gesture = -1);
    DroneResultsPanel* droneResults() const { return droneResults_; }
    // Mission > Plan from here: plan again starting from the edited path.
    void planFromHereNow();
    QAction* planFromHereAction() const { return planFromHere_; }
    // Writes the current plan as these options fly it into dir (planning/PlanExport.h); an unsafe plan only with
    // override. Says why not in a message box (lastError() when quiet).
    bool exportPlanTo(const QString& dir, bool overrideUnsafe, const FlightCheckOptions& options);
    // The same for a plan the export dialog has already scheduled (File > Export): not scheduled again.
    bool exportPlanTo(const QString& dir, bool overrideUnsafe, const ScheduledExport& scheduled);
    // Where a crash's work is kept (written each minute while there are unsaved changes).
    static QString autosavePath();
    // Offers the autosave back if one is newer than the last save; used at start-up.
    void offerAutosave();
    QString recoveryQuestion() const;  // what offerAutosave asks: which file, which mission, when
    // Restores the autosave without asking: under the file's own name when it had one, modified, undoable.
    bool restoreAutosave();
    // Takes the file as the mission's terrain if it is a DEM (one band of heights); says why not otherwise.
    bool setDemFile(const QString& path);
    void chooseDem();
    // File > New mission from image: a blank mission over the image, its box the image's extent.
    bool newMissionFromImage(const QString& path);
    // Mission > Set imagery: the tile under the map (any raster GDAL opens and can place on Earth). This, Set DEM
    // and newMissionFromImage name a GeoTIFF copy of a file in a format a mission cannot name (RasterChoice).
    bool setImageryFile(const QString& path);
    // Mission > Fetch imagery: the tile-fetching dialog (window-modal, deleted on close); on success its GeoTIFF
    // becomes the imagery through setImageryFile.
    FetchImageryDialog* openFetchImageryDialog();
    // Mission > Vehicle parameters (and Mission settings' button): the ArduCopter parameters the plan assumes, an
    // operator's .param file loaded, the defaults. Not modal, one at a time: asked for again, it is raised.
    VehicleParamsDialog* openVehicleParamsDialog();
    // Help > User guide: docs/user-guide.md, shown in the app.
    static QString userGuidePath();
    void showUserGuide();
    void restoreDefaultLayout();
    PlacesPanel* places() const { return places_; }
    void autosaveNow();
    // Adds the file's points as obstacles in one undoable step; returns the summary and what was left out.
    QString importObstaclesFrom(const QString& path, const QString& csvCrs);
    // Tests run without message boxes: errors are recorded here instead.
    void setQuiet(bool quiet) { quiet_ = quiet; }
    QString lastError() const { return lastError_; }
    // The last notice shown in the status bar about a file (a GeoTIFF copy made), for tests.
    QString lastNotice() const { return lastNotice_; }

protected:
    void closeEvent(QCloseEvent* e) override;
    void showEvent(QShowEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    void buildActions();
    void buildDocks();
    void buildViewMenu();
    // The first time the window is shown with the default layout: the Obstacles panel as wide as its columns
    // (as much as the panels beside it leave), which becomes the layout View > Restore the default layout gives.
    // Again when its columns widen (obstacles added, longer names), as long as the operator has not resized it.
    void sizeObstacleDock();
    bool stateRestored_ = false, shownOnce_ = false, obstacleFitPending_ = false;
    int autoObstacleWidth_ = -1;  // the width the panel was last given; another means the operator chose one
    void updateTitle();
    void updatePlanAction();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    bool maybeSave();
    QString askSavePath(const QString& title);
    void showError(const QString& title, const QString& text);
    // The plan session's signals to the views (PlanSession holds the plan's life; these only show it).
    void wirePlanSession();
    void showPlan(std::shared_ptr<const PlanResult> plan);
    void clearPlan(bool setAside);
    void planningStarted();
    void planningFinished();
    DroneResultsPanel* droneResults_ = nullptr;

    MissionDocument* doc_;
    RecentFiles* recent_;
    MapView* map_;
    QTableView* obstacleTable_ = nullptr;
    ObstacleTableModel* obstacleModel_ = nullptr;
    FormationPanel* formation_ = nullptr;
    ProblemsPanel* problems_ = nullptr;
    SettingsPanel* settings_ = nullptr;
    PlacesPanel* places_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QByteArray defaultState_;  // the layout a new user gets (View > Restore the default layout)
    QAction* plan_ = nullptr;
    QAction* cancel_ = nullptr;
    QAction* export_ = nullptr;
    QAction* planFromHere_ = nullptr;
    PlanSession* session_ = nullptr;
    ConvergenceChart* chart_ = nullptr;
    ProfileView* profiles_ = nullptr;
    ThreeDView* threeD_ = nullptr;
    FlightPreview* flight_ = nullptr;  // the plan as flown: time slider, drones moving, error and separation plot
    QLabel* results_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QLabel *statusGeo_, *statusLocal_, *statusTerrain_;
    Autosave* autosave_ = nullptr;
    bool quiet_ = false;
    QString lastError_;
    QString lastNotice_;
    void announceCopy(const RasterChoice& choice, const QString& chosen);
    QPointer<VehicleParamsDialog> vehicleParams_;
};

} // namespace fp
