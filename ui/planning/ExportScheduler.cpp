#include "planning/ExportScheduler.h"

#include <QCoreApplication>

namespace fp {

void ExportScheduleWorker::schedule(int generation, const std::shared_ptr<const PlanResult>& plan, const FlightCheckOptions& options) {
    if (generation != latest_->load() || !plan) {
        emit scheduled(generation, nullptr);  // answered, with nothing: a later request follows
        return;
    }
    emit scheduled(generation, std::make_shared<const ScheduledExport>(scheduleExport(*plan, options)));
}

ExportScheduler::ExportScheduler(QObject* parent) : QObject(parent), worker_(new ExportScheduleWorker(latest_)) {
    static const int registered = [] {
        qRegisterMetaType<std::shared_ptr<const ScheduledExport>>();
        return 0;
    }();
    (void)registered;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &ExportScheduleWorker::scheduled, this, [this](int generation, std::shared_ptr<const ScheduledExport> result) {
        --pending_;
        if (result && generation == latest_->load()) emit scheduled(std::move(result));
    });
    thread_.setObjectName("export schedule");
    thread_.start();
}

ExportScheduler::~ExportScheduler() {
    latest_->fetch_add(1);  // what is queued is skipped, so the wait is for one schedule at most
    thread_.quit();
    thread_.wait();
}

void ExportScheduler::request(std::shared_ptr<const PlanResult> plan, const FlightCheckOptions& options) {
    const int generation = latest_->fetch_add(1) + 1;
    ++pending_;
    QMetaObject::invokeMethod(worker_, [w = worker_, generation, plan = std::move(plan), options] { w->schedule(generation, plan, options); },
                              Qt::QueuedConnection);
}

void ExportScheduler::waitUntilIdle() {
    if (pending_ == 0) return;
    // The worker handles its queue in order, so once this no-op has run everything before it has, and every
    // answer is posted to this thread; deliver them.
    QMetaObject::invokeMethod(worker_, [] {}, Qt::BlockingQueuedConnection);
    QCoreApplication::sendPostedEvents(this);
}

} // namespace fp
