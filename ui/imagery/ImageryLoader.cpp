#include "imagery/ImageryLoader.h"

#include "base/Diagnostic.h"
#include "raster/GeoRaster.h"

#include <QCoreApplication>

#include <algorithm>

namespace fp {

namespace {

QImage toQImage(const RgbaImage& img) {
    const QImage view(img.pixels.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888);
    return view.copy();  // the view borrows img's pixels, which go with it
}

} // namespace

ImageryWarper::ImageryWarper(std::shared_ptr<const ImageryRequests> latest) : latest_(std::move(latest)) {}

ImageryWarper::~ImageryWarper() = default;

void ImageryWarper::open(int generation, const QString& path, const LocalFrame& frame) {
    raster_.reset();
    generation_ = generation;
    frame_ = frame;
    // Another tile or frame was asked for since: answered with nothing (the loader drops it).
    if (generation != latest_->generation.load()) {
        emit failed(generation, QString());
        return;
    }
    Diagnostics d;
    // The mission's imagery: the mission's drivers, unless the operator chose the file (RasterOrigin).
    auto raster = GeoRaster::open(path.toStdString(), d, RasterOrigin::NamedByMission);
    if (!raster) {
        emit failed(generation, QString::fromStdString(d.toString()).trimmed());
        return;
    }
    // Drawn, but with something the operator should hear (a big image without overviews looks coarse zoomed out).
    const QString message = QString::fromStdString(d.toString()).trimmed();
    double minE = 1e300, minN = 1e300, maxE = -1e300, maxN = -1e300;
    for (const GeoPoint& c : raster->cornersGeo()) {
        const Eigen::Vector2d en = frame_.toLocal(c);
        minE = std::min(minE, en.x()); maxE = std::max(maxE, en.x());
        minN = std::min(minN, en.y()); maxN = std::max(maxN, en.y());
    }
    const Eigen::Vector2d a = frame_.toLocal(raster->pixelToGeo(0, 0)), b = frame_.toLocal(raster->pixelToGeo(1, 0));
    const double nativeResM = std::max(0.01, (b - a).norm());
    // Resampled once at the tile's own resolution (at most 4096 px a side: the read takes an overview, or
    // samples, for larger tiles), then drawn scaled by the view.
    const double resM = std::max(nativeResM, std::max(maxE - minE, maxN - minN) / 4096.0);
    RgbaImage img;
    std::string err;
    if (!raster->warpToLocal(frame_, {minE, minN}, {maxE, maxN}, resM, img, &err)) {
        emit failed(generation, QString::fromStdString(err));
        return;
    }
    raster_ = std::move(raster);
    rasterRect_ = QRectF(QPointF(minE, -maxN), QPointF(maxE, -minN));
    emit opened(generation, toQImage(img), rasterRect_, resM, nativeResM, message);
}

void ImageryWarper::warpDetail(int generation, int request, const QRectF& visibleScene, double resolutionM) {
    if (!raster_ || generation != generation_ || request != latest_->detail.load()) {
        emit detailWarped(generation, request, QImage(), QRectF(), 0);  // answered, with nothing: a later one follows
        return;
    }
    const QRectF visible = visibleScene.intersected(rasterRect_);
    RgbaImage img;
    std::string err;
    if (visible.isEmpty() ||
        !raster_->warpToLocal(frame_, {visible.left(), -visible.bottom()}, {visible.right(), -visible.top()}, resolutionM, img, &err)) {
        emit detailWarped(generation, request, QImage(), QRectF(), 0);
        return;
    }
    emit detailWarped(generation, request, toQImage(img), visible, resolutionM);
}

ImageryLoader::ImageryLoader(QObject* parent) : QObject(parent) {
    worker_ = new ImageryWarper(latest_);
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &ImageryWarper::opened, this,
            [this](int generation, const QImage& overview, const QRectF& rect, double resM, double nativeResM, const QString& message) {
                --pending_;
                if (generation == latest_->generation.load()) emit overviewReady(overview, rect, resM, nativeResM, message);
            });
    connect(worker_, &ImageryWarper::failed, this, [this](int generation, const QString& message) {
        --pending_;
        if (generation == latest_->generation.load()) emit failed(message);
    });
    connect(worker_, &ImageryWarper::detailWarped, this,
            [this](int generation, int request, const QImage& image, const QRectF& rect, double resM) {
                --pending_;
                if (generation == latest_->generation.load() && request == latest_->detail.load() && !image.isNull())
                    emit detailReady(image, rect, resM);
            });
    thread_.setObjectName("imagery");
    thread_.start();
}

ImageryLoader::~ImageryLoader() {
    latest_->generation.fetch_add(1);  // what is queued is skipped, so the wait is for one warp at most
    thread_.quit();
    thread_.wait();
}

void ImageryLoader::load(const QString& path, const LocalFrame& frame) {
    const int generation = latest_->generation.fetch_add(1) + 1;
    if (path.isEmpty()) return;
    ++pending_;
    QMetaObject::invokeMethod(worker_, [w = worker_, generation, path, frame] { w->open(generation, path, frame); },
                              Qt::QueuedConnection);
}

void ImageryLoader::clear() { latest_->generation.fetch_add(1); }

void ImageryLoader::requestDetail(const QRectF& visibleScene, double resolutionM) {
    const int generation = latest_->generation.load();
    const int request = latest_->detail.fetch_add(1) + 1;
    ++pending_;
    QMetaObject::invokeMethod(worker_, [w = worker_, generation, request, visibleScene, resolutionM] {
        w->warpDetail(generation, request, visibleScene, resolutionM);
    }, Qt::QueuedConnection);
}

void ImageryLoader::waitUntilIdle() {
    // The worker handles its queue in order, so once this no-op has run everything before it has, and every
    // answer is posted to this thread; deliver them.
    QMetaObject::invokeMethod(worker_, [] {}, Qt::BlockingQueuedConnection);
    QCoreApplication::sendPostedEvents(this);
}

} // namespace fp
