#pragma once

#include "planning/PlanController.h"

#include <QObject>
#include <QString>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

class QTimer;

namespace fp {

class MissionDocument;

// The plan's life in the app: planning runs (through PlanController), the plan shown and what it is for, the
// undoable hand edits of it (each re-judged at once), the plan saved with a mission, and the plan a mission edit
// sets aside and an Undo brings back. It holds no widget: the window connects its signals to the views.
class PlanSession : public QObject {
    Q_OBJECT
public:
    PlanSession(MissionDocument* doc, QObject* parent = nullptr);
    ~PlanSession() override;

    PlanController* planner() const { return planner_; }
    bool isRunning() const { return planner_->isRunning(); }
    // The plan shown and exported: the last run's, or that path as the operator edited it; null when the mission
    // changed since (the plan is set aside then).
    std::shared_ptr<const PlanResult> currentPlan() const { return current_; }

    // Plans the document's mission (when it is valid and no run is under way); startCentroid: a path to start
    // the swarm from ("Plan from here"), or empty.
    void start(const std::vector<Eigen::Vector3d>& startCentroid = {});
    // Mission > Plan from here: the edited path's free waypoints become the mission's count (one undoable step if
    // it changed) and the swarm starts with one particle on the edited path.
    void planFromHere();
    void cancel() { planner_->cancel(); }

    // A centroid path edited by hand (take-off .. landing, local frame): re-judged and shown at once.
    // Each edit is an undo step; the moves of one drag (the same gesture >= 0) merge into one.
    void editPlan(const std::vector<Eigen::Vector3d>& centroid, int gesture = -1, const QString& text = QString());
    // A drone's row moved (the Drones table): the formation's waypoint moves with it, so the formation stays
    // rigid (plan/DroneResults.h). False, with the reason said by statusMessage, when the row cannot be moved.
    bool editDroneRow(int drone, int seq, double latDeg, double lonDeg, double altM);
    // A drone's waypoint dragged on the map (plan view): the centroid's drag that puts it there.
    void moveDroneWaypoint(int drone, int pathPoint, const Eigen::Vector2d& localM, int gesture = -1);
    // After Open: the plan saved with the mission, judged again for it and shown (the file's plan stays the
    // document's, so opening does not mark the mission modified).
    void showSavedPlan();
    // The plan shown before a mission edit that leaves its path alone (the battery's endurance), judged again
    // for the mission as it is now and shown; why starts its message.
    void judgeAgain(const std::shared_ptr<const PlanResult>& plan, const std::string& why);

signals:
    // A plan to show everywhere (the run's, an edit's, the saved one, one set aside and back). Invalid plans too:
    // their message is to be said, and they do not become the current plan.
    void planShown(std::shared_ptr<const fp::PlanResult> plan);
    // The mission changed: the plan no longer applies. setAside: there was one, kept for an Undo (said when no
    // run is under way).
    void planCleared(bool setAside);
    void planningStarted();
    void planningFinished();
    // An edit cancelled the run under way.
    void planningCancelled();
    // The best path so far, at most four times a second however often the swarm improves (a 3D frame costs
    // 20-30 ms of the GUI thread on a software renderer).
    void previewReady(std::shared_ptr<const fp::BestPathReport> best);
    // What the results panel says instead of a plan (the run under way, a result for a mission since edited).
    void resultsNote(const QString& text);
    void statusMessage(const QString& text, int timeoutMs);

private:
    class EditCommand;
    void show(std::shared_ptr<const PlanResult> plan);
    void runFinished();
    void missionChanged();
    void undoIndexChanged(int index);
    void showPendingPreview();

    MissionDocument* doc_;
    PlanController* planner_;
    std::shared_ptr<const PlanResult> current_;
    std::shared_ptr<const PlanResult> opened_;  // the plan as judged on opening: its saved form is the file's
    std::string plannedMission_;  // the mission text the run under way (or the last) was made for
    std::string currentMission_;  // the mission text current_ is for
    int undoIndex_ = -1;          // and the undo step it goes with
    // The plan a mission edit set aside (with the mission text it is for and the undo step it was current at):
    // an Undo back to that mission brings it back, hand edits and all.
    struct SetAside {
        std::shared_ptr<const PlanResult> plan;
        std::string mission;
        int undoIndex = -1;
    } setAside_;
    QTimer* previewTimer_;
    std::shared_ptr<const BestPathReport> pendingPreview_;
    bool previewsWanted_ = false;  // false once an edit cancelled the run: its paths no longer fit the mission
};

} // namespace fp
