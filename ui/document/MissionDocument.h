#pragma once

#include "base/Diagnostic.h"
#include "mission/Mission.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>

namespace fp {

struct Workspace;
struct ParamFileRead;

// The mission being edited: the one model every view binds to (QGroundControl's controller pattern). Every
// edit goes through here as an undoable command; views listen to changed() and never edit the Mission directly.
class MissionDocument : public QObject {
    Q_OBJECT
public:
    explicit MissionDocument(QObject* parent = nullptr);
    ~MissionDocument() override;

    const Mission& mission() const { return mission_; }
    QString filePath() const { return filePath_; }
    // Unsaved: a mission edit since the last save, or a plan other than the file's (a new plan, a hand edit).
    bool isModified() const { return !undo_.isClean() || plan_ != planOnDisk_; }
    QUndoStack* undoStack() { return &undo_; }

    // The mission's problems as the core's validation finds them, refreshed on every change.
    const Diagnostics& problems() const { return problems_; }
    bool isValid() const { return !problems_.hasErrors(); }
    // The compiled workspace (local frame, terrain) when the mission is valid enough to build one.
    std::shared_ptr<const Workspace> workspace() const { return workspace_; }

    // File operations. load() replaces the mission and clears the undo history; both return false with the
    // loader's or writer's message (file, field, fix) in error.
    bool load(const QString& path, QString* error);
    bool save(const QString& path, QString* error);
    void newMission();

    // Edits, each one undoable step ("text" is what Undo shows). Steps with the same mergeId >= 0 in a row
    // become one (a drag is one step): the map gives each gesture its own id.
    void apply(const Mission& edited, const QString& text, int mergeId = -1);
    void setWorkspaceBox(const GeoPoint& sw, const GeoPoint& ne, int mergeId = -1);
    int addObstacle(const ObstacleSpec& obstacle, int mergeId = -1);
    void setObstacle(int index, const ObstacleSpec& obstacle, const QString& text, int mergeId = -1);
    void removeObstacles(QList<int> indices);
    void setTakeoff(const GeoPoint& p, int mergeId = -1);
    void setLanding(const GeoPoint& p, int mergeId = -1);
    void setDrones(const std::vector<DroneSpec>& drones);
    // Mission > Vehicle parameters: an operator's saved .param file (interop/ParamFile.h) as the drones' values,
    // one undoable step. The file replaces any earlier file's values (those go back to ArduCopter's defaults
    // first), and overlays the mission's own as the command line's --vehicle-params does. A file that cannot be
    // read, or gives a value outside ArduCopter's range, leaves the mission as it was. diagnostics gets the
    // reader's errors and warnings, each naming the file and line; changed is false when the file gave the
    // values the mission already had (no step is recorded then); file gets what the file held (every parameter
    // in it, the flight model's or not).
    bool loadVehicleParams(const QString& path, Diagnostics* diagnostics, bool* changed = nullptr, ParamFileRead* file = nullptr);
    // Every vehicle parameter back to ArduCopter's default, one undoable step (none if they already are).
    bool resetVehicleParams();

    // The plan saved with the mission (Mission::plan; mission() never carries it, so comparing missions leaves the
    // plan out): the window sets the plan it shows, whenever that changes (its plan edits are undo steps of their
    // own). planOnDisk: the file's, as last opened or saved.
    void setPlan(std::optional<SavedPlan> plan);
    const std::optional<SavedPlan>& plan() const { return plan_; }
    const std::optional<SavedPlan>& planOnDisk() const { return planOnDisk_; }
    // The mission as save() writes it: with the plan.
    Mission missionWithPlan() const;

    // Called by the undo commands: replace the mission without recording a step.
    void restore(const Mission& m);

signals:
    void changed();
    void fileChanged();
    // isModified() may have changed without an undo step (setPlan).
    void modifiedChanged();
    // Another mission altogether (Open, New, a recovered autosave's file): before changed(). What belonged to the
    // last one (its runs on the chart, the cursor's coordinates, the obstacle last placed) goes.
    void replaced();

private:
    void revalidate();
    Mission mission_;
    std::optional<SavedPlan> plan_, planOnDisk_;
    QString filePath_;
    QUndoStack undo_;
    Diagnostics problems_;
    std::shared_ptr<const Workspace> workspace_;
};

// A blank mission: the paper's triangle and bands, no box yet (the operator draws it).
Mission blankMission();

} // namespace fp
