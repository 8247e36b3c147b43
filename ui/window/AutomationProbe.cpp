#include "window/AutomationProbe.h"
#include "dialogs/ExportDialog.h"

#include "panels/FlightPreview.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"

#include "mission/Workspace.h"
#include "plan/Planner.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QGraphicsItem>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QSaveFile>
#include <QAction>
#include <QMenuBar>
#include <QTabBar>
#include <QKeyEvent>
#include <QWidget>

namespace fp {

namespace {
QJsonObject rectJson(const QWidget* w) {
    const QPoint tl = w->mapToGlobal(QPoint(0, 0));
    return QJsonObject{{"x", tl.x()}, {"y", tl.y()}, {"w", w->width()}, {"h", w->height()}};
}
QJsonObject pointJson(const QPointF& p) { return QJsonObject{{"x", p.x()}, {"y", p.y()}}; }

QJsonObject probe(MainWindow* w) {
    MapView* map = w->map();
    // What a script photographs after asking is what the operator sees once the tile has arrived.
    map->waitForImagery();
    // And once an open export dialog's preview is there (its flight is flown on the scheduler's thread).
    for (ExportDialog* d : w->findChildren<ExportDialog*>()) d->waitForPreview();
    auto screenOf = [map](const GeoPoint& g) { return QPointF(map->viewport()->mapToGlobal(map->mapFromScene(map->sceneFromGeo(g)))); };
    QJsonObject widgets;
    for (QWidget* c : QApplication::allWidgets()) {
        if (!c->isVisible() || c->window()->isHidden()) continue;
        QString name = c->objectName();
        // A button without a name (the toolbar's, the map's zoom buttons) by what it says: "button:Obstacle".
        if (auto* b = qobject_cast<QAbstractButton*>(c); b && name.isEmpty() && !b->text().isEmpty())
            name = "button:" + QString(b->text()).remove('&');
        // A dock's tab (the tabified panels' QTabBar) by its title: "tab:Flight".
        if (auto* bar = qobject_cast<QTabBar*>(c))
            for (int i = 0; i < bar->count(); ++i) {
                const QRect r = bar->tabRect(i);
                const QPoint tl = bar->mapToGlobal(r.topLeft());
                const QJsonObject tab{{"x", tl.x()}, {"y", tl.y()}, {"w", r.width()}, {"h", r.height()}};
                widgets["tab:" + QString(bar->tabText(i)).remove('&')] = tab;
                // A named tab widget's tabs also by its name: "tab:settingsPages/Flight" is not the Flight dock's tab.
                if (bar->parentWidget() && !bar->parentWidget()->objectName().isEmpty())
                    widgets["tab:" + bar->parentWidget()->objectName() + "/" + QString(bar->tabText(i)).remove('&')] = tab;
            }
        // The menu bar's menus by their titles: "menu:Mission" (a menu's mnemonic does not reach it from xdotool).
        if (auto* bar = qobject_cast<QMenuBar*>(c))
            for (QAction* a : bar->actions()) {
                const QRect r = bar->actionGeometry(a);
                const QPoint tl = bar->mapToGlobal(r.topLeft());
                widgets["menu:" + QString(a->text()).remove('&')] = QJsonObject{{"x", tl.x()}, {"y", tl.y()}, {"w", r.width()}, {"h", r.height()}};
            }
        if (name.isEmpty()) continue;
        QJsonObject j = rectJson(c);
        if (auto* e = qobject_cast<QLineEdit*>(c)) j["text"] = e->text();
        if (auto* b = qobject_cast<QComboBox*>(c)) j["text"] = b->currentText();
        if (auto* s = qobject_cast<QAbstractSpinBox*>(c)) j["text"] = s->text();
        if (auto* b = qobject_cast<QAbstractButton*>(c)) {
            j["checked"] = b->isChecked();
            j["enabled"] = b->isEnabled();
        }
        widgets[name] = j;
    }
    widgets["mapViewport"] = rectJson(map->viewport());
    QJsonArray dialog;  // the open dialog's controls, by what they say (a dialog's widgets have no names)
    if (QWidget* modal = QApplication::activeModalWidget()) {
        widgets["activeModal"] = rectJson(modal);
        for (QWidget* c : modal->findChildren<QWidget*>()) {
            if (!c->isVisible()) continue;
            QJsonObject j = rectJson(c);
            j["class"] = c->metaObject()->className();
            j["name"] = c->objectName();
            if (auto* b = qobject_cast<QAbstractButton*>(c)) j["text"] = b->text();
            if (auto* e = qobject_cast<QLineEdit*>(c)) j["text"] = e->text();
            j["enabled"] = c->isEnabled();
            dialog.append(j);
        }
    }
    const Mission& m = w->document()->mission();
    QJsonArray obstacles;
    for (const auto& o : m.obstacles) {
        QJsonObject j = pointJson(screenOf(o.center));
        j["lat"] = o.center.latDeg;
        j["lon"] = o.center.lonDeg;
        obstacles.append(j);
    }
    QJsonArray waypoints;
    if (const auto plan = w->currentPlan()) {
        for (const auto& c : plan->path.centroid) {
            const GeoPoint g = plan->workspace->frame.toGeo(Eigen::Vector2d(c.x(), c.y()));
            QJsonObject j = pointJson(screenOf(g));
            j["e"] = c.x();
            j["n"] = c.y();
            j["lat"] = g.latDeg;
            j["lon"] = g.lonDeg;
            waypoints.append(j);
        }
    }
    QJsonObject box{{"sw", pointJson(screenOf(m.workspaceSw))}, {"ne", pointJson(screenOf(m.workspaceNe))},
                    {"swLat", m.workspaceSw.latDeg}, {"swLon", m.workspaceSw.lonDeg},
                    {"neLat", m.workspaceNe.latDeg}, {"neLon", m.workspaceNe.lonDeg}};
    auto place = [&](const GeoPoint& g) {
        QJsonObject j = pointJson(screenOf(g));
        j["lat"] = g.latDeg;
        j["lon"] = g.lonDeg;
        return j;
    };
    // The flight preview's mark of the worst moment, to point at it (its tooltip says what it is).
    QJsonObject worst;
    if (QGraphicsItem* mark = w->flightPreview()->worstMarker())
        worst = pointJson(QPointF(map->viewport()->mapToGlobal(map->mapFromScene(mark->pos()))));
    return QJsonObject{{"worst", worst}, {"widgets", widgets}, {"dialog", dialog}, {"box", box}, {"obstacles", obstacles}, {"waypoints", waypoints},
                       {"takeoff", place(m.takeoff)}, {"landing", place(m.landing)}, {"file", w->document()->filePath()},
                       {"title", w->windowTitle()}, {"plan", w->currentPlan() ? QString::fromStdString(w->currentPlan()->message) : QString()}};
}
} // namespace

namespace {
// Watches every key press in the application, so the probe answers while a modal dialog is open too (a
// shortcut of the blocked main window would not).
class ProbeFilter : public QObject {
public:
    ProbeFilter(MainWindow* w, QString path) : QObject(w), window_(w), path_(std::move(path)) {}
    bool eventFilter(QObject* o, QEvent* e) override {
        if (e->type() == QEvent::KeyPress) {
            auto* k = static_cast<QKeyEvent*>(e);
            if (k->key() == Qt::Key_F12 && k->modifiers() == (Qt::ControlModifier | Qt::AltModifier | Qt::ShiftModifier)) {
                if (k->isAutoRepeat() || k->timestamp() == last_) return true;  // one key press reaches several filters' objects
                last_ = k->timestamp();
                QSaveFile f(path_);
                if (f.open(QIODevice::WriteOnly)) {
                    f.write(QJsonDocument(probe(window_)).toJson());
                    f.commit();
                }
                return true;
            }
        }
        return QObject::eventFilter(o, e);
    }
private:
    MainWindow* window_;
    QString path_;
    ulong last_ = 0;
};
} // namespace

void installAutomationProbe(MainWindow* window, const QString& path) {
    qApp->installEventFilter(new ProbeFilter(window, path));
}

} // namespace fp
