// Mission > Fetch imagery on the real dialog, offscreen, with file:// tiles written by the test (and, for Cancel,
// served over http from 127.0.0.1 with one tile held back): the imagery is set
// and shown, the progress reaches the total, Cancel stops early and writes nothing, a bad template, a missing tile
// and too many tiles are refused with their message and leave the mission as it was, the URL and zoom are
// remembered.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "dialogs/FetchImageryDialog.h"
#include "window/MainWindow.h"
#include "map/MapView.h"
#include "document/MissionDocument.h"

#include "geo/CoordinateText.h"

#include <QAction>
#include <QBuffer>
#include <QImage>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

using namespace fp;

namespace {
QString small() { return sourcePath("tests/fixtures/small.mission.json"); }
int tileX(double lon, int z) { return int(std::floor((lon + 180.0) / 360.0 * double(1 << z))); }
int tileY(double lat, int z) {
    const double r = lat * M_PI / 180.0;
    return int(std::floor((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * double(1 << z)));
}
QByteArray pngTile(int shade) {
    QImage img(256, 256, QImage::Format_RGB32);
    img.fill(QColor(60, shade, 40));
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return bytes;
}
// Writes every tile of the box at zoom z under root/{z}/{x}/{y}.png; returns the count, and in *offsetPath the
// path under root ("/z/x/y.png") of the tile at (column, row) offset `at` from the north-west one.
int writeTiles(const QString& root, const GeoPoint& sw, const GeoPoint& ne, int z, QPoint at = {-1, -1}, QString* offsetPath = nullptr) {
    int n = 0;
    for (int x = tileX(sw.lonDeg, z); x <= tileX(ne.lonDeg, z); ++x)
        for (int y = tileY(ne.latDeg, z); y <= tileY(sw.latDeg, z); ++y) {
            QDir().mkpath(QString("%1/%2/%3").arg(root).arg(z).arg(x));
            const QString path = QString("%1/%2/%3/%4.png").arg(root).arg(z).arg(x).arg(y);
            ++n;
            if (offsetPath && x - tileX(sw.lonDeg, z) == at.x() && y - tileY(ne.latDeg, z) == at.y())
                *offsetPath = path.mid(root.size());
            QFile f(path);
            if (!f.open(QIODevice::WriteOnly) || f.write(pngTile(100 + n)) <= 0) return -1;
        }
    return n;
}

// A tile server on 127.0.0.1 (a port the system picks) serving root's files, one request at a time on its own
// thread; the tile `held` is answered only once release() is called (a tile still on its way, so Cancel comes
// while the fetch is running). A local file cannot stand in: fetch-tiles reads only plain files (issue 31), and
// a plain file is read at once.
class HoldingTileServer {
public:
    HoldingTileServer(const QString& root, const QString& held) : root_(root), held_(held) {
        listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t len = sizeof addr;
        if (listener_ < 0 || ::bind(listener_, reinterpret_cast<sockaddr*>(&addr), len) != 0 || ::listen(listener_, 8) != 0 ||
            ::getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &len) != 0)
            return;
        port_ = ntohs(addr.sin_port);
        thread_ = std::thread([this] { serve(); });
    }
    ~HoldingTileServer() {
        release();
        stopping_ = true;
        ::shutdown(listener_, SHUT_RDWR);  // wakes accept()
        if (thread_.joinable()) thread_.join();
        ::close(listener_);
    }
    int port() const { return port_; }
    int requests() const { return requests_; }
    bool holding() const { return holding_; }  // the held tile has been asked for and not yet answered
    void release() {
        std::lock_guard<std::mutex> lock(m_);
        released_ = true;
        cv_.notify_all();
    }

private:
    void serve() {
        while (!stopping_) {
            const int c = ::accept(listener_, nullptr, nullptr);
            if (c < 0) return;
            std::string request;
            char buf[1024];
            while (request.find("\r\n\r\n") == std::string::npos) {
                const ssize_t n = ::recv(c, buf, sizeof buf, 0);
                if (n <= 0) break;
                request.append(buf, size_t(n));
            }
            ++requests_;
            const size_t a = request.find(' '), b = a == std::string::npos ? a : request.find(' ', a + 1);
            const QString path = b == std::string::npos ? QString() : QString::fromStdString(request.substr(a + 1, b - a - 1));
            if (path == held_) {
                holding_ = true;
                std::unique_lock<std::mutex> lock(m_);
                cv_.wait(lock, [this] { return released_; });
                holding_ = false;
            }
            QFile f(root_ + path);
            const QByteArray body = !path.contains("..") && f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
            const QByteArray head = (body.isEmpty() ? QByteArray("HTTP/1.1 404 Not Found\r\n") : QByteArray("HTTP/1.1 200 OK\r\n")) +
                                    "Content-Type: image/png\r\nConnection: close\r\nContent-Length: " + QByteArray::number(body.size()) + "\r\n\r\n";
            const QByteArray answer = head + body;
            for (qsizetype sent = 0; sent < answer.size();) {
                const ssize_t n = ::send(c, answer.constData() + sent, size_t(answer.size() - sent), MSG_NOSIGNAL);
                if (n <= 0) break;
                sent += n;
            }
            ::close(c);
        }
    }
    QString root_, held_;
    int listener_ = -1, port_ = 0;
    std::atomic<int> requests_{0};
    std::atomic<bool> holding_{false}, stopping_{false};
    std::mutex m_;
    std::condition_variable cv_;
    bool released_ = false;
    std::thread thread_;
};
QAction* fetchAction(MainWindow& w) { return w.findChild<QAction*>("fetchImagery"); }
} // namespace

class TestFetchImagery : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString at(const QString& rel) const { return dir_.filePath(rel); }
    FetchImageryDialog* openDialog(MainWindow& w) {
        QAction* a = fetchAction(w);
        if (!a) return nullptr;
        a->trigger();
        return w.findChild<FetchImageryDialog*>();
    }
    GeoPoint sw_, ne_;

private slots:
    void initTestCase() {
        isolateAppSettings("tst_gui_fetch_imagery");
        QVERIFY(dir_.isValid());
        qputenv("XDG_CACHE_HOME", at("cache").toLocal8Bit());  // the tile cache, private to this run
        qputenv("no_proxy", "127.0.0.1");  // Cancel's tile server: a proxy in the environment must not take it
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        sw_ = w.document()->mission().workspaceSw;
        ne_ = w.document()->mission().workspaceNe;
    }

    void fetchedTilesBecomeTheMissionsImagery() {
        const int z = 20;
        const int tiles = writeTiles(at("xyz"), sw_, ne_, z);
        QVERIFY(tiles >= 4);
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        w.map()->waitForImagery();
        QVERIFY(!w.map()->hasImagery());
        QVERIFY(fetchAction(w));
        QVERIFY(fetchAction(w)->toolTip().contains("tile server"));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        QVERIFY(QTest::qWaitForWindowExposed(d));
        // The box starts as the mission's workspace box; the cache folder is shown.
        QCOMPARE(d->southWestField()->text(), QString::fromStdString(formatLatLon(sw_)));
        QCOMPARE(d->northEastField()->text(), QString::fromStdString(formatLatLon(ne_)));
        QCOMPARE(d->findChild<QLabel*>("fetchCache")->text(), QString::fromStdString(defaultTileCacheDir()));
        QVERIFY(d->findChild<QLabel*>("fetchCache")->text().startsWith(at("cache")));
        d->urlField()->setText("file://" + at("xyz") + "/{z}/{x}/{y}.png");
        d->zoomField()->setValue(z);
        const QString out = at("fetched.tif");
        d->outputField()->setText(out);
        // The count before anything is fetched.
        QVERIFY2(d->estimateText().startsWith(QString("%1 tiles").arg(tiles)), qPrintable(d->estimateText()));
        QVERIFY(d->fetchButton()->isEnabled());
        QSignalSpy progress(d, &FetchImageryDialog::progressed);
        QSignalSpy ended(d, &FetchImageryDialog::fetchEnded);
        QTest::mouseClick(d->fetchButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 60000);
        QVERIFY2(ended.at(0).at(0).toBool(), qPrintable(ended.at(0).at(2).toString()));
        // Progress from 0 to the total, one step a tile.
        QCOMPARE(progress.count(), tiles + 1);
        QCOMPARE(progress.first().at(0).toInt(), 0);
        QCOMPARE(progress.last().at(0).toInt(), tiles);
        QCOMPARE(progress.last().at(1).toInt(), tiles);
        // The mission's imagery, shown on the map at once, one undo step; the dialog closed.
        QCOMPARE(QString::fromStdString(w.document()->mission().imageryFile), QFileInfo(out).absoluteFilePath());
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QVERIFY(w.map()->imageryMessage().isEmpty());
        QVERIFY(w.document()->isModified());
        QTRY_VERIFY(d.isNull());
        w.document()->undoStack()->undo();
        QVERIFY(w.document()->mission().imageryFile.empty());
        // The URL template and zoom are remembered for the next time.
        QPointer<FetchImageryDialog> again = openDialog(w);
        QVERIFY(again);
        QCOMPARE(again->urlField()->text(), "file://" + at("xyz") + "/{z}/{x}/{y}.png");
        QCOMPARE(again->zoomField()->value(), z);
        again->reject();
        QTRY_VERIFY(again.isNull());
    }

    void aMissionWithNoBoxTakesTheFetchedArea() {
        const int z = 20;
        QVERIFY(writeTiles(at("nobox"), sw_, ne_, z) >= 4);
        MainWindow w;
        QVERIFY(showWindow(w));  // a new, empty mission: no box yet
        QVERIFY(isUnsetPlace(w.document()->mission().workspaceSw));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        QVERIFY(d->southWestField()->text().isEmpty());
        d->southWestField()->setText(QString::fromStdString(formatLatLon(sw_)));
        d->northEastField()->setText(QString::fromStdString(formatLatLon(ne_)));
        d->urlField()->setText("file://" + at("nobox") + "/{z}/{x}/{y}.png");
        d->zoomField()->setValue(z);
        d->outputField()->setText(at("nobox.tif"));
        QSignalSpy ended(d, &FetchImageryDialog::fetchEnded);
        QTest::mouseClick(d->fetchButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 60000);
        QVERIFY2(ended.at(0).at(0).toBool(), qPrintable(ended.at(0).at(2).toString()));
        // The box is the fetched image's extent (whole tiles: it holds the corners typed), the imagery shown.
        const Mission& m = w.document()->mission();
        w.map()->waitForImagery();
        QVERIFY(w.map()->hasImagery());
        QVERIFY(!isUnsetPlace(m.workspaceSw) && !isUnsetPlace(m.workspaceNe));
        QVERIFY2(m.workspaceSw.latDeg <= sw_.latDeg + 1e-9 && m.workspaceSw.lonDeg <= sw_.lonDeg + 1e-9 &&
                     m.workspaceNe.latDeg >= ne_.latDeg - 1e-9 && m.workspaceNe.lonDeg >= ne_.lonDeg - 1e-9,
                 qPrintable(QString::fromStdString(formatLatLon(m.workspaceSw) + " / " + formatLatLon(m.workspaceNe))));
        // Tiles at zoom 20 are about 38 m: the box is at most a tile wider each way than the corners asked for.
        QVERIFY(ne_.latDeg - sw_.latDeg + 2 * 0.00035 > m.workspaceNe.latDeg - m.workspaceSw.latDeg);
        // One undo step takes both back.
        w.document()->undoStack()->undo();
        QVERIFY(w.document()->mission().imageryFile.empty());
        QVERIFY(isUnsetPlace(w.document()->mission().workspaceSw));
    }

    void cancelStopsEarlyAndWritesNothing() {
        const int z = 20;
        QString held;
        // The second tile of the first row is still "on its way": the worker waits on it until the test sends it.
        const int tiles = writeTiles(at("slow"), sw_, ne_, z, QPoint(1, 0), &held);
        QVERIFY(tiles >= 4);
        QVERIFY(!held.isEmpty());
        HoldingTileServer server(at("slow"), held);
        QVERIFY(server.port() > 0);
        auto feed = [&] { server.release(); };
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        d->urlField()->setText(QString("http://127.0.0.1:%1/{z}/{x}/{y}.png").arg(server.port()));
        d->zoomField()->setValue(z);
        const QString out = at("cancelled.tif");
        d->outputField()->setText(out);
        QVERIFY(!d->cancelButton()->isEnabled());
        QSignalSpy progress(d, &FetchImageryDialog::progressed);
        QSignalSpy ended(d, &FetchImageryDialog::fetchEnded);
        QTest::mouseClick(d->fetchButton(), Qt::LeftButton);
        // Running: the fields are locked, Cancel is offered, and the GUI thread is free (the progress arrives).
        QVERIFY(d->running());
        QVERIFY(!d->urlField()->isEnabled());
        QVERIFY(d->cancelButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty() && progress.last().at(0).toInt() == 1, 60000);
        QTRY_VERIFY_WITH_TIMEOUT(server.holding(), 60000);  // the worker is waiting on the held tile
        QVERIFY(d->progressBar()->isVisible());
        QCOMPARE(d->progressBar()->value(), 1);
        QCOMPARE(d->progressBar()->maximum(), tiles);
        QTest::mouseClick(d->cancelButton(), Qt::LeftButton);
        feed();
        QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 60000);
        QVERIFY(!ended.at(0).at(0).toBool());
        QVERIFY(ended.at(0).at(1).toBool());  // cancelled
        QVERIFY(progress.last().at(0).toInt() < tiles);
        QVERIFY(!QFileInfo::exists(out));
        QVERIFY(!QFileInfo::exists(out + ".part.tif"));
        QVERIFY(QDir(dir_.path()).entryList({"cancelled*"}).isEmpty());
        QVERIFY(w.document()->mission().imageryFile.empty());
        QVERIFY(!w.document()->isModified());
        QVERIFY(d);  // the dialog stays, saying so, ready to fetch again
        QVERIFY2(d->statusText().startsWith("Cancelled"), qPrintable(d->statusText()));
        QVERIFY(!d->running());
        QVERIFY(d->urlField()->isEnabled());
        QVERIFY(d->fetchButton()->isEnabled());
        d->reject();
    }

    void badRequestsAreRefusedAndTheMissionKept() {
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        const QString out = at("bad.tif");
        d->outputField()->setText(out);
        d->zoomField()->setValue(20);
        // A template without {x}: refused before anything is fetched, with what is missing.
        d->urlField()->setText("file://" + at("xyz") + "/{z}/{y}.png");
        QVERIFY2(d->estimateText().contains("{x} is missing"), qPrintable(d->estimateText()));
        QVERIFY(!d->fetchButton()->isEnabled());
        QVERIFY(d->fetchButton()->toolTip().contains("{x} is missing"));
        d->start();  // as if it were clicked anyway
        QVERIFY(!d->running());
        QVERIFY2(d->statusText().startsWith("The URL template needs the {z}, {x} and {y} placeholders"), qPrintable(d->statusText()));
        d->urlField()->setText("https://tiles.example.com/tile.png");
        QVERIFY2(d->estimateText().contains("{z} and {x} and {y} are missing"), qPrintable(d->estimateText()));
        // A box that does not read as a place.
        d->urlField()->setText("file://" + at("xyz") + "/{z}/{x}/{y}.png");
        d->southWestField()->setText("twelve, 109");
        QVERIFY2(d->estimateText().startsWith("South-west corner:"), qPrintable(d->estimateText()));
        QVERIFY(!d->fetchButton()->isEnabled());
        d->southWestField()->setText(QString::fromStdString(formatLatLon(sw_)));
        // Too many tiles (a box about 1 km across at zoom 23): counted and refused, as the command line refuses them.
        d->northEastField()->setText(QString::fromStdString(formatLatLon({sw_.latDeg + 0.01, sw_.lonDeg + 0.01})));
        d->zoomField()->setValue(23);
        QVERIFY2(d->estimateText().contains("more than 1024; lower the zoom"), qPrintable(d->estimateText()));
        QVERIFY(!d->fetchButton()->isEnabled());
        d->northEastField()->setText(QString::fromStdString(formatLatLon(ne_)));
        // A tile the server does not have (a 404): said plainly, nothing written, the mission as it was.
        d->zoomField()->setValue(20);
        d->urlField()->setText("file://" + at("empty-server") + "/{z}/{x}/{y}.png");
        QVERIFY(d->fetchButton()->isEnabled());
        QSignalSpy ended(d, &FetchImageryDialog::fetchEnded);
        QTest::mouseClick(d->fetchButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, 60000);
        QVERIFY(!ended.at(0).at(0).toBool());
        QVERIFY(!ended.at(0).at(1).toBool());
        QVERIFY2(d->statusText().contains("no such tile"), qPrintable(d->statusText()));
        QVERIFY(d->statusText().contains("The mission keeps its imagery"));
        QVERIFY(!QFileInfo::exists(out));
        QVERIFY(w.document()->mission().imageryFile.empty());
        QVERIFY(!w.document()->isModified());
        d->reject();
        QTRY_VERIFY(d.isNull());
    }

    void aMissionWithoutABoxAsksForOne() {
        MainWindow w;
        QVERIFY(showWindow(w));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        QVERIFY(d->southWestField()->text().isEmpty());
        d->urlField()->setText("https://tiles.example.com/{z}/{x}/{y}.jpg");
        QVERIFY2(d->estimateText().contains("type the box's corner"), qPrintable(d->estimateText()));
        QVERIFY(!d->fetchButton()->isEnabled());
        d->reject();
    }
};

QTEST_MAIN(TestFetchImagery)
#include "tst_gui_fetch_imagery.moc"
