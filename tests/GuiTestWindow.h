#pragma once

#include "MainWindow.h"

#include <QtTest>

// The main window as an operator has it: shown at 1200 x 800, errors recorded instead of message boxes, and
// (when given) a mission open. False when the window was not exposed or the file did not open.
inline bool showWindow(fp::MainWindow& w, const QString& missionPath = QString()) {
    w.setQuiet(true);
    w.resize(1200, 800);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    return missionPath.isEmpty() || w.openFile(missionPath);
}
