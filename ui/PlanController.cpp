#include "PlanController.h"

#include <algorithm>

namespace fp {

void PlanWorker::plan(const Mission& mission) {
    stop = false;
    PlanOptions opt;
    // Leave a core to the GUI thread (and Qt3D's), so the window stays fluid while the swarm flies. The result
    // does not depend on the thread count.
    opt.threads = std::max(1, QThread::idealThreadCount() - 1);
    opt.shouldStop = [this] { return stop.load(); };
    opt.onIteration = [this](const IterationReport& r) { emit iteration(r); };
    opt.onBestPath = [this](const BestPathReport& b) { emit bestPath(std::make_shared<const BestPathReport>(b)); };
    if (!startCentroid.empty()) opt.startCentroid = startCentroid;
    // The app judges the plan for the start time its export dialog will give (every export has one).
    opt.flight.requireStartTime = false;
    auto result = std::make_shared<PlanResult>(planMission(mission, opt));
    emit finished(result);
}

PlanController::PlanController(QObject* parent) : QObject(parent), worker_(new PlanWorker) {
    static const int registered = [] {
        qRegisterMetaType<IterationReport>();
        qRegisterMetaType<std::shared_ptr<const PlanResult>>();
        qRegisterMetaType<Mission>();
        qRegisterMetaType<std::shared_ptr<const BestPathReport>>();
        return 0;
    }();
    (void)registered;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(this, &PlanController::requestPlan, worker_, &PlanWorker::plan);
    connect(worker_, &PlanWorker::iteration, this, &PlanController::iteration);
    connect(worker_, &PlanWorker::bestPath, this, [this](std::shared_ptr<const BestPathReport> b) {
        if (running_) emit bestPath(std::move(b));
    });
    connect(worker_, &PlanWorker::finished, this, [this](std::shared_ptr<const PlanResult> r) {
        running_ = false;
        last_ = r;
        emit finished(r);
    });
    thread_.start();
}

PlanController::~PlanController() {
    worker_->stop = true;
    thread_.quit();
    thread_.wait();
}

void PlanController::start(const Mission& mission, const std::vector<Eigen::Vector3d>& startCentroid) {
    if (running_) return;
    running_ = true;
    // Read by the worker when the queued request arrives (the event queue orders the write before the read).
    worker_->startCentroid = startCentroid;
    emit started();
    emit requestPlan(mission);
}

void PlanController::cancel() {
    if (running_) worker_->stop = true;
}

} // namespace fp
