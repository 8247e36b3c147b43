#include "Sanitizers.h"
#include "TestPaths.h"

#include "../app/cli/ExitCodes.h"

#include <QtTest>
#include <cmath>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QCryptographicHash>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <sys/resource.h>

namespace {
struct Run {
    int exitCode = -1;
    QString err;
};
Run cli(const QStringList& args, QString* out = nullptr) {
    QProcess p;
    p.start(QStringLiteral(FP_CLI), args);
    p.waitForFinished(-1);  // bounded by the run's iterations, not by a clock
    if (out) *out = QString::fromUtf8(p.readAllStandardOutput());
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardError())};
}
// The same, with the process's address space limited to addressSpaceBytes (thread stacks are 8 MB each).
Run cliWithAddressSpace(const QStringList& args, rlim_t addressSpaceBytes) {
    QProcess p;
    p.setChildProcessModifier([addressSpaceBytes] {
        rlimit lim{};
        lim.rlim_cur = lim.rlim_max = addressSpaceBytes;
        ::setrlimit(RLIMIT_AS, &lim);
    });
    p.start(QStringLiteral(FP_CLI), args);
    p.waitForFinished(-1);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardError())};
}
QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}
QString oneLine(QString s) { return s.simplified(); }
// The "--name" words of a text, without --help (every command takes it).
QSet<QString> optionNames(const QString& text) {
    QSet<QString> names;
    static const QRegularExpression option("--([a-z][a-z-]*)");
    for (auto it = option.globalMatch(text); it.hasNext();) names.insert(it.next().captured(1));
    names.remove("help");
    return names;
}
// Each command's synopsis in a usage text: the line that starts with `prefix` and the command, and the lines
// indented under it.
QMap<QString, QString> synopses(const QString& text, const QString& prefix) {
    QMap<QString, QString> out;
    QString current;
    for (const QString& line : text.split('\n')) {
        const QString t = line.trimmed();
        if (t.startsWith(prefix + " ")) {
            current = t.mid(prefix.size() + 1).section(' ', 0, 0);
            out[current] += t.mid(prefix.size() + 1 + current.size());
        } else if (!current.isEmpty() && line.startsWith("  ") && !t.isEmpty()) {
            out[current] += " " + t;
        } else {
            current.clear();
        }
    }
    return out;
}
QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}
} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void plansTheSampleMission() {
        QTemporaryDir out;
        const Run r = cli({"plan", "--start-utc", "12:00:00", sourcePath("maps/orchard.mission.json"), "--out", out.path(), "--seed", "3"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char* f : {"UAV1.waypoints", "UAV2.waypoints", "UAV3.waypoints", "report.json", "convergence.csv"})
            QVERIFY2(QFileInfo::exists(out.filePath(f)), f);
        const QJsonObject rep = readJson(out.filePath("report.json"));
        QCOMPARE(rep["status"].toString(), QString("ready_to_fly"));
        QCOMPARE(rep["seed"].toInt(), 3);
        for (const char* key : {"cost", "centroid_length_m", "min_clearance_m", "height_above_terrain_m", "evaluations",
                                "wall_time_s", "best_cost_per_iteration"})
            QVERIFY2(rep.contains(key), key);
        for (const char* term : {"range", "safe", "alt", "mission"}) QVERIFY(rep["cost"].toObject().contains(term));
        QCOMPARE(rep["best_cost_per_iteration"].toArray().size(), 101);
        QVERIFY(r.err.contains("iteration  100"));  // progress goes to stderr
        // Issue 32 item 12: each .plan's geofence is the box and the 20 circles ArduCopter's 304-byte fence store
        // holds, nearest the paths; the other 16 trees are said, in report.json and on stderr.
        const QJsonObject fence = rep["geofence"].toObject();
        QCOMPARE(fence["store_bytes"].toInt(), 304);
        QCOMPARE(fence["exclusion_circles"].toInt(), 20);
        QCOMPARE(fence["items"].toInt(), 24);
        QVERIFY(fence["bytes"].toInt() <= 304);
        QCOMPARE(fence["obstacles"].toInt(), 36);
        QCOMPARE(fence["left_out"].toInt(), 16);
        QVERIFY(fence["nearest_left_out_m"].toDouble() > 0);
        QVERIFY(fence["nearest_left_out"].toString().startsWith("tree"));
        QCOMPARE(fence["kml_obstacles"].toInt(), 36);
        QVERIFY2(r.err.contains("Geofence: 16 of 36 exclusion circles left out; the nearest is "), qPrintable(r.err));
        QVERIFY2(r.err.contains("holds the box and the 20 circles nearest the drones' paths"), qPrintable(r.err));
        QCOMPARE(fence["note"].toString().section('\n', 0, 0), r.err.section("Geofence: ", 1).prepend("Geofence: ").section('\n', 0, 0));
        for (const char* f : {"UAV1.plan", "UAV2.plan", "UAV3.plan"}) {
            const QJsonObject geo = readJson(out.filePath(f))["geoFence"].toObject();
            QCOMPARE(geo["polygons"].toArray().size(), 1);
            QCOMPARE(geo["circles"].toArray().size(), 20);
        }
        QFile csv(out.filePath("convergence.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 102);
    }

    void sameSeedSameFiles() {
        QTemporaryDir a, b;
        const Run first = cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/small.mission.json"), "--out", a.path(), "--seed", "9", "--quiet"});
        QCOMPARE(first.exitCode, 0);
        // Its 4 obstacles all fit the geofence: nothing left out, nothing said.
        const QJsonObject fence = readJson(a.filePath("report.json"))["geofence"].toObject();
        QCOMPARE(fence["exclusion_circles"].toInt(), 4);
        QCOMPARE(fence["left_out"].toInt(), 0);
        QVERIFY(!fence.contains("nearest_left_out_m"));
        QCOMPARE(fence["note"].toString(), QString());
        QVERIFY2(!first.err.contains("Geofence"), qPrintable(first.err));
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/small.mission.json"), "--out", b.path(), "--seed", "9", "--quiet", "--threads", "1"}).exitCode, 0);
        QFile fa(a.filePath("UAV2.waypoints")), fb(b.filePath("UAV2.waypoints"));
        QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
        QCOMPARE(fa.readAll(), fb.readAll());
    }

    void planesTheSharedSceneAsItIs() {
        REQUIRE_SHARED();
        QTemporaryDir out;
        const Run r = cli({"plan", "--start-utc", "12:00:00", sharedPath("scenes/orchard.json"), "--out", out.path(), "--quiet", "--iterations", "30"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(out.filePath("UAV1.waypoints")));
    }

    void wallExitsTwoAndWritesNoWaypoints() {
        QTemporaryDir out;
        // A stale file from an earlier plan must not survive beside an unsafe report.
        QFile stale(out.filePath("UAV1.waypoints"));
        QVERIFY(stale.open(QIODevice::WriteOnly));
        stale.write("QGC WPL 110\n");
        stale.close();
        const Run r = cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/wall.mission.json"), "--out", out.path(), "--quiet"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No safe path"), qPrintable(r.err));
        QVERIFY(r.err.contains("NO waypoint files"));
        QVERIFY(QDir(out.path()).entryList({"*.waypoints"}).isEmpty());
        QCOMPARE(readJson(out.filePath("report.json"))["safe"].toBool(), false);
    }

    void outOfBandExitsThreeAndWritesNoMissionWithoutTheOverride() {
        // 12 m buildings across the box: the only collision-free plan climbs over them, out of the 4-5 m band.
        QTemporaryDir out;
        QFile stale(out.filePath("UAV2.plan"));
        QVERIFY(stale.open(QIODevice::WriteOnly));
        stale.write("{}");
        stale.close();
        const Run r = cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/low-wall.mission.json"), "--out", out.path(), "--quiet"});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("Collision-free but NOT ready to fly"), qPrintable(r.err));
        QVERIFY2(r.err.contains("above the altitude band"), qPrintable(r.err));
        QVERIFY(!r.err.contains("Safe plan"));
        QVERIFY2(r.err.contains("--allow-out-of-band"), qPrintable(r.err));
        QVERIFY(QDir(out.path()).entryList({"*.waypoints", "*.plan", "*.kml"}).isEmpty());
        const QJsonObject rep = readJson(out.filePath("report.json"));
        QCOMPARE(rep["status"].toString(), QString("not_ready"));
        QCOMPARE(rep["safe"].toBool(), true);
        QCOMPARE(rep["ready_to_fly"].toBool(), false);
        const QJsonObject verdict = rep["verdict"].toObject();
        QCOMPARE(verdict["level"].toString(), QString("not_ready"));
        bool band = false;
        for (const auto& f : verdict["findings"].toArray()) {
            const QJsonObject o = f.toObject();
            if (o["kind"].toString() != "altitude_band") continue;
            band = true;
            QVERIFY(o.contains("drone") && o.contains("leg") && o["amount_m"].toDouble() > 0);
        }
        QVERIFY(band);

        // Asked for explicitly, the files are written, and the status still says the plan is not ready.
        const Run forced = cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/low-wall.mission.json"), "--out", out.path(), "--quiet", "--allow-out-of-band"});
        QCOMPARE(forced.exitCode, 3);
        QVERIFY(forced.err.contains("NOT ready to fly"));
        for (const char* f : {"UAV1.waypoints", "UAV2.waypoints", "UAV3.waypoints", "plan.kml"}) QVERIFY2(QFileInfo::exists(out.filePath(f)), f);
    }

    void theOverrideDoesNotWriteAnUnsafePlan() {
        QTemporaryDir out;
        const Run r = cli({"plan", "--start-utc", "12:00:00", sourcePath("tests/fixtures/wall.mission.json"), "--out", out.path(), "--quiet", "--allow-out-of-band"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(QDir(out.path()).entryList({"*.waypoints"}).isEmpty());
    }

    void malformedInputExitsNonZeroWithTheReason() {
        QDir bad(sourcePath("tests/fixtures/bad"));
        const QStringList files = bad.entryList({"*.json"});
        QVERIFY(files.size() >= 15);
        for (const QString& f : files) {
            QTemporaryDir out;
            const Run r = cli({"plan", "--start-utc", "12:00:00", bad.filePath(f), "--out", out.path(), "--quiet"});
            QVERIFY2(r.exitCode == 65, qPrintable(f + ": exit " + QString::number(r.exitCode) + " " + r.err));
            QVERIFY2(r.err.contains(f) && r.err.contains("error"), qPrintable(f + ": " + r.err));
            QVERIFY(QDir(out.path()).entryList({"*.waypoints"}).isEmpty());
        }
    }

    // Issue 31, point 5: nothing the planner accepts may give a file its own readers refuse. A 9.4 km box on the
    // steepest plane whose ground stays within -500 .. 9000 m (the fixture bad/ground_beyond_everest.json went to
    // 198 km, and its files to 195 km altitudes), planned in the relative and absolute frames: inspect reads every
    // file it wrote.
    void whatThePlannerAcceptsItsReadersRead() {
        QTemporaryDir dir;
        QFile f(sourcePath("tests/fixtures/bad/ground_beyond_everest.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject m = QJsonDocument::fromJson(f.readAll()).object();
        QJsonObject t = m["terrain"].toObject();
        t["base_m"] = -500.0;  // the lowest ground, at the south-west corner, where the formation takes off
        t["slope_east"] = 0.5;
        t["slope_north"] = 0.5;  // 9.5 km up over the box's 9.4 km each way
        t["hill_m"] = 0.0;
        m["terrain"] = t;
        m["site_elevation_amsl_m"] = 8999.0;  // so absolute altitudes are the highest a valid mission gives
        const QString path = dir.filePath("steep.mission.json");
        QFile w(path);
        QVERIFY(w.open(QIODevice::WriteOnly));
        w.write(QJsonDocument(m).toJson());
        w.close();
        const Run valid = cli({"validate", path});
        QVERIFY2(valid.exitCode == 0, qPrintable(valid.err));
        for (const char* frame : {"relative", "absolute"}) {
            const QString out = dir.filePath(frame);
            const Run plan = cli({"plan", path, "--out", out, "--quiet", "--start-utc", "12:00:00", "--allow-out-of-band", "--altitude-frame", frame});
            QVERIFY2(plan.exitCode == 0 || plan.exitCode == 3, qPrintable(plan.err));
            const QStringList files = QDir(out).entryList({"*.waypoints", "*.plan"});
            QCOMPARE(files.size(), 6);
            for (const QString& file : files) {
                const Run read = cli({"inspect", QDir(out).filePath(file)});
                QVERIFY2(read.exitCode == 0 && !read.err.contains("error"), qPrintable(file + ": " + read.err));
            }
        }
    }

    void compareWritesTheStudy() {
        QTemporaryDir out;
        const Run r = cli({"compare", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--runs", "3",
                           "--algorithms", "gepso,pso,theta-pso,tlbo", "--particles", "12", "--iterations", "10", "--quiet"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char* f : {"curves.csv", "summary.csv", "summary.md", "convergence.svg", "convergence.png",
                              "convergence-by-evaluations.svg", "convergence-by-evaluations.png"})
            QVERIFY2(QFileInfo(out.filePath(f)).size() > 100, f);
        // Both charts are rendered (on two threads): full width, and drawn on, not a blank page.
        for (const char* f : {"convergence.png", "convergence-by-evaluations.png"}) {
            const QImage png(out.filePath(f));
            QCOMPARE(png.width(), 1350);
            int inked = 0;
            for (int y = 0; y < png.height(); y += 4)
                for (int x = 0; x < png.width(); x += 4) inked += png.pixel(x, y) != qRgb(255, 255, 255);
            QVERIFY2(inked > 500, qPrintable(QString(f) + ": " + QString::number(inked) + " drawn pixels in the sample"));
        }
        QVERIFY2(QDir(out.path()).entryList({".*"}, QDir::Files | QDir::Hidden).isEmpty(), "a temporary file was left");
        // Two studies with the same seeds: the same summary apart from its wall-time column.
        QTemporaryDir again;
        QCOMPARE(cli({"compare", sourcePath("tests/fixtures/small.mission.json"), "--out", again.path(), "--runs", "3",
                      "--algorithms", "gepso,pso,theta-pso,tlbo", "--particles", "12", "--iterations", "10", "--quiet", "--threads", "1"})
                     .exitCode,
                 0);
        auto strip = [](const QString& path) {
            QFile f(path);
            f.open(QIODevice::ReadOnly);
            QStringList rows;
            for (const QByteArray& line : f.readAll().split('\n')) rows << QString(line).section(',', 0, -2);
            return rows;
        };
        QCOMPARE(strip(out.filePath("summary.csv")), strip(again.filePath("summary.csv")));
        QCOMPARE(cli({"compare", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--iterations", "5",
                      "--evaluations", "100"}).exitCode,
                 64);
    }

    // The same drone path gets the same verdict from inspect --mission in every frame and both formats, under
    // its own drone's name (the landing's descent is not a leg "touching the ground").
    void inspectGivesOneVerdictForEveryFrameAndFormat() {
        QTemporaryDir out;
        const QString mission = sourcePath("maps/orchard.mission.json");
        for (const char* frame : {"relative", "absolute", "terrain"}) {
            const Run plan = cli({"plan", "--start-utc", "12:00:00", mission, "--out", out.filePath(frame), "--altitude-frame", frame, "--speed", "1.5", "--quiet"});
            QVERIFY2(plan.exitCode == 0, qPrintable(plan.err));
            for (const char* drone : {"UAV1", "UAV2", "UAV3"})
                for (const char* ext : {".waypoints", ".plan"}) {
                    QString report;
                    const QString file = out.filePath(QString(frame) + "/" + drone + ext);
                    const Run r = cli({"inspect", file, "--mission", mission}, &report);
                    QVERIFY2(r.exitCode == 0, qPrintable(file + "\n" + r.err + report));
                    QVERIFY2(report.contains(QString(drone) + ": ") && report.contains("clear of every obstacle") && report.contains("inside"),
                             qPrintable(report));
                    QVERIFY2(!r.err.contains("touches the ground"), qPrintable(r.err));
                }
        }
        // A file whose name is no drone's is matched by its home: UAV3's own take-off spot.
        QVERIFY(QFile::copy(out.filePath("terrain/UAV3.plan"), out.filePath("mine.plan")));
        QString report;
        QCOMPARE(cli({"inspect", out.filePath("mine.plan"), "--mission", mission}, &report).exitCode, 0);
        QVERIFY2(report.startsWith("UAV3: ") || report.contains("\nUAV3: "), qPrintable(report));
        QCOMPARE(cli({"inspect", out.filePath("mine.plan"), "--mission", mission, "--drone", "UAV9"}).exitCode, 64);
    }

    // #15: positions off the Earth from a ground-station file are refused with the field or line, never a crash.
    void inspectRefusesPositionsOffTheEarth() {
        const QString mission = sourcePath("maps/orchard.mission.json");
        const struct { const char* file; const char* names; } cases[] = {
            {"tests/fixtures/interop-bad/home_latitude_off_earth.waypoints", ":2: error: the home row's latitude"},
            {"tests/fixtures/plan-bad/home_latitude_90_5.plan", "/mission/plannedHomePosition: error"},
            {"tests/fixtures/plan-bad/autocontinue_string.plan", "/mission/items/0/autoContinue: error"},
            {"tests/fixtures/plan-bad/filetype_number.plan", "/fileType: error"},
        };
        for (const auto& c : cases) {
            const Run r = cli({"inspect", sourcePath(c.file), "--mission", mission});
            QVERIFY2(r.exitCode == 65, qPrintable(QString(c.file) + ": exit " + QString::number(r.exitCode) + "\n" + r.err));
            QVERIFY2(r.err.contains(c.names), qPrintable(r.err));
        }
    }

    // #14: inspect shows the arc waypoint (36, development dialect) and the payload place (94) with their
    // positions, flies both, and warns that ArduPilot may not fly the arc.
    void inspectReadsArcAndPayloadPositions() {
        QString report;
        const Run r = cli({"inspect", sourcePath("tests/fixtures/interop-cases/arc_and_payload.waypoints"), "--mission",
                           sourcePath("maps/orchard.mission.json")}, &report);
        QVERIFY2(r.exitCode == 0 || r.exitCode == 2, qPrintable(r.err));
        QVERIFY2(report.contains(QRegularExpression("NAV_ARC_WAYPOINT \\(36, development dialect\\).*12\\.23345678 +109\\.11493456 +5\\.500")),
                 qPrintable(report));
        QVERIFY2(report.contains(QRegularExpression("NAV_PAYLOAD_PLACE \\(94\\).*12\\.23350000 +109\\.11500000 +5\\.000")), qPrintable(report));
        QVERIFY2(r.err.contains("ArduPilot may not fly it"), qPrintable(r.err));
        QVERIFY2(!r.err.contains("no position"), qPrintable(r.err));
    }

    // Absolute altitudes only on a stated datum: refused for a mission that states none, and then taken from
    // the site's elevation when the mission gives it.
    void absoluteFrameNeedsTheSiteElevation() {
        QTemporaryDir out;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        const Run refused = cli({"plan", "--start-utc", "12:00:00", small, "--out", out.filePath("no"), "--altitude-frame", "absolute", "--quiet"});
        QCOMPARE(refused.exitCode, 65);
        QVERIFY2(refused.err.contains("site_elevation_amsl_m") && refused.err.contains("Fix:"), qPrintable(refused.err));
        QVERIFY(!QFileInfo::exists(out.filePath("no/UAV1.waypoints")));
        QFile f(small);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject m = QJsonDocument::fromJson(f.readAll()).object();
        m["site_elevation_amsl_m"] = 20.0;
        const QString stated = out.filePath("stated.mission.json");
        QFile w(stated);
        QVERIFY(w.open(QIODevice::WriteOnly));
        w.write(QJsonDocument(m).toJson());
        w.close();
        const Run ok = cli({"plan", "--start-utc", "12:00:00", stated, "--out", out.filePath("yes"), "--altitude-frame", "absolute"});
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        QVERIFY2(ok.err.contains("absolute altitudes from the mission's site elevation"), qPrintable(ok.err));
        // Row 0 (home) is the drone's own take-off ground above sea level: about 20 m on this gentle slope.
        QFile wp(out.filePath("yes/UAV1.waypoints"));
        QVERIFY(wp.open(QIODevice::ReadOnly));
        const QList<QByteArray> home = wp.readAll().split('\n').value(1).split('\t');
        QVERIFY2(std::abs(home.value(10).toDouble() - 20.0) < 0.5, home.value(10).constData());
    }

    // Without a start time the drones cannot be switched on together by hand: not ready (3), no mission written.
    void aPlanWithoutAStartTimeIsNotReady() {
        QTemporaryDir out;
        const Run r = cli({"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--quiet"});
        QCOMPARE(r.exitCode, fp::cli::kExitNotReady);
        QVERIFY2(r.err.contains("--start-utc"), qPrintable(r.err));
        QVERIFY(QDir(out.path()).entryList({"*.waypoints"}).isEmpty());
        const QJsonObject report = readJson(out.filePath("report.json"));
        bool found = false;
        for (const auto f : report["verdict"].toObject()["findings"].toArray()) found = found || f.toObject()["kind"] == "no_start_time";
        QVERIFY(found);
        QVERIFY(report["schedule"].toObject()["start_utc"].isNull());
        QCOMPARE(cli({"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--start-utc", "25:00:00"}).exitCode, fp::cli::kExitUsage);
    }

    // With one, each file waits for it at its slot (row 3: NAV_DELAY, -1, hour, minute, second); the plan's
    // parameters are written as vehicle.param; report.json says when to switch the drones on.
    void aPlanAtAStartTimeWaitsForIt() {
        QTemporaryDir out;
        const Run r = cli({"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--quiet", "--start-utc", "23:59:58"});
        QCOMPARE(r.exitCode, 0);
        const QStringList rows = readText(out.filePath("UAV2.waypoints")).split('\n');
        QVERIFY2(rows[4].startsWith("3\t0\t3\t93\t-1.00000000\t23.00000000\t59.00000000\t58.00000000\t"), qPrintable(rows[4]));
        QVERIFY(readText(out.filePath("vehicle.param")).contains("\nWPNAV_JERK,1\n"));
        const QJsonObject schedule = readJson(out.filePath("report.json"))["schedule"].toObject();
        QCOMPARE(schedule["start_utc"].toString(), QString("23:59:58"));
        QVERIFY(schedule["switch_on_before_start_s"].toDouble() > schedule["takeoff_s"].toDouble());
        QVERIFY(schedule["cruise_factor"].toDouble() <= 1.6);
    }

    // The drones' own parameters shape the plan: a 4.5 list's WPNAV_JERK 2 is in vehicle.param, marked as the
    // vehicle's; a 4.3 list lacks WPNAV_ACCEL_C, which the verdict names (not ready); a bad file is refused (65).
    void theVehiclesParametersShapeThePlan() {
        QTemporaryDir out;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        const Run r = cli({"plan", small, "--out", out.filePath("45"), "--quiet", "--start-utc", "12:00:00", "--vehicle-params",
                           sourcePath("tests/fixtures/params/copter45.param")});
        QCOMPARE(r.exitCode, 0);
        const QString param = readText(out.filePath("45/vehicle.param"));
        QVERIFY(param.contains("\nWPNAV_JERK,2\n"));
        QVERIFY(param.contains("# WPNAV_JERK: waypoint horizontal jerk, m/s/s/s (from the vehicle's file)"));
        const Run old = cli({"plan", small, "--out", out.filePath("43"), "--quiet", "--start-utc", "12:00:00", "--vehicle-params",
                             sourcePath("tests/fixtures/params/qgc-copter43.params")});
        QCOMPARE(old.exitCode, fp::cli::kExitNotReady);
        QVERIFY2(old.err.contains("lacks") && old.err.contains("WPNAV_ACCEL_C"), qPrintable(old.err));
        const Run bad = cli({"plan", small, "--out", out.filePath("bad"), "--quiet", "--start-utc", "12:00:00", "--vehicle-params",
                             sourcePath("tests/fixtures/params/bad_value.param")});
        QCOMPARE(bad.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(bad.err.contains("bad_value.param") && bad.err.contains("WPNAV_JERK"), qPrintable(bad.err));
    }

    // simulate flies the files with the drones switched on by hand --start-skew apart: with the start's NAV_DELAY
    // the formation leaves together whatever the skew the lead allows, and the largest is said; a drone switched on
    // after the start waits at its slot for the next day's (the flight does not end, exit 2).
    void simulateFliesTheFilesSwitchedOnOneByOne() {
        QTemporaryDir out;
        QCOMPARE(cli({"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--quiet", "--start-utc", "12:00:00"}).exitCode, 0);
        QString said;
        const Run ok = cli({"simulate", out.path(), "--start-skew", "1.5"}, &said);
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        const QJsonObject sim = readJson(out.filePath("simulation.json"));
        QVERIFY(sim["ok"].toBool());
        QCOMPARE(sim["start_utc"].toString(), QString("12:00:00"));
        QVERIFY2(sim["largest_skew_s"].toDouble() > 20, qPrintable(QString::number(sim["largest_skew_s"].toDouble())));
        QVERIFY(sim["flight"].toObject()["max_formation_error_m"].toDouble() < 0.3);
        QVERIFY2(said.contains("largest skew the files tolerate"), qPrintable(said));
        const Run late = cli({"simulate", out.path(), "--start-skew", "8", "--lead", "12"});
        QCOMPARE(late.exitCode, fp::cli::kExitUnsafe);
        QVERIFY2(late.err.contains("does not end in a landing"), qPrintable(late.err));
    }

    // Files that are not this mission's are refused: too few for the formation, or 111 km north of its box.
    void simulateRefusesFilesOfAnotherMission() {
        QTemporaryDir out;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        QCOMPARE(cli({"plan", small, "--out", out.path(), "--quiet", "--start-utc", "12:00:00"}).exitCode, 0);
        const Run one = cli({"simulate", out.filePath("UAV1.waypoints"), "--mission", small});
        QCOMPARE(one.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(one.err.contains("1 files for a formation of 3"), qPrintable(one.err));
        // The same files moved a degree of latitude north.
        for (const char* name : {"UAV1", "UAV2", "UAV3"}) {
            QStringList rows = readText(out.filePath(QString(name) + ".waypoints")).split('\n');
            for (QString& row : rows) {
                QStringList f = row.split('\t');
                if (f.size() == 12 && f[8].toDouble() != 0) f[8] = QString::number(f[8].toDouble() + 1.0, 'f', 8);
                row = f.join('\t');
            }
            QFile moved(out.filePath(QString("moved/") + name + ".waypoints"));
            QDir().mkpath(out.filePath("moved"));
            QVERIFY(moved.open(QIODevice::WriteOnly));
            moved.write(rows.join('\n').toUtf8());
        }
        const Run north = cli({"simulate", out.filePath("moved/UAV1.waypoints"), out.filePath("moved/UAV2.waypoints"),
                               out.filePath("moved/UAV3.waypoints"), "--mission", small});
        QCOMPARE(north.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(north.err.contains("not this mission's files"), qPrintable(north.err));
        // Issue 31, point 9: one waypoint moved to latitude 80 (a valid latitude) was flown, a leg of 7,500 km at
        // 400 Hz: 7.5 GB and 99 s, then bad_alloc. It is refused by its row, before anything is flown.
        QStringList rows = readText(out.filePath("UAV1.waypoints")).split('\n');
        int moved = -1;
        for (QString& row : rows) {
            QStringList f = row.split('\t');
            if (f.size() == 12 && f[3] == "16" && f[8].toDouble() != 0 && f[0].toInt() > 2 && moved < 0) {
                f[8] = "80.00000000";
                moved = f[0].toInt();
                row = f.join('\t');
            }
        }
        QVERIFY(moved > 0);
        QFile far(out.filePath("UAV1.waypoints"));
        QVERIFY(far.open(QIODevice::WriteOnly | QIODevice::Truncate));
        far.write(rows.join('\n').toUtf8());
        far.close();
        const Run lat80 = cli({"simulate", out.path()});
        QCOMPARE(lat80.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(lat80.err.contains(QString("UAV1.waypoints: row %1 is ").arg(moved)) && lat80.err.contains("not this mission's files"), qPrintable(lat80.err));
    }

    // Issue 31, point 8: simulation.json ("ok": true) stayed in the folder after a later plan (an unsafe one removed
    // the waypoints it flew). A new plan into the folder takes the earlier simulation with it, and says so.
    void aNewPlanRemovesTheEarlierSimulation() {
        QTemporaryDir out;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        QCOMPARE(cli({"plan", small, "--out", out.path(), "--quiet", "--start-utc", "12:00:00"}).exitCode, 0);
        QCOMPARE(cli({"simulate", out.path()}).exitCode, 0);
        QVERIFY(QFileInfo::exists(out.filePath("simulation.json")) && QFileInfo::exists(out.filePath("simulation.csv")));
        const Run again = cli({"plan", small, "--out", out.path(), "--quiet", "--start-utc", "12:00:00", "--seed", "2"});
        QCOMPARE(again.exitCode, 0);
        QVERIFY(!QFileInfo::exists(out.filePath("simulation.json")) && !QFileInfo::exists(out.filePath("simulation.csv")));
        QVERIFY2(again.err.contains("simulation.json: removed, it was from an earlier plan"), qPrintable(again.err));
    }

    // Issue 31: a raster a mission names is someone else's file, opened with every GDAL driver: a VRT DEM read
    // whatever file it named (here the sample's DEM; it could be any file, or a /vsicurl/ host). Only GeoTIFF,
    // PNG, JPEG, WebP, SRTM .hgt and MBTiles open now; the error names the mission, the field and the fix.
    void aMissionsVrtDemIsRefused() {
        const QString mission = sourcePath("tests/fixtures/reproducers/mission-dem-vrt/mission.json");
        for (const QString& command : {"validate", "plan"}) {
            QTemporaryDir out;
            const Run r = cli(command == "plan" ? QStringList{"plan", mission, "--out", out.path(), "--quiet"} : QStringList{"validate", mission});
            QCOMPARE(r.exitCode, fp::cli::kExitBadInput);
            for (const char* said : {"dem.vrt", "Virtual Raster", "mission.json, /terrain/file", "gdal_translate -of GTiff"})
                QVERIFY2(r.err.contains(said), qPrintable(command + ": " + r.err));
            QVERIFY(!QFileInfo::exists(out.filePath("report.json")) || command == "plan");
        }
        // A virtual path in a mission is refused too, before GDAL sees it.
        QTemporaryDir dir;
        QFile in(mission);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray text = in.readAll();
        text.replace("\"dem.vrt\"", "\"/vsicurl/http://127.0.0.1:9/dem.tif\"");
        QFile m(dir.filePath("m.json"));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write(text);
        m.close();
        const Run v = cli({"validate", dir.filePath("m.json")});
        QCOMPARE(v.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(v.err.contains("virtual path") && v.err.contains("/terrain/file"), qPrintable(v.err));
    }

    // Issue 31, point 8: simulate wrote its outputs beside the plan, outside the folder's transaction and manifest.
    // They are the folder's files now: listed in MANIFEST.txt with their hashes, beside the plan's files still
    // listed, so a later plan (an unsafe one here) removes them with the rest.
    void simulateAddsItsOutputsToThePlanFoldersManifest() {
        QTemporaryDir out;
        QCOMPARE(cli({"plan", sourcePath("tests/fixtures/small.mission.json"), "--out", out.path(), "--quiet", "--start-utc", "12:00:00"}).exitCode, 0);
        const QString before = readText(out.filePath("MANIFEST.txt"));
        QCOMPARE(cli({"simulate", out.path()}).exitCode, 0);
        const QString manifest = readText(out.filePath("MANIFEST.txt"));
        for (const QString& name : {"simulation.json", "simulation.csv"}) {
            QFile f(out.filePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            const QString line = name + "\t" + QString::number(bytes.size()) + "\t" +
                                 QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
            QVERIFY2(manifest.contains(line + "\n"), qPrintable(manifest));
        }
        for (const QString& line : before.split('\n'))
            if (!line.isEmpty() && !line.startsWith('#')) QVERIFY2(manifest.contains(line + "\n"), qPrintable(line));
        const Run unsafe = cli({"plan", sourcePath("tests/fixtures/wall.mission.json"), "--out", out.path(), "--quiet"});
        QCOMPARE(unsafe.exitCode, fp::cli::kExitUnsafe);
        QVERIFY(!QFileInfo::exists(out.filePath("simulation.json")) && !QFileInfo::exists(out.filePath("simulation.csv")));
        QVERIFY(!readText(out.filePath("MANIFEST.txt")).contains("simulation"));
        // A journal that names a path outside its change (another's folder): nothing is moved, nothing is read.
        QFile journal(out.filePath("MANIFEST.txt.journal"));
        QVERIFY(journal.open(QIODevice::WriteOnly));
        journal.write("report.json\t../elsewhere.json\n");
        journal.close();
        const Run foreign = cli({"simulate", out.path()});
        QCOMPARE(foreign.exitCode, fp::cli::kExitBadInput);
        QVERIFY2(foreign.err.contains("a change of this folder was interrupted") && foreign.err.contains("names no file of a change"), qPrintable(foreign.err));
    }

    void generateWritesAValidMission() {
        QTemporaryDir out;
        QCOMPARE(cli({"generate", "dense-orchard", "--seed", "3", "--out", out.filePath("d.json")}).exitCode, 0);
        QCOMPARE(cli({"validate", out.filePath("d.json")}).exitCode, 0);
        QCOMPARE(cli({"generate", "moon", "--out", out.filePath("m.json")}).exitCode, 64);
    }

    // Issue 30, point 5: progress says what the optimiser's cost judged (clear of the obstacles, in the band where
    // the band is a constraint), never "ready", which only the verdict says. The soft band: the cost's best is
    // clear and the verdict NOT ready (it leaves the band), which progress used to call "(ready)".
    void progressSaysWhatTheCostJudgedNotTheVerdict() {
        QTemporaryDir dir;
        QFile in(sourcePath("tests/fixtures/low-wall.mission.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject m = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject weights = m["cost_weights"].toObject();
        weights["altitude_band"] = "soft";
        m["cost_weights"] = weights;
        QFile soft(dir.filePath("low-wall-soft.mission.json"));
        QVERIFY(soft.open(QIODevice::WriteOnly));
        soft.write(QJsonDocument(m).toJson());
        soft.close();
        struct Case { QString mission; int exit; const char* label; };
        const Case cases[] = {
            {soft.fileName(), fp::cli::kExitNotReady, "(clear)"},
            {sourcePath("tests/fixtures/low-wall.mission.json"), fp::cli::kExitNotReady, "(clear, out of band)"},
            {sourcePath("tests/fixtures/wall.mission.json"), fp::cli::kExitUnsafe, "(UNSAFE)"},
            {sourcePath("tests/fixtures/small.mission.json"), fp::cli::kExitOk, "(clear, in band)"},
        };
        for (const Case& c : cases) {
            const Run r = cli({"plan", "--start-utc", "12:00:00", c.mission, "--out", dir.filePath("out")});
            QVERIFY2(r.exitCode == c.exit, qPrintable(c.mission + ": exit " + QString::number(r.exitCode) + "\n" + r.err));
            QStringList progress;
            for (const QString& line : r.err.split('\n'))
                if (line.startsWith("iteration ")) progress << line;
            QVERIFY2(progress.size() >= 4, qPrintable(r.err));  // a log: every tenth iteration and the last
            for (const QString& line : progress) QVERIFY2(!line.contains("ready", Qt::CaseInsensitive), qPrintable(line));
            QVERIFY2(progress.last().contains(QString(c.label) + " "), qPrintable(c.mission + ": " + progress.last()));
            QVERIFY2(r.err.contains("the optimiser's best path by its cost"), qPrintable(r.err));
            if (c.exit == fp::cli::kExitNotReady) QVERIFY2(r.err.contains("NOT ready to fly"), qPrintable(r.err));
        }
    }

    // Issue 30, point 6: each command takes its own options; any other is refused (64) by its name and the
    // command's, before anything is read or written.
    void aCommandRefusesAnOptionItDoesNotTake() {
        QTemporaryDir dir;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        struct Case { QStringList args; QStringList refused; };
        const Case cases[] = {
            {{"plan", small, "--out", dir.filePath("plan"), "--zoom", "3"}, {"--zoom"}},
            {{"plan", small, "--out", dir.filePath("plan"), "--runs", "3", "--image", "x.tif", "--quiet"}, {"--runs", "--image"}},
            {{"compare", small, "--out", dir.filePath("cmp"), "--allow-out-of-band"}, {"--allow-out-of-band"}},
            {{"simulate", dir.path(), "--mission", small, "--seed", "1"}, {"--seed"}},
            {{"validate", small, "--out", dir.filePath("v.json")}, {"--out"}},
            {{"generate", "farm", "--seed", "1", "--out", dir.filePath("g.json"), "--iterations", "5"}, {"--iterations"}},
            {{"fetch-tiles", "--url", "file:///x/{z}/{x}/{y}.png", "--box", "1,2,3,4", "--zoom", "3", "--out", dir.filePath("t.tif"), "--quiet"}, {"--quiet"}},
            {{"inspect", small, "--drone", "UAV1", "--threads", "2"}, {"--threads"}},
            {{"plan", small, "--out", dir.filePath("plan"), "--frobnicate"}, {"--frobnicate"}},
        };
        for (const Case& c : cases) {
            const Run r = cli(c.args);
            const QString what = c.args.join(' ') + "\n" + r.err;
            QVERIFY2(r.exitCode == fp::cli::kExitUsage, qPrintable(QString::number(r.exitCode) + ": " + what));
            const QString first = r.err.section('\n', 0, 0);
            QVERIFY2(first.contains(c.args[0] + " does not take"), qPrintable(what));
            for (const QString& o : c.refused) QVERIFY2(first.contains(o), qPrintable(o + " not named: " + what));
        }
        QVERIFY2(QDir(dir.path()).isEmpty(), qPrintable(QDir(dir.path()).entryList().join(", ")));
        // A flag given a value, and options before the command, are refused too.
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", small, "--out", dir.filePath("plan"), "--quiet=yes"}).exitCode, fp::cli::kExitUsage);
        QCOMPARE(cli({"--quiet", "plan", small, "--out", dir.filePath("plan")}).exitCode, fp::cli::kExitUsage);
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", "--help"}).exitCode, fp::cli::kExitOk);
    }

    // What each command takes is one list: the options the command says it takes when it refuses one, its
    // synopsis in the usage text, and its synopsis in the README.
    void everyCommandTakesItsOwnOptions() {
        QString usage;
        QCOMPARE(cli({"help"}, &usage).exitCode, 0);
        const QMap<QString, QString> inUsage = synopses(usage, "formation-planner-cli");
        const QString readme = readText(sourcePath("README.md"));
        const QString block = readme.section("## Command line", 1).section("```sh", 1).section("```", 0, 0);
        const QMap<QString, QString> inReadme = synopses(block, "build/app/formation-planner-cli");
        QVERIFY2(inUsage.size() >= 10, qPrintable(QStringList(inUsage.keys()).join(", ")));
        QStringList commands = inUsage.keys();
        commands.removeAll("help");
        QCOMPARE(QStringList(inReadme.keys()), commands);
        for (const QString& command : commands) {
            const Run r = cli({command, "--not-an-option-of-any-command"});
            QCOMPARE(r.exitCode, fp::cli::kExitUsage);
            const QString said = r.err.section('\n', 0, 0).section(command + "'s options:", 1);
            QVERIFY2(!said.isEmpty(), qPrintable(command + ": " + r.err.section('\n', 0, 0)));
            QSet<QString> takes = optionNames(said);
            takes.remove("not-an-option-of-any-command");
            auto sorted = [](const QSet<QString>& s) { QStringList l(s.begin(), s.end()); l.sort(); return l.join(' '); };
            QCOMPARE(sorted(optionNames(inUsage[command])), sorted(takes));
            QCOMPARE(sorted(optionNames(inReadme[command])), sorted(takes));
        }
    }

    // Issue 30, point 7: one list of exit statuses (app/cli/ExitCodes.h), and the usage text and the README give
    // exactly it.
    void theExitStatusesAreOneList() {
        QString usage;
        QCOMPARE(cli({"help"}, &usage).exitCode, 0);
        const QString usageList = usage.section("exit status:\n", 1);
        QMap<int, QString> inUsage;
        for (const QString& line : usageList.split('\n', Qt::SkipEmptyParts)) {
            const QString t = line.trimmed();
            inUsage[t.section(' ', 0, 0).toInt()] = oneLine(t.section(' ', 1));
        }
        // The README's list: one bullet a status, "- **N** meaning...", continued on indented lines.
        QMap<int, QString> inReadme;
        const QString readme = readText(sourcePath("README.md"));
        static const QRegularExpression bullet(R"(\n- \*\*(\d+)\*\* ((?:[^\n]|\n  )*))");
        for (auto it = bullet.globalMatch(readme); it.hasNext();) {
            const auto m = it.next();
            QVERIFY2(!inReadme.contains(m.captured(1).toInt()), qPrintable("twice in the README: " + m.captured(1)));
            inReadme[m.captured(1).toInt()] = oneLine(m.captured(2));
        }
        QList<int> codes;
        for (const fp::cli::ExitStatus& s : fp::cli::kExitStatuses) {
            codes << s.code;
            const QString meaning = oneLine(s.meaning);
            QVERIFY2(inUsage.value(s.code) == meaning, qPrintable(QString("usage, %1: \"%2\"").arg(s.code).arg(inUsage.value(s.code))));
            QVERIFY2(inReadme.value(s.code).startsWith(meaning),
                     qPrintable(QString("README, %1: \"%2\", not \"%3...\"").arg(s.code).arg(inReadme.value(s.code), meaning)));
        }
        QCOMPARE(inUsage.keys(), codes);
        QCOMPARE(inReadme.keys(), codes);
        for (int c : {fp::cli::kExitOk, fp::cli::kExitUnsafe, fp::cli::kExitNotReady, fp::cli::kExitUsage, fp::cli::kExitBadInput,
                      fp::cli::kExitInternal, fp::cli::kExitThreads, fp::cli::kExitIo})
            QVERIFY(codes.contains(c));
    }

    // 71 when the system will not start the threads asked for, from plan (the planner reports it) and from
    // compare (the study throws): 1,024 threads' 8 MB stacks in a 1 GB address space.
    void theSystemRefusingThreadsExits71() {
        if (FP_UNDER_ASAN) QSKIP("an address-space limit cannot be set under AddressSanitizer (it reserves terabytes)");
        QTemporaryDir dir;
        const QString small = sourcePath("tests/fixtures/small.mission.json");
        const rlim_t oneGiB = rlim_t(1) << 30;
        const Run plan = cliWithAddressSpace({"plan", "--start-utc", "12:00:00", small, "--out", dir.filePath("plan"), "--quiet", "--threads", "1024"}, oneGiB);
        QVERIFY2(plan.exitCode == fp::cli::kExitThreads, qPrintable(QString::number(plan.exitCode) + ": " + plan.err));
        QVERIFY2(plan.err.contains("cannot start thread") && plan.err.contains("--threads"), qPrintable(plan.err));
        QVERIFY(QDir(dir.filePath("plan")).entryList({"*.waypoints"}).isEmpty());
        const Run compare = cliWithAddressSpace({"compare", small, "--out", dir.filePath("cmp"), "--quiet", "--runs", "1",
                                                 "--iterations", "2", "--algorithms", "gepso", "--threads", "1024"}, oneGiB);
        QVERIFY2(compare.exitCode == fp::cli::kExitThreads, qPrintable(QString::number(compare.exitCode) + ": " + compare.err));
        // The limit is what refused them: the same plan on two threads is made under it.
        QCOMPARE(cliWithAddressSpace({"plan", "--start-utc", "12:00:00", small, "--out", dir.filePath("plan"), "--quiet", "--threads", "2"}, oneGiB).exitCode,
                 fp::cli::kExitOk);
    }

    void badCommandLines() {
        QCOMPARE(cli({}).exitCode, 64);
        QCOMPARE(cli({"fly"}).exitCode, 64);
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", sourcePath("maps/orchard.mission.json")}).exitCode, 64);  // no --out
        const Run r = cli({"plan", "--start-utc", "12:00:00", sourcePath("maps/orchard.mission.json"), "--out", "/tmp/x", "--particles", "many"});
        QCOMPARE(r.exitCode, 64);
        QVERIFY(r.err.contains("--particles"));
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", sourcePath("maps/orchard.mission.json"), "--out", "/tmp/x", "--bogus"}).exitCode, 64);
        QCOMPARE(cli({"validate", "/nonexistent.json"}).exitCode, 65);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
