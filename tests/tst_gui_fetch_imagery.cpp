// Mission > Fetch imagery on the real dialog, offscreen, with file:// tiles written by the test: the imagery is set
// and shown, the progress reaches the total, Cancel stops early and writes nothing, a bad template, a missing tile
// and too many tiles are refused with their message and leave the mission as it was, the URL and zoom are
// remembered.
#include "TestPaths.h"
#include "GuiTestWindow.h"

#include "FetchImageryDialog.h"
#include "MainWindow.h"
#include "MapView.h"
#include "MissionDocument.h"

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

#include <sys/stat.h>

#include <cmath>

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
// Writes every tile of the box at zoom z under root/{z}/{x}/{y}.png; the tile at (column, row) offset `fifoAt`
// from the north-west one is a named pipe instead (a tile the server is still sending), when fifoAt.x() >= 0.
// Returns the count, and the pipe's path in fifo.
int writeTiles(const QString& root, const GeoPoint& sw, const GeoPoint& ne, int z, QPoint fifoAt = {-1, -1}, QString* fifo = nullptr) {
    int n = 0;
    for (int x = tileX(sw.lonDeg, z); x <= tileX(ne.lonDeg, z); ++x)
        for (int y = tileY(ne.latDeg, z); y <= tileY(sw.latDeg, z); ++y) {
            QDir().mkpath(QString("%1/%2/%3").arg(root).arg(z).arg(x));
            const QString path = QString("%1/%2/%3/%4.png").arg(root).arg(z).arg(x).arg(y);
            ++n;
            if (x - tileX(sw.lonDeg, z) == fifoAt.x() && y - tileY(ne.latDeg, z) == fifoAt.y()) {
                if (::mkfifo(path.toLocal8Bit().constData(), 0600) != 0) return -1;
                if (fifo) *fifo = path;
                continue;
            }
            QFile f(path);
            if (!f.open(QIODevice::WriteOnly) || f.write(pngTile(100 + n)) <= 0) return -1;
        }
    return n;
}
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
        QCoreApplication::setOrganizationName("FormationPlannerTest");
        QCoreApplication::setApplicationName("tst_gui_fetch_imagery");
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY(dir_.isValid());
        qputenv("XDG_CACHE_HOME", at("cache").toLocal8Bit());  // the tile cache, private to this run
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
        QString fifo;
        // The second tile of the first row is still "on its way": the worker waits on it until the test sends it.
        const int tiles = writeTiles(at("slow"), sw_, ne_, z, QPoint(1, 0), &fifo);
        QVERIFY(tiles >= 4);
        QVERIFY(!fifo.isEmpty());
        bool fed = false;
        auto feed = [&] {
            if (fed) return;
            fed = true;
            QFile f(fifo);  // opens once the worker is reading it
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Unbuffered));
            f.write(pngTile(200));
            f.close();
        };
        MainWindow w;
        QVERIFY(showWindow(w, small()));
        QPointer<FetchImageryDialog> d = openDialog(w);
        QVERIFY(d);
        d->urlField()->setText("file://" + at("slow") + "/{z}/{x}/{y}.png");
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
