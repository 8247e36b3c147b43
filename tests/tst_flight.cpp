// The formation as ArduCopter flies it: the AUTO model (planner/flight/AutoFlight.h) on hand-built missions
// against hand-derived times and behaviours (take-off and the synchronised start, blended corners and when a
// DO_CHANGE_SPEED takes effect, stops, NAV_DELAY's time of day), the schedule (equal legs, turning legs flown from
// stop to stop), pairwise separation on crossing and parallel legs, and the heading-rate limit.
#include "cost/PathCost.h"
#include "cost/SeparationTerm.h"
#include "export/WaypointsWriter.h"
#include "flight/AutoFlight.h"
#include "flight/FlightMetrics.h"
#include "flight/SCurve.h"
#include "formation/Formation.h"
#include "io/TextFormat.h"
#include "plan/FlightCheck.h"
#include "plan/FlightSchedule.h"
#include "plan/Planner.h"

#include <QtTest>

using namespace fp;
using V3 = Eigen::Vector3d;
using Kind = AutoCommand::Kind;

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
    ws.boxMaxM = {100, 100};
    return ws;
}

// One drone flying a right-angle corner: north 20 m, then east 30 m, at 4.5 m.
Workspace oneDroneCorner(std::vector<V3>& corner) {
    Workspace ws = flatWorkspace();
    ws.turnWithHeading = false;
    ws.drones = {ws.drones[0]};
    ws.drones[0].offsetM = {0, 0, 0};
    ws.landingM = {40, 30};
    corner = {V3(10, 10, 4.5), V3(10, 30, 4.5), V3(40, 30, 4.5)};
    return ws;
}

FormationPath pathThrough(const Workspace& ws, std::vector<V3> centroid) {
    FormationPath p;
    p.centroid = std::move(centroid);
    buildFormationPath(ws, p);
    return p;
}

AutoCommand takeoff(double heightM) {
    AutoCommand c;
    c.kind = Kind::Takeoff;
    c.positionM = {0, 0, heightM};
    return c;
}
AutoCommand waypoint(const V3& p, double holdS = 0) {
    AutoCommand c;
    c.kind = Kind::Waypoint;
    c.positionM = p;
    c.holdS = holdS;
    return c;
}
AutoCommand speed(double mps) {
    AutoCommand c;
    c.kind = Kind::ChangeSpeed;
    c.speedMps = mps;
    return c;
}
AutoCommand delayUntil(int h, int m, int s) {
    AutoCommand c;
    c.kind = Kind::Delay;
    c.utcHour = h;
    c.utcMinute = m;
    c.utcSecond = s;
    return c;
}
AutoCommand land(const V3& p) {
    AutoCommand c;
    c.kind = Kind::Land;
    c.positionM = {p.x(), p.y(), 0};
    return c;
}
// A drone standing at `at` (ground 0) that takes off to 4.5 m, waits at its slot for 12:00:10, then flies `legs`.
AutoMission startAndFly(const V3& at, const std::vector<AutoCommand>& legs) {
    AutoMission m = {takeoff(4.5), waypoint({at.x(), at.y(), 4.5}), delayUntil(12, 0, 10)};
    m.insert(m.end(), legs.begin(), legs.end());
    return m;
}
constexpr double kNoon = 12 * 3600.0;

FlownTrack fly(const AutoMission& m, const V3& ground, double switchOnS = kNoon, double dtS = 0.0025) {
    AutoStart s;
    s.switchOnS = switchOnS;
    s.dtS = dtS;
    s.maxDurationS = 600;
    return flyAuto(m, ground, VehicleParams{}, s);
}

double restToRest(const V3& leg, double speedMps) {
    const VehicleParams p;
    SCurve s;
    s.calculateTrack(V3::Zero(), leg, speedMps, p.wpnavSpeedUpMps, p.wpnavSpeedDnMps, p.wpnavAccelMps2, p.wpnavAccelZMps2, scurveSnapMps4(p), scurveJerkMps3(p));
    return s.timeEnd();
}

// Two drones, one leg each at 2 m/s from the same start: the least distance between them over the flight.
FlightMetrics twoDrones(const V3& aFrom, const V3& aTo, const V3& bFrom, const V3& bTo) {
    Workspace ws = flatWorkspace();
    ws.drones.resize(2);
    ws.drones[0].name = "A";
    ws.drones[1].name = "B";
    ws.drones[0].offsetM = {0, 0, 0};
    ws.drones[1].offsetM = {(bFrom - aFrom).x(), (bFrom - aFrom).y(), 0};
    std::vector<FlownTrack> flights;
    for (auto [from, to, name] : {std::tuple{aFrom, aTo, "A"}, std::tuple{bFrom, bTo, "B"}}) {
        FlownTrack t = fly(startAndFly(from, {speed(2.0), waypoint(to), land(to)}), {from.x(), from.y(), 0});
        t.name = name;
        flights.push_back(std::move(t));
    }
    return measureFlight(ws, flights);
}

} // namespace

class TestFlight : public QObject {
    Q_OBJECT
private slots:
    // Issue 31, point 10: simulate was quadratic in rows (a position lookup scanned the whole track every step:
    // 10,000 rows 51 s). The model's work, counted (FlightWork: its steps, the commands its scans look at, the
    // samples the lookups read, the measure's steps), grows with the rows: ten times the rows, ten times the work
    // (under 15 times; a scan per step would be about 100). Counts, not a clock: the same on any machine.
    void simulatesWorkGrowsLinearlyWithTheRows() {
        auto work = [](int rows) {
            Workspace ws = flatWorkspace();
            ws.drones.resize(2);
            ws.drones[0].name = "A";
            ws.drones[1].name = "B";
            ws.drones[1].offsetM = {0, 3, 0};
            flightWork() = {};
            std::vector<FlownTrack> flights;
            for (int d = 0; d < 2; ++d) {
                const V3 from(0, 3.0 * d, 0);
                std::vector<AutoCommand> legs = {speed(5.0)};
                for (int i = 1; i <= rows; ++i) legs.push_back(waypoint(from + V3(1.0 * i, 0.4 * (i % 2), 4.5)));
                legs.push_back(land(from + V3(1.0 * rows, 0, 0)));
                AutoStart s;
                s.switchOnS = kNoon;
                s.dtS = 0.01;
                s.maxDurationS = 1e5;
                FlownTrack t = flyAuto(startAndFly(from, legs), from, VehicleParams{}, s);
                [&] { QVERIFY2(t.completed, t.notes.empty() ? "" : t.notes.back().c_str()); }();
                t.name = ws.drones[size_t(d)].name;
                flights.push_back(std::move(t));
            }
            measureFlight(ws, flights);
            return flightWork();
        };
        const FlightWork small = work(1000), large = work(10000);
        const double ratio = double(large.total()) / double(small.total());
        const QByteArray said = QString("1,000 rows: %1 (steps %2, commands %3, samples %4, measure %5); 10,000 rows: %6 (%7, %8, %9, %10); ratio %11")
                                    .arg(small.total()).arg(small.modelSteps).arg(small.commandsScanned).arg(small.samplesRead).arg(small.metricSteps)
                                    .arg(large.total()).arg(large.modelSteps).arg(large.commandsScanned).arg(large.samplesRead).arg(large.metricSteps)
                                    .arg(ratio, 0, 'f', 2).toUtf8();
        qInfo("%s", said.constData());
        QVERIFY2(small.modelSteps > 0 && small.samplesRead > 0 && small.metricSteps > 0, said.constData());
        QVERIFY2(ratio > 5 && ratio < 15, said.constData());
        // Each part on its own too: none may grow faster than the rows.
        for (auto [a, b] : {std::pair{small.modelSteps, large.modelSteps}, {small.commandsScanned, large.commandsScanned},
                            {small.samplesRead, large.samplesRead}, {small.metricSteps, large.metricSteps}})
            QVERIFY2(double(b) < 15.0 * double(a), said.constData());
    }

    // Switched on at 12:00:00: spool and throttle slew (MOT_SPOOL_TIME 0.5 + TKOFF_SLEW_TIME 2 s) before lift-off,
    // the climb, the slot reached, the wait; the first leg begins the first loop after 12:00:10 and is one S-curve
    // from rest to rest: its time is the leg's own (hand-checked in tst_scurve).
    void theDroneWaitsAtItsSlotForTheStart() {
        const V3 to(0, 20, 4.5);
        const FlownTrack t = fly(startAndFly({0, 0, 0}, {speed(2.0), waypoint(to), land(to)}), {0, 0, 0});
        QVERIFY(t.completed);
        QVERIFY(std::abs(t.liftoffS - (kNoon + 2.5)) < 0.01);
        QVERIFY(t.takeoffDoneS > t.liftoffS + 1.0 && t.takeoffDoneS < kNoon + 10);
        QVERIFY2(std::abs(t.firstLegS - (kNoon + 10)) < 0.006, qPrintable(QString::number(t.firstLegS - kNoon)));
        const double leg = restToRest(V3(0, 20, 0), 2.0);
        QCOMPARE(t.waypointReachedS.size(), size_t(2));
        QVERIFY2(std::abs(t.waypointReachedS[1] - (t.firstLegS + leg)) < 0.006,
                 qPrintable(QString("%1 vs %2").arg(t.waypointReachedS[1] - t.firstLegS).arg(leg)));
        // Waiting, it hovers over its spot at the take-off height.
        QVERIFY((t.positionAt(kNoon + 9.5) - V3(0, 0, 4.5)).norm() < 1e-6);
        // LAND at 0.5 m/s from 4.5 m (below LAND_ALT_LOW), then the land detector's second.
        QVERIFY(t.touchdownS > t.waypointReachedS[1] + 4.5 / 0.5);
        QVERIFY(std::abs(t.positionAt(t.touchdownS + 1).z()) < 1e-9);
        // The same drone switched on 7 s later leaves at the same time: the delay absorbs it.
        const FlownTrack late = fly(startAndFly({0, 0, 0}, {speed(2.0), waypoint(to), land(to)}), {0, 0, 0}, kNoon + 3.0);
        QVERIFY(std::abs(late.firstLegS - t.firstLegS) < 0.006);
        QVERIFY(std::abs(late.waypointReachedS[1] - t.waypointReachedS[1]) < 0.006);
    }

    // A NAV_DELAY to a time already past waits for the next day's (AP_RTC::get_time_utc); the seconds-only form
    // (hour and minute -1) for the next minute's; without GPS time it does not wait at all.
    void navDelayToATimeOfDay() {
        const V3 to(0, 20, 4.5);
        const FlownTrack past = fly(startAndFly({0, 0, 0}, {speed(2.0), waypoint(to), land(to)}), {0, 0, 0}, kNoon + 20);
        QVERIFY(!past.completed);
        QVERIFY(std::isnan(past.firstLegS));
        AutoMission m = {takeoff(4.5), waypoint({0, 0, 4.5}), delayUntil(-1, -1, 5), speed(2.0), waypoint(to), land(to)};
        const FlownTrack minute = fly(m, {0, 0, 0}, kNoon + 20);  // lands at its slot 12:00:27 or so: waits for 12:01:05
        QVERIFY2(std::abs(minute.firstLegS - (kNoon + 65)) < 0.006, qPrintable(QString::number(minute.firstLegS - kNoon)));
        AutoStart noClock;
        noClock.switchOnS = kNoon + 20;
        noClock.gpsTime = false;
        const FlownTrack blind = flyAuto(m, {0, 0, 0}, VehicleParams{}, noClock);
        QVERIFY(blind.firstLegS < kNoon + 40);
        QVERIFY(!blind.notes.empty());
    }

    // A waypoint followed by another is flown through (its corner blended: the drone never stops and cuts inside
    // the corner by less than WPNAV_RADIUS); followed by a NAV_DELAY or with a hold it is stopped at, exactly.
    void fastWaypointsAreBlendedAndDelaysStop() {
        const V3 a(0, 20, 4.5), b(20, 20, 4.5);
        const FlownTrack through = fly(startAndFly({0, 0, 0}, {speed(3.0), waypoint(a), speed(3.0), waypoint(b), land(b)}), {0, 0, 0});
        AutoCommand pause;
        pause.kind = Kind::Delay;
        pause.delayS = 1.0;
        const FlownTrack stop = fly(startAndFly({0, 0, 0}, {speed(3.0), waypoint(a), pause, speed(3.0), waypoint(b), land(b)}), {0, 0, 0});
        QVERIFY(through.completed && stop.completed);
        auto closestTo = [&](const FlownTrack& t, const V3& p, double& slowest) {
            double best = 1e9;
            slowest = 1e9;
            for (size_t k = 0; k < t.positionsM.size(); ++k) {
                const double d = (t.positionsM[k] - p).norm();
                if (d < best) best = d;
                if (d < 2.0) slowest = std::min(slowest, t.velocitiesMps[k].norm());
            }
            return best;
        };
        double slowThrough = 0, slowStop = 0;
        const double cut = closestTo(through, a, slowThrough);
        QVERIFY2(cut > 0.1 && cut < 2.0, qPrintable(QString::number(cut)));
        QVERIFY2(slowThrough > 0.5, qPrintable(QString::number(slowThrough)));
        QVERIFY(closestTo(stop, a, slowStop) < 1e-6);
        QVERIFY(slowStop < 1e-6);
        // The stop costs the deceleration, the second's pause and the acceleration.
        QVERIFY(stop.waypointReachedS[2] > through.waypointReachedS[2] + 2.0);
    }

    // When a DO_CHANGE_SPEED takes effect: AP_Mission runs it when the waypoint before it is reached, which on a fast
    // waypoint is half way through the corner, and the next leg was already planned at the speed in force before; the
    // change is made only where that leg's cruise has room for about 12 jerk times (SCurve::set_speed_max).
    void aSpeedChangeTakesEffectOnlyWhereTheLegHasRoom() {
        auto peakOnLastLeg = [&](double lastLegM) {
            const V3 a(0, 20, 4.5), b(0, 20 + lastLegM, 4.5);
            const FlownTrack t = fly(startAndFly({0, 0, 0}, {speed(2.0), waypoint(a), speed(4.0), waypoint(b), land(b)}), {0, 0, 0});
            double peak = 0;
            for (size_t k = 0; k < t.positionsM.size(); ++k)
                if (t.positionsM[k].y() > a.y() + 0.5) peak = std::max(peak, t.velocitiesMps[k].norm());
            return peak;
        };
        QVERIFY2(std::abs(peakOnLastLeg(60.0) - 4.0) < 0.01, qPrintable(QString::number(peakOnLastLeg(60.0))));
        QVERIFY2(std::abs(peakOnLastLeg(8.0) - 2.0) < 0.01, qPrintable(QString::number(peakOnLastLeg(8.0))));
        // With the drone stopped before the leg (a NAV_DELAY), the leg is planned at the new speed whatever its length.
        AutoCommand pause;
        pause.kind = Kind::Delay;
        pause.delayS = 1.0;
        const V3 a(0, 20, 4.5), b(0, 28, 4.5);
        const FlownTrack t = fly(startAndFly({0, 0, 0}, {speed(2.0), waypoint(a), pause, speed(4.0), waypoint(b), land(b)}), {0, 0, 0});
        QVERIFY(std::abs(t.waypointReachedS[2] - t.commandDoneS[size_t(t.waypointCommand[1]) + 1] - restToRest(b - a, 4.0)) < 0.006);
    }

    void crossingLegsAreCaughtAtTheMomentTheyMeet() {
        // A east to west, B west to east, 8 m apart at 4.5 m: they meet half way, the same time after the start.
        const FlightMetrics m = twoDrones(V3(4, 20, 4.5), V3(-4, 20, 4.5), V3(-4, 20, 4.5), V3(4, 20, 4.5));
        QVERIFY(m.minSeparationM < 0.05);
        QVERIFY(std::abs(m.minSeparationAtS - (kNoon + 10 + restToRest(V3(8, 0, 0), 2.0) / 2)) < 0.02);
        QVERIFY(m.worstSeparationDeficitM > 1.0);
        QCOMPARE(m.separationPair, std::string("A-B"));
    }

    void crossingPathsAtDifferentTimesAreNotAMeeting() {
        // B crosses A's track well after A has passed.
        const FlightMetrics m = twoDrones(V3(0, 10, 4.5), V3(0, 40, 4.5), V3(-30, 40, 4.5), V3(-30, 80, 4.5));
        QVERIFY(m.minSeparationM > 2.0);
    }

    void parallelLegsKeepTheirDistance() {
        const FlightMetrics m = twoDrones(V3(0, 10, 4.5), V3(0, 30, 4.5), V3(3, 10, 4.5), V3(3, 30, 4.5));
        QVERIFY(std::abs(m.minSeparationM - 3.0) < 1e-9);
        QVERIFY(m.maxFormationErrorM < 1e-9);
        QVERIFY(m.maxArrivalSpreadS < 1e-9);
        QVERIFY(m.worstSeparationDeficitM < 0);
    }

    // A formation that only translates: the three drones' legs are the same vectors, so they get the same speeds
    // and fly the same S-curves; no stop is needed and the formation holds exactly.
    void aTranslatingFormationFliesTogetherWithoutStops() {
        Workspace ws = flatWorkspace();
        ws.turnWithHeading = false;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(12, 25, 4.5), V3(11, 40, 4.5), V3(10, 60, 4.5)});
        FlightScheduleOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightSchedule s = scheduleFlight(ws, path, o);
        QVERIFY(s.ok);
        QVERIFY(s.stops.empty());
        for (size_t j = 0; j < s.legSpeedMps.size(); ++j) {
            QVERIFY(!s.legTurns[j]);
            for (const auto& d : s.droneLegSpeedsMps) QCOMPARE(d[j], s.droneLegSpeedsMps[0][j]);
        }
        const FlightMetrics m = measureFlight(ws, s.flights);
        QVERIFY2(m.maxFormationErrorM < 1e-6, qPrintable(QString::number(m.maxFormationErrorM)));
        QVERIFY(m.maxArrivalSpreadS < 0.006);
        // The cruise: the legs blended at 2 m/s, plus the start and the stop at the ends.
        QVERIFY2(s.cruiseFactor > 1.0 && s.cruiseFactor < 1.3, qPrintable(QString::number(s.cruiseFactor)));
    }

    // A corner whose blended track, flown at the cruise, cuts into a tree's safety cylinder that the polyline clears:
    // flown slower, the blend is tighter, and that is cheaper than a stop. The schedule slows the corner's legs, keeps
    // no stop, and the flown track clears the cylinder.
    void aCornerThatCutsIntoATreeIsFlownSlowerRatherThanStopped() {
        std::vector<V3> corner;
        Workspace ws = oneDroneCorner(corner);
        // The tree sits inside the corner on its bisector, a from both legs; its radius puts the cylinder's surface
        // between the tracks flown at the cruise and at kTurnThroughSpeedMps.
        const V3 ground(10, 10, 0);
        auto closestTo = [&](const Eigen::Vector2d& c, double speedMps) {
            const FlownTrack t = fly(startAndFly(ground, {speed(speedMps), waypoint(corner[1]), waypoint(corner[2]), land(corner[2])}), ground);
            double least = 1e300;
            for (const auto& p : t.positionsM)
                if (p.z() > 4.0) least = std::min(least, (p.head<2>() - c).norm());
            return least;
        };
        const double a = 1.0;
        const Eigen::Vector2d centre(10 + a, 30 - a);
        const double fast = closestTo(centre, 2.0), slow = closestTo(centre, kTurnThroughSpeedMps);
        QVERIFY2(fast < slow - 0.1, qPrintable(QString("%1 %2").arg(fast).arg(slow)));
        Obstacle tree;
        tree.centerM = centre;
        tree.radiusM = 0.5 * (fast + slow) - ws.drones[0].safeRadiusM;
        tree.heightM = tree.topM = 10.0;
        ws.obstacles = {tree};
        QVERIFY(a - tree.radiusM - ws.drones[0].safeRadiusM > 0.05);  // the polyline clears it

        const FormationPath path = pathThrough(ws, corner);
        FlightScheduleOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightSchedule s = scheduleFlight(ws, path, o);
        QVERIFY(s.ok);
        QVERIFY2(s.stops.empty(), qPrintable(QString::number(s.stops.size())));
        QVERIFY(s.legSpeedMps[0] < s.cruiseSpeedMps - 0.1 || s.legSpeedMps[1] < s.cruiseSpeedMps - 0.1);
        const FlightMetrics m = measureFlight(ws, s.flights);
        QVERIFY(m.hasObstacles);
        QVERIFY2(m.leastClearanceM >= 0.0, qPrintable(QString::number(m.leastClearanceM)));
    }

    // A path that enters a tree's safety cylinder as drawn cannot be made safe by stopping or slowing: the schedule
    // flies it once as written (its remedies would spend rounds and seconds for nothing) and the flight still names it.
    void aPathUnsafeAsDrawnIsFlownOnceWithoutRemedies() {
        std::vector<V3> corner;
        Workspace ws = oneDroneCorner(corner);
        Obstacle tree;
        tree.centerM = {10.3, 20};  // the first leg passes 0.3 m from its centre
        tree.radiusM = 1.0;
        tree.heightM = tree.topM = 10.0;
        ws.obstacles = {tree};
        const FormationPath path = pathThrough(ws, corner);
        FlightScheduleOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightSchedule with = scheduleFlight(ws, path, o);
        o.remedies = false;
        const FlightSchedule without = scheduleFlight(ws, path, o);
        QVERIFY(without.stops.empty());
        for (size_t j = 0; j < without.legSpeedMps.size(); ++j) QCOMPARE(without.legLimitedBy[j], std::string());
        bool said = false;
        for (const auto& p : without.problems) said = said || p.find("unsafe as drawn") != std::string::npos;
        QVERIFY(said);
        QVERIFY(without.metrics.hasObstacles && without.metrics.leastClearanceM < -0.5);
        // With remedies the schedule tries (slows the corner or stops) and still cannot clear the tree.
        QVERIFY(!with.stops.empty() || with.legSpeedMps[0] < with.cruiseSpeedMps - 0.1 || with.legSpeedMps[1] < with.cruiseSpeedMps - 0.1);
        QVERIFY(with.metrics.leastClearanceM < -0.5);
        // The plan's check passes the audit's word on: its verdict names the flown collision either way.
        const FlightCheck c = checkFlight(ws, path, {}, false);
        bool named = false;
        for (const auto& f : c.findings) named = named || (f.kind == "flown_collision" && f.severity == FindingSeverity::Safety);
        QVERIFY(named);
    }

    // Where the formation turns, its drones' legs differ: each drone gets its own speeds, fitted with the flight model
    // so they pass each waypoint together; where that is not enough the turning leg is flown from a stop to a stop,
    // all taking the same time, and they leave each stop together at a whole second.
    void aTurningLegIsFlownFromStopToStop() {
        Workspace ws = flatWorkspace();
        ws.landingM = {40, 40};
        ws.landingHeadingRad = M_PI / 2;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 25, 4.5), V3(12, 35, 4.5), V3(20, 40, 4.5),
                                                    V3(30, 40, 4.5), V3(40, 40, 4.5)});
        FlightScheduleOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightSchedule s = scheduleFlight(ws, path, o);
        QVERIFY(s.ok);
        bool turns = false;
        for (size_t j = 0; j < s.legTurns.size(); ++j) {
            if (!s.legTurns[j]) continue;
            turns = true;
            auto isStop = [&](size_t k) {
                if (k == 0 || k + 1 == path.centroid.size()) return true;
                for (const auto& st : s.stops)
                    if (st.pathPoint == int(k)) return true;
                return false;
            };
            if (isStop(j) && isStop(j + 1)) {
                // Flown from rest to rest: each drone's own speed so that all take the same time.
                const double t0 = restToRest(path.drones[0][j + 1] - path.drones[0][j], s.droneLegSpeedsMps[0][j]);
                for (size_t i = 1; i < path.drones.size(); ++i)
                    QVERIFY(std::abs(restToRest(path.drones[i][j + 1] - path.drones[i][j], s.droneLegSpeedsMps[i][j]) - t0) < 1e-4);
            } else {
                // Flown through: each drone's speeds fitted so that they pass its end together.
                double lo = 1e300, hi = -1e300;
                for (const auto& f : s.flights) {
                    lo = std::min(lo, f.waypointReachedS[j + 1]);
                    hi = std::max(hi, f.waypointReachedS[j + 1]);
                }
                QVERIFY2(hi - lo < kArrivalSpreadToleranceS, qPrintable(QString("leg %1: %2 s").arg(j + 1).arg(hi - lo)));
            }
        }
        QVERIFY(turns);
        // They leave every stop at its second together.
        for (size_t st = 0; st < s.stops.size(); ++st)
            for (const auto& f : s.flights) {
                const size_t delay = size_t(f.waypointCommand[size_t(s.stops[st].pathPoint)]) + 1;
                QVERIFY(std::abs(f.commandDoneS[delay] - (s.startS + s.stops[st].secondsAfterStart)) < 0.006);
            }
        const FlightMetrics m = measureFlight(ws, s.flights);
        QVERIFY2(m.maxFormationErrorM < kFlightFormationToleranceM, qPrintable(QString::number(m.maxFormationErrorM)));
        QVERIFY(m.maxArrivalSpreadS < kArrivalSpreadToleranceS);
    }

    // The rows: home, TAKEOFF, the slot, the start's NAV_DELAY (-1, hour, minute, second), then a DO_CHANGE_SPEED and a
    // NAV_WAYPOINT per point, a stop's NAV_DELAY (-1, -1, -1, its second of the minute) after its waypoint, LAND.
    void theExportWritesTheStartTheSpeedsAndTheStops() {
        Workspace ws = flatWorkspace();
        ws.landingM = {40, 40};
        ws.landingHeadingRad = M_PI / 2;
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 25, 4.5), V3(12, 35, 4.5), V3(20, 40, 4.5),
                                                    V3(30, 40, 4.5), V3(40, 40, 4.5)});
        FlightScheduleOptions o;
        o.startSecondOfDay = 23 * 3600 + 59 * 60 + 50;  // just before midnight: the stops' seconds wrap
        const FlightSchedule s = scheduleFlight(ws, path, o);
        QVERIFY(!s.stops.empty());
        const auto& rows = s.items[1];
        QCOMPARE(rows[1].command, int(mav::NavTakeoff));
        QCOMPARE(rows[2].command, int(mav::NavWaypoint));
        QCOMPARE(rows[2].latDeg, rows[0].latDeg);  // the slot: over its own spot
        QCOMPARE(rows[3].command, int(mav::NavDelay));
        QCOMPARE(rows[3].param1, -1.0);
        QCOMPARE(rows[3].param2, 23.0);
        QCOMPARE(rows[3].param3, 59.0);
        QCOMPARE(rows[3].param4, 50.0);
        size_t r = 4;
        for (size_t j = 1; j < path.centroid.size(); ++j) {
            QCOMPARE(rows[r].command, int(mav::DoChangeSpeed));
            QCOMPARE(rows[r].param2, s.droneLegSpeedsMps[1][j - 1]);
            QCOMPARE(rows[++r].command, int(mav::NavWaypoint));
            ++r;
            for (const auto& st : s.stops)
                if (st.pathPoint == int(j)) {
                    QCOMPARE(rows[r].command, int(mav::NavDelay));
                    QCOMPARE(rows[r].param2, -1.0);
                    QCOMPARE(rows[r].param3, -1.0);
                    QCOMPARE(int(rows[r].param4), (23 * 3600 + 59 * 60 + 50 + st.secondsAfterStart) % 60);
                    ++r;
                }
        }
        QCOMPARE(rows[r].command, int(mav::NavLand));
        QCOMPARE(r + 1, rows.size());
        // Flown across midnight as at noon.
        FlightScheduleOptions noon;
        noon.startSecondOfDay = 12 * 3600;
        const FlightSchedule n = scheduleFlight(ws, path, noon);
        for (size_t i = 0; i < s.flights.size(); ++i)
            QVERIFY(std::abs((s.flights[i].lastWaypointS - s.startS) - (n.flights[i].lastWaypointS - n.startS)) < 1e-6);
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
        QVERIFY(c.schedule.metrics.minSeparationM < 1.0);
        QVERIFY(!c.findings.empty());
        QCOMPARE(c.findings.front().kind, std::string("drones_too_close"));
        QVERIFY(c.findings.front().severity == FindingSeverity::Safety);
        QVERIFY(c.findings.front().message.find("apart") != std::string::npos);
        Verdict v;
        for (const auto& f : c.findings) v.add(f);
        QCOMPARE(v.level, PlanStatus::Unsafe);
    }

    // A formation whose shape cannot hold as flown, however the schedule slows or stops it: the triangle turns a
    // quarter on one 20 m leg, and each drone flies a straight chord while a rigid triangle would rotate, so its
    // widest pair (4 m) comes 4 (1 - cos 45 deg) = 1.17 m closer half way. The verdict says so, not ready (a
    // requirement, the pair still 2.8 m apart), naming the pair, the leg and the figure.
    void aFormationOutOfShapeInFlightIsNotReadyNamingThePairTheLegAndTheFigure() {
        Workspace ws = flatWorkspace();
        ws.flight.maxHeadingChangeDeg = 90;
        ws.landingHeadingRad = M_PI / 2;
        ws.landingM = {10, 30};
        const FormationPath path = pathThrough(ws, {V3(10, 10, 4.5), V3(10, 30, 4.5)});
        FlightCheckOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightCheck c = checkFlight(ws, path, o);
        const Finding* shape = nullptr;
        for (const auto& f : c.findings)
            if (f.kind == "formation_in_flight") shape = &f;
        QVERIFY(shape);
        QVERIFY(shape->severity == FindingSeverity::Requirement);
        QCOMPARE(shape->leg, 1);
        QVERIFY2(shape->amountM > 1.0 && shape->amountM < 1.3, qPrintable(QString::number(shape->amountM)));
        QVERIFY(shape->drone.find('-') != std::string::npos);  // a pair: "UAV1-UAV3"
        QVERIFY2(shape->message.find("on leg 1 (waypoint 0 to 1)") != std::string::npos, shape->message.c_str());
        QVERIFY2(shape->message.find(formatText("%.2f", shape->amountM) + " m") != std::string::npos, shape->message.c_str());
        Verdict v;
        for (const auto& f : c.findings) v.add(f);
        QCOMPARE(v.level, PlanStatus::NotReady);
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
        const Fitness crossing = PathCost(ws).evaluate(pathThrough(*ws, centroid));
        QVERIFY(!crossing.feasible);
        QVERIFY(crossing.violation > 0.5);
        auto limited = std::make_shared<Workspace>(*ws);
        limited->flight.maxHeadingChangeDeg = 90;  // two steps of 90 degrees: the pair stays 4 cos(45) apart
        const Fitness turning = PathCost(limited).evaluate(pathThrough(*limited, centroid));
        QVERIFY2(turning.feasible, qPrintable(QString("collision-free %1, out of band %2 m, violation %3").arg(turning.collisionFree).arg(turning.bandViolationM).arg(turning.violation)));
        QVERIFY(turning.terms.value(kSafeTerm) < 1e-12);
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
        FlightCheckOptions o;
        o.startSecondOfDay = 12 * 3600;
        const FlightCheck c = checkFlight(ws, path, o);
        QVERIFY2(c.schedule.metrics.maxFormationErrorM < 0.3, qPrintable(QString::number(c.schedule.metrics.maxFormationErrorM)));
        QVERIFY(c.schedule.metrics.maxArrivalSpreadS < 0.25);
        for (const auto& f : c.findings) QVERIFY2(f.severity == FindingSeverity::Note, f.message.c_str());
        // Without a start time the same flight is not ready: three drones cannot be switched on together by hand.
        FlightCheckOptions byHand;
        byHand.requireStartTime = true;
        const FlightCheck unsynced = checkFlight(ws, path, byHand);
        bool noStart = false;
        for (const auto& f : unsynced.findings) noStart = noStart || (f.kind == "no_start_time" && f.severity == FindingSeverity::Requirement);
        QVERIFY(noStart);
        // A vehicle's file that lacks parameters is the verdict's to say (a requirement), not something the flight
        // breaks: the flight's summary still says it holds.
        Workspace partial = ws;
        partial.flight.vehicle.fromFile = {"WPNAV_SPEED"};
        const FlightCheck p = checkFlight(partial, path, o);
        bool lacks = false;
        for (const auto& f : p.findings) lacks = lacks || (f.kind == "vehicle_params" && f.severity == FindingSeverity::Requirement);
        QVERIFY(lacks);
        const std::string summary = flightSummary(p);
        QVERIFY2(summary.size() > 6 && summary.compare(summary.size() - 6, 6, "holds.") == 0, summary.c_str());
    }
};

QTEST_GUILESS_MAIN(TestFlight)
#include "tst_flight.moc"
