// What the map draws under and over the scene: the metre grid without a tile, the scale bar, the north arrow
// and, for a mission with nowhere to be yet, how to start.
#include "map/MapView.h"

#include "document/MissionDocument.h"

#include "style/DroneColours.h"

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

QList<QRect> MapView::overlayRects() const {
    const int w = viewport()->width(), h = viewport()->height();
    return {QRect(0, h - 50, 300, 50), QRect(w - 60, 10, 60, 70)};  // what drawForeground paints, with room for its text
}

QString MapView::startHint() const {
    return tr("To start: File > New mission from image (a GeoTIFF or any raster: the box becomes its extent),\n"
              "or draw the workspace box (B), or type its corners in Places.\n"
              "Then the take-off (T), the landing (L) and the obstacles (O); Plan with Ctrl+P.");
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
    // A mission with nowhere to be yet (a new one): how to start, rather than a dark grid at 0 deg, 0 deg.
    const Mission& m = doc_->mission();
    if (!imagery_ && !(m.workspaceSw.latDeg < m.workspaceNe.latDeg)) {
        QFont f = p->font();
        f.setPointSizeF(f.pointSizeF() * 1.3);
        p->setFont(f);
        const QRect box = viewport()->rect().adjusted(60, 0, -60, 0);
        p->setPen(QColor(230, 230, 230));
        p->drawText(box, Qt::AlignCenter | Qt::TextWordWrap, startHint());
    }
    p->restore();
}

} // namespace fp
