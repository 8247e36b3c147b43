#include "document/MissionDocument.h"

#include "interop/ParamFile.h"
#include "mission/MissionJson.h"
#include "mission/Validation.h"
#include "mission/Workspace.h"

#include <QFileInfo>
#include <QUndoCommand>

#include <algorithm>

namespace fp {

namespace {

// Every edit is a before/after pair of the whole mission: missions are small, and a snapshot cannot drift
// from the state it restores. Drags merge into one step by their merge id.
class EditCommand : public QUndoCommand {
public:
    EditCommand(MissionDocument* doc, Mission before, Mission after, const QString& text, int mergeId)
        : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeId_(mergeId) {}
    void undo() override { doc_->restore(before_); }
    void redo() override { doc_->restore(after_); }
    int id() const override { return mergeId_; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = dynamic_cast<const EditCommand*>(other);
        if (!o || other->id() != id() || id() < 0) return false;
        after_ = o->after_;
        return true;
    }

private:
    MissionDocument* doc_;
    Mission before_, after_;
    int mergeId_;
};

} // namespace

Mission blankMission() {
    Mission m;
    m.name = "untitled";
    m.drones = paperTriangle(0.5);
    m.workspaceSw = {0, 0};
    m.workspaceNe = {0, 0};
    return m;
}

MissionDocument::MissionDocument(QObject* parent) : QObject(parent), mission_(blankMission()) {
    connect(&undo_, &QUndoStack::cleanChanged, this, &MissionDocument::fileChanged);
    connect(&undo_, &QUndoStack::cleanChanged, this, &MissionDocument::modifiedChanged);
    revalidate();
}

MissionDocument::~MissionDocument() {
    // The undo stack's destructor emits cleanChanged; views listening to this half-destroyed document must not
    // hear it (they would read a mission that is being freed).
    undo_.blockSignals(true);
    blockSignals(true);
}

void MissionDocument::revalidate() {
    problems_ = Diagnostics{};
    validateMission(mission_, filePath_.toStdString(), problems_);
    workspace_.reset();
    if (!problems_.hasErrors()) {
        Diagnostics d;
        workspace_ = buildWorkspace(mission_, d);
    } else {
        // Even an invalid mission usually has a usable box: build it so the map can still place things.
        Diagnostics d;
        if (mission_.workspaceSw.latDeg < mission_.workspaceNe.latDeg && mission_.workspaceSw.lonDeg < mission_.workspaceNe.lonDeg)
            workspace_ = buildWorkspace(mission_, d);
    }
}

void MissionDocument::setPlan(std::optional<SavedPlan> plan) {
    if (plan == plan_) return;
    plan_ = std::move(plan);
    emit modifiedChanged();
}

Mission MissionDocument::missionWithPlan() const {
    Mission m = mission_;
    m.plan = plan_;
    return m;
}

void MissionDocument::restore(const Mission& m) {
    mission_ = m;
    mission_.plan.reset();  // the plan is the window's (setPlan), never part of an edit
    revalidate();
    emit changed();
}

bool MissionDocument::load(const QString& path, QString* error) {
    const MissionLoad l = loadMissionFile(path.toStdString());
    // A file with only semantic problems still opens, so the operator can fix them here; one that cannot be
    // read does not, and the current mission stays as it was.
    if (!l.parsed) {
        if (error) *error = QString::fromStdString(l.errorString());
        return false;
    }
    filePath_ = QFileInfo(path).absoluteFilePath();
    mission_ = l.mission;
    mission_.plan.reset();
    undo_.clear();
    revalidate();
    emit replaced();
    emit changed();
    // After changed(): what listened to it dropped the last mission's plan; this one's is the file's.
    plan_ = planOnDisk_ = l.mission.plan;
    emit modifiedChanged();
    emit fileChanged();
    return true;
}

bool MissionDocument::save(const QString& path, QString* error) {
    std::string err;
    if (!saveMissionFile(missionWithPlan(), path.toStdString(), &err)) {
        if (error) *error = QString::fromStdString(err);
        return false;
    }
    filePath_ = QFileInfo(path).absoluteFilePath();
    planOnDisk_ = plan_;
    undo_.setClean();
    emit modifiedChanged();
    emit fileChanged();
    return true;
}

void MissionDocument::newMission() {
    filePath_.clear();
    mission_ = blankMission();
    plan_.reset();
    planOnDisk_.reset();
    undo_.clear();
    revalidate();
    emit replaced();
    emit changed();
    emit fileChanged();
}

void MissionDocument::apply(const Mission& edited, const QString& text, int mergeId) {
    undo_.push(new EditCommand(this, mission_, edited, text, mergeId));
}

void MissionDocument::setWorkspaceBox(const GeoPoint& sw, const GeoPoint& ne, int mergeId) {
    Mission m = mission_;
    m.workspaceSw = sw;
    m.workspaceNe = ne;
    apply(m, tr("Set workspace box"), mergeId);
}

int MissionDocument::addObstacle(const ObstacleSpec& o, int mergeId) {
    Mission m = mission_;
    ObstacleSpec spec = o;
    if (spec.name.empty()) spec.name = spec.kind + " " + std::to_string(m.obstacles.size() + 1);
    m.obstacles.push_back(spec);
    apply(m, tr("Add obstacle"), mergeId);
    return int(mission_.obstacles.size()) - 1;
}

void MissionDocument::setObstacle(int index, const ObstacleSpec& o, const QString& text, int mergeId) {
    if (index < 0 || index >= int(mission_.obstacles.size())) return;
    Mission m = mission_;
    m.obstacles[size_t(index)] = o;
    apply(m, text, mergeId);
}

void MissionDocument::removeObstacles(QList<int> indices) {
    std::sort(indices.begin(), indices.end(), std::greater<int>());
    Mission m = mission_;
    for (int i : indices)
        if (i >= 0 && i < int(m.obstacles.size())) m.obstacles.erase(m.obstacles.begin() + i);
    apply(m, indices.size() == 1 ? tr("Delete obstacle") : tr("Delete %1 obstacles").arg(indices.size()));
}

void MissionDocument::setTakeoff(const GeoPoint& p, int mergeId) {
    Mission m = mission_;
    m.takeoff = p;
    apply(m, tr("Move take-off"), mergeId);
}

void MissionDocument::setLanding(const GeoPoint& p, int mergeId) {
    Mission m = mission_;
    m.landing = p;
    apply(m, tr("Move landing"), mergeId);
}

void MissionDocument::setDrones(const std::vector<DroneSpec>& drones) {
    Mission m = mission_;
    m.drones = drones;
    apply(m, tr("Change formation"));
}

bool MissionDocument::loadVehicleParams(const QString& path, Diagnostics* diagnostics, bool* changed, ParamFileRead* file) {
    if (changed) *changed = false;
    Diagnostics local;
    Diagnostics& d = diagnostics ? *diagnostics : local;
    const std::string name = path.toStdString();
    ParamFileRead read = readParamFile(name);
    d.items.insert(d.items.end(), read.diagnostics.items.begin(), read.diagnostics.items.end());
    if (!read.ok) return false;
    // An earlier file's values do not outlive it: a parameter this file lacks is ArduCopter's default again, not
    // the last vehicle's (the table would otherwise call it "from the vehicle's file").
    VehicleParams params = mission_.flight.vehicle;
    const VehicleParams defaults;
    for (const std::string& given : params.fromFile)
        if (const VehicleParamInfo* info = findVehicleParam(given)) params.*info->member = defaults.*info->member;
    params.fromFile.clear();
    if (!applyParamFile(read, name, params, d)) return false;
    if (file) *file = read;
    Mission m = mission_;
    m.flight.vehicle = params;
    // The same values again: nothing to undo (the saved mission would be the same text).
    if (missionToJsonText(m) == missionToJsonText(mission_)) return true;
    apply(m, tr("Load vehicle parameters from %1").arg(QFileInfo(path).fileName()));
    if (changed) *changed = true;
    return true;
}

bool MissionDocument::resetVehicleParams() {
    Mission m = mission_;
    m.flight.vehicle = VehicleParams{};
    if (missionToJsonText(m) == missionToJsonText(mission_)) return false;
    apply(m, tr("Vehicle parameters: ArduCopter's defaults"));
    return true;
}

} // namespace fp
