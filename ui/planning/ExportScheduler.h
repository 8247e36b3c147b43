#pragma once

#include "planning/PlanExport.h"

#include <QMetaType>
#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>

Q_DECLARE_METATYPE(std::shared_ptr<const fp::ScheduledExport>)

namespace fp {

// Schedules and flies an export's plan (scheduleExport) on its own thread; a request that a later one has made
// stale before it began is skipped (answered with nothing).
class ExportScheduleWorker : public QObject {
    Q_OBJECT
public:
    explicit ExportScheduleWorker(std::shared_ptr<const std::atomic<int>> latest) : latest_(std::move(latest)) {}
    void schedule(int generation, const std::shared_ptr<const PlanResult>& plan, const FlightCheckOptions& options);
signals:
    void scheduled(int generation, std::shared_ptr<const fp::ScheduledExport> result);  // null when skipped

private:
    std::shared_ptr<const std::atomic<int>> latest_;
};

// The export dialog's preview off the GUI thread: a plan's flight for the options chosen takes the flight model
// a second or more on a long path, and the dialog stays responsive meanwhile. The app's one pattern for background
// work (docs/architecture.md): a worker moved to a QThread this object owns, requests by queued calls, results by
// queued signals; each request has a generation, and only the latest request's result is delivered.
class ExportScheduler : public QObject {
    Q_OBJECT
public:
    explicit ExportScheduler(QObject* parent = nullptr);
    ~ExportScheduler() override;
    // Schedules plan for options; what earlier requests are still to bring is dropped.
    void request(std::shared_ptr<const PlanResult> plan, const FlightCheckOptions& options);
    // A request sent whose answer has not arrived.
    bool busy() const { return pending_ > 0; }
    // Blocks until the worker has done every request sent so far, then delivers the latest's result (tests, the
    // automation probe): deterministic, no timeout.
    void waitUntilIdle();
    // The thread the requests go to, in order (a test queues work there to hold a request back).
    QThread* workerThread() { return &thread_; }

signals:
    void scheduled(std::shared_ptr<const fp::ScheduledExport> result);

private:
    std::shared_ptr<std::atomic<int>> latest_ = std::make_shared<std::atomic<int>>(0);
    QThread thread_;
    ExportScheduleWorker* worker_;
    int pending_ = 0;
};

} // namespace fp
