// The map's plan layers: a finished plan (paths, waypoints, the formation at each, legs that break a
// constraint in red) and the best path so far while planning.
#include "map/MapView.h"

#include "style/DroneColours.h"
#include "map/MapColours.h"

#include "document/MissionDocument.h"

#include "cost/SafetyTerm.h"
#include "formation/Formation.h"
#include "plan/Planner.h"
#include "mission/Workspace.h"
#include "raster/GeoRaster.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>

namespace fp {


void MapView::setPlan(std::shared_ptr<const PlanResult> plan) {
    plan_ = std::move(plan);
    preview_.reset();
    rebuild();
}

void MapView::setPreview(std::shared_ptr<const BestPathReport> preview) {
    preview_ = std::move(preview);
    if (plan_) {
        // An earlier plan would read as this run's: take it off the map while the new one is being found.
        plan_.reset();
        rebuild();  // draws the preview too
        return;
    }
    drawPreview();
}

void MapView::clearPreview() {
    for (QGraphicsItem* i : previewItems_) delete i;
    previewItems_.clear();
}

void MapView::drawPreview() {
    // Its own items, so a new best redraws a few lines rather than the whole map.
    clearPreview();
    if (!preview_ || !preview_->workspace) return;
    const Workspace& ws = *preview_->workspace;
    const FormationPath& path = preview_->path;
    auto scenePt = [&](const Eigen::Vector3d& p) { return sceneFromGeo(ws.frame.toGeo(p.head<2>())); };
    const Fitness& b = preview_->report.best;
    const QString tip = tr("Best so far, iteration %1: %2")
                            .arg(preview_->report.iteration)
                            .arg(b.rankedBy() == RankedBy::Cost            ? tr("cost %1").arg(b.rankedValue(), 0, 'f', 3)
                                 : b.rankedBy() == RankedBy::BandViolation ? tr("%1 m outside the band (safe)").arg(b.rankedValue(), 0, 'f', 3)
                                                                           : tr("%1 m in collision (not safe yet)").arg(b.rankedValue(), 0, 'f', 3));
    auto polyline = [&](const std::vector<Eigen::Vector3d>& pts, QColor colour, Qt::PenStyle style) {
        QPainterPath pp;
        for (size_t j = 0; j < pts.size(); ++j) {
            if (j == 0) pp.moveTo(scenePt(pts[j]));
            else pp.lineTo(scenePt(pts[j]));
        }
        colour.setAlpha(190);
        QPen pen(colour, 2, style);
        pen.setCosmetic(true);
        auto* item = scene()->addPath(pp, pen);
        item->setZValue(9);
        item->setToolTip(tip);
        previewItems_.push_back(item);
    };
    for (size_t i = 0; i < path.drones.size(); ++i) polyline(path.drones[i], droneColour(i), Qt::DashLine);
    polyline(path.centroid, Qt::white, Qt::DotLine);
}

void MapView::drawPlan() {
    violatingLegs_ = 0;
    if (!plan_ || !plan_->workspace) return;
    const Workspace& ws = *plan_->workspace;
    const FormationPath& path = plan_->path;
    auto scenePt = [&](const Eigen::Vector3d& p) { return sceneFromGeo(ws.frame.toGeo(p.head<2>())); };
    // The formation's triangle at each waypoint (H. 5).
    for (size_t j = 0; j < path.centroid.size(); ++j) {
        QPolygonF tri;
        for (const auto& d : path.drones) tri << scenePt(d[j]);
        QPen pen(QColor(255, 255, 255, 140), 0);
        pen.setCosmetic(true);
        auto* t = scene()->addPolygon(tri, pen);
        t->setZValue(8);
        items_.push_back(t);
    }
    for (size_t i = 0; i < path.drones.size(); ++i) {
        const auto& p = path.drones[i];
        const double safeR = ws.drones[i].safeRadiusM;
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            QString why;
            for (size_t k = 0; k < ws.obstacles.size(); ++k)
                if (legPenetrates(p[j], p[j + 1], ws.obstacles[k], safeR))
                    why += tr("enters %1's safety cylinder; ").arg(QString::fromStdString(obstacleName(ws, k)));
            for (int s = 0; s <= 8; ++s) {
                const Eigen::Vector3d q = p[j] + (s / 8.0) * (p[j + 1] - p[j]);
                const double h = q.z() - ws.terrain->heightM(q.x(), q.y());
                if (h < ws.altitudeBandM.minM - 0.01 || h > ws.altitudeBandM.maxM + 0.01) {
                    why += tr("leaves the altitude band (%1 m above ground); ").arg(h, 0, 'f', 2);
                    break;
                }
            }
            QPen pen(why.isEmpty() ? droneColour(i) : kMapProblem, 0);
            pen.setWidth(why.isEmpty() ? 2 : 4);
            pen.setCosmetic(true);
            auto* leg = scene()->addLine(QLineF(scenePt(p[j]), scenePt(p[j + 1])), pen);
            leg->setZValue(9);
            leg->setToolTip(QString::fromStdString(ws.drones[i].name) + tr(" leg %1: ").arg(j) + (why.isEmpty() ? tr("clear") : why));
            if (!why.isEmpty()) ++violatingLegs_;
            items_.push_back(leg);
        }
    }
    QPen centroidPen(Qt::white, 0, Qt::DashLine);
    centroidPen.setCosmetic(true);
    for (size_t j = 0; j + 1 < path.centroid.size(); ++j) {
        auto* leg = scene()->addLine(QLineF(scenePt(path.centroid[j]), scenePt(path.centroid[j + 1])), centroidPen);
        leg->setZValue(9);
        items_.push_back(leg);
    }
    // Each drone's free waypoints: small handles in its colour, dragged to move the formation's waypoint with them.
    for (size_t i = 0; i < path.drones.size(); ++i)
        for (size_t j = 1; j + 1 < path.drones[i].size(); ++j) {
            auto* h = scene()->addEllipse(-3, -3, 6, 6, QPen(Qt::black, 0), QBrush(droneColour(i)));
            h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            h->setPos(scenePt(path.drones[i][j]));
            h->setZValue(10);
            h->setToolTip(tr("%1 waypoint %2: drag to move it; the formation's waypoint moves with it (the formation stays rigid)")
                              .arg(QString::fromStdString(ws.drones[i].name))
                              .arg(j));
            items_.push_back(h);
        }
    for (size_t j = 1; j + 1 < path.centroid.size(); ++j) {
        // A handle: the waypoint can be dragged (Select), or deleted and inserted from the right-click menu.
        auto* handle = scene()->addEllipse(-4, -4, 8, 8, QPen(Qt::black, 0), QBrush(Qt::white));
        handle->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        handle->setPos(scenePt(path.centroid[j]));
        handle->setZValue(10);
        handle->setToolTip(tr("Waypoint %1: drag to move it; right-click to delete it").arg(j));
        items_.push_back(handle);
        auto* label = scene()->addSimpleText(QString::number(j));
        label->setBrush(Qt::white);
        label->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        label->setPos(scenePt(path.centroid[j]));
        label->setZValue(10);
        items_.push_back(label);
    }
    drawHighlight();
}

std::pair<int, int> MapView::droneWaypointAt(const QPoint& viewPos) const {
    if (!plan_ || !plan_->workspace) return {-1, -1};
    const auto& d = plan_->path.drones;
    for (size_t i = 0; i < d.size(); ++i)
        for (size_t j = 1; j + 1 < d[i].size(); ++j) {
            const QPoint at = mapFromScene(sceneFromGeo(plan_->workspace->frame.toGeo(d[i][j].head<2>())));
            if ((at - viewPos).manhattanLength() <= 6) return {int(i), int(j)};
        }
    return {-1, -1};
}

void MapView::setHighlight(int drone, int pathPoint) {
    highlightDrone_ = drone;
    highlightPoint_ = pathPoint;
    drawHighlight();
    if (highlightItem_) ensureVisible(highlightItem_->pos().x(), highlightItem_->pos().y(), 1, 1, 60, 60);
}

void MapView::drawHighlight() {
    delete highlightItem_;
    highlightItem_ = nullptr;
    if (!plan_ || !plan_->workspace || highlightDrone_ < 0 || size_t(highlightDrone_) >= plan_->path.drones.size()) return;
    const auto& p = plan_->path.drones[size_t(highlightDrone_)];
    if (highlightPoint_ < 0 || size_t(highlightPoint_) >= p.size()) return;
    QPen pen(QColor(255, 0, 255), 3);
    pen.setCosmetic(true);
    auto* ring = scene()->addEllipse(-9, -9, 18, 18, pen, Qt::NoBrush);
    ring->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    ring->setPos(sceneFromGeo(plan_->workspace->frame.toGeo(p[size_t(highlightPoint_)].head<2>())));
    ring->setZValue(11);
    ring->setData(0, "highlight");
    ring->setToolTip(tr("%1, path point %2 (the row selected in Drones)")
                         .arg(QString::fromStdString(plan_->workspace->drones[size_t(highlightDrone_)].name))
                         .arg(highlightPoint_));
    highlightItem_ = ring;
}

} // namespace fp
