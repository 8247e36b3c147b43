// The window on an operator's 1280 x 800 screen (the walkthrough's defects, tools/osbs-walkthrough.sh): the verdict
// in the status bar, the Mission settings, Formation and Drones tables, the charts' text, each shown whole in the
// default layout; a typed table edit without Qt's closeEditor warning; the export's start typed after one click.
// The layout functions need a real X server (the _xvfb run); the others run offscreen too.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "charts/ConvergenceChart.h"
#include "dialogs/ExportDialog.h"
#include "document/MissionDocument.h"
#include "panels/FlightPreview.h"
#include "panels/FormationPanel.h"
#include "panels/SettingsPanel.h"
#include "results/DroneResultsPanel.h"
#include "view3d/SceneBuilder.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QGraphicsTextItem>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTimeEdit>
#include <QtTest>
#include <Qt3DCore/QEntity>

using namespace fp;

namespace {
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }

// As the walkthrough has it: the whole 1280 x 800 screen, a mission open.
bool showAt1280x800(MainWindow& w, const QString& mission) {
    w.setQuiet(true);
    w.resize(1280, 800);
    w.move(0, 0);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    QTest::qWait(100);  // the docks' first sizes are set on the event loop after the window is shown
    return w.openFile(mission);
}

void settle() {
    for (int i = 0; i < 5; ++i) {
        QTest::qWait(30);
        QApplication::processEvents();
    }
}

void raise(MainWindow& w, const char* dock) {
    auto* d = w.findChild<QDockWidget*>(dock);
    QVERIFY2(d, dock);
    d->show();
    d->raise();
    settle();
}

// The room the status bar gives its message: from its left margin to the first permanent label shown.
int messageRoom(QStatusBar* bar) {
    int right = bar->width() - 12;
    for (QLabel* l : bar->findChildren<QLabel*>(QString(), Qt::FindDirectChildrenOnly))
        if (l->isVisible()) right = std::min(right, l->x() - 2);
    return right - 6;
}

// Every text a chart draws (axis labels and titles, the legend's names), as its scene holds them.
QStringList chartTexts(QChartView* view) {
    QStringList texts;
    for (QGraphicsItem* item : view->scene()->items()) {
        if (!item->isVisible()) continue;
        if (auto* t = dynamic_cast<QGraphicsTextItem*>(item)) texts << t->toPlainText();
        else if (auto* s = dynamic_cast<QGraphicsSimpleTextItem*>(item)) texts << s->text();
    }
    return texts;
}
} // namespace

class TestGuiLayout : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("FormationPlannerTest");
        QCoreApplication::setApplicationName("tst_gui_layout");
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    // Defect 1: the verdict ("Ready to fly: ..." or "Not ready: ...") was drawn under the cursor readout, cut
    // about 330 px short. The readout gives way while a message needs its room, and is back for a short one.
    void theVerdictIsNotCutByTheCursorReadout() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        QVERIFY(showAt1280x800(w, small()));
        QVERIFY(planIn(w));
        // The cursor over the map: the readout is filled in.
        QWidget* viewport = w.map()->viewport();
        QTest::mouseMove(viewport, viewport->rect().center());
        QMouseEvent move(QEvent::MouseMove, QPointF(viewport->rect().center()), QPointF(viewport->mapToGlobal(viewport->rect().center())),
                         Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &move);
        settle();
        QStatusBar* bar = w.statusBar();
        const QString verdict = bar->currentMessage();
        QVERIFY2(verdict.startsWith("Ready to fly") || verdict.startsWith("Not ready"), qPrintable(verdict));
        const int need = bar->fontMetrics().horizontalAdvance(verdict);
        const int room = messageRoom(bar);
        // The whole message, or (longer than the bar) all the bar has: at least 1200 of the 1280 px.
        QVERIFY2(room >= std::min(need, bar->width() - 80),
                 qPrintable(QString("the verdict needs %1 px and is given %2 px of a %3 px bar: %4").arg(need).arg(room).arg(bar->width()).arg(verdict)));
        // A short message leaves the readout in sight.
        bar->showMessage("Saved.", 5000);
        settle();
        int shown = 0;
        for (QLabel* l : bar->findChildren<QLabel*>(QString(), Qt::FindDirectChildrenOnly))
            if (l->isVisible() && !l->text().isEmpty()) ++shown;
        QCOMPARE(shown, 3);
        QVERIFY(messageRoom(bar) >= bar->fontMetrics().horizontalAdvance("Saved."));
        bar->clearMessage();
        settle();
    }

    // Defect 3: the Mission settings dock showed about 3.5 rows of its pages and cut the Take-off heading field.
    // Every row of the Flight page down to the take-off heading is in sight without scrolling.
    void theMissionSettingsShowTheirRows() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        QVERIFY(showAt1280x800(w, small()));
        raise(w, "SettingsDock");
        auto* panel = w.findChild<SettingsPanel*>();
        QTabWidget* pages = panel->pages();
        auto* flight = qobject_cast<QScrollArea*>(w.findChild<QWidget*>("flightPage"));
        QVERIFY(flight);
        pages->setCurrentWidget(flight);
        settle();
        QWidget* viewport = flight->viewport();
        int inSight = 0;
        bool pastTakeoff = false;
        QStringList cut;
        const auto* form = qobject_cast<QFormLayout*>(flight->widget()->layout());
        QVERIFY(form);
        for (int r = 0; r < form->rowCount(); ++r) {
            QLayoutItem* field = form->itemAt(r, QFormLayout::FieldRole);
            if (!field || !field->widget() || !field->widget()->isVisible()) continue;
            QWidget* f = field->widget();
            const QRect inView(f->mapTo(viewport, QPoint(0, 0)), f->size());
            if (viewport->rect().contains(inView)) ++inSight;
            else if (!pastTakeoff) cut << f->objectName() + QString(" at y %1..%2 of a %3 px page").arg(inView.top()).arg(inView.bottom()).arg(viewport->height());
            pastTakeoff = pastTakeoff || f->objectName() == "takeoffHeading";
        }
        qInfo("Mission settings, Flight page: %d rows in sight in a %d px viewport", inSight, viewport->height());
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join('\n')));
    }

    // Defect 5: the Formation table showed UAV1 and UAV2 and hid UAV3 until scrolled.
    void theFormationTableShowsThreeDrones() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        QVERIFY(showAt1280x800(w, small()));
        settle();
        auto* table = w.formationPanel()->findChild<QTableWidget*>("formationTable");
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 3);
        const int bottom = table->rowViewportPosition(2) + table->rowHeight(2);
        qInfo("Formation: the three drones' rows end at %d px of a %d px table", bottom, table->viewport()->height());
        QVERIFY2(table->rowViewportPosition(0) >= 0 && bottom <= table->viewport()->height(),
                 qPrintable(QString("UAV3's row ends at %1 px of a %2 px table").arg(bottom).arg(table->viewport()->height())));
        // And every column whole: the offsets' headers were made two lines for that.
        QVERIFY2(table->horizontalHeader()->length() <= table->viewport()->width(),
                 qPrintable(QString("columns %1 px, table %2 px").arg(table->horizontalHeader()->length()).arg(table->viewport()->width())));
    }

    // Defect 4: the Drones table's Latitude and Longitude were off the right edge of the bottom dock.
    void theDronesTableShowsEveryColumn() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        QVERIFY(showAt1280x800(w, small()));
        QVERIFY(planIn(w));
        raise(w, "DroneResultsDock");
        auto* table = w.droneResults()->findChild<QTableView*>("droneRows");
        QVERIFY(table);
        QVERIFY(table->model()->rowCount() > 0);
        const int columns = table->horizontalHeader()->length();
        QVERIFY2(columns <= table->viewport()->width(),
                 qPrintable(QString("the columns take %1 px, the table shows %2 px (%3 px cut)")
                                .arg(columns).arg(table->viewport()->width()).arg(columns - table->viewport()->width())));
        // The Obstacles table beside it gives the room, keeping its names and coordinates in sight...
        QTableView* obstacles = w.obstacleTable();
        const int coordinates = obstacles->columnViewportPosition(2) + obstacles->columnWidth(2);
        QVERIFY2(coordinates <= obstacles->viewport()->width(),
                 qPrintable(QString("obstacles: Longitude ends at %1 px, table %2 px").arg(coordinates).arg(obstacles->viewport()->width())));
        // ... and has all its columns back when another tab is in front.
        raise(w, "ProblemsDock");
        QVERIFY2(obstacles->horizontalHeader()->length() <= obstacles->viewport()->width(),
                 qPrintable(QString("obstacles: columns %1 px, table %2 px").arg(obstacles->horizontalHeader()->length()).arg(obstacles->viewport()->width())));
        raise(w, "DroneResultsDock");
        QVERIFY2(table->horizontalHeader()->length() <= table->viewport()->width(),
                 qPrintable(QString("again: the columns take %1 px, the table shows %2 px").arg(table->horizontalHeader()->length()).arg(table->viewport()->width())));
    }

    // Defect 2: the Convergence panel's lines were cut to "..." beside its buttons, and the Flight chart's legend
    // at its right to "formation e...".
    void theChartsTextIsNotCut() {
        if (QGuiApplication::platformName() == "offscreen") QSKIP("needs a real X server (the _xvfb run)");
        MainWindow w;
        QVERIFY(showAt1280x800(w, small()));
        QVERIFY(planIn(w));
        raise(w, "ConvergenceDock");
        auto* chart = w.findChild<ConvergenceChart*>();
        QVERIFY(chart);
        const QString shown = chart->termsShown();
        QVERIFY2(!shown.contains(QChar(0x2026)) && !shown.contains("..."), qPrintable(shown));
        raise(w, "FlightDock");
        auto* flight = w.findChild<FlightPreview*>();
        auto* view = flight->findChild<QChartView*>();
        QVERIFY(view);
        const QStringList texts = chartTexts(view);
        for (const char* name : {"formation error m", "least separation m", "now"})
            QVERIFY2(texts.contains(name), qPrintable(QString("%1 not among: %2").arg(name, texts.join(" | "))));
        for (const QString& t : texts) QVERIFY2(!t.contains("...") && !t.contains(QChar(0x2026)), qPrintable(t));
    }

    // Defect 7: a waypoint typed in the Drones table (F2, the number, Enter) printed "closeEditor called with an
    // editor that does not belong to this view": the plan judged again reset the table's model while the
    // delegate was still committing the editor.
    void aTypedTableEditWarnsNothing() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        raise(w, "DroneResultsDock");
        DroneResultsPanel* panel = w.droneResults();
        panel->setDrone(1);
        auto* table = panel->findChild<QTableView*>("droneRows");
        QVERIFY(table);
        int row = -1;
        for (int r = 0; r < panel->model()->rowCount() && row < 0; ++r)
            if (panel->model()->rows()[size_t(r)].editable) row = r;
        QVERIFY(row >= 0);
        QtWarnings warnings;
        // F2 on the current cell, the text over what it shows, Enter: as the walkthrough types (edit_cell).
        auto typeInCell = [&warnings](QAbstractItemView* view, const QModelIndex& cell, const QString& text) {
            warnings.step = view->objectName();
            view->setCurrentIndex(cell);
            QTest::keyClick(view, Qt::Key_F2);
            QApplication::processEvents();
            auto* editor = view->viewport()->findChild<QLineEdit*>();
            if (!editor) return false;
            QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(editor, text);
            QTest::keyClick(editor, Qt::Key_Return);
            settle();
            return true;
        };
        const auto planned = w.currentPlan();
        const int steps = w.document()->undoStack()->count();
        const QString typed = QLocale().toString(panel->model()->rows()[size_t(row)].altM + 0.3, 'f', 2);
        QVERIFY(typeInCell(table, panel->model()->index(row, DroneRowsModel::Altitude), typed));
        QVERIFY2(w.currentPlan() != planned && w.currentPlan()->editedByHand, "the typed altitude made no plan edit");
        QCOMPARE(w.document()->undoStack()->count(), steps + 1);  // one edit, committed once
        QCOMPARE(panel->model()->data(panel->model()->index(row, DroneRowsModel::Altitude), Qt::DisplayRole).toString(), typed);
        // The same on the Obstacles table and the Formation table: a radius and an offset typed.
        QTableView* obstacles = w.obstacleTable();
        QVERIFY(typeInCell(obstacles, obstacles->model()->index(0, 3), QLocale().toString(1.25)));
        QCOMPARE(w.document()->mission().obstacles[0].radiusM, 1.25);
        auto* formation = w.formationPanel()->findChild<QTableWidget*>("formationTable");
        QVERIFY(typeInCell(formation, formation->model()->index(2, 3), "1"));
        QCOMPARE(w.document()->mission().drones[2].offsetM.z(), 1.0);
        for (const QString& msg : warnings.messages) QVERIFY2(!msg.contains("closeEditor"), qPrintable(msg));
    }

    // Defect 6: Start (UTC) in the Export dialog took typing only after a double-click on the hours (a click put the
    // cursor inside "17" and a digit made a three-digit hour). One click, then the six digits.
    void oneClickOnTheStartTakesTheTypedTime() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        ExportDialog dialog(w.currentPlan(), &w, [] { return QDateTime(QDate(2026, 5, 1), QTime(9, 0), Qt::UTC); });
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QTimeEdit* start = dialog.startEdit();
        QCOMPARE(start->time(), QTime(9, 5));
        auto* line = start->findChild<QLineEdit*>();
        QVERIFY(line);
        // A click on the hours' first digit, as the walkthrough clicks (8 px in).
        QTest::mouseClick(line, Qt::LeftButton, {}, QPoint(8, line->height() / 2));
        settle();
        // The keys go to the field, as the window system delivers them (the line edit is its part).
        QTest::keyClicks(start, "170800");
        settle();
        QCOMPARE(start->time(), QTime(17, 8, 0));
        // A click on the minutes, then two digits: the minutes only.
        const int minutesX = line->fontMetrics().horizontalAdvance("17:0") + 2;
        QTest::mouseClick(line, Qt::LeftButton, {}, QPoint(minutesX, line->height() / 2));
        settle();
        QCOMPARE(start->currentSection(), QDateTimeEdit::MinuteSection);
        QTest::keyClicks(start, "45");
        settle();
        QCOMPARE(start->time(), QTime(17, 45, 0));
    }

    // Defect 8: under software GL the 3D ground past the tile showed speckles and stripes. The terrain runs 5 m past
    // the box, and a tile that is the box's extent (OSBS_029) has no pixels there: alpha 0, drawn as whatever the
    // window held. The texture is opaque, the plain ground colour past the tile.
    void theGroundPastTheTileIsPlain() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QVERIFY(planIn(w));
        const auto plan = w.currentPlan();
        // A tile as warpToLocal gives it for the box and its margin: the box's pixels, transparent around them.
        QImage tile(100, 100, QImage::Format_RGBA8888);
        tile.fill(Qt::transparent);
        for (int y = 10; y < 90; ++y)
            for (int x = 10; x < 90; ++x) tile.setPixelColor(x, y, QColor(30, 120, 40));
        Qt3DCore::QEntity root;
        const SceneContent content = buildMissionScene(&root, *plan->workspace, tile);
        QVERIFY(content.textured);
        QCOMPARE(content.texture.size(), tile.size());
        int transparent = 0;
        for (int y = 0; y < content.texture.height(); ++y)
            for (int x = 0; x < content.texture.width(); ++x)
                if (content.texture.pixelColor(x, y).alpha() < 255) ++transparent;
        QCOMPARE(transparent, 0);
        QCOMPARE(content.texture.pixelColor(2, 2), QColor(120, 140, 90));  // the plain ground, as without a tile
        QCOMPARE(content.texture.pixelColor(50, 50), QColor(30, 120, 40));  // the tile itself as it was
    }
};

QTEST_MAIN(TestGuiLayout)
#include "tst_gui_layout.moc"
