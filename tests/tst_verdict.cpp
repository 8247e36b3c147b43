// The plan's verdict, level by level, on hand-built paths over a hand-built workspace (flat ground, one tree).
#include "TestMissions.h"
#include "TestPaths.h"

#include "interop/Kml.h"
#include "mission/MissionJson.h"
#include "mission/Validation.h"
#include "plan/Planner.h"
#include "plan/Untangle.h"
#include "plan/Verdict.h"

#include <QtTest>

using namespace fp;

namespace {

std::shared_ptr<Workspace> handWorkspace() {
    auto ws = std::make_shared<Workspace>();
    ws->boxMinM = {0, 0};
    ws->boxMaxM = {100, 60};
    ws->terrain = std::make_shared<FlatTerrain>(0.0);
    ws->drones = paperTriangle(0.5);
    ws->altitudeBandM = {4.0, 5.0};
    ws->takeoffM = {10, 30};
    ws->landingM = {90, 30};
    ws->takeoffHeadingRad = ws->landingHeadingRad = bearingRad(ws->takeoffM, ws->landingM);
    Obstacle tree;
    tree.centerM = {50, 10};
    tree.radiusM = 2.0;
    tree.heightM = tree.topM = 10.0;
    ws->obstacles.push_back(tree);
    for (const auto& d : ws->drones) ws->formationRadiusM = std::max(ws->formationRadiusM, std::hypot(d.offsetM.x(), d.offsetM.y()));
    return ws;
}

// A straight east-bound centroid path through the given free waypoints, take-off and landing at 4.5 m.
FormationPath path(const Workspace& ws, std::vector<Eigen::Vector3d> free) {
    FormationPath p;
    p.centroid.push_back({ws.takeoffM.x(), ws.takeoffM.y(), 4.5});
    for (const auto& w : free) p.centroid.push_back(w);
    p.centroid.push_back({ws.landingM.x(), ws.landingM.y(), 4.5});
    buildFormationPath(ws, p);
    return p;
}

Verdict judge(const Workspace& ws, const FormationPath& p, const RouteResult* route = nullptr) {
    Fitness cost;  // collision-free as far as the cost is concerned: the audit decides here
    return judgePlan(ws, auditPlan(ws, p), cost, route);
}

// A mission over flat ground, 100 m x 60 m, with its obstacles named as an operator names them, one left unnamed:
// "tree 1" (row 1), unnamed (row 2), "pine B" (row 3) on the straight line from take-off to landing.
Mission namedObstaclesMission() {
    Mission m;
    m.name = "named obstacles";
    m.workspaceSw = {12.0, 109.0};
    const LocalFrame f(m.workspaceSw);
    m.workspaceNe = f.toGeo(Eigen::Vector2d(100, 60));
    m.takeoff = f.toGeo(Eigen::Vector2d(10, 30));
    m.landing = f.toGeo(Eigen::Vector2d(90, 30));
    m.drones = paperTriangle(0.5);
    auto add = [&](const char* name, Eigen::Vector2d at) {
        ObstacleSpec o;
        o.name = name;
        o.center = f.toGeo(at);
        o.radiusM = 2.0;
        o.heightM = 10.0;
        m.obstacles.push_back(o);
    };
    add("tree 1", {30, 55});
    add("", {40, 5});
    add("pine B", {50, 30});
    return m;
}

const Finding* first(const Verdict& v, const std::string& kind) {
    for (const auto& f : v.findings)
        if (f.kind == kind) return &f;
    return nullptr;
}

} // namespace

class TestVerdict : public QObject {
    Q_OBJECT
private slots:
    void readyToFlyWhenClearAndInBand() {
        auto ws = handWorkspace();
        const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, 4.4}, {70, 30, 4.6}}));
        QCOMPARE(int(v.level), int(PlanStatus::ReadyToFly));
        QVERIFY(v.findings.empty());
        QCOMPARE(QString(toString(v.level)), QString("ready_to_fly"));
    }

    void outsideTheBandIsNotReadyAndSaysWhereAndByHowMuch() {
        auto ws = handWorkspace();
        // The second free waypoint is 1.2 m over the band's top: legs 1 and 2 of every drone leave the band.
        const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, 6.2}, {70, 30, 4.5}}));
        QCOMPARE(int(v.level), int(PlanStatus::NotReady));
        const Finding* f = first(v, "altitude_band");
        QVERIFY(f);
        QCOMPARE(int(f->severity), int(FindingSeverity::Requirement));
        QVERIFY(f->leg == 1 || f->leg == 2);
        QVERIFY(!f->drone.empty());
        QVERIFY2(std::abs(f->amountM - 1.2) < 1e-6, qPrintable(QString::number(f->amountM)));
        QVERIFY2(QString::fromStdString(f->message).contains("1.20 m above the altitude band"), f->message.c_str());
        int bandFindings = 0;
        for (const auto& g : v.findings) bandFindings += g.kind == "altitude_band";
        QCOMPARE(bandFindings, 6);  // 3 drones x 2 legs
        QVERIFY(QString::fromStdString(v.describe(FindingSeverity::Requirement)).contains("3 more"));
    }

    void belowTheBandIsNotReadyToo() {
        auto ws = handWorkspace();
        const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, 3.0}, {70, 30, 4.5}}));
        QCOMPARE(int(v.level), int(PlanStatus::NotReady));
        QVERIFY(QString::fromStdString(first(v, "altitude_band")->message).contains("1.00 m below"));
    }

    void aLegIntoAnObstacleIsUnsafeAndNamesDroneLegAndDepth() {
        auto ws = handWorkspace();
        // The centroid passes 3 m north of the tree's centre at 4.5 m, the formation facing east (it holds the take-off
        // heading here): UAV3, 2 m to the centroid's right (south), passes 1 m from the centre, inside its cylinder.
        const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 13, 4.5}, {70, 30, 4.5}}));
        QCOMPARE(int(v.level), int(PlanStatus::Unsafe));
        const Finding* f = first(v, "collision");
        QVERIFY(f);
        QCOMPARE(int(f->severity), int(FindingSeverity::Safety));
        QVERIFY(!f->drone.empty());
        QVERIFY(f->leg >= 1);
        QVERIFY(f->amountM > 1.0);
        // The hand-built workspace's tree has no name: it is named by its 1-based row, as the table's row header.
        QVERIFY2(QString::fromStdString(f->message).contains("enters obstacle 1's safety cylinder"), f->message.c_str());
    }

    // Issue 32, defect 1: the verdict said "obstacle 17" (0-based) where the table and the map said "tree 18". Every
    // message of the core names an obstacle by its own name, else by its 1-based row: the audit's, the verdict's,
    // the flown track's, and the KML's placemarks.
    void obstaclesAreNamedAsTheTableNamesThem() {
        const Mission m = namedObstaclesMission();
        const auto ws = workspaceOf(m);
        const FormationPath through = path(*ws, {{30, 30, 4.5}, {50, 30, 4.5}, {70, 30, 4.5}});
        const AuditResult a = auditPlan(*ws, through);
        const Verdict v = judgePlan(*ws, a, Fitness{}, nullptr);
        const Finding* f = first(v, "collision");
        QVERIFY(f);
        QVERIFY2(QString::fromStdString(f->message).contains("enters pine B's safety cylinder"), f->message.c_str());
        QVERIFY2(QString::fromStdString(a.closestObstacle).contains("pine B"), a.closestObstacle.c_str());
        for (const std::string& s : a.problems) QVERIFY2(QString::fromStdString(s).contains("pine B"), s.c_str());
        const FlightCheck flown = checkFlight(*ws, through);
        bool flownCollision = false;
        for (const Finding& x : flown.findings)
            if (x.kind == "flown_collision") {
                flownCollision = true;
                QVERIFY2(QString::fromStdString(x.message).contains("inside pine B's safety cylinder"), x.message.c_str());
            }
        QVERIFY(flownCollision);
        for (const Finding& x : v.findings)
            QVERIFY2(!QString::fromStdString(x.message).contains(QRegularExpression("obstacle [0-9]")), x.message.c_str());
        // The unnamed obstacle, row 2: "obstacle 2", never its index 1.
        const FormationPath unnamed = path(*ws, {{25, 20, 4.5}, {40, 6, 4.5}, {60, 15, 4.5}});
        const Verdict u = judgePlan(*ws, auditPlan(*ws, unnamed), Fitness{}, nullptr);
        const Finding* g = first(u, "collision");
        QVERIFY(g);
        QVERIFY2(QString::fromStdString(g->message).contains("enters obstacle 2's safety cylinder"), g->message.c_str());
        // Google Earth lists the placemarks by the same names.
        const std::string kml = kmlText(*ws, through, m.name);
        QVERIFY(kml.find("<name>tree 1</name>") != std::string::npos);
        QVERIFY(kml.find("<name>obstacle 2</name>") != std::string::npos);
        QVERIFY(kml.find("<name>pine B</name>") != std::string::npos);
        // The mission's checks: a landing on the unnamed obstacle names its row, not an empty name.
        Mission onIt = m;
        onIt.landing = onIt.obstacles[1].center;
        Diagnostics d;
        validateMission(onIt, "named.mission.json", d);
        bool said = false;
        for (const Diagnostic& x : d.items)
            if (x.field == "/landing" && x.message.find("inside obstacle") != std::string::npos) {
                said = true;
                QVERIFY2(x.message.find("inside obstacle 2 (") != std::string::npos, x.message.c_str());
            }
        QVERIFY2(said, d.toString().c_str());
    }

    void touchingTheGroundIsUnsafe() {
        auto ws = handWorkspace();
        const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, -0.5}, {70, 30, 4.5}}));
        QCOMPARE(int(v.level), int(PlanStatus::Unsafe));
        QVERIFY(first(v, "ground_contact"));
    }

    void theCostsOwnCollisionMakesItUnsafeEvenIfTheAuditMissedIt() {
        auto ws = handWorkspace();
        Fitness cost;
        cost.collisionFree = cost.feasible = false;
        cost.violation = 0.3;
        const Verdict v = judgePlan(*ws, auditPlan(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, 4.5}, {70, 30, 4.5}})), cost, nullptr);
        QCOMPARE(int(v.level), int(PlanStatus::Unsafe));
    }

    void aFormationThatDoesNotHoldIsNotReady() {
        auto ws = handWorkspace();
        FormationPath p = path(*ws, {{30, 30, 4.5}, {50, 30, 4.5}, {70, 30, 4.5}});
        p.drones[1][2].x() += 0.5;  // one drone off its slot at one waypoint
        const Verdict v = judge(*ws, p);
        QCOMPARE(int(v.level), int(PlanStatus::NotReady));
        QVERIFY(first(v, "formation"));
    }

    void aFormationThatTurnsMoreThanItsPathIsNotReady() {
        // Issue 30: a straight path east, the formation turned a quarter at each free waypoint, a full turn in all.
        auto ws = handWorkspace();
        FormationPath p = path(*ws, {{30, 30, 4.5}, {50, 30, 4.5}, {70, 30, 4.5}});
        QVERIFY(!first(judge(*ws, p), "heading_turn"));  // as planned: it faces east all the way
        const double east = M_PI / 2;
        for (size_t j = 0; j < p.centroid.size(); ++j) {
            const double headingRad = east + M_PI / 2 * double(j);
            for (size_t i = 0; i < p.drones.size(); ++i)
                p.drones[i][j] = p.centroid[j] + rotateOffset(ws->drones[i].offsetM, headingRad);
        }
        const AuditResult a = auditPlan(*ws, p);
        QVERIFY2(std::abs(a.headingTurn.formationDeg - 360.0) < 1e-6, qPrintable(QString::number(a.headingTurn.formationDeg)));
        QVERIFY2(a.headingTurn.pathDeg < 1e-6, qPrintable(QString::number(a.headingTurn.pathDeg)));
        const Verdict v = judge(*ws, p);
        QCOMPARE(int(v.level), int(PlanStatus::NotReady));
        const Finding* f = first(v, "heading_turn");
        QVERIFY(f);
        QCOMPARE(f->severity, FindingSeverity::Requirement);
        // The figure: the extra arc the outermost drone sweeps, a full turn of the formation's radius.
        QVERIFY2(std::abs(f->amountM - 2 * M_PI * ws->formationRadiusM) < 1e-6, qPrintable(QString::number(f->amountM)));
        QVERIFY2(f->message.find("360 degrees") != std::string::npos, f->message.c_str());
    }

    void aFailedRouteSearchIsANoteAtEveryLevel() {
        auto ws = handWorkspace();
        RouteResult route;
        route.found = false;
        route.reason = "no corridor at least 7.20 m wide";
        for (double h : {4.5, 6.2}) {
            const Verdict v = judge(*ws, path(*ws, {{30, 30, 4.5}, {50, 30, h}, {70, 30, 4.5}}), &route);
            QCOMPARE(int(v.level), int(h == 4.5 ? PlanStatus::ReadyToFly : PlanStatus::NotReady));
            const Finding* f = first(v, "route_search");
            QVERIFY(f);
            QCOMPARE(int(f->severity), int(FindingSeverity::Note));
            QVERIFY(QString::fromStdString(f->message).contains("7.20 m"));
        }
    }

    void theLevelOnlyRisesAsFindingsAreAdded() {
        Verdict v;
        v.add({FindingSeverity::Safety, "collision", "UAV1", 2, 0.1, "x"});
        v.add({FindingSeverity::Requirement, "altitude_band", "UAV1", 2, 0.1, "y"});
        v.add({FindingSeverity::Note, "route_search", "", -1, 0, "z"});
        QCOMPARE(int(v.level), int(PlanStatus::Unsafe));
        QCOMPARE(v.findings.size(), size_t(3));
    }

    // The final pass before the verdict: a loop and a double-back are taken out, the waypoint count kept.
    void theFinalPassTakesOutLoopsAndDoubleBacks() {
        auto ws = handWorkspace();
        ws->obstacles.clear();
        const PathProblem problem(ws, 5);
        FormationPath p;
        p.centroid = {{10, 30, 4.5}, {20, 30, 4.5}, {30, 30, 4.5}, {25, 35, 4.5}, {25, 25, 4.5}, {60, 30, 4.5}, {90, 30, 4.5}};
        QVERIFY(hasSelfCrossing(p.centroid));
        Fitness cost = problem.evaluatePath(p);
        const double before = cost.total;
        QVERIFY(untanglePath(problem, p, cost) >= 1);
        QVERIFY(!hasSelfCrossing(p.centroid));
        QVERIFY(!hasBackAndForth(p.centroid));
        QCOMPARE(p.centroid.size(), size_t(7));
        QVERIFY(cost.total < before - 5.0);
        QVERIFY(std::abs(problem.evaluatePath(p).total - cost.total) < 1e-12);  // what is scored is what is flown

        FormationPath back;
        back.centroid = {{10, 30, 4.5}, {40, 30, 4.5}, {30, 30.5, 4.5}, {50, 30, 4.5}, {60, 30, 4.5}, {70, 30, 4.5}, {90, 30, 4.5}};
        QVERIFY(hasBackAndForth(back.centroid));
        cost = problem.evaluatePath(back);
        QVERIFY(untanglePath(problem, back, cost) >= 1);
        QVERIFY(!hasBackAndForth(back.centroid));
        QVERIFY(!hasSelfCrossing(back.centroid));
    }

    void aPlanOverTheLowWallIsCollisionFreeButNotReady() {
        // 12 m buildings right across the box: the plan climbs over them, far above the 4-5 m band.
        const MissionLoad l = loadMissionFile(sourcePath("tests/fixtures/low-wall.mission.json").toStdString());
        QVERIFY(l.ok);
        const PlanResult r = planMission(l.mission);
        QCOMPARE(int(r.status), int(PlanStatus::NotReady));
        const QString msg = QString::fromStdString(r.message);
        QVERIFY2(msg.startsWith("Collision-free but NOT ready to fly"), qPrintable(msg));
        QVERIFY2(msg.contains("above the altitude band"), qPrintable(msg));
        QVERIFY2(msg.contains("Note: the route search found"), qPrintable(msg));
        QVERIFY(!msg.contains("Safe plan") && !msg.contains("Ready to fly"));
    }
};

QTEST_APPLESS_MAIN(TestVerdict)
#include "tst_verdict.moc"
