#pragma once

#include "raster/TileFetcher.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace fp {

// fetchTiles off the GUI thread: moved to a QThread, run() fetches and reports through queued signals. Cancel by
// setting the shared flag from any thread: the fetch stops before the next tile and writes nothing.
class TileFetchWorker : public QObject {
    Q_OBJECT
public:
    TileFetchWorker(TileRequest request, std::shared_ptr<std::atomic<bool>> cancel);

public slots:
    void run();

signals:
    void progress(int done, int total);
    // ok: the file at the request's outPath is whole; cancelled: stopped on request, nothing written.
    void finished(bool ok, bool cancelled, const QString& error, int tiles, int fromCache);

private:
    TileRequest request_;
    std::shared_ptr<std::atomic<bool>> cancel_;
};

} // namespace fp
