#include "planning/StudyController.h"

namespace fp {

void StudyWorker::run(const Mission& mission, StudySpec spec, const CancelToken& cancel) {
    spec.shouldStop = [cancel] { return cancel.cancelled(); };
    spec.onProgress = [this](int done, int total) { emit progressed(done, total); };
    emit finished(std::make_shared<const StudyResult>(runStudy(mission, spec)));
}

StudyController::StudyController(QObject* parent) : QObject(parent), worker_(new StudyWorker) {
    static const int registered = [] {
        qRegisterMetaType<std::shared_ptr<const StudyResult>>();
        return 0;
    }();
    (void)registered;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &StudyWorker::progressed, this, &StudyController::progressed);
    connect(worker_, &StudyWorker::finished, this, [this](std::shared_ptr<const StudyResult> r) {
        running_ = false;
        emit finished(std::move(r));
    });
    thread_.setObjectName("study");
    thread_.start();
}

StudyController::~StudyController() {
    current_.cancel();  // the study stops at its next iteration; the wait is for that
    thread_.quit();
    thread_.wait();
}

void StudyController::start(const Mission& mission, const StudySpec& spec) {
    if (running_) return;
    running_ = true;
    current_ = CancelToken();
    QMetaObject::invokeMethod(worker_, [w = worker_, mission, spec, cancel = current_] { w->run(mission, spec, cancel); },
                              Qt::QueuedConnection);
}

void StudyController::cancel() { current_.cancel(); }

} // namespace fp
