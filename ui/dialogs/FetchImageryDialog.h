#pragma once

#include "raster/TileFetcher.h"

#include <QDialog>
#include <QPointer>

#include <atomic>
#include <functional>
#include <memory>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QThread;

namespace fp {

struct Mission;

// Mission > Fetch imagery: fetch-tiles without the command line. The operator gives the tile server's URL
// template ({z}/{x}/{y}, {-y} for TMS), the zoom, the box (the mission's workspace box to start with, as
// "lat, lon" corners) and the output GeoTIFF; the dialog counts the tiles before anything is fetched and refuses
// more than the command line does, fetches in a worker thread with progress and Cancel (a cancelled fetch writes
// no file), shows where tiles are cached, and on success hands the file to useImagery (the window's Set imagery)
// and closes. A failure is shown in the dialog and leaves the mission as it was. The URL template and zoom are
// remembered (QSettings, fetchImagery/).
class FetchImageryDialog : public QDialog {
    Q_OBJECT
public:
    FetchImageryDialog(const Mission& mission, const QString& folder, std::function<bool(const QString&)> useImagery,
                       QWidget* parent = nullptr);
    ~FetchImageryDialog() override;

    // The request the fields describe (the box as typed; check estimate() for whether it can be fetched).
    TileRequest request() const;
    bool running() const { return thread_ != nullptr; }
    QString statusText() const;
    QString estimateText() const;
    QLineEdit* urlField() const { return url_; }
    QSpinBox* zoomField() const { return zoom_; }
    QLineEdit* southWestField() const { return sw_; }
    QLineEdit* northEastField() const { return ne_; }
    QLineEdit* outputField() const { return out_; }
    QPushButton* fetchButton() const { return fetch_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }

public slots:
    void start();
    void cancelFetch();
    void reject() override;  // while fetching: cancel, and close when the worker has stopped

signals:
    void progressed(int done, int total);
    // The fetch ended: ok (the imagery was set), cancelled, or failed with error.
    void fetchEnded(bool ok, bool cancelled, const QString& error);

private:
    void updateEstimate();
    void setRunning(bool running);
    void onFinished(bool ok, bool cancelled, const QString& error, int tiles, int fromCache);
    void showStatus(const QString& text, bool isError);
    bool readBox(GeoPoint& sw, GeoPoint& ne, QString* why) const;
    QString defaultOutput() const;

    std::function<bool(const QString&)> useImagery_;
    QString folder_, missionName_;
    QLineEdit *url_, *sw_, *ne_, *out_;
    QSpinBox* zoom_;
    QLabel *estimate_, *cache_, *status_;
    QProgressBar* progress_;
    QPushButton *fetch_, *cancel_, *close_, *browse_;
    QPointer<QThread> thread_;
    std::shared_ptr<std::atomic<bool>> cancelFlag_;
    bool outputEdited_ = false;
    bool closeWhenStopped_ = false;
};

} // namespace fp
