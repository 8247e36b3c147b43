#pragma once

#include "geo/LocalFrame.h"

#include <QImage>
#include <QObject>
#include <QRectF>
#include <QString>
#include <QThread>

#include <atomic>
#include <memory>

namespace fp {

class GeoRaster;

// The latest request of each kind, shared by the loader (which writes it) and the worker (which skips a request
// that a later one has made needless: a pan that settles three times warps once).
struct ImageryRequests {
    std::atomic<int> generation{0};  // one per tile opened (or cleared) in one view frame
    std::atomic<int> detail{0};
};

// Opens the mission's tile and warps it into the view frame, on its own thread: GDAL's warp of a big tile takes
// long enough to freeze the window. It owns its GeoRaster (a GDAL dataset is used by one thread only).
class ImageryWarper : public QObject {
    Q_OBJECT
public:
    explicit ImageryWarper(std::shared_ptr<const ImageryRequests> latest);
    ~ImageryWarper() override;
    // The whole tile at its own resolution, at most 4096 px a side.
    void open(int generation, const QString& path, const LocalFrame& frame);
    // The visible part (scene metres: x east, y south) at resolutionM.
    void warpDetail(int generation, int request, const QRectF& visibleScene, double resolutionM);

signals:
    void opened(int generation, const QImage& overview, const QRectF& sceneRect, double overviewResM, double nativeResM,
                const QString& message);
    void failed(int generation, const QString& message);
    void detailWarped(int generation, int request, const QImage& image, const QRectF& sceneRect, double resolutionM);

private:
    std::shared_ptr<const ImageryRequests> latest_;
    std::unique_ptr<GeoRaster> raster_;
    LocalFrame frame_;
    int generation_ = -1;
    QRectF rasterRect_;
};

// The map's side of the imagery thread (the app's one pattern for background work, docs/architecture.md: a worker
// QObject moved to a QThread this object owns; requests go by queued calls, results come back by queued signals,
// and a result that a later request has made stale is dropped here).
class ImageryLoader : public QObject {
    Q_OBJECT
public:
    explicit ImageryLoader(QObject* parent = nullptr);
    ~ImageryLoader() override;

    // Opens path in frame; anything still coming from an earlier tile is dropped. An empty path only clears.
    void load(const QString& path, const LocalFrame& frame);
    void clear();
    void requestDetail(const QRectF& visibleScene, double resolutionM);
    // Blocks until the worker has done everything asked so far, then delivers its results (tests, the automation
    // probe): deterministic, no timeout.
    void waitUntilIdle();
    // Requests sent whose answer has not arrived.
    bool busy() const { return pending_ > 0; }

signals:
    void overviewReady(const QImage& overview, const QRectF& sceneRect, double overviewResM, double nativeResM,
                       const QString& message);
    void failed(const QString& message);
    void detailReady(const QImage& image, const QRectF& sceneRect, double resolutionM);

private:
    std::shared_ptr<ImageryRequests> latest_ = std::make_shared<ImageryRequests>();
    QThread thread_;
    ImageryWarper* worker_ = nullptr;
    int pending_ = 0;
};

} // namespace fp
