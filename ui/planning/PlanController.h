#pragma once

#include "mission/Mission.h"
#include "optim/Optimizer.h"
#include "plan/Planner.h"

#include <QMetaType>
#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

namespace fp {

// One run's cancel, in the style of OMPL's PlannerTerminationCondition: made when the run is started and handed
// to the worker with the run's request, so a cancel made before the worker begins the run is kept (nothing
// resets it), and a cancel made for one run cannot stop another. Copies share the one flag.
class CancelToken {
public:
    CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
    void cancel() const { flag_->store(true); }
    bool cancelled() const { return flag_->load(); }

private:
    std::shared_ptr<std::atomic<bool>> flag_;
};

// Everything one run needs, queued to the worker as one value.
struct PlanRequest {
    Mission mission;
    std::vector<Eigen::Vector3d> startCentroid;  // "Plan from here": a path to start from, or empty
    CancelToken cancel;
};

} // namespace fp

Q_DECLARE_METATYPE(fp::IterationReport)
Q_DECLARE_METATYPE(std::shared_ptr<const fp::PlanResult>)
Q_DECLARE_METATYPE(fp::PlanRequest)
Q_DECLARE_METATYPE(std::shared_ptr<const fp::BestPathReport>)

namespace fp {

// Runs planMission on a worker QObject living in its own QThread; the GUI thread only receives signals.
class PlanWorker : public QObject {
    Q_OBJECT
public slots:
    void plan(const fp::PlanRequest& request);
signals:
    void iteration(const fp::IterationReport& report);
    void bestPath(std::shared_ptr<const fp::BestPathReport> best);
    void finished(std::shared_ptr<const fp::PlanResult> result);
};

// The app's planning: start, cancel (cooperative: the optimiser checks between iterations, a few
// milliseconds apart), the last result. One run at a time.
class PlanController : public QObject {
    Q_OBJECT
public:
    explicit PlanController(QObject* parent = nullptr);
    ~PlanController() override;
    bool isRunning() const { return running_; }
    std::shared_ptr<const PlanResult> lastResult() const { return last_; }
    // startCentroid: a path to start from ("Plan from here"), or empty.
    void start(const Mission& mission, const std::vector<Eigen::Vector3d>& startCentroid = {});
    // Cancels the run under way, whether or not its worker has begun it yet.
    void cancel();
    // The thread the runs go to, in the order they are started (a test queues work there to hold a run back).
    QThread* workerThread() { return &thread_; }

signals:
    void started();
    void iteration(const fp::IterationReport& report);
    // The best path so far, whenever an iteration improves it: one signal per improvement (the views coalesce).
    void bestPath(std::shared_ptr<const fp::BestPathReport> best);
    void finished(std::shared_ptr<const fp::PlanResult> result);
    void requestPlan(const fp::PlanRequest& request);

private:
    QThread thread_;
    PlanWorker* worker_;
    bool running_ = false;
    CancelToken current_;  // the run under way's (a fresh one per run)
    std::shared_ptr<const PlanResult> last_;
};

} // namespace fp
