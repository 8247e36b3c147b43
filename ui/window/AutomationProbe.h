#pragma once

class QString;

namespace fp {

class MainWindow;

// For a click-through driven from outside the app (tools/clickthrough.sh, with xdotool): where things are on
// the screen, so a script can click what an operator would. Installed only when FP_AUTOMATION_PROBE names a file:
// then Ctrl+Alt+Shift+F12 writes that file (atomically) with the global screen rectangles of the named widgets
// shown, the screen positions of the workspace box's corners, of the obstacles and of the current plan's centroid
// waypoints. The app's behaviour is otherwise unchanged; without the variable nothing is installed.
void installAutomationProbe(MainWindow* window, const QString& path);

} // namespace fp
