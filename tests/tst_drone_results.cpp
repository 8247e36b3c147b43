// The plan per drone (plan/DroneResults.h): the rows of each drone's file with the flight model's times and the
// legs' clearances, the drone's totals and battery, a drone's waypoint moved with the formation kept rigid, and
// the plan kept in the mission file (Mission::plan) judged again when it is opened.
#include "TestMissions.h"

#include "mission/MissionJson.h"
#include "plan/DroneResults.h"
#include "plan/Planner.h"

#include <QtTest>

#include <cmath>

using namespace fp;

namespace {

// The sample orchard planned on a small budget (bounded by iterations; the same plan every run).
const PlanResult& samplePlan() {
    static const PlanResult r = [] {
        PlanOptions o;
        o.particles = 20;
        o.iterations = 15;
        o.threads = 1;
        o.seed = 1;
        return planMission(sampleMission(), o);
    }();
    return r;
}

} // namespace

class TestDroneResults : public QObject {
    Q_OBJECT
private slots:
    void rowsAreTheExportedRowsWithTheFlightsTimes();
    void totalsAreTheFlightsMeasures();
    void aShortEnduranceMakesThePlanNotReady();
    void enduranceIsValidatedWithItsField();
    void aDronesWaypointMovesTheFormationRigidly();
    void thePlanKeptInTheFileComesBackJudgedAgain();
    void aBadPlanFieldNamesTheFileAndField();
};

void TestDroneResults::rowsAreTheExportedRowsWithTheFlightsTimes() {
    const PlanResult& r = samplePlan();
    QVERIFY2(r.status != PlanStatus::Invalid && r.status != PlanStatus::Cancelled, r.message.c_str());
    const auto drones = droneResults(r);
    QCOMPARE(drones.size(), r.path.drones.size());
    double leastLegClearance = 1e9;
    for (size_t i = 0; i < drones.size(); ++i) {
        const auto& items = r.schedule.items[i];
        const FlownTrack& track = r.schedule.flights[i];
        QCOMPARE(drones[i].rows.size(), items.size());
        int waypoints = 0, land = 0;
        double lastWaypointS = -1e9;
        for (size_t k = 0; k < items.size(); ++k) {
            const DroneResultRow& row = drones[i].rows[k];
            QCOMPARE(row.seq, items[k].seq);
            QCOMPARE(row.command, items[k].command);
            QCOMPARE(row.latDeg, items[k].latDeg);
            QCOMPARE(row.altM, items[k].altM);
            QCOMPARE(row.frame, items[k].frame);
            if (row.command == mav::NavWaypoint && row.seq > 0) {
                QCOMPARE(row.commandName, std::string("NAV_WAYPOINT"));
                QCOMPARE(row.pathPoint, waypoints);
                QCOMPARE(row.reachedS, track.waypointReachedS[size_t(waypoints)] - r.schedule.startS);
                // the speed on the leg to it is the DO_CHANGE_SPEED the schedule wrote for that leg
                if (waypoints >= 1) QCOMPARE(row.speedMps, r.schedule.droneLegSpeedsMps[i][size_t(waypoints) - 1]);
                if (waypoints >= 1) {
                    QVERIFY(std::isfinite(row.legClearanceM));
                    QVERIFY(!row.clearanceObstacle.empty());
                    leastLegClearance = std::min(leastLegClearance, row.legClearanceM);
                    QVERIFY2(row.reachedS > lastWaypointS, "waypoints are reached in order");
                } else {
                    QVERIFY(std::isnan(row.legClearanceM));  // the slot over take-off: a climb, no leg
                }
                QCOMPARE(row.editable, waypoints >= 1 && size_t(waypoints) + 1 < r.path.drones[i].size());
                lastWaypointS = row.reachedS;
                ++waypoints;
            }
            if (row.command == mav::NavLand) {
                ++land;
                QCOMPARE(row.reachedS, track.touchdownS - r.schedule.startS);
                QVERIFY(row.reachedS > lastWaypointS);
            }
            if (row.command == mav::DoChangeSpeed) QCOMPARE(row.speedMps, items[k].param2);
        }
        QCOMPARE(size_t(waypoints), r.path.drones[i].size());
        QCOMPARE(land, 1);
    }
    // Every leg of every drone is a row's leg: their least clearance is the audit's.
    QVERIFY(r.audit.hasClearance());
    QCOMPARE(leastLegClearance, r.audit.minClearanceM);
}

void TestDroneResults::totalsAreTheFlightsMeasures() {
    const PlanResult& r = samplePlan();
    const auto drones = droneResults(r);
    double leastSeparation = 1e9, leastClearance = 1e9;
    for (size_t i = 0; i < drones.size(); ++i) {
        QCOMPARE(drones[i].name, r.workspace->drones[i].name);
        QCOMPARE(drones[i].flightTimeS, r.schedule.metrics.flightTimeS[i]);
        // flown, a drone covers at least its waypoints' polyline in plan view (it rounds corners only by cutting them a little)
        double polyline = 0;
        const auto& p = r.path.drones[i];
        for (size_t j = 1; j < p.size(); ++j) polyline += (p[j] - p[j - 1]).norm();
        QVERIFY2(drones[i].distanceM > 0.9 * polyline && drones[i].distanceM < polyline + 20.0,
                 qPrintable(QString("%1 flew %2 m for a %3 m path").arg(drones[i].name.c_str()).arg(drones[i].distanceM).arg(polyline)));
        QVERIFY(!drones[i].nearestDrone.empty());
        leastSeparation = std::min(leastSeparation, drones[i].leastSeparationM);
        leastClearance = std::min(leastClearance, drones[i].leastClearanceM);
        QVERIFY(!drones[i].enduranceS);  // the sample sets none
        QVERIFY(drones[i].withinEndurance);
    }
    QCOMPARE(leastSeparation, r.schedule.metrics.minSeparationM);
    QCOMPARE(leastClearance, r.schedule.metrics.leastClearanceM);
}

void TestDroneResults::aShortEnduranceMakesThePlanNotReady() {
    const PlanResult& base = samplePlan();
    QVERIFY(base.status == PlanStatus::ReadyToFly);
    Mission m = sampleMission();
    m.plan = savedPlanOf(base);
    m.flight.enduranceS = 60.0;  // the least the mission takes; the sample's flight is longer than 48 s
    m.flight.batteryReservePct = 20.0;
    const PlanResult shortBattery = reviewSavedPlan(m);
    QCOMPARE(int(shortBattery.status), int(PlanStatus::NotReady));
    int endurance = 0;
    for (const Finding& f : shortBattery.verdict.findings)
        if (f.kind == "endurance") {
            ++endurance;
            QCOMPARE(f.severity, FindingSeverity::Requirement);
            QVERIFY2(f.message.find(f.drone) == 0 && f.message.find("endurance of 60 s") != std::string::npos &&
                         f.message.find("20 % reserve (48 s)") != std::string::npos,
                     f.message.c_str());
        }
    QCOMPARE(endurance, int(base.path.drones.size()));
    for (const DroneResult& d : droneResults(shortBattery)) {
        QVERIFY(!d.withinEndurance);
        QCOMPARE(d.usableS, 48.0);
        QCOMPARE(d.batteryNeededPct, 100.0 * d.flightTimeS / 60.0);
    }
    m.flight.enduranceS = 3600.0;
    const PlanResult longBattery = reviewSavedPlan(m);
    QCOMPARE(int(longBattery.status), int(PlanStatus::ReadyToFly));
    for (const DroneResult& d : droneResults(longBattery)) QVERIFY(d.withinEndurance);
}

void TestDroneResults::enduranceIsValidatedWithItsField() {
    Mission m = sampleMission();
    m.flight.enduranceS = 30.0;
    m.flight.batteryReservePct = 90.0;
    const MissionLoad l = loadMissionText(missionToJsonText(m), "short.mission.json");
    QVERIFY(!l.ok);
    const std::string all = l.errorString();
    QVERIFY2(all.find("short.mission.json") != std::string::npos && all.find("/flight/endurance_s") != std::string::npos &&
                 all.find("/flight/battery_reserve_pct") != std::string::npos,
             all.c_str());
}

void TestDroneResults::aDronesWaypointMovesTheFormationRigidly() {
    const PlanResult& r = samplePlan();
    const Workspace& ws = *r.workspace;
    const size_t drone = 1;
    const int point = 3;
    const Eigen::Vector3d target = r.path.drones[drone][point] + Eigen::Vector3d(0.8, -0.5, 0.3);
    const auto centroid = centroidForDroneMove(ws, r.path, drone, point, target);
    QCOMPARE(centroid.size(), r.path.centroid.size());
    const PlanResult edited = reviewEditedPath(r, centroid);
    QVERIFY(edited.editedByHand);
    QVERIFY((edited.path.drones[drone][point] - target).norm() < 1e-3);
    // the other waypoints stay; the formation's shape at the moved one too (plan view, heights follow the ground)
    for (size_t w = 0; w < centroid.size(); ++w)
        if (int(w) != point) QCOMPARE(centroid[w], r.path.centroid[w]);
    for (size_t a = 0; a < ws.drones.size(); ++a)
        for (size_t b = a + 1; b < ws.drones.size(); ++b) {
            const double nominal = (ws.drones[a].offsetM - ws.drones[b].offsetM).head<2>().norm();
            QVERIFY(std::abs((edited.path.drones[a][point] - edited.path.drones[b][point]).head<2>().norm() - nominal) < 1e-9);
        }
    // take-off and landing are the mission's: not moved from here
    QVERIFY(centroidForDroneMove(ws, r.path, drone, 0, target).empty());
    QVERIFY(centroidForDroneMove(ws, r.path, drone, int(r.path.centroid.size()) - 1, target).empty());
    // a row edited in its own frame gives the same move
    const auto rows = droneResults(r)[drone].rows;
    const DroneResultRow* row = nullptr;
    for (const auto& x : rows)
        if (x.pathPoint == point) row = &x;
    QVERIFY(row && row->editable);
    const GeoPoint g = ws.frame.toGeo(Eigen::Vector2d(target.head<2>()));
    const auto fromRow = centroidForRowEdit(r, drone, row->seq, g.latDeg, g.lonDeg, row->altM + 0.3);
    QCOMPARE(fromRow.size(), centroid.size());
    QVERIFY((fromRow[size_t(point)] - centroid[size_t(point)]).norm() < 2e-3);
    std::string why;
    QVERIFY(centroidForRowEdit(r, drone, 1, g.latDeg, g.lonDeg, 5.0, &why).empty());  // the take-off row
    QVERIFY(!why.empty());
}

void TestDroneResults::thePlanKeptInTheFileComesBackJudgedAgain() {
    const PlanResult& r = samplePlan();
    const auto centroid = centroidForDroneMove(*r.workspace, r.path, 0, 2, r.path.drones[0][2] + Eigen::Vector3d(0.4, 0.4, 0));
    const PlanResult edited = reviewEditedPath(r, centroid);
    Mission m = sampleMission();
    m.plan = savedPlanOf(edited);
    QVERIFY(m.plan->editedByHand);
    const std::string text = missionToJsonText(m, sourcePath("maps").toStdString());
    const MissionLoad l = loadMissionText(text, "edited.mission.json", sourcePath("maps").toStdString());
    QVERIFY2(l.ok, l.errorString().c_str());
    QVERIFY(l.mission.plan);
    QVERIFY(*l.mission.plan == *m.plan);  // the file keeps every digit
    const PlanResult back = reviewSavedPlan(l.mission);
    QVERIFY(back.editedByHand);
    QVERIFY2(back.message.rfind("Edited by hand", 0) == 0, back.message.c_str());
    QCOMPARE(back.path.centroid.size(), edited.path.centroid.size());
    for (size_t w = 0; w < back.path.centroid.size(); ++w) QVERIFY((back.path.centroid[w] - edited.path.centroid[w]).norm() < 1e-6);
    QCOMPARE(int(back.status), int(edited.status));
    QVERIFY(std::abs(back.audit.minClearanceM - edited.audit.minClearanceM) < 1e-6);  // through degrees and back: under a micrometre
    // without a plan the file has no "plan" field, and a mission without one has nothing to judge
    Mission none = sampleMission();
    QVERIFY(missionToJsonText(none).find("\"plan\"") == std::string::npos);
    QCOMPARE(int(reviewSavedPlan(none).status), int(PlanStatus::Invalid));
}

void TestDroneResults::aBadPlanFieldNamesTheFileAndField() {
    std::string text = missionToJsonText(sampleMission(), sourcePath("maps").toStdString());
    const size_t end = text.rfind('}');
    text.insert(end, ", \"plan\": {\"centroid\": [[12.2, 109.1, 4.5], [12.2, 109.1]]}\n");
    const MissionLoad l = loadMissionText(text, "bad-plan.mission.json", sourcePath("maps").toStdString());
    QVERIFY(!l.ok);
    QVERIFY2(l.errorString().find("bad-plan.mission.json") != std::string::npos && l.errorString().find("/plan/centroid/1") != std::string::npos,
             l.errorString().c_str());
}

QTEST_GUILESS_MAIN(TestDroneResults)
#include "tst_drone_results.moc"
