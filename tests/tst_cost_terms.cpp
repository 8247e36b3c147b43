// Hand-computed checks of each branch of Eqs. 7-14 as ../shared/paper/NOTES.md reads them.
#include "cost/AltitudeTerm.h"
#include "base/Fitness.h"
#include "cost/InspectionTerm.h"
#include "cost/PathCost.h"
#include "cost/RangeTerm.h"
#include "cost/SafetyTerm.h"
#include "cost/TurnTerm.h"

#include <QtTest>

#include <random>

using namespace fp;
using V3 = Eigen::Vector3d;

namespace {
Obstacle tree(double e, double n, double radius, double top, bool inspect = true) {
    Obstacle o;
    o.centerM = {e, n};
    o.radiusM = radius;
    o.heightM = top;
    o.topM = top;
    o.inspect = inspect;
    return o;
}

std::shared_ptr<Workspace> flatWorkspace(std::vector<Obstacle> obstacles) {
    auto ws = std::make_shared<Workspace>();
    ws->boxMaxM = {100, 100};
    ws->terrain = std::make_shared<FlatTerrain>(0.0);
    ws->obstacles = std::move(obstacles);
    ws->drones = {{"A", {0, 0, 0}, 0.5}};
    ws->largestSafeRadiusM = 0.5;
    ws->altitudeBandM = {4, 5};
    ws->inspectionBandM = {0.5, 4};
    ws->weights.safetyMarginM = 0.0;
    return ws;
}
} // namespace

class TestCostTerms : public QObject {
    Q_OBJECT
private slots:
    void rangeIsThePathLength() {
        QCOMPARE(pathLengthM({V3(0, 0, 0), V3(3, 4, 0), V3(3, 4, 12)}), 17.0);
        QCOMPARE(horizontalPathLengthM({V3(0, 0, 0), V3(3, 4, 0), V3(3, 4, 12)}), 5.0);
        QCOMPARE(pathLengthM({V3(1, 1, 1)}), 0.0);
    }

    void legThroughTheCentre() {
        // R = 1 + 0.5 = 1.5; d = 0 <= l = 3: R l = 4.5 (Eq. 9, first branch).
        const double c = legObstacleCost(V3(-5, 0, 4.5), V3(5, 0, 4.5), tree(0, 0, 1.0, 6.0), 0.5, 0.5);
        QVERIFY(std::abs(c - 4.5) < 1e-12);
    }

    void legGrazingTheEdge() {
        // d = 1.4, half chord sqrt(1.5^2 - 1.4^2), l = 2 sqrt(0.29) = 1.0770 < d: R l / d (Eq. 9, second branch).
        const double l = 2 * std::sqrt(0.29);
        const double c = legObstacleCost(V3(-5, 1.4, 4.5), V3(5, 1.4, 4.5), tree(0, 0, 1.0, 6.0), 0.5, 0.5);
        QVERIFY(std::abs(c - 1.5 * l / 1.4) < 1e-12);
    }

    void legMissingTheCylinder() {
        QCOMPARE(legObstacleCost(V3(-5, 1.5, 4.5), V3(5, 1.5, 4.5), tree(0, 0, 1.0, 6.0), 0.5, 0.5), 0.0);  // Eq. 8: d >= R
        QCOMPARE(legObstacleCost(V3(2, 0, 4.5), V3(9, 0, 4.5), tree(0, 0, 1.0, 6.0), 0.5, 0.5), 0.0);
    }

    void legOverATreeShorterThanTheBand() {
        // A 3.5 m shed under a leg at 4.5 m: 1 m over its top, more than the 0.5 m safe radius: free.
        QCOMPARE(legObstacleCost(V3(-5, 0, 4.5), V3(5, 0, 4.5), tree(0, 0, 3.0, 3.5), 0.5, 0.5), 0.0);
        // At 3.8 m it is within the safe radius of the roof: R l = 3.5 * 7.
        QVERIFY(std::abs(legObstacleCost(V3(-5, 0, 3.8), V3(5, 0, 3.8), tree(0, 0, 3.0, 3.5), 0.5, 0.5) - 3.5 * 7.0) < 1e-12);
        QVERIFY(!legPenetrates(V3(-5, 0, 4.5), V3(5, 0, 4.5), tree(0, 0, 3.0, 3.5), 0.5));
        QVERIFY(legPenetrates(V3(-5, 0, 3.8), V3(5, 0, 3.8), tree(0, 0, 3.0, 3.5), 0.5));
    }

    void climbingLegCountsWhereItIsLowest() {
        // Climbing from 2 m to 12 m across a 6 m tree: low where it enters, so it counts.
        QVERIFY(legObstacleCost(V3(-5, 0, 2), V3(5, 0, 12), tree(0, 0, 1.0, 6.0), 0.5, 0.5) > 0);
        // The same leg starting at 7 m is above 6.5 m all the way across.
        QCOMPARE(legObstacleCost(V3(-5, 0, 7), V3(5, 0, 12), tree(0, 0, 1.0, 6.0), 0.5, 0.5), 0.0);
    }

    void safetyTermWeighsDangerAndEveryDrone() {
        auto ws = flatWorkspace({tree(0, 0, 1.0, 6.0)});
        ws->obstacles[0].danger = 2.0;
        SafetyTerm term(*ws);
        std::vector<int> scratch;
        const auto r = term.evaluate({{V3(-5, 0, 4.5), V3(5, 0, 4.5)}}, scratch);
        QVERIFY(std::abs(r.cost - 2.0 * 4.5) < 1e-12);
        QVERIFY(r.penetrates);
        QVERIFY(r.violationM > 3.0);
        const auto clear = term.evaluate({{V3(-5, 3, 4.5), V3(5, 3, 4.5)}}, scratch);
        QCOMPARE(clear.cost, 0.0);
        QVERIFY(!clear.penetrates);
    }

    void altitudeBranches() {
        const BandM band{4, 5};
        QCOMPARE(altitudeDeviationM(4.5, band), 0.0);
        QCOMPARE(altitudeDeviationM(4.0, band), 0.0);
        QCOMPARE(altitudeDeviationM(6.0, band), 1.0);
        QCOMPARE(altitudeDeviationM(3.0, band), 1.0);
        QCOMPARE(altitudeDeviationM(0.0, band), kGroundContactPenaltyM + 4.0);
        QCOMPARE(altitudeDeviationM(-0.5, band), kGroundContactPenaltyM + 4.5);
    }

    void altitudeIsSampledAlongLegs() {
        // Ground rising to a ridge between two waypoints that are both in the band.
        HeightGrid g;
        g.spacingM = 5;
        g.cols = 3;
        g.rows = 1;
        g.heightsM = {0, 2, 0};
        GridTerrain ridge(g);
        AltitudeTerm term(ridge, {4, 5}, 3);
        // Samples at t = 1/4, 1/2, 3/4 and 1 of a leg from (0,0,4.5) to (10,0,4.5): heights 3.5, 2.5, 3.5, 4.5.
        const auto r = term.evaluate({{V3(0, 0, 4.5), V3(10, 0, 4.5)}});
        QVERIFY(std::abs(r.cost - (0.5 + 1.5 + 0.5 + 0.0)) < 1e-12);
        QVERIFY(!r.touchesGround);
    }

    void droneUnderTheGround() {
        FlatTerrain flat(0.0);
        AltitudeTerm term(flat, {4, 5}, 1);
        const auto r = term.evaluate({{V3(0, 0, 4.5), V3(10, 0, -1.0)}});
        QVERIFY(r.touchesGround);
        QVERIFY(r.groundDepthM >= 1.0);
        // Samples at h = 1.75 and -1: 2.25 + 100 + 5.
        QVERIFY(std::abs(r.cost - (2.25 + kGroundContactPenaltyM + 5.0)) < 1e-12);
    }

    void inspectionBranches() {
        const BandM band{0.5, 4};
        QCOMPARE(inspectionDeviationM(2.0, band), 0.0);
        QVERIFY(std::abs(inspectionDeviationM(0.2, band) - 0.3) < 1e-12);
        QCOMPARE(inspectionDeviationM(9.0, band), 5.0);
        const Obstacle t = tree(0, 0, 1.0, 6.0);
        QCOMPARE(distanceToCylinderM(V3(3, 0, 4.5), t), 2.0);
        QCOMPARE(distanceToCylinderM(V3(0, 0, 9.0), t), 3.0);
        QCOMPARE(distanceToCylinderM(V3(4, 0, 10.0), t), 5.0);  // 3 aside, 4 above
    }

    void droneTooFarFromEveryTarget() {
        auto ws = flatWorkspace({tree(0, 0, 1.0, 6.0), tree(40, 0, 1.0, 6.0), tree(0, 40, 1.0, 6.0, false)});
        InspectionTerm term(*ws);
        // Only cruise waypoints count: take-off and landing (first and last) are left out.
        // Free waypoints: 11 m from the first tree (surface 10 m: 6 too far), and 2 m from the second (in band).
        // The third is nearer to the last point but not a target.
        const auto d = term.evaluate({{V3(-50, -50, 4.5), V3(11, 0, 4.5), V3(37, 0, 4.5), V3(0, 38, 4.5)}});
        QVERIFY(std::abs(d - 6.0) < 1e-12);
        // Without targets the term is zero.
        auto none = flatWorkspace({tree(0, 0, 1.0, 6.0, false)});
        QCOMPARE(InspectionTerm(*none).evaluate({{V3(0, 0, 0), V3(50, 50, 4.5), V3(0, 0, 0)}}), 0.0);
    }

    void weightsComposeTheTotal() {
        auto ws = flatWorkspace({tree(5, 0, 1.0, 6.0)});
        ws->weights.range = 2.0;
        ws->weights.safe = 10.0;
        ws->weights.alt = 3.0;
        ws->weights.mission = 0.5;
        PathCost cost(ws);
        FormationPath p;
        p.centroid = {V3(0, 0, 4.5), V3(5, 0, 6.0), V3(10, 0, 4.5)};
        buildFormationPath(*ws, p);
        const Fitness c = cost.evaluate(p);
        QVERIFY(std::abs(c.terms.value(kRangeTerm) - 2.0 * pathLengthM(p.centroid)) < 1e-9);
        QVERIFY(c.terms.value(kSafeTerm) > 0);
        QVERIFY(!c.feasible);
        QVERIFY(std::abs(c.total - (c.terms.value(kRangeTerm) + c.terms.value(kSafeTerm) + c.terms.value(kAltTerm) + c.terms.value(kMissionTerm))) < 1e-9);
        QVERIFY(c.fitness() > c.total + ws->weights.unsafePenalty - 1e-9);
    }

    // cost_weights.turn: the plan-view heading change at each waypoint, the short way round, summed in degrees.
    void turnTermOnAHandPath() {
        // 90 left at (10, 0), 90 right at (10, 10), a vertical step at (20, 10) passed over, then 45 left: 225.
        const std::vector<V3> path = {V3(0, 0, 4.5), V3(10, 0, 4.5), V3(10, 10, 4.5), V3(20, 10, 4.5), V3(20, 10, 6.0), V3(30, 20, 6.0)};
        QVERIFY2(std::abs(pathTurnDeg(path) - 225.0) < 1e-9, qPrintable(QString::number(pathTurnDeg(path), 'g', 17)));
        QCOMPARE(pathTurnDeg({V3(0, 0, 0), V3(5, 0, 1), V3(10, 0, 2)}), 0.0);               // straight, climbing
        QVERIFY(std::abs(pathTurnDeg({V3(0, 0, 0), V3(5, 0, 0), V3(0, 0, 0)}) - 180.0) < 1e-9);  // doubling back
        QCOMPARE(pathTurnDeg({V3(0, 0, 0), V3(5, 0, 0)}), 0.0);                             // one leg: no corner
        QCOMPARE(pathTurnDeg({V3(0, 0, 0), V3(0, 0, 5), V3(0, 0, 9)}), 0.0);                // no heading at all

        // In PathCost: a term named "turn", weighted, last in the total; with weight 0 not there at all.
        auto ws = flatWorkspace({});
        FormationPath p;
        p.centroid = {V3(10, 10, 4.5), V3(40, 10, 4.5), V3(40, 40, 4.5)};  // one corner of 90 degrees
        buildFormationPath(*ws, p);
        const Fitness off = PathCost(ws).evaluate(p);
        QVERIFY(!off.terms.has(kTurnTerm));
        QCOMPARE(off.terms.size(), 4);
        ws->weights.turn = 2.0;
        const Fitness on = PathCost(ws).evaluate(p);
        QCOMPARE(on.terms.size(), 5);
        QCOMPARE(std::string(on.terms[4].name), std::string(kTurnTerm));
        QVERIFY(std::abs(on.terms.value(kTurnTerm) - 2.0 * 90.0) < 1e-9);
        QCOMPARE(on.total, off.total + on.terms.value(kTurnTerm));
        for (int i = 0; i < 4; ++i) QCOMPARE(on.terms[i].value, off.terms[i].value);
    }

    void feasibilityFirst() {
        Fitness safeLong, unsafeShort, unsafeShorter;
        safeLong.total = 500;
        unsafeShort.total = 70;
        unsafeShort.feasible = false;
        unsafeShort.violation = 2;
        unsafeShorter = unsafeShort;
        unsafeShorter.violation = 1;
        unsafeShorter.total = 90;
        QVERIFY(betterThan(safeLong, unsafeShort));
        QVERIFY(!betterThan(unsafeShort, safeLong));
        QVERIFY(betterThan(unsafeShorter, unsafeShort));  // less violation wins over a lower cost
    }

    void aBetterPathNeverReadsWorseUnderTheCostItIsRankedBy() {
        // Issue 30: whatever betterThan prefers, rankedBy moves only from collision towards cost, and under one
        // rankedBy the value never rises. Random fitnesses as the cost makes them (a collision-free path has no
        // violation; feasible is collision-free and in band), with ties on purpose.
        std::mt19937 rng(30);
        auto pick = [&](std::initializer_list<double> values) { return *(values.begin() + std::uniform_int_distribution<int>(0, int(values.size()) - 1)(rng)); };
        std::vector<Fitness> costs(400);
        for (auto& c : costs) {
            c.collisionFree = pick({0, 1}) > 0.5;
            c.violation = c.collisionFree ? 0.0 : pick({0.0, 0.5, 2.0, 7.0});
            c.bandViolationM = pick({0.0, 0.0, 3.0, 40.0});
            c.feasible = c.collisionFree && c.bandViolationM == 0.0;
            c.total = pick({70.0, 80.0, 5000.0, 200000.0});
            c.unsafePenalty = 1000.0;
        }
        int better = 0;
        for (const auto& a : costs)
            for (const auto& b : costs) {
                if (!betterThan(a, b)) continue;
                ++better;
                QVERIFY(int(a.rankedBy()) <= int(b.rankedBy()));
                if (a.rankedBy() == b.rankedBy()) QVERIFY(a.rankedValue() <= b.rankedValue());
            }
        QVERIFY(better > 10000);
        // The fitness, J plus the penalties, does not: the reason a run's best is recorded by rank.
        bool fitnessRises = false;
        for (const auto& a : costs)
            for (const auto& b : costs) fitnessRises = fitnessRises || (betterThan(a, b) && a.fitness() > b.fitness());
        QVERIFY(fitnessRises);
        Fitness grazing;  // penetrates without length inside: a collision, ranked after any collision-free path
        grazing.feasible = grazing.collisionFree = false;
        Fitness over = grazing;
        over.collisionFree = true;
        over.bandViolationM = 50.0;
        QVERIFY(betterThan(over, grazing) && !betterThan(grazing, over));
        QCOMPARE(int(grazing.rankedBy()), int(RankedBy::Collision));
        QCOMPARE(int(over.rankedBy()), int(RankedBy::BandViolation));
    }

    void theBandIsAConstraintByDefault() {
        auto ws = flatWorkspace({tree(50, 50, 1.0, 6.0, false)});
        FormationPath inBand, over, through;
        inBand.centroid = {V3(0, 0, 4.5), V3(10, 0, 4.6), V3(20, 0, 4.5)};
        over.centroid = {V3(0, 0, 4.5), V3(10, 0, 7.0), V3(20, 0, 4.5)};       // climbs 2 m over the band
        through.centroid = {V3(40, 50, 4.5), V3(50, 50, 4.6), V3(60, 50, 4.5)}; // through the tree, in band
        for (FormationPath* p : {&inBand, &over, &through}) buildFormationPath(*ws, *p);
        const Fitness a = PathCost(ws).evaluate(inBand), b = PathCost(ws).evaluate(over), c = PathCost(ws).evaluate(through);
        QVERIFY(a.feasible && a.collisionFree && a.bandViolationM == 0.0);
        QVERIFY(!b.feasible && b.collisionFree && b.bandViolationM > 0.0);
        QVERIFY(!c.feasible && !c.collisionFree);
        QVERIFY(betterThan(a, b));                 // in band beats out of band, however long
        QVERIFY(betterThan(b, c));                 // out of band beats a collision
        QVERIFY(b.fitness() > b.total + ws->weights.unsafePenalty - 1e-9);
        // The paper's soft reading: only J_alt sees the band.
        ws->weights.altitudeBandIsConstraint = false;
        const Fitness soft = PathCost(ws).evaluate(over);
        QVERIFY(soft.feasible && soft.bandViolationM == 0.0);
        QVERIFY(std::abs(soft.total - b.total) < 1e-12);
    }

    void longLegsAreSampledAsDenselyAsTheGroundNeeds() {
        // A 50 m leg at 4.5 m over flat ground with a 2 m bump, 2 m wide, between the samples 3 a leg would take.
        struct Bump final : Terrain {
            double heightM(double e, double) const override { return std::abs(e - 26.0) < 1.0 ? 2.0 : 0.0; }
            std::string describe() const override { return "bump"; }
        } bump;
        const BandM band{4, 5};
        const std::vector<std::vector<V3>> leg = {{V3(0, 0, 4.5), V3(50, 0, 4.5)}};
        QCOMPARE(AltitudeTerm(bump, band, 3).evaluate(leg).outOfBandM, 0.0);
        QVERIFY(AltitudeTerm(bump, band, 3, 1.0).evaluate(leg).outOfBandM > 0.0);
    }
};

QTEST_APPLESS_MAIN(TestCostTerms)
#include "tst_cost_terms.moc"
