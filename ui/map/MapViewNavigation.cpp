// The map's navigation: zoom buttons in its corner, the right-click menu, and the ruler (click, click: the
// distance on the ellipsoid and the bearing from true north).
#include "map/MapView.h"

#include "document/MissionDocument.h"

#include "mission/Workspace.h"
#include "plan/Planner.h"

#include "geo/CoordinateText.h"

#include <QApplication>
#include <QClipboard>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QMenu>
#include <QScrollBar>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace fp {

void MapView::buildZoomButtons() {
    auto button = [this](const QString& text, const QString& tip, const char* name) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        b->setObjectName(name);
        b->setFixedSize(30, 30);
        b->setAutoRaise(false);
        b->setFocusPolicy(Qt::NoFocus);
        return b;
    };
    zoomInButton_ = button("+", tr("Zoom in (wheel up, or +)"), "zoomIn");
    zoomOutButton_ = button(QString::fromUtf8("\u2212"), tr("Zoom out (wheel down, or -)"), "zoomOut");
    fitButton_ = button(tr("Fit"), tr("Show the whole mission (F)"), "zoomFit");
    connect(zoomInButton_, &QToolButton::clicked, this, &MapView::zoomIn);
    connect(zoomOutButton_, &QToolButton::clicked, this, &MapView::zoomOut);
    connect(fitButton_, &QToolButton::clicked, this, &MapView::fitMission);
    placeZoomButtons();
}

void MapView::placeZoomButtons() {
    if (!zoomInButton_) return;
    const QPoint corner = viewport()->geometry().topLeft() + QPoint(10, 10);
    zoomInButton_->move(corner);
    zoomOutButton_->move(corner + QPoint(0, 34));
    fitButton_->move(corner + QPoint(0, 68));
    for (QToolButton* b : {zoomInButton_, zoomOutButton_, fitButton_}) b->raise();
}

void MapView::zoomIn() { zoomAbout(viewport()->rect().center(), 1.5); }
void MapView::zoomOut() { zoomAbout(viewport()->rect().center(), 1 / 1.5); }

ObstacleSpec MapView::newObstacleAt(const GeoPoint& g) const {
    ObstacleSpec o;
    if (lastPlaced_) {
        // The next tree in a row is most likely like the last one: its size, kind and whether it is inspected.
        const ObstacleSpec& last = *lastPlaced_;
        o.radiusM = last.radiusM > 0 ? last.radiusM : 1.5;
        o.heightM = last.heightM > 0 ? last.heightM : 6.0;
        o.kind = last.kind.empty() ? "tree" : last.kind;
        o.danger = last.danger > 0 ? last.danger : 1.0;
        o.inspect = last.inspect;
    } else {
        o.radiusM = 1.5;
        o.heightM = 6.0;
        o.kind = "tree";
        o.inspect = true;
    }
    o.center = g;
    return o;
}

QMenu* MapView::contextMenuAt(const QPoint& viewPos) {
    auto* menu = new QMenu(this);
    const QPointF s = mapToScene(viewPos);
    const GeoPoint g = geoFromScene(s);
    const int hit = obstacleAt(s, nullptr);
    // On a plan: delete the waypoint under the cursor, or insert one on the centroid's leg there.
    if (plan_ && plan_->workspace) {
        const std::vector<Eigen::Vector3d> c = plan_->path.centroid;
        const int wp = waypointAt(viewPos);
        if (wp >= 0 && c.size() > 3) {
            menu->addAction(tr("Delete waypoint %1").arg(wp), this, [this, c, wp] {
                std::vector<Eigen::Vector3d> edited = c;
                edited.erase(edited.begin() + wp);
                emit centroidEdited(edited);
            });
        } else {
            const Eigen::Vector2d p = plan_->workspace->frame.toLocal(g);
            const double tol = pixelsToMetres(8);
            for (size_t j = 0; j + 1 < c.size(); ++j) {
                const Eigen::Vector2d a = c[j].head<2>(), b = c[j + 1].head<2>();
                const double t = std::clamp((p - a).dot(b - a) / std::max(1e-9, (b - a).squaredNorm()), 0.0, 1.0);
                if ((a + t * (b - a) - p).norm() > tol) continue;
                menu->addAction(tr("Insert a waypoint here (leg %1)").arg(j), this, [this, c, j, t] {
                    std::vector<Eigen::Vector3d> edited = c;
                    edited.insert(edited.begin() + long(j) + 1, c[j] + t * (c[j + 1] - c[j]));
                    emit centroidEdited(edited);
                });
                break;
            }
        }
        if (!menu->isEmpty()) menu->addSeparator();
    }
    menu->addAction(tr("Add obstacle here"), this, [this, g] {
        const ObstacleSpec o = newObstacleAt(g);
        lastPlaced_ = o;
        const int i = doc_->addObstacle(o);
        lastPlacedIndex_ = i;
        setSelectedObstacles({i});
    });
    menu->addAction(tr("Set take-off here"), this, [this, g] { doc_->setTakeoff(g); });
    menu->addAction(tr("Set landing here"), this, [this, g] { doc_->setLanding(g); });
    if (hit >= 0) {
        menu->addSeparator();
        const std::string name = doc_->mission().obstacles[size_t(hit)].name;
        const QString which = name.empty() ? QString::number(hit + 1) : "\"" + QString::fromStdString(name) + "\"";  // its row without a name
        menu->addAction(tr("Delete obstacle %1").arg(which), this, [this, hit] {
            selected_.clear();
            doc_->removeObstacles({hit});
            emit selectionChanged({});
        });
    }
    menu->addSeparator();
    const QString position = QString::fromStdString(formatLatLon(g));
    menu->addAction(tr("Copy position (%1)").arg(position), this, [position] { QApplication::clipboard()->setText(position); });
    menu->addAction(tr("Centre here"), this, [this, s] { centerOn(s); });
    menu->addAction(tr("Fit the mission"), this, &MapView::fitMission);
    return menu;
}

int MapView::waypointAt(const QPoint& viewPos) const {
    if (!plan_ || !plan_->workspace) return -1;
    const auto& c = plan_->path.centroid;
    for (size_t j = 1; j + 1 < c.size(); ++j) {
        const QPoint at = mapFromScene(sceneFromGeo(plan_->workspace->frame.toGeo(c[j].head<2>())));
        if ((at - viewPos).manhattanLength() <= 8) return int(j);
    }
    return -1;
}

void MapView::rulerClick(const QPointF& s) {
    if (!rulerMeasuring_) {
        clearRuler();
        rulerStart_ = s;
        rulerMeasuring_ = true;
        QPen pen(QColor(255, 255, 255), 2, Qt::DashLine);
        pen.setCosmetic(true);
        rulerLine_ = scene()->addLine(QLineF(s, s), pen);
        rulerLine_->setZValue(20);
        rulerLabel_ = scene()->addSimpleText(QString());
        rulerLabel_->setBrush(Qt::white);
        rulerLabel_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        rulerLabel_->setZValue(21);
        rulerMove(s);
        return;
    }
    rulerMove(s);
    rulerMeasuring_ = false;  // the measurement stays on the map until the next click or another tool
}

void MapView::rulerMove(const QPointF& s) {
    if (!rulerMeasuring_ || !rulerLine_) return;
    rulerLine_->setLine(QLineF(rulerStart_, s));
    const GeoPoint a = geoFromScene(rulerStart_), b = geoFromScene(s);
    const Eigen::Vector2d en = LocalFrame(a).toLocal(b);
    const double bearing = std::fmod(std::atan2(en.x(), en.y()) * 180.0 / M_PI + 360.0, 360.0);
    rulerText_ = tr("%1 m, bearing %2\u00b0").arg(en.norm(), 0, 'f', 2).arg(bearing, 0, 'f', 1);
    rulerLabel_->setText(rulerText_);
    rulerLabel_->setPos(s);
}

void MapView::clearRuler() {
    delete rulerLine_;
    delete rulerLabel_;
    rulerLine_ = nullptr;
    rulerLabel_ = nullptr;
    rulerMeasuring_ = false;
}

} // namespace fp
