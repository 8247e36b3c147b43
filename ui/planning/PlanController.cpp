#include "planning/PlanController.h"

#include <algorithm>

namespace fp {

void PlanWorker::plan(const PlanRequest& request) {
    PlanOptions opt;
    // Leave a core to the GUI thread (and Qt3D's), so the window stays fluid while the swarm flies. The result
    // does not depend on the thread count.
    opt.threads = std::max(1, QThread::idealThreadCount() - 1);
    opt.shouldStop = [cancel = request.cancel] { return cancel.cancelled(); };
    opt.onIteration = [this](const IterationReport& r) { emit iteration(r); };
    opt.onBestPath = [this](const BestPathReport& b) { emit bestPath(std::make_shared<const BestPathReport>(b)); };
    if (!request.startCentroid.empty()) opt.startCentroid = request.startCentroid;
    // The app judges the plan for the start time its export dialog will give (every export has one):
    // opt.flight.requireStartTime stays false.
    auto result = std::make_shared<PlanResult>(planMission(request.mission, opt));
    emit finished(result);
}

PlanController::PlanController(QObject* parent) : QObject(parent), worker_(new PlanWorker) {
    static const int registered = [] {
        qRegisterMetaType<IterationReport>();
        qRegisterMetaType<std::shared_ptr<const PlanResult>>();
        qRegisterMetaType<PlanRequest>();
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
    current_.cancel();
    thread_.quit();
    thread_.wait();
}

void PlanController::start(const Mission& mission, const std::vector<Eigen::Vector3d>& startCentroid) {
    if (running_) return;
    running_ = true;
    current_ = CancelToken();
    emit started();
    emit requestPlan(PlanRequest{mission, startCentroid, current_});
}

void PlanController::cancel() {
    if (running_) current_.cancel();
}

} // namespace fp
