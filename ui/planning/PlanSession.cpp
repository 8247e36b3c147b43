#include "planning/PlanSession.h"

#include "document/MissionDocument.h"
#include "text/ProblemText.h"

#include "mission/MissionJson.h"
#include "plan/DroneResults.h"

#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

namespace fp {

// A plan edit as an undo step: the plan before and after it. It acts only while the plan it leaves is the one
// shown (a later run or a mission edit has replaced it otherwise, and there is nothing of it to undo).
class PlanSession::EditCommand : public QUndoCommand {
public:
    EditCommand(PlanSession* s, std::shared_ptr<const PlanResult> before, std::shared_ptr<const PlanResult> after, const QString& text, int gesture)
        : QUndoCommand(text), s_(s), before_(std::move(before)), after_(std::move(after)), gesture_(gesture) {}
    void undo() override { swap(after_, before_); }
    void redo() override { swap(before_, after_); }
    // The moves of one drag are one step (the map's gesture ids are the mission edits' too: those are another
    // kind of command and never merge with this).
    int id() const override { return gesture_ < 0 ? -1 : kIdBase + gesture_ % kIdBase; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = dynamic_cast<const EditCommand*>(other);
        if (!o || o->id() != id() || id() < 0 || o->before_ != after_) return false;
        after_ = o->after_;
        return true;
    }
    static constexpr int kIdBase = 1 << 29;

private:
    void swap(const std::shared_ptr<const PlanResult>& from, const std::shared_ptr<const PlanResult>& to) {
        if (s_->current_ != from || s_->isRunning()) return;
        s_->show(to);
    }
    PlanSession* s_;
    std::shared_ptr<const PlanResult> before_, after_;
    int gesture_;
};

PlanSession::PlanSession(MissionDocument* doc, QObject* parent) : QObject(parent), doc_(doc), planner_(new PlanController(this)) {
    connect(planner_, &PlanController::finished, this, &PlanSession::runFinished);
    previewTimer_ = new QTimer(this);
    previewTimer_->setObjectName("previewTimer");  // a test fires it at once rather than wait for it
    previewTimer_->setSingleShot(true);
    previewTimer_->setInterval(250);
    connect(previewTimer_, &QTimer::timeout, this, &PlanSession::showPendingPreview);
    connect(planner_, &PlanController::bestPath, this, [this](std::shared_ptr<const BestPathReport> b) {
        if (!previewsWanted_) return;
        pendingPreview_ = std::move(b);
        if (!previewTimer_->isActive()) previewTimer_->start();
    });
    connect(doc_, &MissionDocument::changed, this, &PlanSession::missionChanged);
    connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &PlanSession::undoIndexChanged);
    // Another mission: the last one's set-aside plan is not for it.
    connect(doc_, &MissionDocument::replaced, this, [this] { setAside_ = {}; });
}

PlanSession::~PlanSession() = default;

void PlanSession::start(const std::vector<Eigen::Vector3d>& startCentroid) {
    if (!doc_->isValid() || planner_->isRunning()) return;
    plannedMission_ = missionToJsonText(doc_->mission());
    previewsWanted_ = true;
    emit planningStarted();
    emit resultsNote(tr("Planning..."));
    planner_->start(doc_->mission(), startCentroid);
}

void PlanSession::planFromHere() {
    if (!current_ || !doc_->isValid() || planner_->isRunning()) return;
    const std::vector<Eigen::Vector3d> start = current_->path.centroid;
    const int free = int(start.size()) - 2;
    if (free != doc_->mission().waypoints) {
        Mission m = doc_->mission();
        m.waypoints = free;
        doc_->apply(m, tr("Waypoints from the edited path"));
    }
    this->start(start);
}

void PlanSession::editPlan(const std::vector<Eigen::Vector3d>& centroid, int gesture, const QString& text) {
    if (!current_ || planner_->isRunning()) return;
    // Re-judged at once (cost, audit, verdict) and shown everywhere the plan is: what is exported is this path.
    // One undo step (Edit > Undo "Move waypoint", one for the whole drag), which shows the plan as it was. Each
    // step holds the plan it leads to; the plan it leaves is the step before's (the same object, not a copy).
    auto edited = std::make_shared<const PlanResult>(reviewEditedPath(*current_, centroid));
    doc_->undoStack()->push(new EditCommand(this, current_, edited,
                                            !text.isEmpty() ? text : gesture >= 0 ? tr("Move waypoint") : tr("Edit the planned path"), gesture));
}

bool PlanSession::editDroneRow(int drone, int seq, double latDeg, double lonDeg, double altM) {
    if (!current_ || planner_->isRunning()) return false;
    std::string why;
    const auto centroid = centroidForRowEdit(*current_, size_t(drone), seq, latDeg, lonDeg, altM, &why);
    if (centroid.empty()) {
        emit statusMessage(tr("Row %1 cannot be moved: %2.").arg(seq).arg(QString::fromStdString(why)), 10000);
        return false;
    }
    const QString name = size_t(drone) < current_->workspace->drones.size() ? QString::fromStdString(current_->workspace->drones[size_t(drone)].name) : QString();
    editPlan(centroid, -1, tr("Move %1's row %2").arg(name).arg(seq));
    return true;
}

void PlanSession::moveDroneWaypoint(int drone, int pathPoint, const Eigen::Vector2d& localM, int gesture) {
    if (!current_ || planner_->isRunning() || size_t(drone) >= current_->path.drones.size()) return;
    const auto& p = current_->path.drones[size_t(drone)];
    if (pathPoint < 1 || size_t(pathPoint) + 1 >= p.size()) return;
    // Plan view only, as a centroid drag: the drone keeps its height there.
    const Eigen::Vector3d target(localM.x(), localM.y(), p[size_t(pathPoint)].z());
    const auto centroid = centroidForDroneMove(*current_->workspace, current_->path, size_t(drone), pathPoint, target);
    if (centroid.empty()) return;
    editPlan(centroid, gesture, tr("Move %1's waypoint").arg(QString::fromStdString(current_->workspace->drones[size_t(drone)].name)));
}

void PlanSession::showSavedPlan() {
    opened_.reset();
    if (!doc_->plan() || !doc_->isValid()) {
        if (doc_->plan()) emit statusMessage(tr("The plan saved with this mission is shown once the mission's problems are fixed."), 15000);
        return;
    }
    auto r = std::make_shared<const PlanResult>(reviewSavedPlan(doc_->missionWithPlan()));
    if (r->status == PlanStatus::Invalid) {
        emit statusMessage(tr("The plan saved with this mission cannot be shown: %1").arg(appTerms(r->message)), 15000);
        return;
    }
    currentMission_ = missionToJsonText(doc_->mission());
    undoIndex_ = doc_->undoStack()->index();
    setAside_ = {};
    opened_ = r;
    show(r);
}

void PlanSession::judgeAgain(const std::shared_ptr<const PlanResult>& plan, const std::string& why) {
    if (!plan || !doc_->isValid() || planner_->isRunning()) return;
    // The same path and the same export options: the flight does not change, the verdict may.
    Mission withPlan = doc_->mission();
    withPlan.plan = savedPlanOf(*plan);
    auto again = std::make_shared<const PlanResult>(reviewSavedPlan(withPlan, plan->flightOptions, why));
    if (again->status == PlanStatus::Invalid) return;
    currentMission_ = missionToJsonText(doc_->mission());
    undoIndex_ = doc_->undoStack()->index();
    show(again);
}

void PlanSession::show(std::shared_ptr<const PlanResult> r) {
    if (r->status != PlanStatus::Invalid) {
        current_ = r;
        // What Save writes with the mission: this plan (the file's own form when it is the plan opened from it,
        // so that opening a mission does not mark it modified).
        doc_->setPlan(r == opened_ ? doc_->planOnDisk() : std::optional<SavedPlan>(savedPlanOf(*r)));
    }
    emit planShown(r);
}

void PlanSession::showPendingPreview() {
    if (!pendingPreview_ || !planner_->isRunning() || !pendingPreview_->workspace) return;
    emit previewReady(pendingPreview_);
    pendingPreview_.reset();
}

void PlanSession::runFinished() {
    previewTimer_->stop();
    pendingPreview_.reset();
    emit planningFinished();
    auto r = planner_->lastResult();
    if (!r) return;
    if (missionToJsonText(doc_->mission()) != plannedMission_) {
        emit resultsNote(tr("The mission changed while planning; plan again."));
        return;
    }
    currentMission_ = plannedMission_;
    undoIndex_ = doc_->undoStack()->index();
    setAside_ = {};
    show(r);
}

void PlanSession::missionChanged() {
    // Editing the mission while it is being planned cancels the run: the result would not be for this mission.
    if (planner_->isRunning()) {
        previewsWanted_ = false;
        previewTimer_->stop();
        pendingPreview_.reset();
        planner_->cancel();
        emit planningCancelled();
    }
    // Set aside, not thrown away: Undo back to the mission it is for brings it back, hand edits and all.
    const bool setAside = bool(current_);
    if (current_) setAside_ = {current_, currentMission_, undoIndex_};
    current_.reset();
    opened_.reset();
    doc_->setPlan(std::nullopt);  // the file keeps no plan for a mission it was not made for
    emit planCleared(setAside);
}

void PlanSession::undoIndexChanged(int index) {
    // The undo step the shown plan goes with; back at the step a plan was set aside at (an Undo, or a Redo after
    // one), with the mission as it was then, that plan again. (The stack's index moves after the edit's changed().)
    if (current_) {
        undoIndex_ = index;
        return;
    }
    if (setAside_.plan && !planner_->isRunning() && index == setAside_.undoIndex && missionToJsonText(doc_->mission()) == setAside_.mission) {
        const auto back = setAside_.plan;
        currentMission_ = setAside_.mission;
        undoIndex_ = index;
        show(back);
        emit statusMessage(tr("The plan for this mission is back: %1").arg(appTerms(back->message)), 15000);
    }
}

} // namespace fp
