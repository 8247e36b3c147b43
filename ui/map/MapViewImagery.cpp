// The map's imagery layer: the mission's tile warped into the view frame once, plus a detail picture of the
// visible part at the tile's own resolution when zoomed in; both warped on the imagery thread, drawn here.
#include "map/MapView.h"

#include "document/MissionDocument.h"
#include "imagery/ImageryLoader.h"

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
    // The same tile in the same frame: drawn, arriving, or refused with its message already.
    if (path == imageryPath_) return;
    imageryPath_ = path;
    imageryMessage_.clear();
    delete imagery_;
    imagery_ = nullptr;
    delete detail_;
    detail_ = nullptr;
    detailRes_ = 0;
    baseRes_ = 0;
    if (path.isEmpty()) {
        imageryLoader_->clear();
        fitWhenImageryArrives_ = false;
        return;
    }
    imageryLoader_->load(path, viewFrame_);
}

void MapView::showOverview(const QImage& overview, const QRectF& sceneRect, double overviewResM, double nativeResM,
                           const QString& message) {
    delete imagery_;
    imagery_ = scene()->addPixmap(QPixmap::fromImage(overview));
    imagery_->setTransformationMode(Qt::SmoothTransformation);
    imagery_->setScale(overviewResM);
    imagery_->setPos(sceneRect.topLeft());
    imagery_->setZValue(-10);
    imageryMessage_ = message;
    baseRes_ = overviewResM;
    nativeRes_ = nativeResM;
    rasterRect_ = sceneRect;
    if (fitWhenImageryArrives_) {
        fitWhenImageryArrives_ = false;
        fitMission();
    }
    detailTimer_->start();
    emit imageryChanged();
}

void MapView::updateDetailNow() {
    if (!imagery_) return;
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
    imageryLoader_->requestDetail(visible, res);
}

void MapView::showDetail(const QImage& image, const QRectF& sceneRect, double resolutionM) {
    if (!imagery_) return;
    if (!detail_) {
        detail_ = scene()->addPixmap(QPixmap());
        detail_->setTransformationMode(Qt::SmoothTransformation);
        detail_->setZValue(-9);
    }
    detail_->setPixmap(QPixmap::fromImage(image));
    detail_->setScale(resolutionM);
    detail_->setPos(sceneRect.topLeft());
    detail_->show();
    detailRes_ = resolutionM;
}

void MapView::waitForImagery() { imageryLoader_->waitUntilIdle(); }

bool MapView::imageryLoading() const { return imageryLoader_->busy(); }

} // namespace fp
