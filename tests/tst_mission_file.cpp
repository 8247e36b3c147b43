#include "TestPaths.h"

#include "base/Diagnostic.h"
#include "mission/MissionJson.h"

#include <QtTest>
#include <QTemporaryDir>

using namespace fp;

class TestMissionFile : public QObject {
    Q_OBJECT
private slots:
    void aDiagnosticReadsAsSentences() {
        // The JSON parser's messages end without a full stop; the fix must still read as a sentence of its own.
        Diagnostic bare{Diagnostic::Severity::Error, "m.json", "", 3, "unexpected end of input", "close the bracket."};
        QCOMPARE(QString::fromStdString(bare.toString()), QString("m.json:3: error: unexpected end of input. Fix: close the bracket."));
        Diagnostic ended{Diagnostic::Severity::Error, "m.json", "/seed", 0, "seed must be whole.", "give an integer."};
        QCOMPARE(QString::fromStdString(ended.toString()), QString("m.json: /seed: error: seed must be whole. Fix: give an integer."));
    }
    void sampleMissionLoads() {
        const MissionLoad l = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        QCOMPARE(l.mission.obstacles.size(), size_t(36));
        QCOMPARE(l.mission.drones.size(), size_t(3));
        QCOMPARE(l.mission.drones[0].offsetM.y(), 2.0);
        QCOMPARE(l.mission.optimizer.particles, 100);
        QCOMPARE(l.mission.altitudeBandM.minM, 4.0);
        QVERIFY(l.mission.terrain.kind == TerrainSpec::Kind::Dem);  // its generated DEM, beside it
        QVERIFY(QFileInfo(QString::fromStdString(l.mission.terrain.demFile)).isFile());
        QVERIFY(QFileInfo(QString::fromStdString(l.mission.imageryFile)).isFile());
        QVERIFY(l.mission.reference.has_value());
        QCOMPARE(l.diagnostics.items.size(), size_t(0));
    }

    void sharedSceneLoadsAsItIs() {
        REQUIRE_SHARED();
        const MissionLoad l = loadMissionFile(sharedPath("scenes/orchard.json").toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        QVERIFY(l.mission.fromScene);
        QCOMPARE(l.mission.obstacles.size(), size_t(36));
        QCOMPARE(l.mission.obstacles[34].kind, std::string("pole"));
        QCOMPARE(l.mission.obstacles[34].danger, 2.0);
        QVERIFY(!l.mission.obstacles[35].inspect);
        QCOMPARE(l.mission.drones[2].safeRadiusM, 0.5);
        QCOMPARE(l.mission.reference->formationDiscM, 76.664);
        // The bundled sample is that scene in our own format: same obstacles, same numbers.
        const MissionLoad sample = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
        for (size_t i = 0; i < l.mission.obstacles.size(); ++i) {
            QCOMPARE(sample.mission.obstacles[i].center.latDeg, l.mission.obstacles[i].center.latDeg);
            QCOMPARE(sample.mission.obstacles[i].radiusM, l.mission.obstacles[i].radiusM);
            QCOMPARE(sample.mission.obstacles[i].heightM, l.mission.obstacles[i].heightM);
        }
    }

    void saveThenLoadGivesTheSameMission() {
        MissionLoad l = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
        QVERIFY(l.ok);
        l.mission.takeoffHeadingDeg = 30.0;
        l.mission.turnWithHeading = false;
        l.mission.optimizer.paramsJson = "{\"inertia\":\"constant\"}";
        QTemporaryDir dir;
        const std::string path = dir.filePath("m.json").toStdString();
        std::string err;
        QVERIFY(saveMissionFile(l.mission, path, &err));
        const MissionLoad back = loadMissionFile(path);
        QVERIFY2(back.ok, back.errorString().c_str());
        QCOMPARE(missionToJsonText(back.mission), missionToJsonText(l.mission));
        QCOMPARE(*back.mission.takeoffHeadingDeg, 30.0);
        QVERIFY(!back.mission.turnWithHeading);
    }

    void atomicSaveKeepsTheOldFileOnFailure() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("m.json").toStdString();
        MissionLoad l = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
        std::string err;
        QVERIFY(saveMissionFile(l.mission, path, &err));
        // Saving into a folder that does not exist fails cleanly and names the file.
        QVERIFY(!saveMissionFile(l.mission, dir.filePath("missing/m.json").toStdString(), &err));
        QVERIFY(err.find("missing/m.json") != std::string::npos);
        QVERIFY(loadMissionFile(path).ok);
        // No temporary files are left behind.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void unknownFieldIsAWarningNotAnError() {
        QFile f(sourcePath("tests/fixtures/small.mission.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        text.replace("\"waypoints\"", "\"colour\": \"red\", \"waypoints\"");
        const MissionLoad l = loadMissionText(text.toStdString(), "x.json");
        QVERIFY(l.ok);
        QCOMPARE(l.diagnostics.items.size(), size_t(1));
        QVERIFY(!l.diagnostics.items[0].isError());
        QCOMPARE(l.diagnostics.items[0].field, std::string("/colour"));
    }

    void malformedFixturesEachGiveAClearError_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QFile manifest(sourcePath("tests/fixtures/bad/EXPECTED.tsv"));
        QVERIFY(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
        int rows = 0;
        while (!manifest.atEnd()) {
            const QString line = QString::fromUtf8(manifest.readLine()).trimmed();
            if (line.isEmpty() || line.startsWith('#')) continue;
            const QStringList cols = line.split('\t');
            QTest::newRow(qPrintable(cols[0])) << cols[0] << cols.value(1);
            ++rows;
        }
        QVERIFY(rows >= 15);
    }

    void malformedFixturesEachGiveAClearError() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const std::string path = sourcePath("tests/fixtures/bad/" + file).toStdString();
        const MissionLoad l = loadMissionFile(path);
        QVERIFY(!l.ok);
        QVERIFY(l.diagnostics.hasErrors());
        const std::string text = l.errorString();
        QVERIFY2(text.find(path) != std::string::npos, ("the message must name the file: " + text).c_str());
        QVERIFY2(text.find(expected.toStdString()) != std::string::npos, ("expected \"" + expected.toStdString() + "\" in: " + text).c_str());
        QVERIFY2(text.find("Fix:") != std::string::npos, ("the message must say how to fix it: " + text).c_str());
        // However long the bad value (a 20 KB array, a name pasted twice), the message quotes only its start.
        QVERIFY2(text.size() < 2000, ("the message must stay short, not paste the value: " + text.substr(0, 300)).c_str());
    }

    // Issue 31, point 13: docs/mission-format.md and the check agree on the seed's range, 0 .. 2^53 - 1 (as --seed),
    // and a whole number past it is not rounded into it (2^53 + 1 reads as 2^53 in a double).
    void theSeedRangeIsTheDocumentedOne() {
        QFile doc(sourcePath("docs/mission-format.md"));
        QVERIFY(doc.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(doc.readAll()).contains("| `seed` | whole number 0 .. 2^53 - 1 (9,007,199,254,740,991) |"));
        QFile f(sourcePath("tests/fixtures/small.mission.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY(text.contains("\"seed\": 1,"));
        auto withSeed = [&](const char* seed) { return loadMissionText(QString(text).replace("\"seed\": 1,", QString("\"seed\": %1,").arg(seed)).toStdString(), "s.json"); };
        const MissionLoad top = withSeed("9007199254740991");
        QVERIFY2(top.ok, top.errorString().c_str());
        QCOMPARE(top.mission.seed, std::uint64_t(9007199254740991ULL));
        QCOMPARE(withSeed("0").mission.seed, std::uint64_t(0));
        QCOMPARE(withSeed("1e3").mission.seed, std::uint64_t(1000));
        for (const char* bad : {"9007199254740992", "9007199254740993", "18446744073709551615", "-1", "1.5", "1e16"}) {
            const MissionLoad l = withSeed(bad);
            QVERIFY2(!l.ok && l.errorString().find("/seed: error: the seed") != std::string::npos &&
                         l.errorString().find("0 to 9007199254740991") != std::string::npos,
                     (std::string(bad) + ": " + l.errorString()).c_str());
        }
    }

    void missingFileIsAnError() {
        const MissionLoad l = loadMissionFile("/nonexistent/mission.json");
        QVERIFY(!l.ok);
        QVERIFY(l.errorString().find("no such file") != std::string::npos);
    }

    void noInputCrashesTheLoader() {
        // Random bytes, and every prefix of a real file: all must come back as diagnostics.
        QFile f(sourcePath("tests/fixtures/small.mission.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const std::string text = f.readAll().toStdString();
        for (size_t n = 0; n < text.size(); n += 37) {
            const MissionLoad l = loadMissionText(text.substr(0, n), "prefix.json");
            QVERIFY(!l.ok);
        }
        std::string mutated = text;
        for (size_t i = 0; i < 300; ++i) {
            mutated[(i * 7919) % mutated.size()] = char("0-:,{}[]\"e9"[i % 11]);
            (void)loadMissionText(mutated, "mutated.json");
        }
    }
};

QTEST_APPLESS_MAIN(TestMissionFile)
#include "tst_mission_file.moc"
