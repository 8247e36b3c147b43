// formation-planner: the desktop mission planner.
#include "window/AutomationProbe.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>

#include <clocale>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    // QApplication has set the user's locale in the C library. The core never depends on it (io/TextFormat.h; the
    // tests run it under de_DE and vi_VN), but GDAL, PROJ and Mesa are C code too: as Qt's documentation advises,
    // numbers go back to the C locale's '.' there. What the user sees follows QLocale, which this does not touch.
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setApplicationName("formation-planner");
    QApplication::setOrganizationName("FormationPlanner");
    QCommandLineParser parser;
    parser.setApplicationDescription("Formation Planner: plan a drone formation's path over an orchard");
    parser.addHelpOption();
    parser.addPositionalArgument("mission", "a mission or scene file to open");
    parser.process(app);
    fp::MainWindow window;
    if (qEnvironmentVariableIsSet("FP_AUTOMATION_PROBE")) fp::installAutomationProbe(&window, qEnvironmentVariable("FP_AUTOMATION_PROBE"));
    window.show();
    if (!parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
    else window.offerAutosave();
    return app.exec();
}
