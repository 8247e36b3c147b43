// formation-planner: the desktop mission planner.
#include "AutomationProbe.h"
#include "MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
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
