// Issue 15's reproducers that are not malformed mission files (those are tests/fixtures/bad): output folders
// written as one change, a thread pool the system refuses threads, the audit's edge cases, formatting without
// fixed buffers, the obstacle importer's GDAL crash, and the CLI's answers to each. docs/reliability.md.
#include "Sanitizers.h"
#include "TestPaths.h"

#include "export/WaypointsWriter.h"
#include "interop/WaypointsFile.h"
#include "io/FolderTransaction.h"
#include "io/Sha256.h"
#include "geo/LocalFrame.h"
#include "io/TextFormat.h"
#include "mission/MissionJson.h"
#include "interop/ObstacleImport.h"
#include "mission/Validation.h"
#include "mission/Workspace.h"
#include "base/Random.h"
#include "optim/ThreadPool.h"
#include "plan/SafetyAudit.h"
#include "study/SampleMap.h"
#include "terrain/DemTerrain.h"
#include "terrain/GridTerrain.h"

#include <QtTest>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <QCryptographicHash>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace fp;

namespace {

struct Run {
    int exitCode = -1;
    QString out, err;
};
Run cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(FP_CLI), args);
    p.waitForFinished(-1);  // bounded by the run's iterations, not by a clock
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// A file's whole contents, empty when it cannot be read.
QByteArray fileBytes(const std::string& path) {
    QFile f(QString::fromStdString(path));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}
void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}
QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

// Stops a forked child at the N-th step of a file-by-file change (FP_TEST_STOP_IN_FOLDER_CHANGE, io/FolderTransaction)
// and kills it there with SIGKILL. Returns true when it was killed, false when it ran to its end first.
template <typename F>
bool killAtStep(int step, F&& body) {
    const pid_t child = ::fork();
    if (child == 0) {
        ::setenv("FP_TEST_STOP_IN_FOLDER_CHANGE", std::to_string(step).c_str(), 1);
        body();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, WUNTRACED);
    if (!WIFSTOPPED(status)) return false;
    ::kill(child, SIGKILL);
    ::waitpid(child, &status, 0);
    return true;
}

// The folder holds one whole plan: every file MANIFEST.txt lists is there with its size and SHA-256, and nothing
// else is but the user's own subfolder `own` (no journal, no temporary).
bool oneWholePlan(const QString& dir, const QString& own, QString* why) {
    QStringList listed{"MANIFEST.txt", own};
    for (const QString& line : readText(dir + "/MANIFEST.txt").split('\n')) {
        if (line.isEmpty() || line.startsWith('#')) continue;
        const QStringList f = line.split('\t');
        QFile file(dir + "/" + f.value(0));
        if (f.size() != 3 || !file.open(QIODevice::ReadOnly)) return (*why = "listed, missing: " + line), false;
        const QByteArray bytes = file.readAll();
        if (QString::number(bytes.size()) != f[1] || QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex() != f[2].toLatin1())
            return (*why = "listed, other contents: " + line), false;
        listed << f[0];
    }
    for (const QString& n : QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot))
        if (!listed.contains(n)) return (*why = "not listed: " + n), false;
    return true;
}
// The small mission, fast to plan, with a change applied to its JSON.
QString smallMission(const QString& dir, const std::function<void(QJsonObject&)>& edit = {}) {
    QFile f(sourcePath("tests/fixtures/small.mission.json"));
    f.open(QIODevice::ReadOnly);
    QJsonObject m = QJsonDocument::fromJson(f.readAll()).object();
    QJsonObject opt = m["optimizer"].toObject();
    opt["particles"] = 10;
    opt["iterations"] = 5;
    m["optimizer"] = opt;
    if (edit) edit(m);
    const QString path = dir + "/mission.json";
    writeText(path, QJsonDocument(m).toJson());
    return path;
}

} // namespace

class TestReliability : public QObject {
    Q_OBJECT
private slots:
    // --- the output folder, one change at a time ---

    void aFolderChangeReplacesTheEarlierSetWhole() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        FolderCommit c = commitFolder(dir.toStdString(), {{{"A.txt", "a1"}, {"B.txt", "b1"}, {"C.txt", "c1"}}, {}});
        QVERIFY2(c.ok, c.error.c_str());
        QVERIFY(c.whole);
        QCOMPARE(entries(dir), QStringList({"A.txt", "B.txt", "C.txt", "MANIFEST.txt"}));
        writeText(dir + "/notes.txt", "the operator's own file");
        struct stat before {};
        ::stat((dir + "/notes.txt").toUtf8().constData(), &before);
        // The next change writes A and B only: C was the earlier change's (its manifest says so) and goes with it;
        // the operator's file stays, the same file (a hard link, not a copy).
        c = commitFolder(dir.toStdString(), {{{"A.txt", "a2"}, {"B.txt", "b2"}}, {}});
        QVERIFY2(c.ok, c.error.c_str());
        QCOMPARE(c.removed, std::vector<std::string>{"C.txt"});
        QCOMPARE(entries(dir), QStringList({"A.txt", "B.txt", "MANIFEST.txt", "notes.txt"}));
        QCOMPARE(readText(dir + "/A.txt"), QString("a2"));
        QCOMPARE(readText(dir + "/notes.txt"), QString("the operator's own file"));
        struct stat after {};
        ::stat((dir + "/notes.txt").toUtf8().constData(), &after);
        QCOMPARE(after.st_ino, before.st_ino);
        QCOMPARE(folderManifestFiles(dir.toStdString()), (std::vector<std::string>{"A.txt", "B.txt"}));
        // Nothing hidden is left beside it or in it.
        QCOMPARE(entries(parent.path()), QStringList({"out"}));
    }

    void aStagingFolderAKillLeftIsClearedByTheNextChange() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}}, {}}).ok);
        QVERIFY(QDir(parent.path()).mkdir(".out.fp-stage-abc123"));
        writeText(parent.filePath(".out.fp-stage-abc123/A.txt"), "half");
        QVERIFY(QDir(parent.path()).mkdir(".other.fp-stage-abc123"));  // another folder's: not ours to clear
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a2"}}, {}}).ok);
        QCOMPARE(entries(parent.path()), QStringList({".other.fp-stage-abc123", "out"}));
    }

    void aReadOnlyFolderIsLeftAsItWasAndSaysSo() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}}, {}}).ok);
        QVERIFY(::chmod(dir.toUtf8().constData(), 0555) == 0);
        const FolderCommit c = commitFolder(dir.toStdString(), {{{"B.txt", "b"}}, {"A.txt"}});
        ::chmod(dir.toUtf8().constData(), 0755);
        QVERIFY(!c.ok);
        QVERIFY2(c.error.find("read-only") != std::string::npos, c.error.c_str());
        QVERIFY(c.removed.empty());
        QCOMPARE(entries(dir), QStringList({"A.txt", "MANIFEST.txt"}));
    }

    void aFullDiskLeavesTheEarlierSetWhole() {
        // A file-size limit makes a write fail as a full disk does (EFBIG instead of ENOSPC), in a child process.
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}, {"B.txt", "b1"}}, {}}).ok);
        const pid_t child = ::fork();
        if (child == 0) {
            ::signal(SIGXFSZ, SIG_IGN);
            rlimit lim{};
            lim.rlim_cur = lim.rlim_max = 1000;
            ::setrlimit(RLIMIT_FSIZE, &lim);
            const FolderCommit c = commitFolder(dir.toStdString(), {{{"A.txt", "a2"}, {"B.txt", std::string(5000, 'b')}}, {}});
            ::_exit(c.ok ? 3 : c.error.find("nothing was changed") != std::string::npos ? 0 : 4);
        }
        int status = 0;
        QCOMPARE(::waitpid(child, &status, 0), child);
        QVERIFY(WIFEXITED(status));
        QCOMPARE(WEXITSTATUS(status), 0);
        QCOMPARE(entries(dir), QStringList({"A.txt", "B.txt", "MANIFEST.txt"}));
        QCOMPARE(readText(dir + "/A.txt"), QString("a1"));
        QCOMPARE(entries(parent.path()), QStringList({"out"}));
    }

    void aFolderHoldingASubfolderIsWrittenFileByFileAndSaysSo() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(QDir().mkpath(dir + "/maps"));
        const FolderCommit c = commitFolder(dir.toStdString(), {{{"A.txt", "a"}}, {"gone.txt"}});
        QVERIFY2(c.ok, c.error.c_str());
        QVERIFY(!c.whole);
        QVERIFY2(c.notWholeReason.find("maps") != std::string::npos, c.notWholeReason.c_str());
        QCOMPARE(entries(dir), QStringList({"A.txt", "MANIFEST.txt", "maps"}));
    }

    // Issue 31, point 6: a full disk in the file-by-file fallback (a folder holding a subfolder) replaced A.txt,
    // then failed on B.txt and said "1 of 2 files were already replaced": a mixed plan. Now nothing is replaced.
    void aFullDiskInTheFileByFileFallbackReplacesNothing() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(QDir().mkpath(dir + "/maps"));
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}, {"B.txt", "b1"}, {"C.txt", "c1"}}, {}}).ok);
        const QString manifestBefore = readText(dir + "/MANIFEST.txt");
        for (const size_t bigBytes : {size_t(5000), size_t(800)}) {  // B.txt too big; then the manifest over the limit
            const pid_t child = ::fork();
            if (child == 0) {
                ::signal(SIGXFSZ, SIG_IGN);
                rlimit lim{};
                lim.rlim_cur = lim.rlim_max = 1000;
                ::setrlimit(RLIMIT_FSIZE, &lim);
                const std::string manifestFiller(bigBytes == 800 ? 1 : 0, 'x');
                FolderChange c{{{"A.txt", "a2"}, {"B.txt", std::string(bigBytes, 'b')}, {"C.txt", "c2"}}, {}};
                // The second case: every file fits, the manifest (their names padded to ~1.1 KB) does not.
                if (bigBytes == 800)
                    for (int i = 0; i < 40; ++i) c.write.push_back({formatText("padding-name-%02d-xxxxxxxxxxxxxxxx.txt", i), manifestFiller});
                const FolderCommit r = commitFolder(dir.toStdString(), c);
                ::_exit(r.ok ? 3 : r.whole ? 5 : r.error.find("nothing was changed") != std::string::npos ? 0 : 4);
            }
            int status = 0;
            QCOMPARE(::waitpid(child, &status, 0), child);
            QVERIFY(WIFEXITED(status));
            QCOMPARE(WEXITSTATUS(status), 0);
            QCOMPARE(entries(dir), QStringList({"A.txt", "B.txt", "C.txt", "MANIFEST.txt", "maps"}));
            QCOMPARE(readText(dir + "/A.txt"), QString("a1"));
            QCOMPARE(readText(dir + "/B.txt"), QString("b1"));
            QCOMPARE(readText(dir + "/MANIFEST.txt"), manifestBefore);
        }
        // A kill's leftovers in the folder are deleted by the next change, which then goes through whole.
        writeText(dir + "/.A.txt.fp-new-abc123", "half");
        const FolderCommit c = commitFolder(dir.toStdString(), {{{"A.txt", "a3"}}, {}});
        QVERIFY2(c.ok && !c.whole, c.error.c_str());
        QCOMPARE(entries(dir), QStringList({"A.txt", "MANIFEST.txt", "maps"}));  // B, C: the earlier manifest's
        QCOMPARE(readText(dir + "/A.txt"), QString("a3"));
    }

    void badNamesChangeNothing() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        for (const char* bad : {"../escape.txt", "", "MANIFEST.txt"}) {
            const FolderCommit c = commitFolder(dir.toStdString(), {{{bad, "x"}}, {}});
            QVERIFY(!c.ok);
        }
        QVERIFY(!QFileInfo::exists(dir));
    }

    // --- threads ---

    void aThreadPoolTheSystemRefusesThreadsFailsCleanly() {
        if (FP_UNDER_ASAN) QSKIP("an address-space limit cannot be set under AddressSanitizer (it reserves terabytes)");
        // In a child process with little address space left, so thread stacks (8 MB each) cannot be mapped.
        const pid_t child = ::fork();
        if (child == 0) {
            // What the process maps now (first field of statm, in pages) plus room for a few stacks.
            long pages = 0;
            if (FILE* f = std::fopen("/proc/self/statm", "r")) {
                if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
                std::fclose(f);
            }
            rlimit lim{};
            lim.rlim_cur = lim.rlim_max = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE)) + (rlim_t(64) << 20);
            ::setrlimit(RLIMIT_AS, &lim);
            try {
                ThreadPool pool(1000);
                ::_exit(3);  // all started: the limit did not bite (the test then says so)
            } catch (const ThreadStartError&) {
                ::_exit(0);  // refused, and every started thread was joined (else the exit would hang or abort)
            }
            ::_exit(4);
        }
        int status = 0;
        QCOMPARE(::waitpid(child, &status, 0), child);
        QVERIFY2(WIFEXITED(status), "the child was killed by a signal: the pool did not fail cleanly");
        QVERIFY2(WEXITSTATUS(status) != 3, "1000 threads started in 64 MB more: the test's limit did not take effect");
        QCOMPARE(WEXITSTATUS(status), 0);
    }

    // --- the audit and the numbers written ---

    void anEmptyPathIsNotSafeAndHasNoClearanceFigure() {
        const MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString());
        QVERIFY(l.ok);
        Diagnostics d;
        auto ws = buildWorkspace(l.mission, d);
        QVERIFY(ws);
        FormationPath empty;
        empty.drones.resize(ws->drones.size());
        const AuditResult a = auditPlan(*ws, empty);
        QVERIFY(!a.safe);
        QCOMPARE(a.legs, 0);
        QVERIFY(!a.hasClearance());
        QVERIFY(!a.problems.empty());
    }

    void aKilometresHighLegIsAuditedQuicklyAndOutOfBand() {
        const MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString());
        Diagnostics d;
        auto ws = buildWorkspace(l.mission, d);
        QVERIFY(ws);
        Workspace single = *ws;
        single.drones = {ws->drones.front()};
        FormationPath p;
        p.centroid = {{5, 5, 4.5}, {5, 5, 4e8}, {60, 40, 4e8}, {60, 40, 4.5}};
        p.drones = {p.centroid};
        p.headingRad.assign(4, 0.0);
        const AuditResult a = auditPlan(single, p);  // was 25 s (4e8 m / 0.25 m samples on the vertical legs)
        QVERIFY(!a.heightsInBand);
        QVERIFY(a.maxHeightAboveTerrainM > 1e8);
        QCOMPARE(a.legs, 3);
    }

    void aNaNPositionDoesNotReachTheGridsIndexing() {
        HeightGrid g;
        g.cols = 2;
        g.rows = 2;
        g.spacingM = 1;
        g.heightsM = {1, 2, 3, 4};
        const GridTerrain t(g);
        QCOMPARE(t.heightM(std::nan(""), std::nan("")), 1.0);  // cell 0, not undefined behaviour
        QCOMPARE(t.heightM(1e300, -1e300), 2.0);
    }

    void hugeNumbersFormatWholeRows() {
        MissionItem it;
        it.command = 16;
        it.frame = 3;
        it.latDeg = 12.5;
        it.lonDeg = 109.1;
        it.altM = 1e300;
        const std::string text = formatWaypoints({it, it});
        const std::string row = text.substr(text.find('\n') + 1, text.find('\n', text.find('\n') + 1) - text.find('\n') - 1);
        QCOMPARE(std::count(row.begin(), row.end(), '\t'), 11L);  // 12 fields, not cut into 132
        QVERIFY(row.size() > 300);
        QCOMPARE(formatText("%s-%d", std::string(5000, 'x').c_str(), 7).size(), size_t(5002));
        // Either side of the first pass's buffer (256 bytes with the terminating zero): whole, and the same text.
        for (size_t n : {254, 255, 256, 257}) {
            const std::string want = std::string(n - 2, 'y') + "-7";
            QCOMPARE(formatText("%s-%d", std::string(n - 2, 'y').c_str(), 7), want);
        }
    }

    // appendFixed (std::to_chars) prints what printf's %.Nf prints: ties of every kind, signs, zeros, the extremes,
    // NaN and infinities, and 200,000 coordinates of the kind plan.kml holds.
    void fixedDecimalsAsPrintf() {
        auto same = [](double x, int decimals) {
            std::string fast;
            appendFixed(fast, x, decimals);
            const std::string slow = formatText("%.*f", decimals, x);
            if (fast != slow) qWarning("%.17g to %d decimals: %s, printf %s", x, decimals, fast.c_str(), slow.c_str());
            return fast == slow;
        };
        const double special[] = {0.0, -0.0, 0.5, 1.5, 2.5, -2.5, 0.125, 0.375, 1.0005, 2.675, 1e-9, -1e-9, 5e-9, 1e300, -1e300,
                                  1.7976931348623157e308, 4.9e-324, 123456789.123456789, NAN, -NAN, INFINITY, -INFINITY};
        for (double x : special)
            for (int d : {0, 1, 3, 6, 8, 17}) QVERIFY(same(x, d));
        Random rng(7);
        for (int i = 0; i < 200000; ++i) {
            const double lon = rng.uniform(-180.0, 180.0), alt = rng.uniform(-50.0, 9000.0);
            // Exact binary ties at the last printed digit: k / 2^11 has at most 11 binary places, so to 3 decimals
            // some are exactly halfway.
            const double tie = double(rng.below(1 << 20)) / 2048.0;
            QVERIFY(same(lon, 8));
            QVERIFY(same(alt, 3));
            QVERIFY(same(tie, 3));
        }
    }

    // --- obstacle files ---

    void theCsvHeaderThatCrashedGdalIsRefusedWithItsColumns() {
        QTemporaryDir dir;
        const QString path = dir.filePath("crash.csv");
        writeText(path, "north,north,r,h\n,,,\n");  // the 19-byte reproducer: GDAL 3.6.2 segfaulted on it
        const ObstacleImport r = importObstacles(path.toStdString());
        QVERIFY(!r.ok);
        const std::string text = r.diagnostics.toString();
        QVERIFY2(text.find("columns 1 and 2 are both named \"north\"") != std::string::npos, text.c_str());
        QVERIFY2(text.find(path.toStdString() + ":1:") != std::string::npos, text.c_str());
    }

    void aCsvWithGeometryColumnsKeptStillImports() {
        QTemporaryDir dir;
        const QString path = dir.filePath("trees.csv");
        writeText(path, "lon,lat,radius_m,height_m,name\n109.1146,12.2332,1.2,6,a\n109.1147,12.2333,0.8,5,b\n");
        const ObstacleImport r = importObstacles(path.toStdString());
        QVERIFY2(r.ok, r.diagnostics.toString().c_str());
        QCOMPARE(r.obstacles.size(), size_t(2));
        QCOMPARE(r.obstacles[1].name, std::string("b"));
        QVERIFY(std::abs(r.obstacles[0].center.latDeg - 12.2332) < 1e-9);
    }

    // --- the command line ---

    void importObstaclesOnTheCommandLine() {
        QTemporaryDir dir;
        const QString mission = smallMission(dir.path());
        const QString csv = dir.filePath("more.csv");
        writeText(csv, "lon,lat,radius_m,height_m,name\n109.1150,12.2334,0.9,5,new tree\nnot,a,row,x,y\n");
        const QString out = dir.filePath("with-trees.json");
        const Run r = cli({"import-obstacles", csv, "--mission", mission, "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("imported 1 obstacles"), qPrintable(r.err));
        QVERIFY2(r.err.contains("row 2 left out"), qPrintable(r.err));
        const MissionLoad l = loadMissionFile(out.toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        QCOMPARE(l.mission.obstacles.size(), size_t(5));
        QCOMPARE(l.mission.obstacles.back().name, std::string("new tree"));
        // The crashing header: a clear error, no file written.
        writeText(csv, "north,north,r,h\n,,,\n");
        const Run bad = cli({"import-obstacles", csv, "--mission", mission, "--out", dir.filePath("no.json")});
        QCOMPARE(bad.exitCode, 65);
        QVERIFY2(bad.err.contains("both named"), qPrintable(bad.err));
        QVERIFY(!QFileInfo::exists(dir.filePath("no.json")));
    }

    // Issue 31, points 4 and 14, on the command line: an obstacle 9,877 km from the box is an error, not a note;
    // a problem with an imported obstacle names the input's line (CSV) or feature (GeoJSON) and column, not the
    // new mission's /obstacles/N, in lines of sane length (1e308 once printed as 309 digits, twice a line).
    void importErrorsNameTheInputAndStayShort_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("outside the box") << "outside-the-box.csv" << "outside-the-box.csv:2: error: row 1 (\"mast\") at 22.000000, 14.000000 is 9877 km outside";
        QTest::newRow("csv radius") << "huge-radius.csv" << "huge-radius.csv:2: error: row 1, radius_m: 1e+308 m is outside";
        QTest::newRow("geojson radius") << "huge-radius.geojson" << "huge-radius.geojson: /features/1/properties/radius_m: error: 1e+308 m";
        QTest::newRow("not utf-8") << "not-utf8-name.csv" << "not-utf8-name.csv:2: error: row 1: its name";
    }
    void importErrorsNameTheInputAndStayShort() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QString out = dir.filePath("new.json");
        const Run r = cli({"import-obstacles", sourcePath("tests/fixtures/import/" + file), "--mission", sourcePath("tests/fixtures/small.mission.json"), "--out", out});
        QCOMPARE(r.exitCode, 65);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        QVERIFY2(!r.err.contains("/obstacles/"), qPrintable(r.err));
        for (const QString& line : r.err.split('\n')) QVERIFY2(line.size() < 400, qPrintable(line.left(200)));
        QVERIFY2(!r.err.contains(QRegularExpression("[0-9]{20}")), qPrintable(r.err.left(400)));
        QVERIFY(!QFileInfo::exists(out));
    }

    // Issue 31, point 11: a box whose rectangle in the local frame is inverted (a box 340 degrees of longitude wide
    // comes out so) gave a negative column count, whose product with the rows passed "<= 16e6" into std::vector.
    void aDemOverAnInvertedBoxIsRefusedNotAllocated() {
        const LocalFrame frame({12.233106, 109.114506});
        for (const auto& hi : {Eigen::Vector2d(-100, 200), Eigen::Vector2d(200, -100), Eigen::Vector2d(-100, -200)}) {
            Diagnostics d;
            std::shared_ptr<GridTerrain> t;
            try {
                t = loadDemTerrain(sourcePath("maps/orchard-dem.tif").toStdString(), frame, {0, 0}, hi, "m.json", d);
            } catch (const std::exception& e) {
                QFAIL(e.what());
            }
            QVERIFY(!t);
            QVERIFY2(d.toString().find("no DEM is sampled over that") != std::string::npos, d.toString().c_str());
        }
    }

    // Issue 31, point 6: a kill during the file-by-file fallback (a folder holding a subfolder) left a mixed plan
    // (trial 102 of 200: a new UAV1.waypoints beside the rest of the earlier plan). The fallback is journaled:
    // killed at each of its steps in turn, the folder is, once a reader has looked at it, one whole plan: the
    // earlier one wherever the journal was left, else the earlier or the new one. Bounded by its steps.
    void aKillAtEveryStepOfTheFileByFileFallbackLeavesOneWholePlan() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(QDir().mkpath(dir + "/maps"));
        const FolderChange earlier{{{"A.txt", "a1"}, {"B.txt", "b1"}, {"C.txt", "c1"}}, {}};
        const FolderChange later{{{"A.txt", "a2"}, {"B.txt", "b2"}, {"D.txt", "d2"}}, {}};  // C.txt removed
        QVERIFY(commitFolder(dir.toStdString(), earlier).ok);
        const QString earlierManifest = readText(dir + "/MANIFEST.txt");
        int journaled = 0, mixedBeforeRecovery = 0, step = 1;
        QString why;
        for (; step <= 50; ++step) {
            if (!killAtStep(step, [&] { commitFolder(dir.toStdString(), later); })) break;
            const bool journal = QFileInfo::exists(dir + "/" + kFolderJournal);
            mixedBeforeRecovery += (readText(dir + "/A.txt") == "a2") != (readText(dir + "/B.txt") == "b2");
            const FolderRecovery back = recoverFolder(dir.toStdString());
            QVERIFY2(back.ok, back.message.c_str());
            QCOMPARE(back.found, journal);
            if (journal) {
                ++journaled;
                QVERIFY2(back.message.find("the earlier files were put back") != std::string::npos, back.message.c_str());
                QCOMPARE(readText(dir + "/MANIFEST.txt"), earlierManifest);
            }
            QVERIFY2(oneWholePlan(dir, "maps", &why), qPrintable(QString("step %1: %2").arg(step).arg(why)));
            if (readText(dir + "/MANIFEST.txt") != earlierManifest) QVERIFY(commitFolder(dir.toStdString(), earlier).ok);
        }
        QVERIFY2(step > 5 && step <= 50, qPrintable(QString::number(step)));  // it ran to its end before 50 steps
        QVERIFY(journaled >= 4);
        QVERIFY(mixedBeforeRecovery >= 1);  // what a reader would have met without the journal
        QVERIFY2(oneWholePlan(dir, "maps", &why), qPrintable(why));
        QCOMPARE(readText(dir + "/D.txt"), QString("d2"));  // the last run, unkilled, put the later change in
        // A change to the folder rolls an interrupted one back first, and says so.
        QVERIFY(commitFolder(dir.toStdString(), earlier).ok);
        QVERIFY(killAtStep(3, [&] { commitFolder(dir.toStdString(), later); }));
        const FolderCommit c = commitFolder(dir.toStdString(), {{{"A.txt", "a3"}}, {}});
        QVERIFY2(c.ok && c.recovered.find("put back") != std::string::npos, c.recovered.c_str());
        QVERIFY2(oneWholePlan(dir, "maps", &why), qPrintable(why));
        QCOMPARE(entries(dir), QStringList({"A.txt", "MANIFEST.txt", "maps"}));
    }

    // A journal that names a path outside its change is not followed: nothing is moved, and the reader is told.
    void aForeignJournalIsNotFollowed() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}}, {}}).ok);
        writeText(parent.filePath("secret.txt"), "mine");
        writeText(dir + "/" + kFolderJournal, "A.txt\t../secret.txt\n");
        const FolderRecovery back = recoverFolder(dir.toStdString());
        QVERIFY(back.found && !back.ok);
        QCOMPARE(readText(dir + "/A.txt"), QString("a1"));
        QCOMPARE(readText(parent.filePath("secret.txt")), QString("mine"));
        QVERIFY(!commitFolder(dir.toStdString(), {{{"A.txt", "a2"}}, {}}).ok);
    }

    // Issue 31, point 8: files added to a plan (simulate's outputs) join its manifest, the plan's files still
    // listed, and only while the files they were made from are as they were read; a new plan removes them.
    void filesAddedToAPlanJoinItsManifest() {
        QTemporaryDir parent;
        const QString dir = parent.filePath("out");
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a1"}, {"B.txt", "b1"}}, {}}).ok);
        FolderChange add{{{"S.json", "s"}}, {}};
        add.keepListed = true;
        add.expect = {{"A.txt", sha256Hex("a1")}};
        const FolderCommit c = commitFolder(dir.toStdString(), add);
        QVERIFY2(c.ok, c.error.c_str());
        QCOMPARE(folderManifestFiles(dir.toStdString()), (std::vector<std::string>{"A.txt", "B.txt", "S.json"}));
        QString why;
        QVERIFY2(oneWholePlan(dir, "", &why), qPrintable(why));
        add.write = {{"S.json", "other"}};
        add.expect = {{"A.txt", sha256Hex("a-changed")}};
        const FolderCommit stale = commitFolder(dir.toStdString(), add);
        QVERIFY(!stale.ok && stale.error.find("changed since it was read") != std::string::npos);
        QCOMPARE(readText(dir + "/S.json"), QString("s"));
        QVERIFY(commitFolder(dir.toStdString(), {{{"A.txt", "a2"}}, {}}).ok);
        QCOMPARE(entries(dir), QStringList({"A.txt", "MANIFEST.txt"}));
        QCOMPARE(sha256Hex(""), std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QCOMPARE(sha256Hex(std::string(1000, 'a')), std::string("41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3"));
    }

    // Issue 31: make-sample-map renamed the image, then the DEM: a kill between left a new image beside the old DEM.
    // Now the pair is one journaled change: killed after the image went in, the next reader puts the old pair back.
    void aKillBetweenTheImageAndTheDemLeavesTheEarlierPair() {
        QTemporaryDir dir;
        const MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString());
        QVERIFY(l.ok);
        const std::string image = dir.filePath("ortho.tif").toStdString(), dem = dir.filePath("dem.tif").toStdString();
        std::string err;
        QVERIFY2(writeSampleMap(l.mission, image, dem, SampleMapOptions{}, &err), err.c_str());
        const QByteArray imageBefore = fileBytes(image), demBefore = fileBytes(dem);
        SampleMapOptions other;
        other.marginM = 12.0;  // another extent: both files differ
        QVERIFY(killAtStep(2, [&] { writeSampleMap(l.mission, image, dem, other, &err); }));  // after the image's rename
        QVERIFY(QFileInfo::exists(dir.filePath(kFolderJournal)));
        QVERIFY(fileBytes(image) != imageBefore && fileBytes(dem) == demBefore);  // the mix a reader met before
        Diagnostics d;
        const auto t = loadDemTerrain(dem, LocalFrame(l.mission.workspaceSw), {0, 0}, {10, 10}, "m.json", d);  // a reader
        QVERIFY2(t, d.toString().c_str());
        QVERIFY2(d.toString().find("the earlier files were put back") != std::string::npos, d.toString().c_str());
        QVERIFY(fileBytes(image) == imageBefore && fileBytes(dem) == demBefore);
        QVERIFY(!QFileInfo::exists(dir.filePath(kFolderJournal)));
        // Two folders cannot change as one: refused before anything is drawn.
        QVERIFY(!writeSampleMap(l.mission, image, dir.filePath("sub/dem.tif").toStdString(), other, &err));
        QVERIFY2(err.find("must be in one folder") != std::string::npos, err.c_str());
        QVERIFY(writeSampleMap(l.mission, image, dem, other, &err));
        QVERIFY(fileBytes(image) != imageBefore && fileBytes(dem) != demBefore);
    }

    // Issue 31, point 7: make-sample-map wrote straight onto its targets (GDAL CreateCopy): on a full disk the
    // earlier image was gone (a short file left). Now both are written beside the targets and renamed in whole.
    void aFullDiskLeavesTheEarlierSampleMapWhole() {
        QTemporaryDir dir;
        const MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString());
        QVERIFY(l.ok);
        const std::string image = dir.filePath("ortho.tif").toStdString(), dem = dir.filePath("dem.tif").toStdString();
        std::string err;
        QVERIFY2(writeSampleMap(l.mission, image, dem, SampleMapOptions{}, &err), err.c_str());
        const QByteArray imageBefore = fileBytes(image), demBefore = fileBytes(dem);
        QVERIFY(imageBefore.size() > 60000 && demBefore.size() > 20000);
        // A 40 KB limit: the image (about 140 KB) fails. 100 KB with a coarser map: the image fits, the DEM does not,
        // and neither target may be replaced.
        for (const rlim_t limitBytes : {rlim_t(40000), rlim_t(100000)}) {
            const pid_t child = ::fork();
            if (child == 0) {
                ::signal(SIGXFSZ, SIG_IGN);
                rlimit lim{};
                lim.rlim_cur = lim.rlim_max = limitBytes;
                ::setrlimit(RLIMIT_FSIZE, &lim);
                SampleMapOptions opt;
                opt.seed = 8;  // another map, so a replaced file would show
                if (limitBytes == 100000) {
                    opt.imageResolutionM = 0.3;  // about 20 KB
                    opt.demResolutionM = 0.1;    // about 1 MB
                }
                std::string why;
                const bool ok = writeSampleMap(l.mission, image, dem, opt, &why);
                ::_exit(ok ? 3 : why.find("as it was") != std::string::npos || why.find("as they were") != std::string::npos ? 0 : 4);
            }
            int status = 0;
            QCOMPARE(::waitpid(child, &status, 0), child);
            QVERIFY(WIFEXITED(status));
            QCOMPARE(WEXITSTATUS(status), 0);
            QVERIFY2(fileBytes(image) == imageBefore, "the earlier image was replaced or cut");
            QVERIFY2(fileBytes(dem) == demBefore, "the earlier DEM was replaced or cut");
            QCOMPARE(entries(dir.path()), QStringList({"dem.tif", "ortho.tif"}));
        }
    }

    // Issue 31, point 7: a valid 10 km box asked for 100,000^2 x 3 bytes (bad_alloc). The resolution is coarsened
    // to the pixel budget (here a small one, so the test stays fast: the default 16 million took 28 s).
    void aSampleMapOfALargeBoxStaysWithinItsBudget() {
        QTemporaryDir dir;
        MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/small.mission.json").toStdString());
        QVERIFY(l.ok);
        l.mission.workspaceNe = {l.mission.workspaceSw.latDeg + 0.0898, l.mission.workspaceSw.lonDeg + 0.0919};  // 10 km a side
        Diagnostics d;
        validateMission(l.mission, "m.json", d);
        QVERIFY2(!d.hasErrors(), d.toString().c_str());
        SampleMapOptions opt;
        opt.maxImagePixels = 250000;
        opt.maxDemSamples = 40000;
        SampleMapWritten w;
        std::string err;
        QVERIFY2(writeSampleMap(l.mission, dir.filePath("i.tif").toStdString(), dir.filePath("d.tif").toStdString(), opt, &err, &w), err.c_str());
        QVERIFY(double(w.imageWidth) * w.imageHeight <= opt.maxImagePixels && w.imageWidth > 400);
        QVERIFY(double(w.demWidth) * w.demHeight <= opt.maxDemSamples && w.demWidth > 150);
        QVERIFY(w.imageResolutionM > 19 && w.imageResolutionM < 22);  // 10 km + margins over 500 px
    }

    // Issue 31, point 5, for a DEM: a height no ground has (feet or centimetres read as metres, an unset nodata of
    // -3.4e38) was flown over and written into the files as an altitude our own readers refuse.
    void aDemHeightOffTheEarthIsRefusedByWhere() {
        QTemporaryDir dir;
        const LocalFrame frame({12.233106, 109.114506});
        for (const float bad : {20000.0f, -3.4e38f}) {
            const std::string path = dir.filePath(QString("dem%1.tif").arg(bad > 0 ? "high" : "nodata")).toStdString();
            GDALAllRegister();
            const int w = 160, h = 120;  // 1e-5 degrees a pixel (about 1.1 m), around the small mission's 78 x 51 m box
            GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.c_str(), w, h, 1, GDT_Float32, nullptr);
            QVERIFY(ds);
            double gt[6] = {109.1142, 1e-5, 0, 12.2339, 0, -1e-5};
            ds->SetGeoTransform(gt);
            OGRSpatialReference wgs;
            wgs.importFromEPSG(4326);
            ds->SetSpatialRef(&wgs);
            std::vector<float> heights(size_t(w) * h, 100.0f);
            heights[size_t(60) * w + 80] = bad;  // inside the box
            QVERIFY(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, heights.data(), w, h, GDT_Float32, 0, 0, nullptr) == CE_None);
            GDALClose(ds);
            Diagnostics d;
            const auto t = loadDemTerrain(path, frame, {0, 0}, {77.5, 50.5}, "m.json", d);
            QVERIFY2(!t, d.toString().c_str());
            QVERIFY2(d.toString().find("outside -500 .. 9000 m") != std::string::npos && d.toString().find("near 12.23") != std::string::npos,
                     d.toString().c_str());
        }
    }

    void collidingDroneNamesAreRefusedBeforePlanning() {
        QTemporaryDir dir;
        const QString mission = smallMission(dir.path(), [](QJsonObject& m) {
            QJsonObject f = m["formation"].toObject();
            QJsonArray d = f["drones"].toArray();
            const char* names[] = {"UAV 1", "UAV_1", "UAV/1"};
            for (int i = 0; i < 3; ++i) {
                QJsonObject o = d[i].toObject();
                o["name"] = names[i];
                d[i] = o;
            }
            f["drones"] = d;
            m["formation"] = f;
        });
        const Run r = cli({"plan", "--start-utc", "12:00:00", mission, "--out", dir.filePath("out"), "--quiet"});
        QCOMPARE(r.exitCode, 65);
        QVERIFY2(r.err.contains("\"UAV 1\" and \"UAV_1\" would both be written to UAV_1.waypoints"), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(dir.filePath("out/UAV_1.waypoints")));
    }

    void anEmptyFormatSaysSo() {
        QTemporaryDir dir;
        const QString mission = smallMission(dir.path(), [](QJsonObject& m) { m["format"] = ""; });
        const Run r = cli({"validate", mission});
        QCOMPARE(r.exitCode, 65);
        QVERIFY2(r.err.contains("/format: error: the format is empty"), qPrintable(r.err));
    }

    void aReadOnlyOutputFolderSaysNothingWasRemoved() {
        QTemporaryDir dir;
        const QString mission = smallMission(dir.path());
        const QString out = dir.filePath("out");
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", mission, "--out", out, "--quiet"}).exitCode, 0);
        const QStringList before = entries(out);
        QVERIFY(before.contains("UAV1.waypoints"));
        // An unsafe plan (a wall across the box) into the same folder, now read-only.
        const QString wall = sourcePath("tests/fixtures/wall.mission.json");
        QVERIFY(::chmod(out.toUtf8().constData(), 0555) == 0);
        const Run r = cli({"plan", "--start-utc", "12:00:00", wall, "--out", out, "--quiet", "--iterations", "5", "--particles", "10"});
        ::chmod(out.toUtf8().constData(), 0755);
        QCOMPARE(r.exitCode, 74);
        QVERIFY2(r.err.contains("read-only"), qPrintable(r.err));
        QVERIFY2(!r.err.contains(": removed"), qPrintable(r.err));  // no file is said to be removed
        QVERIFY2(r.err.contains("nothing was written or removed"), qPrintable(r.err));
        QCOMPARE(entries(out), before);
    }

    void aPlanWithRenamedDronesLeavesNoFileOfTheEarlierPlan() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        QCOMPARE(cli({"plan", "--start-utc", "12:00:00", smallMission(dir.path()), "--out", out, "--quiet"}).exitCode, 0);
        const QString renamed = smallMission(dir.path(), [](QJsonObject& m) {
            QJsonObject f = m["formation"].toObject();
            QJsonArray d = f["drones"].toArray();
            QJsonObject o = d[2].toObject();
            o["name"] = "Tail";
            d[2] = o;
            f["drones"] = d;
            m["formation"] = f;
        });
        const Run r = cli({"plan", "--start-utc", "12:00:00", renamed, "--out", out, "--quiet"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList now = entries(out);
        QVERIFY2(now.contains("Tail.waypoints") && !now.contains("UAV3.waypoints") && !now.contains("UAV3.plan"), qPrintable(now.join(' ')));
        QVERIFY2(r.err.contains("UAV3.waypoints: removed"), qPrintable(r.err));
        QCOMPARE(entries(dir.path()), QStringList({"mission.json", "out"}));  // no staging folder left beside it
    }

    void groundStationReproducersNameTheField_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QFile manifest(sourcePath("tests/fixtures/reproducers/EXPECTED.tsv"));
        QVERIFY(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
        while (!manifest.atEnd()) {
            const QString line = QString::fromUtf8(manifest.readLine()).trimmed();
            if (line.isEmpty() || line.startsWith('#')) continue;
            const QStringList cols = line.split('\t');
            QTest::newRow(qPrintable(cols[0])) << cols[0] << cols.value(1);
        }
    }

    void groundStationReproducersNameTheField() {
        // Each once crashed inspect (NaN into the terrain's indexing) or escaped as "internal error" (exit 70).
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const QString path = sourcePath("tests/fixtures/" + file);
        const Run r = cli({"inspect", path, "--mission", sourcePath("tests/fixtures/small.mission.json")});
        const QString all = r.out + r.err;
        QVERIFY2(r.exitCode == 65 || r.exitCode == 0 || r.exitCode == 2, qPrintable(QString("exit %1: %2").arg(r.exitCode).arg(all)));
        QVERIFY2(!all.contains("internal error") && !all.contains("nan") && !all.contains("inf "), qPrintable(all));
        QVERIFY2(r.err.contains(path + expected) || r.err.contains(expected), qPrintable("expected \"" + expected + "\" in: " + r.err));
    }

    void inspectSaysAPathWithoutLegsIsNotFlyable() {
        QTemporaryDir dir;
        const QString wp = dir.filePath("home-only.waypoints");
        writeText(wp, "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t12.2332\t109.1147\t0\t1\n");
        const Run r = cli({"inspect", wp, "--mission", sourcePath("tests/fixtures/small.mission.json")});
        QVERIFY2(!r.out.contains("1000000000") && !r.out.contains("clear of every obstacle"), qPrintable(r.out));
        QVERIFY2(r.exitCode == 2 || r.exitCode == 65, qPrintable(r.out + r.err));
    }
};

QTEST_GUILESS_MAIN(TestReliability)
#include "tst_reliability.moc"
