#include "dialogs/FetchImageryDialog.h"

#include "imagery/TileFetchWorker.h"

#include "geo/CoordinateText.h"
#include "mission/Mission.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <cmath>

namespace fp {

namespace {
const char* kUrlKey = "fetchImagery/urlTemplate";
const char* kZoomKey = "fetchImagery/zoom";
QString sentence(const std::string& s) {
    QString t = QString::fromStdString(s);
    if (!t.isEmpty()) t[0] = t[0].toUpper();
    return t;
}
QString tilesText(int n) { return n == 1 ? FetchImageryDialog::tr("1 tile") : FetchImageryDialog::tr("%1 tiles").arg(n); }
} // namespace

FetchImageryDialog::FetchImageryDialog(const Mission& mission, const QString& folder, std::function<bool(const QString&)> useImagery,
                                       QWidget* parent)
    : QDialog(parent), useImagery_(std::move(useImagery)), folder_(folder), missionName_(QString::fromStdString(mission.name)) {
    setObjectName("FetchImagery");
    setWindowTitle(tr("Fetch imagery"));
    auto* form = new QFormLayout;
    QSettings settings;

    url_ = new QLineEdit(settings.value(kUrlKey).toString());
    url_->setObjectName("fetchUrl");
    url_->setPlaceholderText("https://tiles.example.com/{z}/{x}/{y}.jpg");
    url_->setToolTip(tr("Your tile server's address, with {z} where the zoom goes, {x} the column and {y} the row "
                        "({-y} when the server numbers rows from the south, TMS). file:// reads tiles from a folder. "
                        "You are responsible for honouring the server's licence."));
    form->addRow(tr("Tile server URL"), url_);

    zoom_ = new QSpinBox;
    zoom_->setObjectName("fetchZoom");
    zoom_->setRange(0, 23);
    zoom_->setValue(settings.value(kZoomKey, 18).toInt());
    zoom_->setToolTip(tr("How detailed the tiles are: each level up halves the pixel size and needs four times the "
                         "tiles (zoom 18 is about 0.6 m a pixel at the equator, 19 about 0.3 m)"));
    form->addRow(tr("Zoom level"), zoom_);

    sw_ = new QLineEdit;
    ne_ = new QLineEdit;
    sw_->setObjectName("fetchSouthWest");
    ne_->setObjectName("fetchNorthEast");
    if (!(isUnsetPlace(mission.workspaceSw) && isUnsetPlace(mission.workspaceNe))) {
        sw_->setText(QString::fromStdString(formatLatLon(mission.workspaceSw)));
        ne_->setText(QString::fromStdString(formatLatLon(mission.workspaceNe)));
    }
    sw_->setPlaceholderText("12.233194, 109.114557");
    ne_->setPlaceholderText("12.233650, 109.115230");
    sw_->setToolTip(tr("The south-west corner of the area to fetch: latitude, longitude (the mission's workspace box to start with)"));
    ne_->setToolTip(tr("The north-east corner of the area to fetch: latitude, longitude (the mission's workspace box to start with)"));
    form->addRow(tr("South-west corner"), sw_);
    form->addRow(tr("North-east corner"), ne_);

    estimate_ = new QLabel;
    estimate_->setObjectName("fetchEstimate");
    estimate_->setWordWrap(true);
    estimate_->setToolTip(tr("The tiles the box needs at this zoom, counted before anything is fetched; more than %1 are refused, as on the command line")
                              .arg(TileRequest{}.maxTiles));
    form->addRow(tr("Tiles"), estimate_);

    out_ = new QLineEdit;
    out_->setObjectName("fetchOutput");
    out_->setText(defaultOutput());
    out_->setToolTip(tr("The GeoTIFF the tiles are put together into (Web Mercator); it becomes the mission's imagery"));
    browse_ = new QPushButton(tr("Browse..."));
    browse_->setToolTip(tr("Choose where the GeoTIFF is written"));
    auto* outRow = new QHBoxLayout;
    outRow->addWidget(out_, 1);
    outRow->addWidget(browse_);
    form->addRow(tr("Output file"), outRow);

    cache_ = new QLabel(QDir::toNativeSeparators(QString::fromStdString(defaultTileCacheDir())));
    cache_->setObjectName("fetchCache");
    cache_->setWordWrap(true);
    cache_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    cache_->setToolTip(tr("Every tile fetched is kept here, so fetching the same area again needs no network"));
    form->addRow(tr("Tile cache"), cache_);

    progress_ = new QProgressBar;
    progress_->setObjectName("fetchProgress");
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("%v of %m tiles"));
    progress_->setToolTip(tr("Tiles fetched so far"));
    progress_->setVisible(false);  // shown from the first fetch on
    status_ = new QLabel;
    status_->setObjectName("fetchStatus");
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    fetch_ = new QPushButton(tr("Fetch"));
    fetch_->setObjectName("fetchStart");
    fetch_->setDefault(true);
    fetch_->setToolTip(tr("Fetch the tiles and make them the mission's imagery"));
    cancel_ = new QPushButton(tr("Cancel fetch"));
    cancel_->setObjectName("fetchCancel");
    cancel_->setToolTip(tr("Stop before the next tile; nothing is written and the mission keeps its imagery"));
    close_ = new QPushButton(tr("Close"));
    close_->setObjectName("fetchClose");
    close_->setToolTip(tr("Close without fetching"));
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(fetch_);
    buttons->addWidget(cancel_);
    buttons->addWidget(close_);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addLayout(buttons);
    resize(620, sizeHint().height());

    connect(url_, &QLineEdit::textChanged, this, &FetchImageryDialog::updateEstimate);
    connect(sw_, &QLineEdit::textChanged, this, &FetchImageryDialog::updateEstimate);
    connect(ne_, &QLineEdit::textChanged, this, &FetchImageryDialog::updateEstimate);
    connect(zoom_, &QSpinBox::valueChanged, this, [this] {
        if (!outputEdited_) out_->setText(defaultOutput());
        updateEstimate();
    });
    connect(out_, &QLineEdit::textEdited, this, [this] { outputEdited_ = true; });
    connect(out_, &QLineEdit::textChanged, this, &FetchImageryDialog::updateEstimate);
    connect(browse_, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Imagery file"), out_->text(), tr("GeoTIFF (*.tif *.tiff)"));
        if (p.isEmpty()) return;
        out_->setText(p.endsWith(".tif", Qt::CaseInsensitive) || p.endsWith(".tiff", Qt::CaseInsensitive) ? p : p + ".tif");
        outputEdited_ = true;
    });
    connect(fetch_, &QPushButton::clicked, this, &FetchImageryDialog::start);
    connect(cancel_, &QPushButton::clicked, this, &FetchImageryDialog::cancelFetch);
    connect(close_, &QPushButton::clicked, this, &FetchImageryDialog::reject);
    setRunning(false);
}

FetchImageryDialog::~FetchImageryDialog() {
    if (thread_) {
        cancelFlag_->store(true);
        thread_->quit();
        thread_->wait();
    }
}

QString FetchImageryDialog::defaultOutput() const {
    QString base = missionName_.isEmpty() || missionName_ == "untitled" ? QString("imagery") : missionName_;
    base.replace(QRegularExpression("[^A-Za-z0-9_.-]+"), "-");
    return QDir(folder_.isEmpty() ? QDir::currentPath() : folder_).filePath(QString("%1-z%2.tif").arg(base).arg(zoom_->value()));
}

bool FetchImageryDialog::readBox(GeoPoint& sw, GeoPoint& ne, QString* why) const {
    std::string reason;
    if (!parseLatLon(sw_->text().toStdString(), sw, &reason)) {
        *why = tr("South-west corner: %1").arg(sw_->text().trimmed().isEmpty() ? tr("type the box's corner as latitude, longitude")
                                                                               : QString::fromStdString(reason));
        return false;
    }
    if (!parseLatLon(ne_->text().toStdString(), ne, &reason)) {
        *why = tr("North-east corner: %1").arg(ne_->text().trimmed().isEmpty() ? tr("type the box's corner as latitude, longitude")
                                                                               : QString::fromStdString(reason));
        return false;
    }
    return true;
}

TileRequest FetchImageryDialog::request() const {
    TileRequest r;
    r.urlTemplate = url_->text().trimmed().toStdString();
    r.zoom = zoom_->value();
    QString why;
    readBox(r.sw, r.ne, &why);
    r.outPath = out_->text().trimmed().toStdString();
    return r;
}

QString FetchImageryDialog::statusText() const { return status_->text(); }
QString FetchImageryDialog::estimateText() const { return estimate_->text(); }

void FetchImageryDialog::updateEstimate() {
    if (running()) return;
    QString why;
    GeoPoint sw, ne;
    QString text;
    bool ok = false;
    if (url_->text().trimmed().isEmpty()) {
        text = tr("Type the tile server's URL template, with {z}, {x} and {y}.");
    } else if (!readBox(sw, ne, &why)) {
        text = why;
    } else {
        const TileEstimate e = estimateTiles(request());
        if (!e.error.empty()) {
            text = sentence(e.error);
        } else {
            const double metresPerPixel = 156543.034 * std::cos((sw.latDeg + ne.latDeg) / 2 * M_PI / 180.0) / double(1 << zoom_->value());
            text = tr("%1, a %2 x %3 pixel image, about %4 m a pixel")
                       .arg(tilesText(e.tiles))
                       .arg(e.widthPx)
                       .arg(e.heightPx)
                       .arg(metresPerPixel, 0, 'f', metresPerPixel < 1 ? 2 : 1);
            ok = true;
        }
    }
    if (ok && out_->text().trimmed().isEmpty()) {
        text += tr("; choose the output file");
        ok = false;
    }
    estimate_->setText(text);
    estimate_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00000"));
    fetch_->setEnabled(ok);
    fetch_->setToolTip(ok ? tr("Fetch the tiles and make them the mission's imagery") : text);
}

void FetchImageryDialog::setRunning(bool running) {
    for (QWidget* w : std::initializer_list<QWidget*>{url_, zoom_, sw_, ne_, out_, browse_, close_}) w->setEnabled(!running);
    cancel_->setEnabled(running);
    fetch_->setEnabled(!running);
    if (!running) updateEstimate();
}

void FetchImageryDialog::showStatus(const QString& text, bool isError) {
    status_->setText(text);
    status_->setStyleSheet(isError ? QStringLiteral("color: #b00000") : QString());
}

void FetchImageryDialog::start() {
    if (running()) return;
    GeoPoint sw, ne;
    QString why;
    if (!readBox(sw, ne, &why)) {
        showStatus(why, true);
        return;
    }
    const TileRequest req = request();
    const TileEstimate e = estimateTiles(req);
    if (!e.error.empty() || req.outPath.empty()) {
        showStatus(e.error.empty() ? tr("Choose the output file.") : sentence(e.error), true);
        return;
    }
    QSettings settings;
    settings.setValue(kUrlKey, url_->text().trimmed());
    settings.setValue(kZoomKey, zoom_->value());
    progress_->setRange(0, e.tiles);
    progress_->setValue(0);
    progress_->setVisible(true);
    showStatus(tr("Fetching %1...").arg(tilesText(e.tiles)), false);
    cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
    auto* thread = new QThread(this);
    auto* worker = new TileFetchWorker(req, cancelFlag_);
    worker->moveToThread(thread);
    connect(thread, &QThread::started, worker, &TileFetchWorker::run);
    connect(worker, &TileFetchWorker::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
        emit progressed(done, total);
    });
    connect(worker, &TileFetchWorker::finished, this, &FetchImageryDialog::onFinished);
    connect(thread, &QThread::finished, worker, &QObject::deleteLater);
    thread_ = thread;
    setRunning(true);
    thread->start();
}

void FetchImageryDialog::cancelFetch() {
    if (!running()) return;
    cancelFlag_->store(true);
    cancel_->setEnabled(false);
    showStatus(tr("Cancelling after the tile being fetched..."), false);
}

void FetchImageryDialog::reject() {
    if (running()) {
        closeWhenStopped_ = true;
        cancelFetch();
        return;
    }
    QDialog::reject();
}

void FetchImageryDialog::onFinished(bool ok, bool cancelled, const QString& error, int tiles, int fromCache) {
    if (thread_) {
        thread_->quit();  // the worker has returned from run(); its thread's loop ends now
        thread_->wait();
        thread_->deleteLater();
        thread_ = nullptr;
    }
    setRunning(false);
    if (cancelled) {
        showStatus(tr("Cancelled after %1; nothing was written and the mission keeps its imagery. "
                      "The tiles fetched are cached.").arg(tilesText(tiles)), false);
        emit fetchEnded(false, true, error);
        if (closeWhenStopped_) QDialog::reject();
        return;
    }
    if (!ok) {
        showStatus(tr("Not fetched: %1. The mission keeps its imagery.").arg(error), true);
        emit fetchEnded(false, false, error);
        if (closeWhenStopped_) QDialog::reject();
        return;
    }
    const QString path = out_->text().trimmed();
    showStatus(tr("Fetched %1 (%2 from the cache) into %3.").arg(tilesText(tiles)).arg(fromCache).arg(QFileInfo(path).fileName()), false);
    if (!useImagery_ || !useImagery_(path)) {
        const QString why = tr("%1 was written but cannot be used as the imagery").arg(path);
        showStatus(why, true);
        emit fetchEnded(false, false, why);
        return;
    }
    emit fetchEnded(true, false, QString());
    accept();
}

} // namespace fp
