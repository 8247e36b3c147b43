#pragma once

#include "mission/Mission.h"
#include "optim/Optimizer.h"
#include "plan/Planner.h"

#include <QMetaType>
#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

Q_DECLARE_METATYPE(fp::IterationReport)
Q_DECLARE_METATYPE(std::shared_ptr<const fp::PlanResult>)
Q_DECLARE_METATYPE(fp::Mission)
Q_DECLARE_METATYPE(std::shared_ptr<const fp::BestPathReport>)

namespace fp {

// Runs planMission on a worker QObject living in its own QThread; the GUI thread only receives signals.
class PlanWorker : public QObject {
    Q_OBJECT
public:
    std::atomic<bool> stop{false};
    std::vector<Eigen::Vector3d> startCentroid;  // set by the controller before each request
public slots:
    void plan(const fp::Mission& mission);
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
    void cancel();

signals:
    void started();
    void iteration(const fp::IterationReport& report);
    // The best path so far, whenever an iteration improves it: one signal per improvement (the views coalesce).
    void bestPath(std::shared_ptr<const fp::BestPathReport> best);
    void finished(std::shared_ptr<const fp::PlanResult> result);
    void requestPlan(const fp::Mission& mission);

private:
    QThread thread_;
    PlanWorker* worker_;
    bool running_ = false;
    std::shared_ptr<const PlanResult> last_;
};

} // namespace fp
