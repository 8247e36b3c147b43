#pragma once

#include "planning/PlanController.h"  // CancelToken

#include "mission/Mission.h"
#include "study/Study.h"

#include <QObject>
#include <QThread>

#include <memory>

Q_DECLARE_METATYPE(std::shared_ptr<const fp::StudyResult>)

namespace fp {

// Runs one comparison (runStudy) on a worker QObject in its own thread, as PlanWorker runs a plan.
class StudyWorker : public QObject {
    Q_OBJECT
public:
    void run(const Mission& mission, StudySpec spec, const CancelToken& cancel);
signals:
    void progressed(int done, int total);
    void finished(std::shared_ptr<const fp::StudyResult> result);
};

// Mission > Compare optimisers' runs: start, cancel (between runs' iterations), progress, the result; one study
// at a time. The app's one pattern for background work (docs/architecture.md), like PlanController.
class StudyController : public QObject {
    Q_OBJECT
public:
    explicit StudyController(QObject* parent = nullptr);
    ~StudyController() override;
    bool isRunning() const { return running_; }
    // spec's shouldStop and onProgress are this controller's (what the caller set is replaced).
    void start(const Mission& mission, const StudySpec& spec);
    void cancel();

signals:
    void progressed(int done, int total);
    void finished(std::shared_ptr<const fp::StudyResult> result);

private:
    QThread thread_;
    StudyWorker* worker_;
    CancelToken current_;
    bool running_ = false;
};

} // namespace fp
