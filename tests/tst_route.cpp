// The route search (planner/plan/RouteSeeder.h) on orchards of thousands of trees: it finds the tracks, keeps its
// clearance, stops when asked, reports progress and says so when its work bound runs out.
#include "TestMissions.h"

#include "geo/LocalFrame.h"
#include "geometry/SegmentCircle.h"
#include "plan/Planner.h"
#include "plan/RouteLowerBound.h"
#include "plan/StartPoints.h"
#include "study/SceneGenerator.h"

#include <QtTest>

using namespace fp;

namespace {

// Independently of the search: every leg of the route keeps the clearance from every obstacle too tall to overfly.
double leastMarginM(const Workspace& ws, const RouteResult& r) {
    double least = std::numeric_limits<double>::infinity();
    for (const auto& o : ws.obstacles) {
        const double ground = ws.terrain->heightM(o.centerM.x(), o.centerM.y());
        if (o.topM + ws.largestSafeRadiusM + ws.weights.safetyMarginM + 0.1 <= ground + ws.cruiseHeightAboveGroundM()) continue;
        for (size_t i = 1; i < r.polyline.size(); ++i)
            least = std::min(least, pointSegmentDistance(o.centerM, r.polyline[i - 1], r.polyline[i]) - o.radiusM - r.clearanceM);
    }
    return least;
}

} // namespace

class TestRoute : public QObject {
    Q_OBJECT
private slots:
    void orchardBlocksHaveTheirTreesAndSpacing() {
        const Mission m = makeOrchardBlockMission(2000, 1);
        QCOMPARE(int(m.obstacles.size()), 2000);
        const auto ws = workspaceOf(m);
        // Nearest neighbour of each tree: 4-6 m (a row or the next tree in it), give or take the 0.3 m jitter.
        int checked = 0;
        for (size_t i = 0; i < ws->obstacles.size(); i += 37, ++checked) {
            double nearest = 1e9;
            for (size_t j = 0; j < ws->obstacles.size(); ++j)
                if (j != i) nearest = std::min(nearest, (ws->obstacles[i].centerM - ws->obstacles[j].centerM).norm());
            QVERIFY2(nearest > 3.3 && nearest < 6.7, qPrintable(QString("tree %1: %2 m").arg(i).arg(nearest)));
        }
        QVERIFY(checked > 50);
        QCOMPARE(int(makeOrchardBlockMission(20000, 1).obstacles.size()), 20000);
    }

    void findsTheTracksOfATwentyThousandTreeBlock() {
        const auto ws = workspaceOf(makeOrchardBlockMission(20000, 1));
        const PathProblem problem(ws, 10);
        const RouteResult r = findProblemRoute(problem);
        QVERIFY2(r.found, r.reason.c_str());
        QVERIFY(!r.gaveUp && !r.cancelled);
        QVERIFY2(leastMarginM(*ws, r) >= -1e-9, qPrintable(QString::number(leastMarginM(*ws, r))));
        // The tracks are a grid: corner to corner the route is about the sum of the box's sides, never much more.
        const Eigen::Vector2d d = ws->landingM - ws->takeoffM;
        QVERIFY2(r.lengthM >= d.norm() && r.lengthM <= 1.05 * (std::abs(d.x()) + std::abs(d.y())), qPrintable(QString::number(r.lengthM)));
        // Its work follows the tracks it explores, not the 375,000 nodes of the grid.
        QVERIFY2(r.expansions < 100000, qPrintable(QString::number(r.expansions)));
    }

    void theWaypointCountCoversTheCornersTheRouteNeeds() {
        // The block's tracks turn more often than the mission's 10 free waypoints can follow: with 10 the swarm
        // started off the tracks and the plan climbed over the trees (not ready to fly). The plan carries at least
        // the corners the route cannot do without, and waypoints placed on them keep the route's clearance.
        const auto ws = workspaceOf(makeOrchardBlockMission(20000, 1));
        const PathProblem problem(ws, 10);
        const RouteResult r = findProblemRoute(problem);
        QVERIFY2(r.found, r.reason.c_str());
        const int needed = routeCornersNeeded(*ws, r);
        QVERIFY2(needed > 10 && needed < int(r.polyline.size()) - 2,
                 qPrintable(QString("%1 of %2 corners").arg(needed).arg(r.polyline.size() - 2)));
        QVERIFY(freeWaypointsFor(*ws, 10, r) >= needed);
        QCOMPARE(freeWaypointsFor(*ws, needed + 5, r), needed + 5);  // the mission's count stays the minimum
        RouteResult onWaypoints = r;
        onWaypoints.polyline = {ws->takeoffM};
        for (const auto& p : routeToWaypoints(*ws, r, needed)) onWaypoints.polyline.push_back(p.head<2>());
        onWaypoints.polyline.push_back(ws->landingM);
        QVERIFY2(leastMarginM(*ws, onWaypoints) >= -1e-9, qPrintable(QString::number(leastMarginM(*ws, onWaypoints))));
        // No route, no corners: the count comes from the mission and the ground alone.
        QCOMPARE(routeCornersNeeded(*ws, RouteResult{}), 0);
    }

    void stopsAtTheFirstPollAfterCancel() {
        const auto ws = workspaceOf(makeOrchardBlockMission(20000, 1));
        const PathProblem problem(ws, 10);
        RouteControl control;
        control.pollEvery = 256;
        int polls = 0;
        control.shouldStop = [&] { return ++polls >= 3; };
        const RouteResult r = findProblemRoute(problem, control);
        QVERIFY(!r.found);
        QVERIFY(r.cancelled);
        QCOMPARE(polls, 3);
        QCOMPARE(r.expansions, 3L * 256);
        QVERIFY2(r.reason.find("cancelled") != std::string::npos, r.reason.c_str());
    }

    void reportsProgressBetweenPolls() {
        const auto ws = workspaceOf(makeOrchardBlockMission(5000, 1));
        const PathProblem problem(ws, 10);
        RouteControl control;
        control.pollEvery = 500;
        std::vector<RouteProgress> seen;
        control.onProgress = [&](const RouteProgress& p) { seen.push_back(p); };
        const RouteResult r = findProblemRoute(problem, control);
        QVERIFY(r.found);
        QVERIFY(seen.size() >= 3);
        for (size_t i = 1; i < seen.size(); ++i) {
            QCOMPARE(seen[i].expansions - seen[i - 1].expansions, 500L);
            QVERIFY(seen[i].bestRemainingM <= seen[i - 1].bestRemainingM);
        }
        QCOMPARE(seen.back().maxExpansions, control.maxExpansions);
    }

    void saysSoWhenItsWorkBoundRunsOut() {
        const auto ws = workspaceOf(makeOrchardBlockMission(5000, 1));
        const PathProblem problem(ws, 10);
        RouteControl control;
        control.maxExpansions = 1000;
        const RouteResult r = findProblemRoute(problem, control);
        QVERIFY(!r.found);
        QVERIFY(r.gaveUp);
        QCOMPARE(r.expansions, 1000L);
        QVERIFY2(r.reason.find("gave up after 1000 grid nodes") != std::string::npos, r.reason.c_str());
    }

    // The coarse distance field (RouteLowerBound.h) on a wall of discs across a 40 x 30 m box with its way round
    // at the top: the bound at take-off lies between the straight line and the shortest way round, and the
    // search is told it is a maze; with the wall gone it is not.
    void theCoarseBoundLiesBetweenTheStraightLineAndTheWayRound() {
        std::vector<Eigen::Vector2d> centers;
        std::vector<double> radii2;
        for (double y = 0; y <= 25; y += 1.0) {
            centers.push_back({20, y});
            radii2.push_back(4.0);  // 2 m: thicker than two coarse cells (a coarse cell is open by its edges)
        }
        const Eigen::Vector2d lo(0, 0), start(5, 5), goal(35, 5);
        const double cellM = 0.25;
        const int cols = 161, rows = 121;
        const RouteLowerBound wall(centers, radii2, lo, cellM, cols, rows, start, goal, 1.125);
        QVERIFY(wall.maze());
        // Round the wall's end (y = 27): at least twice the line from (5, 5) to (20, 27).
        const double wayRoundM = 2 * std::hypot(15.0, 22.0);
        const double atStart = wall.atNode(20, 20);
        QVERIFY2(atStart > 1.125 * 30.0 && atStart <= wayRoundM, qPrintable(QString::number(atStart)));
        // Never above the way round from anywhere on the take-off side, never negative.
        for (int iy = 0; iy < rows; iy += 7)
            for (int ix = 0; ix < 76; ix += 7) {
                const Eigen::Vector2d p = lo + cellM * Eigen::Vector2d(ix, iy);
                const Eigen::Vector2d top(20, 27);
                const double round = (p - top).norm() + (top - goal).norm();
                QVERIFY(wall.atNode(ix, iy) >= 0.0 && wall.atNode(ix, iy) <= round);
            }
        // The even rows are classified as the search's point test would; the odd ones are left to it.
        const RouteLowerBound open({}, {}, lo, cellM, cols, rows, start, goal, 1.125);
        QVERIFY(!open.maze());
        QCOMPARE(int(wall.nodeStates()[size_t(0 * cols + 80)]), 2);   // (20, 0): in a disc
        QCOMPARE(int(wall.nodeStates()[size_t(0 * cols + 20)]), 1);   // (5, 0): free
        QCOMPARE(int(wall.nodeStates()[size_t(0 * cols + 88)]), 1);   // (22, 0): on the edge, free
        QCOMPARE(int(wall.nodeStates()[size_t(1 * cols + 20)]), 0);   // an odd row
    }

    // On a block of tracks the search opens far fewer nodes than with the straight line as its estimate
    // (39,819 on the 20,000-tree block; 12,784 on the 2,000-tree one), and the bigger block no more than 3 x.
    void aBlockOfTracksIsSearchedAlongItsTracks() {
        const RouteResult small = findProblemRoute(PathProblem(workspaceOf(makeOrchardBlockMission(2000, 1)), 10));
        const RouteResult big = findProblemRoute(PathProblem(workspaceOf(makeOrchardBlockMission(20000, 1)), 10));
        QVERIFY(small.found && big.found);
        QVERIFY2(big.expansions < 10000 && big.expansions < 3 * small.expansions,
                 qPrintable(QString("%1 / %2").arg(big.expansions).arg(small.expansions)));
    }

    void theGridCoarsensToStayWithinItsNodeBound() {
        const auto ws = workspaceOf(makeOrchardBlockMission(2000, 1));
        const PathProblem problem(ws, 10);
        const RouteResult fine = findProblemRoute(problem);
        RouteControl control;
        control.maxNodes = 20000;
        const RouteResult coarse = findProblemRoute(problem, control);
        QVERIFY(coarse.cellM > fine.cellM);
        std::vector<double> lo, hi;
        problem.bounds(lo, hi);
        const double nodes = (std::ceil((hi[0] - lo[0]) / coarse.cellM) + 1) * (std::ceil((hi[10] - lo[10]) / coarse.cellM) + 1);
        QVERIFY2(nodes <= 20000, qPrintable(QString::number(nodes)));
        if (coarse.found) QVERIFY(leastMarginM(*ws, coarse) >= -1e-9);
    }

    // A wall of trees across the box with one gap of 3 m between crowns: a column of three drones 3 m apart fits
    // (each drone needs 1.2 m with its safe radius), its 7.2 m disc does not. Issue 11 item 3: the search uses the
    // formation's real footprint, turned along each leg, where the disc finds nothing.
    void aColumnPassesAGapItsDiscCannot() {
        Mission m;
        m.name = "gap";
        m.workspaceSw = {12.2300, 109.1100};
        LocalFrame frame(m.workspaceSw);
        m.workspaceNe = frame.toGeo({40, 30});
        m.takeoff = frame.toGeo({5, 6});
        m.landing = frame.toGeo({35, 26});
        m.drones = {{"UAV1", {0, 3, 0}, 0.5}, {"UAV2", {0, 0, 0}, 0.5}, {"UAV3", {0, -3, 0}, 0.5}};
        m.optimizer.iterations = 60;
        // Crowns 2 m across every 2.4 m along x = 20 (0.4 m between them), but 5 m apart at y = 15.5.
        for (double y = 1.0; y < 29.5; y += 2.4) {
            const double at = y < 15 ? y : y + 2.6;
            if (at > 29) break;
            ObstacleSpec o;
            o.name = "tree " + std::to_string(m.obstacles.size() + 1);
            o.center = frame.toGeo({20, at});
            o.radiusM = 1.0;
            o.heightM = 8.0;
            m.obstacles.push_back(o);
        }
        const auto ws = workspaceOf(m);
        const PathProblem problem(ws, 10);
        const RouteResult route = findProblemRoute(problem);
        QVERIFY2(route.found, route.reason.c_str());
        QVERIFY(route.footprint);
        // Through the gap, not round the wall (there is no way round).
        bool crosses = false;
        for (size_t i = 1; i < route.polyline.size(); ++i) {
            const Eigen::Vector2d a = route.polyline[i - 1], b = route.polyline[i];
            if ((a.x() - 20) * (b.x() - 20) <= 0) {
                const double y = a.y() + (b.y() - a.y()) * (20 - a.x()) / (b.x() - a.x());
                crosses = crosses || (y > 13.4 && y < 17.6);
            }
        }
        QVERIFY(crosses);
        // With the disc alone there is nothing: the same scene with a formation 3 m abreast finds no route.
        Mission abreast = m;
        abreast.drones = {{"UAV1", {-3, 0, 0}, 0.5}, {"UAV2", {0, 0, 0}, 0.5}, {"UAV3", {3, 0, 0}, 0.5}};
        const RouteResult none = findProblemRoute(PathProblem(workspaceOf(abreast), 10));
        QVERIFY(!none.found);
        QVERIFY2(none.reason.find("footprint") != std::string::npos, none.reason.c_str());
        // And the plan flown from it keeps every drone clear.
        const PlanResult r = planMission(m);
        QVERIFY2(r.route.found && r.audit.safe, r.message.c_str());
    }

    void aCancelDuringTheRouteSearchCancelsThePlan() {
        Mission m = makeOrchardBlockMission(20000, 1);
        m.optimizer.iterations = 50;
        PlanOptions opt;
        int routePolls = 0;
        bool routeDone = false;
        opt.onRouteProgress = [&](const RouteProgress&) { ++routePolls; };
        opt.shouldStop = [&] { return routeDone || routePolls >= 2; };
        opt.onIteration = [&](const IterationReport&) { routeDone = true; };
        const PlanResult r = planMission(m, opt);
        QCOMPARE(int(r.status), int(PlanStatus::Cancelled));
        QVERIFY(r.route.cancelled);
        QVERIFY(r.optimizer.iterations <= 1);
        // Cancel means now: the best path so far is not flown (that can take tens of seconds on a raw path) and
        // the verdict says so rather than calling it ready.
        QVERIFY(r.schedule.flights.empty());
        bool said = false;
        for (const auto& f : r.verdict.findings) said = said || (f.kind == "flight_not_checked" && f.severity == FindingSeverity::Requirement);
        QVERIFY2(said, r.message.c_str());
        QVERIFY(r.verdict.level != PlanStatus::ReadyToFly);
    }
};

QTEST_GUILESS_MAIN(TestRoute)
#include "tst_route.moc"
