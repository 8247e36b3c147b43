// How responsive the app stays while it plans, and how soon Cancel lands: a measurement, not a test.
// Run: QT_QPA_PLATFORM=offscreen build/bench/bench_gui [MISSION]
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"
#include "planning/PlanController.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

// Times every event delivered on the GUI thread, so a stall can be traced to the receiver and event type.
class TimingApplication : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        if (!recording || QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
        ++depth;
        QElapsedTimer t;
        t.start();
        const int type = event->type();
        QByteArray who = QByteArray(receiver->metaObject()->className()) + " '" + receiver->objectName().toUtf8() + "'";
        if (receiver->parent()) who += QByteArray(" in ") + receiver->parent()->metaObject()->className();
        const bool r = QApplication::notify(receiver, event);
        const qint64 us = t.nsecsElapsed() / 1000;
        --depth;
        if (us > thresholdUs) slow.push_back({us, depth, type, who});
        return r;
    }
    struct Slow { qint64 us; int depth; int type; QByteArray who; };
    std::vector<Slow> slow;
    bool recording = false;
    qint64 thresholdUs = 8000;
    int depth = 0;
};

int main(int argc, char** argv) {
    // The default window layout, not whatever the last session of the app left in the user's settings.
    QTemporaryDir settings;
    qputenv("XDG_CONFIG_HOME", settings.path().toUtf8());
    TimingApplication app(argc, argv);
    const QString mission = argc > 1 ? argv[1] : QString(FP_SOURCE_DIR "/maps/orchard.mission.json");
    fp::MainWindow w;
    w.setQuiet(true);
    w.resize(1400, 900);
    w.show();
    if (!w.openFile(mission)) return 1;
    // Let the window settle first (Qt3D's start-up compiles its shaders on the GUI thread): measure the plan only.
    {
        QElapsedTimer settle;
        settle.start();
        while (settle.elapsed() < 3000) app.processEvents(QEventLoop::AllEvents, 50);
    }
    // 0. One repaint of the map's viewport (tile, obstacles with their rings, take-off and landing), median of 20.
    {
        std::vector<double> ms;
        for (int i = 0; i < 20; ++i) {
            QElapsedTimer t;
            t.start();
            w.map()->viewport()->repaint();
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        std::sort(ms.begin(), ms.end());
        std::printf("map repaint: median %.1f ms, worst %.1f ms (20)\n", ms[10], ms.back());
    }
    // 0b. An edit, as a drag of an obstacle's edge makes them: the obstacle's radius, ten times; each timed from
    // the change to the event loop drained (validation, the map, the table, the problems, the 3D scene).
    {
        std::vector<double> ms;
        for (int i = 0; i < 10; ++i) {
            fp::ObstacleSpec o = w.document()->mission().obstacles[0];
            o.radiusM += (i % 2 ? -0.1 : 0.1);
            QElapsedTimer t;
            t.start();
            w.document()->setObstacle(0, o, "bench edit");
            for (int k = 0; k < 5; ++k) app.processEvents();
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        std::sort(ms.begin(), ms.end());
        std::printf("an obstacle edit (%zu obstacles): median %.1f ms, worst %.1f ms (10)\n",
                    w.document()->mission().obstacles.size(), ms[5], ms.back());
    }
    // 1. The longest gap between 5 ms timer ticks on the GUI thread during a whole plan and its drawing.
    QElapsedTimer clock;
    qint64 last = 0, worst = 0;
    QTimer tick;
    tick.setInterval(5);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        worst = std::max(worst, now - last);
        last = now;
    });
    bool finished = false;
    QObject::connect(w.planner(), &fp::PlanController::finished, [&] { finished = true; });
    app.recording = std::getenv("FP_BENCH_TRACE") != nullptr;
    clock.start();
    tick.start();
    w.planAction()->trigger();
    while (!finished) app.processEvents(QEventLoop::WaitForMoreEvents);
    for (int i = 0; i < 20; ++i) app.processEvents();  // the drawing that follows the result
    const qint64 planMs = clock.elapsed();
    std::printf("plan + drawing: %lld ms; longest GUI-thread stall: %lld ms\n", planMs, worst);
    for (const auto& e : app.slow)
        std::printf("  slow event: %6.1f ms depth %d type %d %s\n", e.us / 1000.0, e.depth, e.type, e.who.constData());
    app.slow.clear();
    // 2. A run of 1500 iterations (about 2.5 s here; GEPSO improves mostly in its second half, as its velocity
    // clamp narrows): the longest stall while the best path so far is redrawn on the map and in 3D.
    fp::Mission m = w.document()->mission();
    {
        m.optimizer.iterations = 1500;
        w.document()->apply(m, "longer");
        finished = false;
        int previews = 0;
        auto c = QObject::connect(w.planner(), &fp::PlanController::bestPath, [&] { ++previews; });
        last = 0;
        worst = 0;
        clock.restart();
        w.planAction()->trigger();
        while (!finished) app.processEvents(QEventLoop::WaitForMoreEvents);
        for (int i = 0; i < 20; ++i) app.processEvents();
        QObject::disconnect(c);
        std::printf("1500 iterations with live previews (%d improvements) in %lld ms: longest GUI-thread stall: %lld ms\n",
                    previews, clock.elapsed(), worst);
        for (const auto& e : app.slow)
            std::printf("  slow event: %6.1f ms depth %d type %d %s\n", e.us / 1000.0, e.depth, e.type, e.who.constData());
        app.slow.clear();
    }
    m.optimizer.iterations = 100000;
    w.document()->apply(m, "long");
    // 3. Cancel: from the click to the result, ten times, on a run that would otherwise take minutes.
    qint64 cancelWorst = 0, cancelSum = 0, drainedWorst = 0, drainedSum = 0;
    QElapsedTimer t;
    qint64 resultMs = 0;
    auto atResult = QObject::connect(w.planner(), &fp::PlanController::finished, [&] { resultMs = t.elapsed(); });
    std::vector<TimingApplication::Slow> worstTrace;
    const bool trace = app.recording;
    for (int k = 0; k < 10; ++k) {
        finished = false;
        int iterations = 0;
        auto c = QObject::connect(w.planner(), &fp::PlanController::iteration, [&] { ++iterations; });
        w.planAction()->trigger();
        while (iterations < 5) app.processEvents(QEventLoop::WaitForMoreEvents);
        // With FP_BENCH_TRACE, what the GUI thread did between the click and the result, for the slowest run.
        app.slow.clear();
        app.thresholdUs = 2000;
        t.start();
        w.cancelAction()->trigger();
        while (!finished) app.processEvents(QEventLoop::WaitForMoreEvents);
        // resultMs: the result handled (status, map, profiles, 3D scene updated; MainWindow's slot runs first);
        // drained: also everything the event loop ran in the same pass (layout, painting, a 3D frame).
        cancelSum += resultMs;
        drainedSum += t.elapsed();
        drainedWorst = std::max(drainedWorst, t.elapsed());
        if (resultMs > cancelWorst && trace) worstTrace = app.slow;
        cancelWorst = std::max(cancelWorst, resultMs);
        app.thresholdUs = 8000;
        QObject::disconnect(c);
    }
    app.slow = worstTrace;
    QObject::disconnect(atResult);
    std::printf("cancel to result: mean %.1f ms, worst %lld ms; to the event loop drained: mean %.1f ms, worst %lld ms (10 runs)\n",
                cancelSum / 10.0, cancelWorst, drainedSum / 10.0, drainedWorst);
    for (const auto& e : app.slow)
        std::printf("  slow event: %6.1f ms depth %d type %d %s\n", e.us / 1000.0, e.depth, e.type, e.who.constData());
    return 0;
}
