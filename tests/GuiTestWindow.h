#pragma once

#include "window/MainWindow.h"
#include "map/MapView.h"
#include "planning/PlanController.h"

#include "mission/Workspace.h"

#include <QCoreApplication>
#include <QLineEdit>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <clocale>

// The suite's own settings, autosave and recent files, empty at its start. QStandardPaths' test mode alone puts them
// under $HOME/.qttest, shared by the suite's offscreen, Xvfb and locale runs (ctest -j runs them at once) and by
// every other clone on the machine: one run's recent files or autosave then showed up in another's. So HOME is a
// temporary folder of this process's (the CLI processes a test starts inherit it), removed at exit.
inline void isolateAppSettings(const char* suite) {
    static QTemporaryDir home;
    QVERIFY2(home.isValid(), qPrintable(home.errorString()));
    qputenv("HOME", QFile::encodeName(home.path()));
    QCoreApplication::setOrganizationName("FormationPlannerTest");
    QCoreApplication::setApplicationName(suite);
    QStandardPaths::setTestModeEnabled(true);
    // QSettings fixes its folders when first used: a use before this would have kept the shared one.
    QVERIFY2(QSettings().fileName().startsWith(home.path()) &&
                 QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).startsWith(home.path()),
             qPrintable("the settings are not in this process's folder: " + QSettings().fileName()));
}

// Qt's warnings and errors while it lives (not its debug and info lines), each after `step` when one is set: for a
// test that an action makes Qt warn nothing ("closeEditor ... does not belong to this view").
class QtWarnings {
public:
    QtWarnings() : previous_(qInstallMessageHandler(&QtWarnings::collect)) { current() = this; }
    ~QtWarnings() {
        qInstallMessageHandler(previous_);
        current() = nullptr;
    }
    QtWarnings(const QtWarnings&) = delete;
    QtWarnings& operator=(const QtWarnings&) = delete;
    QStringList messages;
    QString step;

private:
    static QtWarnings*& current() {
        static QtWarnings* c = nullptr;
        return c;
    }
    static void collect(QtMsgType type, const QMessageLogContext&, const QString& msg) {
        QtWarnings* c = current();
        if (c && type != QtDebugMsg && type != QtInfoMsg) c->messages.append(c->step.isEmpty() ? msg : c->step + ": " + msg);
    }
    QtMessageHandler previous_;
};

// The main window as an operator has it: shown at 1200 x 800, errors recorded instead of message boxes, and
// (when given) a mission open. False when the window was not exposed or the file did not open.
inline bool showWindow(fp::MainWindow& w, const QString& missionPath = QString()) {
    w.setQuiet(true);
    w.resize(1200, 800);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    return missionPath.isEmpty() || w.openFile(missionPath);
}

// Empty when the locale the test was started under (LC_ALL, as CI runs the GUI tests under de_DE.UTF-8 and vi_VN)
// is the C library's locale now; else why not. QApplication calls setlocale(LC_ALL, "") as the app does, and a
// locale this machine lacks silently leaves "C": a test of comma-decimal behaviour would then prove nothing.
inline QString requestedLocaleProblem() {
    const QByteArray wanted = qgetenv("LC_ALL");
    if (wanted.isEmpty()) return {};
    const char* now = std::setlocale(LC_NUMERIC, nullptr);
    if (now && wanted == now) return {};
    return QString("LC_ALL=%1 was asked for but the C library runs in \"%2\": generate the locale (locale-gen)")
        .arg(QString::fromLatin1(wanted), QString::fromLatin1(now ? now : "?"));
}

// An export's options as the dialog gives them, with a start at noon UTC (the flight is the same at any start).
inline fp::FlightCheckOptions noonStart() {
    fp::FlightCheckOptions o;
    o.startSecondOfDay = 12 * 3600;
    return o;
}

// What a hand does, sent to a widget as events: a mouse event, a press-move-release drag in eight steps, a click,
// a field's text replaced and Enter pressed.
inline void send(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButtons buttons, Qt::KeyboardModifiers mods = {}) {
    const QPointF local(at);
    QMouseEvent e(type, local, w->mapToGlobal(local), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, mods);
    QCoreApplication::sendEvent(w, &e);
}
inline void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers mods = {}) {
    send(w, QEvent::MouseButtonPress, from, Qt::LeftButton, mods);
    for (int i = 1; i <= 8; ++i) send(w, QEvent::MouseMove, from + (to - from) * i / 8, Qt::LeftButton, mods);
    send(w, QEvent::MouseButtonRelease, to, Qt::NoButton, mods);
}
inline void click(QWidget* w, QPoint at) {
    send(w, QEvent::MouseButtonPress, at, Qt::LeftButton);
    send(w, QEvent::MouseButtonRelease, at, Qt::NoButton);
}
inline void typeInto(QLineEdit* e, const QString& text) {
    e->setFocus();
    e->selectAll();
    QTest::keyClicks(e, text);
    QTest::keyClick(e, Qt::Key_Return);
}

// The window's mission planned, as Plan does it (the fixtures' budgets are small; the spy's bound is only a safety
// net, never what ends a passing test).
inline bool planIn(fp::MainWindow& w) {
    QSignalSpy done(w.planner(), &fp::PlanController::finished);
    w.planAction()->trigger();
    return done.wait(120000) && w.currentPlan();
}

// A view position on the map of a point of the plan's local frame.
inline QPoint viewOf(fp::MapView* map, const fp::Workspace& ws, const Eigen::Vector2d& en) {
    return map->mapFromScene(map->sceneFromGeo(ws.frame.toGeo(en)));
}
