#include "imagery/TileFetchWorker.h"

#include <utility>

namespace fp {

TileFetchWorker::TileFetchWorker(TileRequest request, std::shared_ptr<std::atomic<bool>> cancel)
    : request_(std::move(request)), cancel_(std::move(cancel)) {}

void TileFetchWorker::run() {
    const TileResult r = fetchTiles(request_, [this](int done, int total) {
        emit progress(done, total);
        return !cancel_->load();
    });
    emit finished(r.ok, r.cancelled, QString::fromStdString(r.error), r.tiles, r.fromCache);
}

} // namespace fp
