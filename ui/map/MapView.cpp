#include "map/MapView.h"

#include "style/DroneColours.h"
#include "map/MapColours.h"

#include "document/MissionDocument.h"

#include "cost/SafetyTerm.h"
#include "formation/Formation.h"
#include "plan/Planner.h"
#include "mission/Workspace.h"
#include "imagery/ImageryLoader.h"
#include "raster/GeoRaster.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>

namespace fp {


MapView::MapView(MissionDocument* doc, QWidget* parent) : QGraphicsView(parent), doc_(doc) {
    setScene(new QGraphicsScene(this));
    setRenderHint(QPainter::Antialiasing);
    // Zoom keeps the point under the cursor in place (zoomAbout): QGraphicsView's AnchorUnderMouse reads the
    // last position its own mouse handler saw, which the tools' handler never passes on.
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    scene()->setSceneRect(-5000, -5000, 10000, 10000);
    scale(8, 8);
    detailTimer_ = new QTimer(this);
    detailTimer_->setSingleShot(true);
    detailTimer_->setInterval(120);
    connect(detailTimer_, &QTimer::timeout, this, &MapView::updateDetailNow);
    imageryLoader_ = new ImageryLoader(this);
    connect(imageryLoader_, &ImageryLoader::overviewReady, this, &MapView::showOverview);
    connect(imageryLoader_, &ImageryLoader::detailReady, this, &MapView::showDetail);
    connect(imageryLoader_, &ImageryLoader::failed, this, [this](const QString& message) {
        imageryMessage_ = message;
        fitWhenImageryArrives_ = false;
        emit imageryChanged();
    });
    connect(doc_, &MissionDocument::changed, this, [this] {
        plan_.reset();
        preview_.reset();
        rebuild();
    });
    connect(doc_, &MissionDocument::replaced, this, [this] {
        lastPlaced_.reset();
        lastPlacedIndex_ = -1;
        goToMark_.reset();
    });
    // The obstacle last placed, as the operator then typed it in (its height, kind, ...), while it is where it was put.
    connect(doc_, &MissionDocument::changed, this, [this] {
        const auto& obs = doc_->mission().obstacles;
        if (!lastPlaced_ || lastPlacedIndex_ < 0 || size_t(lastPlacedIndex_) >= obs.size()) return;
        const ObstacleSpec& o = obs[size_t(lastPlacedIndex_)];
        if (o.center.latDeg == lastPlaced_->center.latDeg && o.center.lonDeg == lastPlaced_->center.lonDeg) lastPlaced_ = o;
    });
    connect(doc_, &MissionDocument::fileChanged, this, [this] {
        // Already drawn in this mission's own frame with its own tile (just re-placed by rebuild, or saved):
        // nothing to redo (a large tile's warp takes seconds).
        const Mission& m = doc_->mission();
        if (haveFrame_ && !framePlaceholder_ && viewFrame_.origin().latDeg == m.workspaceSw.latDeg &&
            viewFrame_.origin().lonDeg == m.workspaceSw.lonDeg && imageryPath_ == QString::fromStdString(m.imageryFile))
            return;
        // A different mission: draw it in its own frame, with its own tile.
        if (imageryPath_ != QString::fromStdString(doc_->mission().imageryFile) || !doc_->isModified()) {
            haveFrame_ = false;
            rebuild();
            fitMission();
        }
    });
    buildZoomButtons();
    rebuild();
}

MapView::~MapView() = default;

void MapView::setTool(Tool t) {
    if (t != Tool::Ruler) clearRuler();
    tool_ = t;
    viewport()->setCursor(t == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
}

QPointF MapView::sceneFromGeo(const GeoPoint& g) const {
    const Eigen::Vector2d en = viewFrame_.toLocal(g);
    return {en.x(), -en.y()};
}

GeoPoint MapView::geoFromScene(const QPointF& p) const { return viewFrame_.toGeo({p.x(), -p.y()}); }

double MapView::pixelsToMetres(double px) const { return px / std::max(1e-9, transform().m11()); }

void MapView::scrollContentsBy(int dx, int dy) {
    QGraphicsView::scrollContentsBy(dx, dy);
    // The viewport scrolls by moving its pixels, the scale bar and north arrow with them; they are drawn at
    // fixed places on the screen, so repaint where they are and where the scroll moved their old pixels to.
    for (const QRect& r : overlayRects()) {
        viewport()->update(r);
        viewport()->update(r.translated(dx, dy));
    }
    if (imagery_) detailTimer_->start();
}

void MapView::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    placeZoomButtons();
    if (imagery_) detailTimer_->start();
}

void MapView::rebuild() {
    const Mission& m = doc_->mission();
    const bool boxSet = m.workspaceSw.latDeg < m.workspaceNe.latDeg && m.workspaceSw.lonDeg < m.workspaceNe.lonDeg;
    // A mission that had nowhere to be (a new one, or one restored into a new document) gets its own frame as
    // soon as it has a box or a tile; drawn in a frame at 0 deg, 0 deg it would be thousands of km off the map.
    bool refit = false;
    if (haveFrame_ && framePlaceholder_ && (boxSet || !m.imageryFile.empty())) {
        haveFrame_ = false;
        refit = true;
    }
    if (!haveFrame_) {
        // The view's frame: the box's south-west corner, else the tile's, else the take-off.
        GeoPoint origin = m.workspaceSw;
        if (!(m.workspaceSw.latDeg < m.workspaceNe.latDeg) && !m.imageryFile.empty()) {
            Diagnostics d;
            if (auto r = GeoRaster::open(m.imageryFile, d, RasterOrigin::NamedByMission)) origin = r->cornersGeo()[3];
        }
        viewFrame_ = LocalFrame(origin);
        haveFrame_ = true;
        framePlaceholder_ = !boxSet && m.imageryFile.empty();
        delete imagery_;
        imagery_ = nullptr;
        delete detail_;
        detail_ = nullptr;
        detailRes_ = 0;
        imageryLoader_->clear();
        imageryPath_.clear();
        imageryMessage_.clear();
    }
    // Placed by its tile alone: the tile's extent is known once it arrives.
    if (refit && !boxSet) fitWhenImageryArrives_ = true;
    loadImagery();
    for (QGraphicsItem* i : items_) delete i;
    items_.clear();
    delete highlightItem_;
    highlightItem_ = nullptr;
    auto problemAt = [&](const std::string& prefix) {
        for (const auto& d : doc_->problems().items)
            if (d.isError() && d.field.rfind(prefix, 0) == 0) return true;
        return false;
    };
    auto keep = [&](QGraphicsItem* i) { items_.push_back(i); return i; };
    if (goToMark_) {
        // A cross-hair the same size at any zoom, over everything but the plan's handles.
        QPainterPath cross;
        cross.addEllipse(QPointF(0, 0), 9, 9);
        for (const QLineF& l : {QLineF(-15, 0, -4, 0), QLineF(4, 0, 15, 0), QLineF(0, -15, 0, -4), QLineF(0, 4, 0, 15)}) {
            cross.moveTo(l.p1());
            cross.lineTo(l.p2());
        }
        QPen pen(QColor(255, 0, 200), 2);
        pen.setCosmetic(true);
        auto* mark = scene()->addPath(cross, pen);
        mark->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        mark->setPos(sceneFromGeo(*goToMark_));
        mark->setZValue(20);
        mark->setData(0, "goto");
        mark->setToolTip(tr("Go to: %1, %2").arg(goToMark_->latDeg, 0, 'f', 7).arg(goToMark_->lonDeg, 0, 'f', 7));
        keep(mark);
    }
    if (boxSet) {
        const QPointF sw = sceneFromGeo(m.workspaceSw), ne = sceneFromGeo(m.workspaceNe);
        QPen boxPen(problemAt("/workspace") ? kMapProblem : kMapBox, 2);
        boxPen.setCosmetic(true);
        auto* box = scene()->addRect(QRectF(sw, ne).normalized(), boxPen);
        box->setData(0, "box");
        keep(box);
        for (const QPointF& c : {QPointF(sw.x(), ne.y()), QPointF(ne.x(), ne.y()), QPointF(ne.x(), sw.y()), QPointF(sw.x(), sw.y())}) {
            auto* h = scene()->addRect(QRectF(-4, -4, 8, 8), QPen(Qt::black, 0), QBrush(kMapBox));
            h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            h->setPos(c);
            h->setZValue(5);
            keep(h);
        }
    }
    double safe = 0;
    for (const auto& d : m.drones) safe = std::max(safe, d.safeRadiusM);
    for (size_t k = 0; k < m.obstacles.size(); ++k) {
        const ObstacleSpec& o = m.obstacles[k];
        const QPointF c = sceneFromGeo(o.center);
        const std::string field = "/obstacles/" + std::to_string(k);
        bool bad = problemAt(field + "/");
        for (const auto& d : doc_->problems().items) bad = bad || (d.isError() && d.field == field);
        const double r = std::max(0.05, o.radiusM);
        const QColor fill = o.inspect ? kMapTree : kMapOther;
        QPen pen(bad ? kMapProblem : (selected_.contains(int(k)) ? kMapSelected : fill.darker(150)), 0);
        pen.setWidthF(selected_.contains(int(k)) || bad ? 3 : 1);
        pen.setCosmetic(true);
        QColor f = fill;
        f.setAlpha(60);  // light: the tree's crown in the tile stays visible under its disc
        auto* body = scene()->addEllipse(c.x() - r, c.y() - r, 2 * r, 2 * r, pen, QBrush(f));
        body->setZValue(2);
        body->setToolTip(QString("%1: radius %2 m, height %3 m, danger %4%5")
                             .arg(QString::fromStdString(obstacleName(o, k))).arg(o.radiusM).arg(o.heightM).arg(o.danger)
                             .arg(o.inspect ? ", inspected" : ""));
        keep(body);
        QPen ring(QColor(255, 80, 60), 0, Qt::DashLine);
        ring.setCosmetic(true);
        keep(scene()->addEllipse(c.x() - r - safe, c.y() - r - safe, 2 * (r + safe), 2 * (r + safe), ring))->setZValue(1);
        if (o.inspect) {
            const double band = r + m.inspectionBandM.maxM;
            QPen inspect(QColor(80, 200, 255, 110), 0, Qt::DotLine);
            inspect.setCosmetic(true);
            keep(scene()->addEllipse(c.x() - band, c.y() - band, 2 * band, 2 * band, inspect))->setZValue(1);
        }
    }
    // Take-off and landing, each with the formation standing where its drones will be.
    auto ws = doc_->workspace();
    for (int which = 0; which < 2; ++which) {
        const GeoPoint g = which == 0 ? m.takeoff : m.landing;
        if (isUnsetPlace(g)) continue;
        const QPointF p = sceneFromGeo(g);
        const QColor colour = which == 0 ? QColor(40, 200, 90) : QColor(230, 80, 200);
        QPen pen(problemAt(which == 0 ? "/takeoff" : "/landing") ? kMapProblem : colour, 0);
        pen.setWidth(2);
        pen.setCosmetic(true);
        if (ws && !ws->drones.empty()) {
            QPolygonF triangle;
            for (size_t i = 0; i < ws->drones.size(); ++i) {
                const Eigen::Vector2d spot = droneGroundSpot(*ws, i, which == 0);
                triangle << sceneFromGeo(ws->frame.toGeo(spot));
            }
            auto* t = scene()->addPolygon(triangle, pen, QBrush(QColor(colour.red(), colour.green(), colour.blue(), 60)));
            t->setZValue(4);
            keep(t);
            for (const QPointF& q : triangle) {
                auto* dot = scene()->addEllipse(-4, -4, 8, 8, QPen(Qt::black, 0), QBrush(colour));
                dot->setFlag(QGraphicsItem::ItemIgnoresTransformations);
                dot->setPos(q);
                dot->setZValue(6);
                keep(dot);
            }
        }
        auto* mark = scene()->addEllipse(-7, -7, 14, 14, pen, QBrush(colour));
        mark->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        mark->setPos(p);
        mark->setZValue(7);
        mark->setToolTip(which == 0 ? tr("Take-off") : tr("Landing"));
        keep(mark);
    }
    drawPlan();
    drawPreview();
    viewport()->update();
    if (refit) fitMission();
}

void MapView::fitMission() {
    const Mission& m = doc_->mission();
    QRectF r;
    if (m.workspaceSw.latDeg < m.workspaceNe.latDeg) r = QRectF(sceneFromGeo(m.workspaceSw), sceneFromGeo(m.workspaceNe)).normalized();
    else if (imagery_) r = imagery_->sceneBoundingRect();
    if (r.isEmpty()) r = QRectF(-50, -50, 100, 100);
    fitInView(r.adjusted(-r.width() * 0.08, -r.height() * 0.08, r.width() * 0.08, r.height() * 0.08), Qt::KeepAspectRatio);
    if (imagery_) detailTimer_->start();
}

void MapView::goTo(const GeoPoint& g) {
    goToMark_ = g;
    rebuild();
    centreOn(g);
}

void MapView::centreOn(const GeoPoint& g) {
    centerOn(sceneFromGeo(g));
    if (imagery_) detailTimer_->start();
}

QList<int> MapView::selectedObstacles() const {
    QList<int> l = selected_.values();
    std::sort(l.begin(), l.end());
    return l;
}

void MapView::setSelectedObstacles(const QList<int>& indices) {
    const QSet<int> s(indices.begin(), indices.end());
    if (s == selected_) return;
    selected_ = s;
    rebuild();
    emit selectionChanged(selectedObstacles());
}

void MapView::deleteSelection() {
    if (selected_.isEmpty()) return;
    const QList<int> l = selectedObstacles();
    selected_.clear();
    doc_->removeObstacles(l);
    emit selectionChanged({});
}

int MapView::obstacleAt(const QPointF& p, bool* onEdge) const {
    const double tol = pixelsToMetres(6);
    const auto& obs = doc_->mission().obstacles;
    int best = -1;
    double bestD = 1e300;
    for (size_t k = 0; k < obs.size(); ++k) {
        const double d = std::hypot(p.x() - sceneFromGeo(obs[k].center).x(), p.y() - sceneFromGeo(obs[k].center).y());
        if (d <= obs[k].radiusM + tol && std::abs(d - obs[k].radiusM) < bestD) {
            bestD = std::abs(d - obs[k].radiusM);
            best = int(k);
        }
    }
    if (onEdge) *onEdge = best >= 0 && bestD <= tol;
    return best;
}

int MapView::boxCornerAt(const QPointF& p) const {
    const Mission& m = doc_->mission();
    if (!(m.workspaceSw.latDeg < m.workspaceNe.latDeg)) return -1;
    const QPointF sw = sceneFromGeo(m.workspaceSw), ne = sceneFromGeo(m.workspaceNe);
    const QPointF corners[4] = {QPointF(sw.x(), ne.y()), ne, QPointF(ne.x(), sw.y()), sw};  // NW, NE, SE, SW
    const double tol = pixelsToMetres(8);
    for (int i = 0; i < 4; ++i)
        if (std::hypot(p.x() - corners[i].x(), p.y() - corners[i].y()) < tol) return i;
    return -1;
}

void MapView::wheelEvent(QWheelEvent* e) { zoomAbout(e->position().toPoint(), std::pow(1.2, e->angleDelta().y() / 120.0)); }

void MapView::zoomAbout(const QPoint& viewPos, double factor) {
    const double current = transform().m11();
    if (current * factor < 0.02 || current * factor > 2000) return;
    const QPointF anchor = mapToScene(viewPos);
    scale(factor, factor);
    // Scroll so the anchor is back under viewPos.
    const QPointF off = QPointF(mapFromScene(anchor)) - QPointF(viewPos);
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + int(std::lround(off.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + int(std::lround(off.y())));
    if (imagery_) detailTimer_->start();
}

void MapView::mousePressEvent(QMouseEvent* e) {
    pressViewPos_ = e->pos();
    pressScenePos_ = mapToScene(e->pos());
    dragMoved_ = false;
    ++gesture_;
    if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
        drag_ = Drag::Pan;  // a right click that does not move opens the menu on release
        return;
    }
    if (e->button() != Qt::LeftButton) return;
    switch (tool_) {
    case Tool::Box:
        drag_ = Drag::Box;
        rubber_ = scene()->addRect(QRectF(pressScenePos_, pressScenePos_), QPen(kMapBox, 0, Qt::DashLine));
        return;
    case Tool::Ruler:
        rulerClick(pressScenePos_);
        return;
    case Tool::Obstacle: {
        const ObstacleSpec o = newObstacleAt(geoFromScene(pressScenePos_));
        const int i = doc_->addObstacle(o, gesture_);
        lastPlaced_ = o;
        lastPlacedIndex_ = i;
        // Dragging on from the click sets the radius (the edge follows the cursor).
        dragObstacle_ = i;
        drag_ = Drag::ResizeObstacle;
        selected_ = {i};
        emit selectionChanged({i});
        return;
    }
    case Tool::Takeoff:
        drag_ = Drag::Takeoff;
        doc_->setTakeoff(geoFromScene(pressScenePos_), gesture_);
        return;
    case Tool::Landing:
        drag_ = Drag::Landing;
        doc_->setLanding(geoFromScene(pressScenePos_), gesture_);
        return;
    case Tool::Select: break;
    }
    // A plan's waypoint first: it is drawn over everything else.
    dragWaypoint_ = waypointAt(e->pos());
    if (dragWaypoint_ >= 0) {
        drag_ = Drag::Waypoint;
        return;
    }
    if (const auto [drone, point] = droneWaypointAt(e->pos()); drone >= 0) {
        dragDrone_ = drone;
        dragWaypoint_ = point;
        drag_ = Drag::DroneWaypoint;
        return;
    }
    dragCorner_ = boxCornerAt(pressScenePos_);
    if (dragCorner_ >= 0) {
        drag_ = Drag::BoxCorner;
        return;
    }
    bool edge = false;
    const int hit = obstacleAt(pressScenePos_, &edge);
    if (hit >= 0) {
        if (e->modifiers() & Qt::ControlModifier) {
            if (selected_.contains(hit)) selected_.remove(hit); else selected_.insert(hit);
            rebuild();
            emit selectionChanged(selectedObstacles());
            drag_ = Drag::None;
            return;
        }
        if (!selected_.contains(hit)) {
            selected_ = {hit};
            rebuild();
            emit selectionChanged(selectedObstacles());
        }
        dragObstacle_ = hit;
        drag_ = edge ? Drag::ResizeObstacle : Drag::MoveObstacle;
        return;
    }
    if (e->modifiers() & Qt::ShiftModifier) {
        drag_ = Drag::RubberBand;
        rubber_ = scene()->addRect(QRectF(pressScenePos_, pressScenePos_), QPen(kMapSelected, 0, Qt::DashLine));
        return;
    }
    if (!selected_.isEmpty()) {
        selected_.clear();
        rebuild();
        emit selectionChanged({});
    }
    drag_ = Drag::Pan;
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
    const QPointF s = mapToScene(e->pos());
    if ((e->pos() - pressViewPos_).manhattanLength() > 2) dragMoved_ = true;
    {
        const GeoPoint g = geoFromScene(s);
        auto ws = doc_->workspace();
        double terrain = 0;
        bool known = false;
        if (ws) {
            const Eigen::Vector2d en = ws->frame.toLocal(g);
            terrain = ws->terrain->heightM(en.x(), en.y());
            known = true;
        }
        emit cursorMoved(g, QPointF(s.x(), -s.y()), terrain, known);
    }
    if (tool_ == Tool::Ruler) rulerMove(s);
    switch (drag_) {
    case Drag::Pan: {
        const QPoint d = e->pos() - pressViewPos_;
        pressViewPos_ = e->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        return;
    }
    case Drag::Box:
    case Drag::RubberBand:
        if (rubber_) rubber_->setRect(QRectF(pressScenePos_, s).normalized());
        return;
    case Drag::BoxCorner: {
        Mission m = doc_->mission();
        const GeoPoint g = geoFromScene(s);
        // NW, NE, SE, SW: move the corner's latitude and longitude edges.
        if (dragCorner_ == 0 || dragCorner_ == 1) m.workspaceNe.latDeg = g.latDeg; else m.workspaceSw.latDeg = g.latDeg;
        if (dragCorner_ == 1 || dragCorner_ == 2) m.workspaceNe.lonDeg = g.lonDeg; else m.workspaceSw.lonDeg = g.lonDeg;
        doc_->setWorkspaceBox(m.workspaceSw, m.workspaceNe, gesture_);
        return;
    }
    case Drag::MoveObstacle: {
        const QPointF delta = s - pressScenePos_;
        pressScenePos_ = s;
        const auto& obs = doc_->mission().obstacles;
        Mission m = doc_->mission();
        for (int k : selected_)
            if (k >= 0 && k < int(obs.size())) m.obstacles[size_t(k)].center = geoFromScene(sceneFromGeo(obs[size_t(k)].center) + delta);
        doc_->apply(m, selected_.size() == 1 ? tr("Move obstacle") : tr("Move obstacles"), gesture_);
        return;
    }
    case Drag::ResizeObstacle: {
        if (!dragMoved_) return;
        ObstacleSpec o = doc_->mission().obstacles[size_t(dragObstacle_)];
        const QPointF c = sceneFromGeo(o.center);
        o.radiusM = std::max(0.1, std::hypot(s.x() - c.x(), s.y() - c.y()));
        doc_->setObstacle(dragObstacle_, o, tr("Resize obstacle"), gesture_);
        if (lastPlaced_) lastPlaced_->radiusM = o.radiusM;  // the one just placed, as it was drawn
        return;
    }
    case Drag::Waypoint: {
        if (!plan_ || !plan_->workspace || dragWaypoint_ < 1 || dragWaypoint_ + 1 >= int(plan_->path.centroid.size())) return;
        std::vector<Eigen::Vector3d> c = plan_->path.centroid;
        c[size_t(dragWaypoint_)].head<2>() = plan_->workspace->frame.toLocal(geoFromScene(s));
        emit centroidEdited(c, gesture_);  // the window sets the re-judged plan back here
        return;
    }
    case Drag::DroneWaypoint: {
        if (!plan_ || !plan_->workspace || dragDrone_ < 0 || size_t(dragDrone_) >= plan_->path.drones.size()) return;
        emit droneWaypointDragged(dragDrone_, dragWaypoint_, plan_->workspace->frame.toLocal(geoFromScene(s)), gesture_);
        return;
    }
    case Drag::Takeoff: doc_->setTakeoff(geoFromScene(s), gesture_); return;
    case Drag::Landing: doc_->setLanding(geoFromScene(s), gesture_); return;
    case Drag::None: return;
    }
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
    const QPointF s = mapToScene(e->pos());
    if (e->button() == Qt::RightButton && !dragMoved_) {
        drag_ = Drag::None;
        std::unique_ptr<QMenu> menu(contextMenuAt(e->pos()));
        menu->exec(e->globalPosition().toPoint());
        return;
    }
    if (drag_ == Drag::Box && rubber_) {
        const QRectF r = QRectF(pressScenePos_, s).normalized();
        delete rubber_;
        rubber_ = nullptr;
        if (r.width() > pixelsToMetres(4) && r.height() > pixelsToMetres(4))
            doc_->setWorkspaceBox(geoFromScene(r.bottomLeft()), geoFromScene(r.topRight()), gesture_);
    } else if (drag_ == Drag::RubberBand && rubber_) {
        const QRectF r = rubber_->rect();
        delete rubber_;
        rubber_ = nullptr;
        const auto& obs = doc_->mission().obstacles;
        for (size_t k = 0; k < obs.size(); ++k)
            if (r.contains(sceneFromGeo(obs[k].center))) selected_.insert(int(k));
        rebuild();
        emit selectionChanged(selectedObstacles());
    }
    drag_ = Drag::None;
}

void MapView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) {
        deleteSelection();
        return;
    }
    if (e->key() == Qt::Key_Escape) {
        clearRuler();
        setTool(Tool::Select);
        setSelectedObstacles({});
        return;
    }
    QGraphicsView::keyPressEvent(e);
}

} // namespace fp
