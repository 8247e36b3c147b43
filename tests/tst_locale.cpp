// The core's files and number parsing under the comma-decimal locales operators use (issue 30, point 1). The
// desktop app runs with the user's locale (Qt calls setlocale(LC_ALL, "")): this test does the same for each
// locale and compares what the core writes and reads with the C locale's result, byte for byte.
#include "HandPath.h"

#include "export/WaypointsWriter.h"
#include "geo/CoordinateText.h"
#include "interop/WaypointsFile.h"
#include "io/TextFormat.h"

#include <QtTest>

#include <clocale>
#include <cstdlib>
#include <string>

using namespace fp;

namespace {

// What the core writes for the hand path, in whatever locale the process is in now.
std::string everythingWritten(const Workspace& ws, const FormationPath& path) {
    std::string all;
    for (auto frame : {AltitudeFrame::RelativeToHome, AltitudeFrame::Absolute, AltitudeFrame::AboveTerrain}) {
        WaypointsOptions opt;
        opt.frame = frame;
        opt.legSpeedsMps.assign(path.centroid.size() - 1, 1.75);
        for (size_t i = 0; i < path.drones.size(); ++i) all += waypointsText(ws, path, i, opt);
    }
    all += formatLatLon({12.233194, 109.114557});
    all += formatText("%.3f|%g|%e", 1.5, 0.25, 1234.5);
    all += decimalText(0.8);
    return all;
}

// Sets the whole process's locale as Qt does (both the C library and the C++ global locale stay as they are
// otherwise). False when this machine has no such locale.
bool useLocale(const char* name) { return std::setlocale(LC_ALL, name) != nullptr; }

} // namespace

class TestLocale : public QObject {
    Q_OBJECT
    std::shared_ptr<const Workspace> ws_;
    FormationPath path_;
    std::string inC_;

private slots:
    void initTestCase() {
        const HandPath hand;
        QVERIFY(hand.ok);
        ws_ = hand.workspace;
        path_ = hand.path;
        QVERIFY(useLocale("C"));
        inC_ = everythingWritten(*ws_, path_);
        QVERIFY(inC_.find("1.75") != std::string::npos);
    }
    void cleanup() { useLocale("C"); }

    void locales_data() {
        QTest::addColumn<QString>("name");
        for (const char* n : {"de_DE.UTF-8", "fr_FR.UTF-8", "vi_VN.UTF-8", "vi_VN"}) QTest::newRow(n) << QString(n);
    }

    // The same bytes in every locale; the numbers read back the same; a '.'-decimal text parses.
    void locales() {
        QFETCH(QString, name);
        if (!useLocale(name.toUtf8().constData())) {
            // CI generates these locales and sets FP_REQUIRE_LOCALES: there a missing locale is a failure.
            if (qEnvironmentVariableIsSet("FP_REQUIRE_LOCALES")) QFAIL(qPrintable(name + " is not installed (locale-gen)"));
            QSKIP(qPrintable(name + " is not installed on this machine (generate it with locale-gen to run this case)"));
        }
        // The C library really is comma-decimal now: what the test guards against.
        char probe[16];
        std::snprintf(probe, sizeof probe, "%.1f", 1.5);
        if (std::string(probe) == "1.5") QSKIP(qPrintable(name + " uses a '.' decimal point; nothing to test"));
        QCOMPARE(std::string(probe), std::string("1,5"));

        QCOMPARE(everythingWritten(*ws_, path_), inC_);

        double v = 0;
        QVERIFY(parseDecimal(std::string("12.233194"), v));
        QCOMPARE(v, 12.233194);
        QVERIFY(!parseDecimal(std::string("12,5"), v));  // a file's number is never read the user's way
        QVERIFY(parseDecimal(std::string(" -2e3 "), v));
        QCOMPARE(v, -2000.0);

        GeoPoint g;
        QVERIFY(parseLatLon("12.233194, 109.114557", g));
        QCOMPARE(g.latDeg, 12.233194);
        QCOMPARE(g.lonDeg, 109.114557);
        QCOMPARE(formatLatLon(g), std::string("12.23319400, 109.11455700"));

        // A .waypoints file written in C reads back to the same items in this locale.
        const std::string text = waypointsText(*ws_, path_, 0);
        const WaypointsRead r = readWaypointsText(text, "UAV1.waypoints");
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(formatWaypoints(r.items), text);
    }
};

QTEST_GUILESS_MAIN(TestLocale)
#include "tst_locale.moc"
