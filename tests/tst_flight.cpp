// The formation as it is flown: the flight model against hand-computed times, the schedule (equal leg times,
// speed caps), pairwise separation on hand-built crossing and parallel legs, and the heading-rate limit.
#include "cost/PathCost.h"
#include "cost/SeparationTerm.h"
#include "export/WaypointsWriter.h"
#include "flight/CopterModel.h"
#include "flight/FlightMetrics.h"
#include "formation/Formation.h"
#include "plan/FlightSchedule.h"
#include "plan/Planner.h"

#include <QtTest>

using namespace fp;
using V3 = Eigen::Vector3d;

namespace {

Workspace flatWorkspace() {
    Workspace ws;
    ws.terrain = std::make_shared<FlatTerrain>(0.0);
    ws.drones = paperTriangle(0.5);
    ws.altitudeBandM = {4.0, 5.0};  // the paper's band: the paths below fly at 4.5 m
    ws.takeoffM = {10, 10};
    ws.landingM = {10, 60};
    ws.takeoffHeadingRad = 0.0;
    ws.landingHeadingRad = 0.0;
    return ws;
}

FormationPath pathThrough(const Workspace& ws, std::vector<V3> centroid) {
    FormationPath p;
    p.centroid = std::move(centroid);
    buildFormationPath(ws, p);
    return p;
}

// Two drones, one leg each, at 2 m/s: the least distance between them over the flight.
FlightMetrics twoDrones(const V3& aFrom, const V3& aTo, const V3& bFrom, const V3& bTo) {
    FlightSpec spec;
    std::vector<DroneTrajectory> flights;
    for (auto [from, to, name] : {std::tuple{aFrom, aTo, "A"}, std::tuple{bFrom, bTo, "B"}}) {
        DroneFlightPlan p;
        p.name = name;
        p.groundM = {from.x(), from.y(), 0};
        p.takeoffHeightM = from.z();
        p.waypointsM = {to};
        p.legSpeedMps = {2.0};
        p.landM = {to.x(), to.y(), 0};
        flights.push_back(flyDrone(p, spec));
    }
    std::vector<DroneSpec> specs(2);
    specs[0].offsetM = {0, 0, 0};
    specs[1].offsetM = {(bFrom - aFrom).x(), (bFrom - aFrom).y(), 0};
    MeasureOptions mo;
    mo.stepS = 0.01;
    return measureFlight(flights, specs, mo);
}

} // namespace

class TestFlight : public QObject {
    Q_OBJECT
private slots:
    void aLegAcceleratesCruisesAndBrakes() {
        // 10 m at 2 m/s with 2.5 m/s^2: 0.8 s up to speed (0.8 m), 4.2 s cruising, 0.8 s braking: 5.8 s.
        DroneFlightPlan p;
        p.groundM = {0, 0, 0};
        p.takeoffHeightM = 0;
        p.waypointsM = {V3(10, 0, 0)};
        p.legSpeedMps = {2.0};
        p.landM = {10, 0, 0};
        const DroneTrajectory t = flyDrone(p, FlightSpec{});
        QCOMPARE(t.waypointTimesS.size(), size_t(1));
        QVERIFY(std::abs(t.waypointTimesS[0] - 5.8) < 1e-9);
        QVERIFY(std::abs(t.positionAt(0.8).x() - 0.8) < 1e-9);
        QVERIFY(std::abs(t.positionAt(2.9).x() - 5.0) < 1e-9);
        QVERIFY(std::abs(t.velocityAt(2.9).x() - 2.0) < 1e-9);
    }

    void twoLegMissionAgainstHandComputedTimes() {
        // TAKEOFF to 5 m at WPNAV_SPEED_UP 2.5 with WPNAV_ACCEL_Z 1: too short to reach 2.5 m/s, it peaks at
        // sqrt(1 * 5) = 2.236 m/s after 2.236 s: 4.472 s. Leg 1: 10 m east at 2 m/s (5.8 s). Leg 2: 10 m north at
        // 2 m/s; the corner is flown through, the legs overlapping by 0.8 s (the braking of one, the acceleration
        // of the other; the rounded corner's innermost point is 0.283 m from the waypoint, inside WPNAV_RADIUS).
        // LAND: 5 m down at LAND_SPEED 0.5 with 1 m/s^2: 0.5 s, 9.5 s, 0.5 s.
        DroneFlightPlan p;
        p.groundM = {0, 0, 0};
        p.takeoffHeightM = 5;
        p.waypointsM = {V3(10, 0, 5), V3(10, 10, 5)};
        p.legSpeedMps = {2.0, 2.0};
        p.landM = {10, 10, 0};
        const DroneTrajectory t = flyDrone(p, FlightSpec{});
        const double takeoff = 2 * std::sqrt(5.0);
        QVERIFY(std::abs(t.takeoffDoneS - takeoff) < 1e-9);
        QCOMPARE(t.waypointTimesS.size(), size_t(2));
        QVERIFY(std::abs(t.waypointTimesS[0] - (takeoff + 5.8 - 0.4)) < 1e-9);
        QVERIFY(std::abs(t.waypointTimesS[1] - (takeoff + 5.8 - 0.8 + 5.8)) < 1e-9);
        QVERIFY(std::abs(t.landingStartS - t.waypointTimesS[1]) < 1e-9);
        QVERIFY(std::abs(t.touchdownS - (t.landingStartS + 10.5)) < 1e-9);
        // Mid-corner: 0.2 m short of the waypoint on the first leg plus 0.2 m along the second.
        const V3 corner = t.positionAt(t.waypointTimesS[0]);
        QVERIFY((corner - V3(9.8, 0.2, 5)).norm() < 1e-9);
        // Through the corner the speed does not drop to zero (it is not stopped at): sqrt(2) m/s at its middle.
        QVERIFY(std::abs(t.velocityAt(t.waypointTimesS[0]).norm() - std::sqrt(2.0)) < 1e-9);
        QCOMPARE(t.phaseAt(1.0), FlightPhase::TakingOff);
        QCOMPARE(t.phaseAt(8.0), FlightPhase::Cruising);
        QCOMPARE(t.phaseAt(t.touchdownS - 1), FlightPhase::Landing);
        QVERIFY(std::abs(t.positionAt(t.touchdownS + 1).z()) < 1e-9);
    }

    void aClimbingLegIsHeldToTheClimbRate() {
        // 4 m east and 3 m up at a 10 m/s setting: the vertical limit (2.5 m/s up) holds the track to 2.5 / 0.6
        // = 4.17 m/s along it, 3.33 m/s over the ground.
        double v = 0, a = 0;
        trackLimits(V3(0.8, 0, 0.6), 10.0, FlightSpec{}, v, a);
        QVERIFY(std::abs(v - 2.5 / 0.6) < 1e-9);
        QVERIFY(std::abs(a - 1.0 / 0.6) < 1e-9);  // WPNAV_ACCEL_Z governs too
    }

    void aTranslatingFormationFliesAtTheCruiseSpeedTogether() {
        Workspace ws = flatWorkspace();
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 30, 4.5), V3(10, 60, 4.5)});
        const FlightSchedule s = scheduleFlight(ws, path);
        QVERIFY(s.ok);
        QCOMPARE(s.drones.size(), size_t(3));
        for (const auto& d : s.drones) {
            QCOMPARE(d.legSpeedMps.size(), size_t(2));
            for (double v : d.legSpeedMps) QVERIFY(std::abs(v - 2.0) < 1e-3);
        }
        // Equal leg times: every drone passes every waypoint at the same moment.
        for (size_t k = 0; k < 2; ++k)
            for (const auto& f : s.flights) QVERIFY(std::abs(f.waypointTimesS[k] - s.flights[0].waypointTimesS[k]) < 1e-3);
        QVERIFY(s.maxTimingErrorS < 1e-3);
    }

    void aTurningFormationGivesTheOuterDroneMoreSpeed() {
        Workspace ws = flatWorkspace();
        ws.landingM = {40, 40};
        ws.landingHeadingRad = M_PI / 2;
        ws.flight.maxHeadingChangeDeg = 180;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 40, 4.5), V3(40, 40, 4.5)});
        const FlightSchedule s = scheduleFlight(ws, path);
        QVERIFY(s.ok);
        // Turning right (north to east) the left drone (UAV2, offset [-2, -1]) flies further than the right one.
        const double left = (path.drones[1][1] - path.drones[1][0]).head<2>().norm();
        const double right = (path.drones[2][1] - path.drones[2][0]).head<2>().norm();
        QVERIFY(left > right + 0.5);
        QVERIFY(s.drones[1].legSpeedMps[0] > s.drones[2].legSpeedMps[0]);
        for (size_t k = 0; k < 2; ++k)
            for (const auto& f : s.flights) QVERIFY(std::abs(f.waypointTimesS[k] - s.flights[0].waypointTimesS[k]) < 0.01);
    }

    void aLegOverADronesLimitSlowsTheWholeFormation() {
        Workspace ws = flatWorkspace();
        ws.flight.cruiseSpeedMps = 2.0;
        ws.flight.maxSpeedMps = 2.0;  // no drone may fly faster than the centroid
        ws.landingM = {40, 40};
        ws.landingHeadingRad = M_PI / 2;
        ws.flight.maxHeadingChangeDeg = 180;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 40, 4.5), V3(40, 40, 4.5)});
        const FlightSchedule s = scheduleFlight(ws, path);
        for (const auto& d : s.drones)
            for (double v : d.legSpeedMps) QVERIFY(v <= 2.0 + 1e-9);
        // The outer drone's leg is longer than the centroid's: the leg takes longer than 30 m / 2 m/s.
        const double outer = (path.drones[1][1] - path.drones[1][0]).head<2>().norm();
        QVERIFY(outer > 30.5);
        QVERIFY(s.legDurationS[0] >= outer / 2.0 - 1e-6);
        QVERIFY(!s.legLimitedBy[0].empty());
        QVERIFY(s.legLimitedBy[0].find("UAV2") != std::string::npos);
        QVERIFY(s.maxTimingErrorS < kScheduleToleranceS);
    }

    void theExportWritesEachLegsSpeedBeforeIt() {
        Workspace ws = flatWorkspace();
        ws.frame = LocalFrame({12.0, 109.0});
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 30, 4.5), V3(10, 60, 4.5)});
        const FlightSchedule s = scheduleFlight(ws, path);
        WaypointsOptions opt;
        opt.legSpeedsMps = s.drones[0].legSpeedMps;
        const auto items = droneMissionItems(ws, path, 0, opt);
        // home, TAKEOFF, then DO_CHANGE_SPEED + NAV_WAYPOINT per leg, LAND.
        QCOMPARE(items.size(), size_t(2 + 2 * 2 + 1));
        for (size_t k = 0; k < 2; ++k) {
            const MissionItem& speed = items[2 + 2 * k];
            QCOMPARE(speed.command, int(mav::DoChangeSpeed));
            QCOMPARE(speed.param1, 1.0);  // ground speed
            QCOMPARE(speed.param2, s.drones[0].legSpeedMps[k]);
            QCOMPARE(items[3 + 2 * k].command, int(mav::NavWaypoint));
        }
        QCOMPARE(items.back().command, int(mav::NavLand));
    }

    void crossingLegsAreCaughtAtTheMomentTheyMeet() {
        // A flies south-west to north-east, B south-east to north-west, both at 2 m/s at the same height: they
        // meet in the middle at the same moment.
        const FlightMetrics m = twoDrones(V3(0, 0, 4), V3(10, 10, 4), V3(10, 0, 4), V3(0, 10, 4));
        QVERIFY(m.minSeparationM < 0.05);
        // At the middle of the leg: take-off 4 m (4 s with a triangle profile at 1 m/s^2) then half the leg.
        const double takeoff = 2 * std::sqrt(4.0);
        const double leg = std::sqrt(200.0) / 2.0 + 2.0 / 2.5;
        QVERIFY(std::abs(m.minSeparationAtS - (takeoff + leg / 2)) < 0.02);
        QVERIFY(m.worstSeparationDeficitM > 1.0);
        QCOMPARE(m.separationPair, std::string("A-B"));
    }

    void crossingPathsAtDifferentTimesAreNotAMeeting() {
        // The same crossing, but B's leg starts from further back: it reaches the crossing point later.
        const FlightMetrics m = twoDrones(V3(0, 0, 4), V3(10, 10, 4), V3(20, -10, 4), V3(0, 10, 4));
        QVERIFY(m.minSeparationM > 2.0);
    }

    void parallelLegsKeepTheirDistance() {
        const FlightMetrics m = twoDrones(V3(0, 0, 4), V3(30, 0, 4), V3(0, 3, 4), V3(30, 3, 4));
        QVERIFY(std::abs(m.minSeparationM - 3.0) < 1e-9);
        QVERIFY(m.maxFormationErrorM < 1e-9);
        QVERIFY(m.maxArrivalSpreadS < 1e-9);
        QVERIFY(m.worstSeparationDeficitM < 0);
    }

    void aFormationThatTurnsAboutInOneLegIsUnsafe() {
        // Heading-rate limit off, the formation turns through 180 degrees on one leg: the two rear drones swap
        // sides and pass through each other half way.
        Workspace ws = flatWorkspace();
        ws.flight.maxHeadingChangeDeg = 180;
        ws.landingHeadingRad = M_PI;
        ws.landingM = {10, 30};
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 30, 4.5)});
        const FlightCheck c = checkFlight(ws, path);
        QVERIFY(c.metrics.minSeparationM < 1.0);
        QVERIFY(!c.findings.empty());
        QCOMPARE(c.findings.front().kind, std::string("drones_too_close"));
        QCOMPARE(c.findings.front().severity, FindingSeverity::Safety);
        QVERIFY(c.findings.front().message.find("apart") != std::string::npos);
        Verdict v;
        for (const auto& f : c.findings) v.add(f);
        QCOMPARE(v.level, VerdictLevel::Unsafe);
    }

    void theCostSeesDronesThatCrossOnALeg() {
        // Offsets between two drones at a leg's ends: swapping sides passes through zero; parallel keeps 3 m;
        // a quarter turn of a 4 m pair is nearest half way, 4 cos(45 deg) = 2.83 m.
        QVERIFY(SeparationTerm::leastDistance(V3(4, 0, 0), V3(-4, 0, 0)) < 1e-12);
        QVERIFY(std::abs(SeparationTerm::leastDistance(V3(3, 0, 0), V3(3, 0, 0)) - 3.0) < 1e-12);
        QVERIFY(std::abs(SeparationTerm::leastDistance(V3(4, 0, 0), V3(0, 4, 0)) - 4 * std::cos(M_PI / 4)) < 1e-12);
        // On a whole path: the formation turning about in one leg is infeasible, the same path with the heading
        // limit is not, and it costs more than the straight one only by its length.
        // Legs of 30 m, long enough that the turn per leg's length (kHeadingTurnPerLegFraction) allows it.
        auto ws = std::make_shared<Workspace>(flatWorkspace());
        ws->flight.maxHeadingChangeDeg = 180;
        ws->landingHeadingRad = M_PI;
        ws->landingM = {10, 70};
        const std::vector<V3> centroid = {V3(10, 10, 4.5), V3(10, 40, 4.5), V3(10, 70, 4.5)};
        const CostBreakdown crossing = PathCost(ws).evaluate(pathThrough(*ws, centroid));
        QVERIFY(!crossing.feasible);
        QVERIFY(crossing.violation > 0.5);
        auto limited = std::make_shared<Workspace>(*ws);
        limited->flight.maxHeadingChangeDeg = 90;  // two steps of 90 degrees: the pair stays 4 cos(45) apart
        const CostBreakdown turning = PathCost(limited).evaluate(pathThrough(*limited, centroid));
        QVERIFY2(turning.feasible, qPrintable(QString("collision-free %1, out of band %2 m, violation %3").arg(turning.collisionFree).arg(turning.bandViolationM).arg(turning.violation)));
        QVERIFY(turning.safe < 1e-12);
    }

    void aShortLegTurnsTheFormationLessThanALongOne() {
        // A pivot on a short leg leaves the inner drone almost still (below ArduCopter's least speed) while the
        // outer one races: a leg turns the formation by at most kHeadingTurnPerLegFraction x its length over the
        // formation's largest offset, and every drone's leg keeps a share of the centroid's.
        Workspace ws = flatWorkspace();
        double radiusM = 0;
        for (const auto& d : ws.drones) radiusM = std::max(radiusM, d.offsetM.head<2>().norm());
        ws.landingM = {40, 11};
        ws.landingHeadingRad = M_PI / 2;
        // North 1 m, then east: the route turns a quarter on a 1 m leg, then runs 30 m east in three legs (enough
        // waypoints at 25 degrees each for the turn to the landing heading).
        const FormationPath p = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 11, 4.5), V3(20, 11, 4.5), V3(30, 11, 4.5), V3(40, 11, 4.5)});
        const double allowed = kHeadingTurnPerLegFraction * 1.0 / radiusM;
        QVERIFY2(std::abs(std::remainder(p.headingRad[1] - p.headingRad[0], 2 * M_PI)) <= allowed + 1e-9,
                 qPrintable(QString("%1 > %2").arg(p.headingRad[1] - p.headingRad[0]).arg(allowed)));
        for (size_t i = 0; i < p.drones.size(); ++i) {
            const double legM = (p.drones[i][1] - p.drones[i][0]).head<2>().norm();
            QVERIFY2(legM >= (1.0 - kHeadingTurnPerLegFraction) * 1.0 - 0.05, qPrintable(QString("drone %1: %2 m").arg(i).arg(legM)));
        }
        // The long leg after it takes the rest of the turn: the landing heading is kept.
        QVERIFY(std::abs(std::remainder(p.headingRad.back() - M_PI / 2, 2 * M_PI)) < 1e-12);
    }

    void headingsTurnAtMostTheLimitPerWaypoint() {
        std::vector<double> h = {0.0, M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2};
        const double step = 25.0 * M_PI / 180.0;
        QVERIFY(limitHeadingChange(h, step));
        QCOMPARE(h.front(), 0.0);
        QCOMPARE(h.back(), M_PI / 2);
        for (size_t j = 1; j < h.size(); ++j) QVERIFY(std::abs(std::remainder(h[j] - h[j - 1], 2 * M_PI)) <= step + 1e-12);
        // The turn starts early enough to end at the landing heading: 90 degrees over 4 steps of at most 25.
        QVERIFY(std::abs(h[3] - (M_PI / 2 - step)) < 1e-12 || h[3] > M_PI / 2 - step);
    }

    void headingsTurnTheShortWayAcrossNorth() {
        std::vector<double> h = {M_PI * 170 / 180, -M_PI * 170 / 180, -M_PI * 170 / 180};  // 170 to 190 degrees
        QVERIFY(limitHeadingChange(h, 25.0 * M_PI / 180.0));
        QVERIFY(std::abs(std::remainder(h[1] - h[0], 2 * M_PI)) <= 25.0 * M_PI / 180.0 + 1e-12);
        QVERIFY(std::abs(std::remainder(h[1] + M_PI * 170 / 180, 2 * M_PI)) < 1e-12);  // kept: within the step
    }

    void endsTooFarApartAreSpreadAndReported() {
        std::vector<double> h = {0.0, 0.0, M_PI};  // a U-turn over two steps of 25 degrees cannot be done
        QVERIFY(!limitHeadingChange(h, 25.0 * M_PI / 180.0));
        QVERIFY(std::abs(std::abs(h[1]) - M_PI / 2) < 1e-9);
    }

    void theTriangleHoldsBetweenWaypointsUnderTheDefaultLimit() {
        // The default limit was chosen so that a chord cut by two drones across a step of it keeps their
        // distance within 0.3 m: 4 m (the paper triangle's widest pair) x (1 - cos(25/2 degrees)) = 0.095 m, the
        // rest of the budget for the drones' different accelerations. Fly a 90-degree bend.
        Workspace ws = flatWorkspace();
        ws.landingM = {40, 40};
        ws.landingHeadingRad = M_PI / 2;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 25, 4.5), V3(12, 35, 4.5), V3(20, 40, 4.5),
                                                    V3(30, 40, 4.5), V3(40, 40, 4.5)});
        for (size_t j = 1; j < path.headingRad.size(); ++j)
            QVERIFY(std::abs(std::remainder(path.headingRad[j] - path.headingRad[j - 1], 2 * M_PI)) <= 25.0 * M_PI / 180.0 + 1e-9);
        const FlightCheck c = checkFlight(ws, path);
        QVERIFY2(c.metrics.maxFormationErrorM < 0.3, qPrintable(QString::number(c.metrics.maxFormationErrorM)));
        QVERIFY(c.metrics.maxArrivalSpreadS < 0.25);
        for (const auto& f : c.findings) QCOMPARE(f.severity, FindingSeverity::Note);
    }
};

QTEST_GUILESS_MAIN(TestFlight)
#include "tst_flight.moc"
