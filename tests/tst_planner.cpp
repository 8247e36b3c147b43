#include "Sanitizers.h"
#include "TestPaths.h"

#include "cost/RangeTerm.h"
#include "cost/TurnTerm.h"
#include "formation/HeadingTurn.h"
#include "geometry/SegmentCircle.h"
#include "mission/MissionJson.h"
#include "plan/PlanReport.h"
#include "plan/Planner.h"
#include "raster/GeoRaster.h"
#include "study/SceneGenerator.h"

#include <QtTest>

#include <nlohmann/json.hpp>

using namespace fp;

namespace {
// Whether segments ab and cd cross strictly inside both (plan view).
bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
    const Eigen::Vector2d r = b - a, s = d - c, q = c - a;
    const double den = r.x() * s.y() - r.y() * s.x();
    if (std::abs(den) < 1e-12) return false;
    const double t = (q.x() * s.y() - q.y() * s.x()) / den, u = (q.x() * r.y() - q.y() * r.x()) / den;
    return t > 0 && t < 1 && u > 0 && u < 1;
}

Mission loadOrFail(const QString& rel) {
    const MissionLoad l = loadMissionFile(sourcePath(rel).toStdString());
    if (!l.ok) qFatal("%s", l.errorString().c_str());
    return l.mission;
}
// Issue 30: a formation that follows its path, checked from the drones' positions. The formation turns no more
// than its path (and no heading_turn finding), no centroid leg is stacked, no drone's track crosses another's in
// plan view, and UAV1's bearing from the centroid, unwrapped step by step, spans less than maxSpanDeg.
void checkTheFormationFollowsItsPath(const PlanResult& r, double maxSpanDeg) {
    const HeadingTurn& t = r.audit.headingTurn;
    QVERIFY2(t.formationDeg <= t.pathDeg + kHeadingTurnToleranceDeg, qPrintable(QString("formation %1 deg, path %2").arg(t.formationDeg).arg(t.pathDeg)));
    for (const auto& f : r.verdict.findings) QVERIFY2(f.kind != "heading_turn", f.message.c_str());
    const auto& c = r.path.centroid;
    for (size_t j = 0; j + 1 < c.size(); ++j)
        QVERIFY2((c[j + 1] - c[j]).norm() >= kStackedLegM, qPrintable(QString("leg %1 is %2 m").arg(j).arg((c[j + 1] - c[j]).norm())));
    const auto& d = r.path.drones;
    for (size_t i = 0; i < d.size(); ++i)
        for (size_t k = i + 1; k < d.size(); ++k)
            for (size_t a = 0; a + 1 < d[i].size(); ++a)
                for (size_t b = 0; b + 1 < d[k].size(); ++b)
                    QVERIFY2(!segmentsCross(d[i][a].head<2>(), d[i][a + 1].head<2>(), d[k][b].head<2>(), d[k][b + 1].head<2>()),
                             qPrintable(QString("drone %1 leg %2 crosses drone %3 leg %4").arg(i + 1).arg(a).arg(k + 1).arg(b)));
    double u = 0, lo = 0, hi = 0, before = 0;
    for (size_t j = 0; j < c.size(); ++j) {
        const double bearing = bearingRad(c[j].head<2>(), d[0][j].head<2>());
        if (j > 0) u += std::remainder(bearing - before, 2 * M_PI);
        before = bearing;
        lo = std::min(lo, u);
        hi = std::max(hi, u);
    }
    QVERIFY2((hi - lo) * 180 / M_PI < maxSpanDeg, qPrintable(QString("UAV1's bearing from the centroid spans %1 degrees").arg((hi - lo) * 180 / M_PI)));
}

} // namespace

class TestPlanner : public QObject {
    Q_OBJECT
    static void osbsScenes() {
        QTest::addColumn<QString>("file");
        QTest::newRow("line abreast") << "maps/osbs-029.mission.json";
        QTest::newRow("triangle") << "maps/osbs-029-triangle.mission.json";
    }
private slots:
    void generatedScenesAreReadyToFly_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<int>("seed");
        for (const char* kind : {"hill-orchard", "farm"})
            for (int s = 1; s <= 5; ++s) QTest::newRow(qPrintable(QString("%1 %2").arg(kind).arg(s))) << QString(kind) << s;
    }

    // Scenes nobody tuned for (docs/results.md): the hill's flanks and the farm's 1.4 km legs stay in band.
    void generatedScenesAreReadyToFly() {
        QFETCH(QString, kind);
        QFETCH(int, seed);
        Mission m;
        std::string err;
        QVERIFY2(generateMission(kind.toStdString(), std::uint64_t(seed), m, &err), err.c_str());
        const PlanResult r = planMission(m);
        QVERIFY2(r.status == PlanStatus::ReadyToFly, r.message.c_str());
        QVERIFY(r.audit.heightsInBand && r.audit.minHeightAboveTerrainM >= 3.99 && r.audit.maxHeightAboveTerrainM <= 5.01);
        // The waypoint count follows the ground: no route leg longer than a straight leg can stay in band over.
        const double legM = longestLegInBandM(*r.workspace);
        QVERIFY(legM > 0);
        QVERIFY(r.waypoints >= m.waypoints);
        QVERIFY(r.waypoints + 1 >= int(std::ceil(r.route.lengthM / legM)));
    }

    // The scenes drawn over the NEON tile: a line-abreast formation 6 m wide among five pines, and (drawn after
    // the planner's constants were chosen, so not tuned to them) the paper's triangle among eight.
    void osbsSceneIsReadyAndNearTheFormationsShortestPath_data() { osbsScenes(); }
    void osbsSceneIsReadyAndNearTheFormationsShortestPath() {
        QFETCH(QString, file);
        const Mission m = loadOrFail(file);
        QVERIFY(m.reference && m.reference->formationDiscM > 0);
        for (std::uint64_t seed : {1, 2, 3}) {
            PlanOptions opt;
            opt.seed = seed;
            const PlanResult r = planMission(m, opt);
            QVERIFY2(r.status == PlanStatus::ReadyToFly, r.message.c_str());
            QVERIFY2(r.audit.centroidLengthM <= 1.10 * m.reference->formationDiscM, qPrintable(QString::number(r.audit.centroidLengthM)));
        }
    }

    // Issue 30: on the real tile, as drawn and with the take-off moved 0.7 m north (as on the sample below).
    void osbsSceneTurnsNoMoreThanItsPath_data() { osbsScenes(); }
    void osbsSceneTurnsNoMoreThanItsPath() {
        REQUIRE_SHARED();
        QFETCH(QString, file);
        Mission m = loadOrFail(file);
        QVERIFY2(QFileInfo::exists(QString::fromStdString(m.imageryFile)), m.imageryFile.c_str());
        for (double northDeg : {0.0, 6.3e-6}) {
            m.takeoff.latDeg += northDeg;
            for (std::uint64_t seed : {1, 2, 3}) {
                PlanOptions opt;
                opt.seed = seed;
                const PlanResult r = planMission(m, opt);
                QVERIFY2(r.status == PlanStatus::ReadyToFly, r.message.c_str());
                checkTheFormationFollowsItsPath(r, 180.0);
                if (QTest::currentTestFailed()) return;
            }
        }
    }

    // Issue 30: the sample with its take-off typed as 12.2332, 109.11456 (0.7 m from the sample's). Before, seed 1
    // spun the formation a full turn (UAV1's bearing 71, 107, 143, ... 359, 35, 71) beside two waypoints 3 cm apart
    // and called it ready to fly.
    void aTakeOffMovedSlightlyDoesNotSpinTheFormation() {
        Mission m = loadOrFail("maps/orchard.mission.json");
        m.takeoff = {12.2332, 109.11456};
        for (std::uint64_t seed : {1, 2, 3}) {
            PlanOptions opt;
            opt.seed = seed;
            const PlanResult r = planMission(m, opt);
            QVERIFY2(r.status == PlanStatus::ReadyToFly, r.message.c_str());
            // The path runs between 39 and 95 degrees: the formation never faces further apart than that.
            checkTheFormationFollowsItsPath(r, 90.0);
            if (QTest::currentTestFailed()) return;
        }
    }

    // Issue 30 point 4: the sample with one obstacle 28 m in radius and 6 m tall across the box. No path stays in
    // the band (the formation must climb over it), so every best is collision-free and out of band, ranked by its
    // metres outside the band: convergence.csv's best_fitness (J plus the penalties) rose from 6,797 at iteration 50
    // to 215,511 at 60 as the band violation fell and J_safe (the scoring margin over the top) jumped, and the app
    // said "unsafe penalty 1000.00" beside "collision-free". The recorded best never rises under the cost it is
    // ranked by, the report says which cost that is, and the final terms agree with the verdict.
    void theRecordedBestNeverGetsWorseUnderItsOwnCost() {
        SKIP_UNDER_SANITIZERS("plans poor paths, about a minute under ASan");
        Mission m = loadOrFail("maps/orchard.mission.json");
        ObstacleSpec wall;
        wall.name = "big";
        wall.kind = "building";
        wall.center = {0.5 * (m.workspaceSw.latDeg + m.workspaceNe.latDeg), 0.5 * (m.workspaceSw.lonDeg + m.workspaceNe.lonDeg)};
        wall.radiusM = 28.0;
        wall.heightM = 6.0;
        m.obstacles = {wall};
        PlanOptions opt;
        opt.seed = 1;
        const PlanResult r = planMission(m, opt);
        QCOMPARE(int(r.verdict.level), int(PlanStatus::NotReady));
        const auto& history = r.optimizer.history;
        QCOMPARE(history.size(), size_t(101));
        // The case the issue saw: J plus the penalties rises somewhere while the best improves by the ranking.
        bool penalisedRose = false;
        for (size_t k = 1; k < history.size(); ++k) penalisedRose = penalisedRose || history[k].best.fitness() > history[k - 1].best.fitness();
        QVERIFY(penalisedRose);
        // What betterThan ranks a best under, from its own fields: 2 in collision, 1 out of band, 0 feasible.
        auto tier = [](const Fitness& c) { return c.feasible ? 0 : !c.collisionFree || c.violation > 0 ? 2 : 1; };
        const char* tierName[] = {"cost", "band_violation_m", "collision_m"};
        const auto report = nlohmann::json::parse(planReportJson(m, r, {}));
        const auto& curve = report.at("best_cost_per_iteration");
        QCOMPARE(curve.size(), history.size());
        for (size_t k = 1; k < history.size(); ++k) {
            QVERIFY(tier(history[k].best) <= tier(history[k - 1].best));
            if (tier(history[k].best) == tier(history[k - 1].best))
                QVERIFY2(curve[k].get<double>() <= curve[k - 1].get<double>(),
                         qPrintable(QString("iteration %1: best %2 after %3").arg(k).arg(curve[k].get<double>()).arg(curve[k - 1].get<double>())));
        }
        // Each number says which cost it is under, and convergence.csv says the same.
        QVERIFY(report.contains("best_ranked_by_per_iteration"));
        const auto& names = report.at("best_ranked_by_per_iteration");
        const QStringList rows = QString::fromStdString(convergenceCsv(r)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), int(history.size()) + 1);
        const QStringList header = rows[0].split(',');
        const int byColumn = int(header.indexOf("ranked_by")), bestColumn = int(header.indexOf("best"));
        QVERIFY2(byColumn >= 0 && bestColumn >= 0, qPrintable(rows[0]));
        for (size_t k = 0; k < history.size(); ++k) {
            QCOMPARE(QString::fromStdString(names[k].get<std::string>()), QString(tierName[tier(history[k].best)]));
            const QStringList cells = rows[int(k) + 1].split(',');
            QCOMPARE(cells[byColumn], QString(tierName[tier(history[k].best)]));
            QVERIFY(std::abs(cells[bestColumn].toDouble() - curve[k].get<double>()) <= 1e-6 * std::max(1.0, std::abs(curve[k].get<double>())));
        }
        // The plan's own terms agree with the verdict: collision-free, out of band (by the figure the audit found).
        const auto& cost = report.at("cost");
        QCOMPARE(cost.at("collision_free").get<bool>(), true);
        QCOMPARE(cost.at("feasible").get<bool>(), false);
        QCOMPARE(QString::fromStdString(cost.at("ranked_by").get<std::string>()), QString("band_violation_m"));
        QVERIFY(cost.at("band_violation_m").get<double>() > 0);
        bool outOfBand = false;
        for (const auto& f : r.verdict.findings) {
            QVERIFY2(f.severity != FindingSeverity::Safety, f.message.c_str());
            outOfBand = outOfBand || f.kind == "altitude_band";
        }
        QVERIFY(outOfBand);
    }

    void osbsSceneLiesOnTheTile_data() { osbsScenes(); }
    void osbsSceneLiesOnTheTile() {
        REQUIRE_SHARED();
        QFETCH(QString, file);
        const Mission m = loadOrFail(file);
        QVERIFY2(QFileInfo::exists(QString::fromStdString(m.imageryFile)), m.imageryFile.c_str());
        Diagnostics diags;
        const auto tile = GeoRaster::open(m.imageryFile, diags);
        QVERIFY2(tile, diags.toString().c_str());
        auto onTile = [&](const GeoPoint& g) {
            double px = 0, py = 0;
            return tile->geoToPixel(g, px, py) && px >= 0 && py >= 0 && px <= tile->width() && py <= tile->height();
        };
        for (const auto& o : m.obstacles) QVERIFY2(onTile(o.center), o.name.c_str());
        QVERIFY(onTile(m.workspaceSw) && onTile(m.workspaceNe) && onTile(m.takeoff) && onTile(m.landing));
    }

    void orchardIsSafeForSeedsOneToTen_data() {
        QTest::addColumn<int>("seed");
        for (int s = 1; s <= 10; ++s) QTest::newRow(qPrintable(QString("seed %1").arg(s))) << s;
    }

    // The planning core's bar, checked here independently of the planner's own audit.
    void orchardIsSafeForSeedsOneToTen() {
        QFETCH(int, seed);
        const Mission m = loadOrFail("maps/orchard.mission.json");
        PlanOptions opt;
        opt.seed = std::uint64_t(seed);
        const PlanResult r = planMission(m, opt);
        QVERIFY2(r.status == PlanStatus::ReadyToFly, r.message.c_str());
        const Workspace& ws = *r.workspace;
        QCOMPARE(r.path.drones.size(), size_t(3));
        for (size_t i = 0; i < r.path.drones.size(); ++i) {
            const auto& p = r.path.drones[i];
            const double safeR = ws.drones[i].safeRadiusM;
            for (size_t j = 0; j + 1 < p.size(); ++j) {
                const Eigen::Vector3d a = p[j], b = p[j + 1];
                // Straight legs keep the safe radius from every obstacle they fly below the top of.
                const int steps = 400;
                for (int s = 0; s <= steps; ++s) {
                    const Eigen::Vector3d q = a + (double(s) / steps) * (b - a);
                    for (const Obstacle& o : ws.obstacles)
                        if (q.z() < o.topM + safeR)
                            QVERIFY2((q.head<2>() - o.centerM).norm() >= o.radiusM + safeR - 1e-6, "a leg cuts a safety cylinder");
                    const double h = q.z() - ws.terrain->heightM(q.x(), q.y());
                    QVERIFY2(h >= ws.altitudeBandM.minM - 1e-6 && h <= ws.altitudeBandM.maxM + 1e-6,
                             qPrintable(QString("height %1 m above terrain is outside the band").arg(h)));
                }
            }
        }
        // The triangle's sides hold within 0.1 m at every waypoint.
        for (size_t w = 0; w < r.path.centroid.size(); ++w)
            for (size_t i = 0; i < 3; ++i)
                for (size_t k = i + 1; k < 3; ++k) {
                    const double nominal = (ws.drones[i].offsetM - ws.drones[k].offsetM).norm();
                    QVERIFY(std::abs((r.path.drones[i][w] - r.path.drones[k][w]).norm() - nominal) < 0.1);
                }
        // At most 3% longer than the scene's formation_disc_m reference.
        const double length = pathLengthM(r.path.centroid);
        QVERIFY2(length <= 1.03 * m.reference->formationDiscM, qPrintable(QString("centroid %1 m").arg(length)));
        // Every drone takes off and lands at its own offset spot.
        for (size_t i = 0; i < 3; ++i) {
            QVERIFY((r.path.drones[i].front().head<2>() - droneGroundSpot(ws, i, true)).norm() < 1e-9);
            QVERIFY((r.path.drones[i].back().head<2>() - droneGroundSpot(ws, i, false)).norm() < 1e-9);
        }
        QCOMPARE(r.evaluations, 100L * 101);
    }

    void sameSeedSamePlanOnAnyThreadCount() {
        Mission m = loadOrFail("tests/fixtures/small.mission.json");
        PlanOptions one, two;
        one.threads = 1;
        two.threads = 2;
        one.seed = two.seed = 5;
        const PlanResult a = planMission(m, one), b = planMission(m, two);
        QCOMPARE(a.path.centroid.size(), b.path.centroid.size());
        for (size_t j = 0; j < a.path.centroid.size(); ++j) QVERIFY(a.path.centroid[j] == b.path.centroid[j]);
        QCOMPARE(a.cost.total, b.cost.total);
    }

    // cost_weights.turn is optional and off by default: a file that says "turn": 0 plans as one without it, to
    // the byte (report.json but its wall time, convergence.csv); a weight enters the cost and the report.
    void theTurnWeightIsOffUnlessGiven() {
        const Mission m = loadOrFail("tests/fixtures/small.mission.json");
        nlohmann::json j = nlohmann::json::parse(missionToJsonText(m));
        QVERIFY(!j["cost_weights"].contains("turn"));
        j["cost_weights"]["turn"] = 0;
        const MissionLoad zero = loadMissionText(j.dump(), "zero.json");
        QVERIFY2(zero.ok, zero.errorString().c_str());
        j["cost_weights"]["turn"] = 2.0;
        const MissionLoad weighted = loadMissionText(j.dump(), "turn.json");
        QVERIFY2(weighted.ok, weighted.errorString().c_str());
        QCOMPARE(weighted.mission.weights.turn, 2.0);
        PlanOptions o;
        o.seed = 5;
        o.threads = 1;
        const PlanResult a = planMission(m, o), b = planMission(zero.mission, o), c = planMission(weighted.mission, o);
        auto report = [&](const PlanResult& r) {
            nlohmann::json k = nlohmann::json::parse(planReportJson(m, r, {}));
            k.erase("wall_time_s");
            return k.dump(1);
        };
        QCOMPARE(report(b), report(a));
        QCOMPARE(convergenceCsv(b), convergenceCsv(a));
        QVERIFY(!a.cost.terms.has("turn"));
        QVERIFY(convergenceCsv(a).find("turn") == std::string::npos);
        // Weighted: the term is in the cost, its column in convergence.csv, and it is what the turn measures.
        QVERIFY(c.cost.terms.has("turn"));
        QVERIFY(std::abs(c.cost.terms.value("turn") - 2.0 * pathTurnDeg(c.path.centroid)) < 1e-9 * std::max(1.0, c.cost.terms.value("turn")));
        QVERIFY(nlohmann::json::parse(planReportJson(weighted.mission, c, {}))["cost"].contains("turn"));
        QVERIFY(convergenceCsv(c).find(",mission,turn,") != std::string::npos);
        QVERIFY(c.cost.total != a.cost.total);
    }

    void aWallAcrossTheBoxIsReportedUnsafe() {
        const Mission m = loadOrFail("tests/fixtures/wall.mission.json");
        const PlanResult r = planMission(m);
        QCOMPARE(int(r.status), int(PlanStatus::Unsafe));
        QVERIFY(!r.route.found);
        QVERIFY2(r.message.find("No safe path") != std::string::npos, r.message.c_str());
        QVERIFY(!r.audit.problems.empty());
    }

    void cancelKeepsTheBestSoFar() {
        const Mission m = loadOrFail("maps/orchard.mission.json");
        PlanOptions opt;
        int seen = 0;
        opt.onIteration = [&](const IterationReport&) { ++seen; };
        opt.shouldStop = [&] { return seen >= 5; };
        const PlanResult r = planMission(m, opt);
        QCOMPARE(int(r.status), int(PlanStatus::Cancelled));
        QCOMPARE(r.optimizer.iterations, 4);
        QCOMPARE(r.path.centroid.size(), size_t(m.waypoints + 2));
        QVERIFY(r.message.find("Cancelled") != std::string::npos);
    }

    void theBestPathSoFarIsReportedAsItImproves() {
        const Mission m = loadOrFail("maps/orchard.mission.json");
        PlanOptions opt;
        std::vector<BestPathReport> seen;
        opt.onBestPath = [&](const BestPathReport& b) { seen.push_back(b); };
        const PlanResult r = planMission(m, opt);
        QVERIFY(seen.size() >= 2);  // the seeded start, then at least one improvement (the sample does improve)
        QVERIFY(seen.size() <= size_t(r.optimizer.iterations + 1));
        const PathProblem problem(r.workspace, m.waypoints);
        for (size_t k = 0; k < seen.size(); ++k) {
            QVERIFY(seen[k].workspace == r.workspace);
            QCOMPARE(seen[k].path.centroid.size(), size_t(m.waypoints + 2));
            QCOMPARE(seen[k].path.drones.size(), r.workspace->drones.size());
            // The decoded path is the one the report scores.
            const Fitness c = problem.cost().evaluate(seen[k].path);
            QVERIFY2(std::abs(c.fitness() - seen[k].report.best.fitness()) < 1e-9,
                     qPrintable(QString("report %1: %2 vs %3").arg(k).arg(c.fitness()).arg(seen[k].report.best.fitness())));
            if (k > 0) {
                QVERIFY(seen[k].report.iteration > seen[k - 1].report.iteration);
                QVERIFY(betterThan(seen[k].report.best, seen[k - 1].report.best));
            }
        }
        QCOMPARE(seen.back().report.best.fitness(), r.optimizer.best.fitness());
    }

    void invalidMissionIsRefusedWithItsReason() {
        Mission m = loadOrFail("tests/fixtures/small.mission.json");
        m.waypoints = 0;
        const PlanResult r = planMission(m);
        QCOMPARE(int(r.status), int(PlanStatus::Invalid));
        QVERIFY(r.message.find("/waypoints") != std::string::npos);
    }

    void withoutTheRouteSeedTheSwarmStillPlans() {
        SKIP_UNDER_SANITIZERS("plans poor paths, about a minute under ASan");
        // Literal start (Eq. 20 only): the result may be poor, but it is scored and audited honestly.
        Mission m = loadOrFail("tests/fixtures/small.mission.json");
        PlanOptions opt;
        opt.seedRoute = false;
        const PlanResult r = planMission(m, opt);
        QVERIFY(r.status == PlanStatus::ReadyToFly || r.status == PlanStatus::NotReady || r.status == PlanStatus::Unsafe);
        QVERIFY(!r.route.found);
        QCOMPARE(r.status == PlanStatus::Unsafe, !(r.cost.collisionFree && r.audit.safe));
        QCOMPARE(r.status == PlanStatus::ReadyToFly, r.cost.collisionFree && r.audit.safe && r.audit.heightsInBand);
    }

    void aPathEditedByHandIsJudgedAsAPlannedOne() {
        Mission m = loadOrFail("tests/fixtures/small.mission.json");
        const PlanResult base = planMission(m);
        QCOMPARE(int(base.status), int(PlanStatus::ReadyToFly));
        // The same centroid, reviewed: the same cost and verdict.
        const PlanResult same = reviewEditedPath(base, base.path.centroid);
        QCOMPARE(int(same.status), int(PlanStatus::ReadyToFly));
        QVERIFY(std::abs(same.cost.total - base.cost.total) < 1e-6);
        QCOMPARE(same.path.drones.size(), base.path.drones.size());
        // A waypoint dragged onto a tree's centre: unsafe, and the drones' paths follow the centroid.
        std::vector<Eigen::Vector3d> c = base.path.centroid;
        const Eigen::Vector2d tree = base.workspace->obstacles[0].centerM;
        const size_t j = c.size() / 2;
        c[j].head<2>() = tree;
        const PlanResult moved = reviewEditedPath(base, c);
        QCOMPARE(int(moved.status), int(PlanStatus::Unsafe));
        QVERIFY(moved.audit.minClearanceM < 0);
        QVERIFY((moved.path.drones[0][j].head<2>() - tree).norm() < 5.0);
        QVERIFY(moved.message.rfind("Edited by hand", 0) == 0);
        // One waypoint fewer: still a path from take-off to landing, judged.
        c = base.path.centroid;
        c.erase(c.begin() + long(j));
        const PlanResult fewer = reviewEditedPath(base, c);
        QCOMPARE(fewer.waypoints, base.waypoints - 1);
        QCOMPARE(fewer.path.drones[0].size(), c.size());
    }

    void planningFromAnEditedPathStartsThere() {
        SKIP_UNDER_SANITIZERS("plans poor paths, about a minute under ASan");
        Mission m = loadOrFail("tests/fixtures/small.mission.json");
        const PlanResult base = planMission(m);
        // One iteration from random starts (no route) against one iteration with the planned path as a start.
        m.seedRoute = false;
        PlanOptions one;
        one.iterations = 1;
        const PlanResult fromRandom = planMission(m, one);
        one.startCentroid = base.path.centroid;
        const PlanResult fromHere = planMission(m, one);
        QVERIFY2(fromHere.cost.fitness() <= base.cost.fitness() + 0.06, qPrintable(QString("%1 vs %2").arg(fromHere.cost.fitness()).arg(base.cost.fitness())));
        QVERIFY(fromRandom.cost.fitness() > fromHere.cost.fitness() + 1.0);
        // A path with another number of waypoints than the plan carries is resampled along its shape, still a start:
        // every other waypoint of the planned path keeps its shape and starts the swarm near it.
        std::vector<Eigen::Vector3d> half;
        for (size_t k = 0; k < base.path.centroid.size(); k += 2) half.push_back(base.path.centroid[k]);
        if ((base.path.centroid.size() - 1) % 2 != 0) half.push_back(base.path.centroid.back());
        one.startCentroid = half;
        const PlanResult resampled = planMission(m, one);
        QCOMPARE(resampled.path.centroid.size(), base.path.centroid.size());
        QVERIFY2(fromRandom.cost.fitness() > resampled.cost.fitness() + 1.0,
                 qPrintable(QString("%1 vs %2").arg(resampled.cost.fitness()).arg(fromRandom.cost.fitness())));
    }
};

QTEST_APPLESS_MAIN(TestPlanner)
#include "tst_planner.moc"
