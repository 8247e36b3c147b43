// The map's imagery layer: the mission's tile warped into the view frame once, plus a detail picture of the
// visible part at the tile's own resolution when zoomed in.
#include "map/MapView.h"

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

void MapView::loadImagery() {
    const QString path = QString::fromStdString(doc_->mission().imageryFile);
    if (path == imageryPath_ && (imagery_ || !imageryMessage_.isEmpty())) return;
    imageryPath_ = path;
    imageryMessage_.clear();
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
        imageryMessage_ = QString::fromStdString(d.toString()).trimmed();
        return;
    }
    // Drawn, but with something the operator should hear (a big image without overviews looks coarse zoomed out).
    imageryMessage_ = QString::fromStdString(d.toString()).trimmed();
    // The tile's extent in the view frame, resampled once at its own resolution (at most 4096 px a side: the
    // read takes an overview, or samples, for larger tiles), then drawn scaled by the view.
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
        imageryMessage_ = QString::fromStdString(err);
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

} // namespace fp
