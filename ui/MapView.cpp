#include "MapView.h"

#include "DroneColours.h"

#include "MissionDocument.h"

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

namespace {
const QColor kBox(255, 220, 40), kProblem(230, 30, 30), kTree(40, 160, 60), kOther(150, 150, 160), kSelected(60, 170, 255);
} // namespace

MapView::MapView(MissionDocument* doc, QWidget* parent) : QGraphicsView(parent), doc_(doc) {
    setScene(new QGraphicsScene(this));
    setRenderHint(QPainter::Antialiasing);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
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
    connect(doc_, &MissionDocument::changed, this, [this] {
        plan_.reset();
        preview_.reset();
        rebuild();
    });
    connect(doc_, &MissionDocument::fileChanged, this, [this] {
        // A different mission: draw it in its own frame, with its own tile.
        if (imageryPath_ != QString::fromStdString(doc_->mission().imageryFile) || !doc_->isModified()) {
            haveFrame_ = false;
            rebuild();
            fitMission();
        }
    });
    rebuild();
}

MapView::~MapView() = default;

void MapView::setTool(Tool t) {
    tool_ = t;
    viewport()->setCursor(t == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
}

QPointF MapView::sceneFromGeo(const GeoPoint& g) const {
    const Eigen::Vector2d en = viewFrame_.toLocal(g);
    return {en.x(), -en.y()};
}

GeoPoint MapView::geoFromScene(const QPointF& p) const { return viewFrame_.toGeo({p.x(), -p.y()}); }

double MapView::pixelsToMetres(double px) const { return px / std::max(1e-9, transform().m11()); }

void MapView::loadImagery() {
    const QString path = QString::fromStdString(doc_->mission().imageryFile);
    if (path == imageryPath_ && (imagery_ || !imageryError_.isEmpty())) return;
    imageryPath_ = path;
    imageryError_.clear();
    delete imagery_;
    imagery_ = nullptr;
    delete detail_;
    detail_ = nullptr;
    detailRes_ = 0;
    raster_.reset();
    if (path.isEmpty()) return;
    Diagnostics d;
    auto raster = GeoRaster::open(path.toStdString(), d);
    if (!raster) {
        imageryError_ = QString::fromStdString(d.toString()).trimmed();
        return;
    }
    // The tile's extent in the view frame, resampled once at its own resolution (at most 4096 px a side: GDAL
    // reads an overview for larger tiles), then drawn scaled by the view.
    double minE = 1e300, minN = 1e300, maxE = -1e300, maxN = -1e300;
    for (const GeoPoint& c : raster->cornersGeo()) {
        const Eigen::Vector2d en = viewFrame_.toLocal(c);
        minE = std::min(minE, en.x()); maxE = std::max(maxE, en.x());
        minN = std::min(minN, en.y()); maxN = std::max(maxN, en.y());
    }
    const Eigen::Vector2d a = viewFrame_.toLocal(raster->pixelToGeo(0, 0)), b = viewFrame_.toLocal(raster->pixelToGeo(1, 0));
    const double native = std::max(0.01, (b - a).norm());
    const double res = std::max(native, std::max(maxE - minE, maxN - minN) / 4096.0);
    RgbaImage img;
    std::string err;
    if (!raster->warpToLocal(viewFrame_, {minE, minN}, {maxE, maxN}, res, img, &err)) {
        imageryError_ = QString::fromStdString(err);
        return;
    }
    QImage q(img.pixels.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888);
    imagery_ = scene()->addPixmap(QPixmap::fromImage(q.copy()));
    imagery_->setTransformationMode(Qt::SmoothTransformation);
    imagery_->setScale(res);
    imagery_->setPos(minE, -maxN);
    imagery_->setZValue(-10);
    raster_ = std::move(raster);
    baseRes_ = res;
    nativeRes_ = native;
    rasterRect_ = QRectF(QPointF(minE, -maxN), QPointF(maxE, -minN));
    detailTimer_->start();
}

void MapView::updateDetailNow() {
    if (!raster_) return;
    const double metresPerPixel = pixelsToMetres(1);
    const double res = std::max(nativeRes_, metresPerPixel);
    // The overview picture is sharp enough at this zoom: no detail layer.
    if (res >= baseRes_ * 0.9) {
        if (detail_) detail_->hide();
        detailRes_ = 0;
        return;
    }
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect().intersected(rasterRect_);
    if (visible.isEmpty()) return;
    RgbaImage img;
    std::string err;
    if (!raster_->warpToLocal(viewFrame_, {visible.left(), -visible.bottom()}, {visible.right(), -visible.top()}, res, img, &err)) return;
    QImage q(img.pixels.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888);
    if (!detail_) {
        detail_ = scene()->addPixmap(QPixmap());
        detail_->setTransformationMode(Qt::SmoothTransformation);
        detail_->setZValue(-9);
    }
    detail_->setPixmap(QPixmap::fromImage(q.copy()));
    detail_->setScale(res);
    detail_->setPos(visible.left(), visible.top());
    detail_->show();
    detailRes_ = res;
}

void MapView::scrollContentsBy(int dx, int dy) {
    QGraphicsView::scrollContentsBy(dx, dy);
    if (raster_) detailTimer_->start();
}

void MapView::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    if (raster_) detailTimer_->start();
}

void MapView::rebuild() {
    const Mission& m = doc_->mission();
    if (!haveFrame_) {
        // The view's frame: the box's south-west corner, else the tile's, else the take-off.
        GeoPoint origin = m.workspaceSw;
        if (!(m.workspaceSw.latDeg < m.workspaceNe.latDeg) && !m.imageryFile.empty()) {
            Diagnostics d;
            if (auto r = GeoRaster::open(m.imageryFile, d)) origin = r->cornersGeo()[3];
        }
        viewFrame_ = LocalFrame(origin);
        haveFrame_ = true;
        delete imagery_;
        imagery_ = nullptr;
        delete detail_;
        detail_ = nullptr;
        raster_.reset();
        imageryPath_.clear();
        imageryError_.clear();
    }
    loadImagery();
    for (QGraphicsItem* i : items_) delete i;
    items_.clear();
    auto problemAt = [&](const std::string& prefix) {
        for (const auto& d : doc_->problems().items)
            if (d.isError() && d.field.rfind(prefix, 0) == 0) return true;
        return false;
    };
    auto keep = [&](QGraphicsItem* i) { items_.push_back(i); return i; };
    const bool haveBox = m.workspaceSw.latDeg < m.workspaceNe.latDeg && m.workspaceSw.lonDeg < m.workspaceNe.lonDeg;
    if (haveBox) {
        const QPointF sw = sceneFromGeo(m.workspaceSw), ne = sceneFromGeo(m.workspaceNe);
        QPen boxPen(problemAt("/workspace") ? kProblem : kBox, 2);
        boxPen.setCosmetic(true);
        auto* box = scene()->addRect(QRectF(sw, ne).normalized(), boxPen);
        box->setData(0, "box");
        keep(box);
        for (const QPointF& c : {QPointF(sw.x(), ne.y()), QPointF(ne.x(), ne.y()), QPointF(ne.x(), sw.y()), QPointF(sw.x(), sw.y())}) {
            auto* h = scene()->addRect(QRectF(-4, -4, 8, 8), QPen(Qt::black, 0), QBrush(kBox));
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
        const QColor fill = o.inspect ? kTree : kOther;
        QPen pen(bad ? kProblem : (selected_.contains(int(k)) ? kSelected : fill.darker(150)), 0);
        pen.setWidthF(selected_.contains(int(k)) || bad ? 3 : 1);
        pen.setCosmetic(true);
        QColor f = fill;
        f.setAlpha(150);
        auto* body = scene()->addEllipse(c.x() - r, c.y() - r, 2 * r, 2 * r, pen, QBrush(f));
        body->setZValue(2);
        body->setToolTip(QString("%1: radius %2 m, height %3 m, danger %4%5")
                             .arg(QString::fromStdString(o.name)).arg(o.radiusM).arg(o.heightM).arg(o.danger)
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
        if (g.latDeg == 0 && g.lonDeg == 0) continue;
        const QPointF p = sceneFromGeo(g);
        const QColor colour = which == 0 ? QColor(40, 200, 90) : QColor(230, 80, 200);
        QPen pen(problemAt(which == 0 ? "/takeoff" : "/landing") ? kProblem : colour, 0);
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
}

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
    const QString tip = tr("Best so far, iteration %1: cost %2 (%3)")
                            .arg(preview_->report.iteration)
                            .arg(preview_->report.best.fitness(), 0, 'f', 3)
                            .arg(preview_->report.best.collisionFree ? tr("safe") : tr("not safe yet"));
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
                    why += tr("enters the safety cylinder of obstacle %1; ").arg(k + 1);
            for (int s = 0; s <= 8; ++s) {
                const Eigen::Vector3d q = p[j] + (s / 8.0) * (p[j + 1] - p[j]);
                const double h = q.z() - ws.terrain->heightM(q.x(), q.y());
                if (h < ws.altitudeBandM.minM - 0.01 || h > ws.altitudeBandM.maxM + 0.01) {
                    why += tr("leaves the altitude band (%1 m above ground); ").arg(h, 0, 'f', 2);
                    break;
                }
            }
            QPen pen(why.isEmpty() ? droneColour(i) : kProblem, 0);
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
    for (size_t j = 1; j + 1 < path.centroid.size(); ++j) {
        auto* label = scene()->addSimpleText(QString::number(j));
        label->setBrush(Qt::white);
        label->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        label->setPos(scenePt(path.centroid[j]));
        label->setZValue(10);
        items_.push_back(label);
    }
}

void MapView::fitMission() {
    const Mission& m = doc_->mission();
    QRectF r;
    if (m.workspaceSw.latDeg < m.workspaceNe.latDeg) r = QRectF(sceneFromGeo(m.workspaceSw), sceneFromGeo(m.workspaceNe)).normalized();
    else if (imagery_) r = imagery_->sceneBoundingRect();
    if (r.isEmpty()) r = QRectF(-50, -50, 100, 100);
    fitInView(r.adjusted(-r.width() * 0.08, -r.height() * 0.08, r.width() * 0.08, r.height() * 0.08), Qt::KeepAspectRatio);
    if (raster_) detailTimer_->start();
}

void MapView::centreOn(const GeoPoint& g) {
    centerOn(sceneFromGeo(g));
    if (raster_) detailTimer_->start();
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

void MapView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    const double factor = std::pow(1.2, steps);
    const double current = transform().m11();
    if (current * factor < 0.02 || current * factor > 2000) return;
    scale(factor, factor);
    if (raster_) detailTimer_->start();
}

void MapView::mousePressEvent(QMouseEvent* e) {
    pressViewPos_ = e->pos();
    pressScenePos_ = mapToScene(e->pos());
    dragMoved_ = false;
    ++gesture_;
    if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
        drag_ = Drag::Pan;
        return;
    }
    if (e->button() != Qt::LeftButton) return;
    switch (tool_) {
    case Tool::Box:
        drag_ = Drag::Box;
        rubber_ = scene()->addRect(QRectF(pressScenePos_, pressScenePos_), QPen(kBox, 0, Qt::DashLine));
        return;
    case Tool::Obstacle: {
        ObstacleSpec o;
        o.center = geoFromScene(pressScenePos_);
        o.radiusM = 1.5;
        o.heightM = 6.0;
        o.kind = "tree";
        o.inspect = true;
        const int i = doc_->addObstacle(o);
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
        rubber_ = scene()->addRect(QRectF(pressScenePos_, pressScenePos_), QPen(kSelected, 0, Qt::DashLine));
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
        return;
    }
    case Drag::Takeoff: doc_->setTakeoff(geoFromScene(s), gesture_); return;
    case Drag::Landing: doc_->setLanding(geoFromScene(s), gesture_); return;
    case Drag::None: return;
    }
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
    const QPointF s = mapToScene(e->pos());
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
        setTool(Tool::Select);
        setSelectedObstacles({});
        return;
    }
    QGraphicsView::keyPressEvent(e);
}

void MapView::drawBackground(QPainter* p, const QRectF& rect) {
    p->fillRect(rect, QColor(40, 44, 48));
    if (imagery_) return;
    // A plain metre grid where there is no tile: 10 m lines, 100 m darker.
    QPen thin(QColor(70, 76, 82), 0), thick(QColor(100, 108, 116), 0);
    const double step = transform().m11() < 0.5 ? 100 : 10;
    for (double x = std::floor(rect.left() / step) * step; x < rect.right(); x += step) {
        p->setPen(std::fmod(std::abs(x), 100.0) < 1e-6 ? thick : thin);
        p->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
    }
    for (double y = std::floor(rect.top() / step) * step; y < rect.bottom(); y += step) {
        p->setPen(std::fmod(std::abs(y), 100.0) < 1e-6 ? thick : thin);
        p->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    }
}

void MapView::drawForeground(QPainter* p, const QRectF&) {
    // Scale bar and north arrow, in screen pixels.
    p->save();
    p->resetTransform();
    const double metresPerPixel = pixelsToMetres(1);
    const double target = 120 * metresPerPixel;
    const double magnitude = std::pow(10.0, std::floor(std::log10(target)));
    double bar = magnitude;
    for (double f : {2.0, 5.0, 10.0})
        if (magnitude * f <= target) bar = magnitude * f;
    const double px = bar / metresPerPixel;
    const QPointF origin(16, viewport()->height() - 20);
    p->setPen(QPen(Qt::white, 3));
    p->drawLine(origin, origin + QPointF(px, 0));
    p->setPen(QPen(Qt::black, 1));
    p->drawLine(origin, origin + QPointF(px, 0));
    p->setPen(Qt::white);
    p->drawText(origin + QPointF(0, -8), bar >= 1 ? QString("%1 m").arg(bar) : QString("%1 cm").arg(bar * 100));
    const QPointF n(viewport()->width() - 30, 40);
    QPolygonF arrow;
    arrow << n + QPointF(0, -18) << n + QPointF(8, 8) << n + QPointF(0, 3) << n + QPointF(-8, 8);
    p->setBrush(Qt::white);
    p->setPen(QPen(Qt::black, 1));
    p->drawPolygon(arrow);
    p->setPen(Qt::white);
    p->drawText(n + QPointF(-4, 24), "N");
    p->restore();
}

} // namespace fp
