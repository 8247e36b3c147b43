// The fast cost path (index walk with stamps or a vectorised sweep for safety; density-sized cells and a tight ring
// bound for the nearest inspection target) against the scalar reference (PathCost::evaluateReference): the same
// cost to 1e-9 on random and on converged paths, on the sample, a farm, an orchard block and a sparse farm; the altitude
// samples two or four at a time on the sample's DEM grid, and four at a time on the farms' and the block's analytic
// ground, against one at a time, bit for bit; the AVX2 kernels against the SSE2
// ones bit for bit; each way the safety term finds a leg's obstacles (fine index, sweep, coarse index) against the
// reference bit for bit.
#include "TestMissions.h"

#include "cost/InspectionTerm.h"
#include "cost/SafetyTerm.h"
#include "cost/VectorWidth.h"
#include "mission/MissionJson.h"
#include "base/Random.h"
#include "plan/PathCodec.h"
#include "geometry/NearestSurfaceGrid.h"
#include "study/SceneGenerator.h"

#include <QtTest>

using namespace fp;

namespace {

// Each way's safety sums on one path against the reference's, bit for bit; counts the paths that meet an obstacle.
void sameSafetyEveryWay(const SafetyTerm& reference, std::initializer_list<const SafetyTerm*> ways, const FormationPath& path,
                        const QString& where, int& meeting) {
    std::vector<int> scratch;
    const SafetyResult exact = reference.evaluateReference(path.drones, scratch);
    for (const SafetyTerm* way : ways) {
        const SafetyResult r = way->evaluate(path.drones, scratch);
        QVERIFY2(r.cost == exact.cost, qPrintable(QString("%1: %2 vs %3").arg(where).arg(r.cost, 0, 'g', 17).arg(exact.cost, 0, 'g', 17)));
        QVERIFY(r.violationM == exact.violationM);
        QCOMPARE(r.penetrates, exact.penetrates);
    }
    meeting += exact.cost > 0;
}

void compareOn(const Mission& m, int paths, std::uint64_t seed) {
    const auto ws = workspaceOf(m);
    const PathProblem problem(ws, m.waypoints);
    // Each way of finding a leg's obstacles, forced on every leg, against the scalar reference.
    const SafetyTerm reference(*ws);
    const InspectionTerm inspection(*ws);
    const SafetyTerm fineOnly(*ws, SafetySearch::FineIndex), sweepOnly(*ws, SafetySearch::Sweep),
        coarseOnly(*ws, SafetySearch::CoarseIndex);
    std::vector<int> scratch;
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);
    int withCollisions = 0, withInspection = 0, withAltitude = 0;
    for (int i = 0; i < paths; ++i) {
        std::vector<double> x(problem.dimension());
        for (size_t k = 0; k < x.size(); ++k) {
            // Half the paths anywhere in the box, half short hops about a random point (legs of a few metres, the
            // converged case where the index walk is used instead of the sweep).
            const double u = rng.uniform(lo[k], hi[k]);
            x[k] = k >= size_t(2 * m.waypoints) ? rng.uniform(2.0, 7.0) : u;
        }
        if (i % 2) {
            const size_t n = size_t(m.waypoints);
            for (size_t j = 1; j < n; ++j) {
                x[j] = std::clamp(x[0] + rng.uniform(-6, 6), lo[j], hi[j]);
                x[n + j] = std::clamp(x[n] + rng.uniform(-6, 6), lo[n + j], hi[n + j]);
            }
        }
        FormationPath path;
        problem.decode(x.data(), path);
        const Fitness fast = problem.cost().evaluate(path), ref = problem.cost().evaluateReference(path);
        // Four lanes (AVX2, where the CPU has it) and two (SSE2) give the same sums bit for bit.
        allowCostAvx2(false);
        const Fitness narrow = problem.cost().evaluate(path);
        allowCostAvx2(true);
        QVERIFY(narrow.total == fast.total);
        QVERIFY(narrow.terms.value(kSafeTerm) == fast.terms.value(kSafeTerm));
        QVERIFY(narrow.terms.value(kAltTerm) == fast.terms.value(kAltTerm));
        QVERIFY(narrow.violation == fast.violation);
        QVERIFY(narrow.bandViolationM == fast.bandViolationM);
        QVERIFY2(std::abs(fast.terms.value(kSafeTerm) - ref.terms.value(kSafeTerm)) <= 1e-9 * std::max(1.0, std::abs(ref.terms.value(kSafeTerm))), qPrintable(QString("%1 vs %2").arg(fast.terms.value(kSafeTerm)).arg(ref.terms.value(kSafeTerm))));
        QVERIFY(std::abs(fast.terms.value(kMissionTerm) - ref.terms.value(kMissionTerm)) <= 1e-9 * std::max(1.0, std::abs(ref.terms.value(kMissionTerm))));
        // The nearest targets from the grid, the reference's deviations in its order (those certainly in the band
        // as the +0 they add): its sum bit for bit.
        const double insp = inspection.evaluate(path.drones), inspRef = inspection.evaluateReference(path.drones);
        QVERIFY2(insp == inspRef, qPrintable(QString("path %1: %2 vs %3").arg(i).arg(insp, 0, 'g', 17).arg(inspRef, 0, 'g', 17)));
        QVERIFY(std::abs(fast.terms.value(kAltTerm) - ref.terms.value(kAltTerm)) <= 1e-9 * std::max(1.0, std::abs(ref.terms.value(kAltTerm))));
        // The altitude samples (on a DEM grid; on the analytic slope+hill, with or without its hill) add the
        // reference's terms in its order: its sums bit for bit.
        const AltitudeResult alt = problem.cost().altitude().evaluate(path.drones),
                             altRef = problem.cost().altitude().evaluateReference(path.drones);
        QVERIFY2(alt.cost == altRef.cost, qPrintable(QString("path %1: %2 vs %3").arg(i).arg(alt.cost, 0, 'g', 17).arg(altRef.cost, 0, 'g', 17)));
        QVERIFY(alt.outOfBandM == altRef.outOfBandM);
        QVERIFY(alt.groundDepthM == altRef.groundDepthM);
        QCOMPARE(alt.touchesGround, altRef.touchesGround);
        QVERIFY(std::abs(fast.bandViolationM - ref.bandViolationM) <= 1e-9 * std::max(1.0, std::abs(ref.bandViolationM)));
        QVERIFY(std::abs(fast.total - ref.total) <= 1e-9 * std::max(1.0, std::abs(ref.total)));
        QVERIFY(std::abs(fast.violation - ref.violation) <= 1e-9 * std::max(1.0, std::abs(ref.violation)));
        QCOMPARE(fast.feasible, ref.feasible);
        QCOMPARE(fast.collisionFree, ref.collisionFree);
        // Every way finds a superset of the obstacles that count, in ascending id, and skips the rest: the
        // reference's sums bit for bit, not only to 1e-9.
        const SafetyResult exact = reference.evaluateReference(path.drones, scratch);
        for (const SafetyTerm* way : {&reference, &fineOnly, &sweepOnly, &coarseOnly}) {
            const SafetyResult r = way->evaluate(path.drones, scratch);
            QVERIFY2(r.cost == exact.cost, qPrintable(QString("path %1: %2 vs %3").arg(i).arg(r.cost, 0, 'g', 17).arg(exact.cost, 0, 'g', 17)));
            QVERIFY(r.violationM == exact.violationM);
            QCOMPARE(r.penetrates, exact.penetrates);
        }
        withCollisions += ref.terms.value(kSafeTerm) > 0;
        withInspection += ref.terms.value(kMissionTerm) > 0;
        withAltitude += ref.terms.value(kAltTerm) > 0;
    }
    // The comparison means something only where both terms are at work.
    QVERIFY2(withCollisions > paths / 4, qPrintable(QString::number(withCollisions)));
    if (m.obstacles.size() > 0) QVERIFY(withInspection > 0);
    QVERIFY(withAltitude > 0);
}

// The lowest id among the circles whose edge is nearest (the reference's plain loop).
int nearestByLoop(const std::vector<ObstacleIndex::Circle>& circles, const Eigen::Vector2d& p) {
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < circles.size(); ++k) {
        const double d = (p - circles[k].center).norm() - circles[k].radiusM;
        if (d < bestD) { bestD = d; best = int(k); }
    }
    return best;
}

} // namespace

class TestCostFast : public QObject {
    Q_OBJECT
private slots:
    void sameCostOnTheSample() { compareOn(sampleMission(), 400, 1); }
    void sameCostOnAFarm() { compareOn(makeFarmMission(), 200, 2); }
    void sameCostOnAnOrchardBlock() { compareOn(makeOrchardBlockMission(2000, 3), 100, 3); }
    // The per-cell lists against the plain loop: random circles, and a regular lattice of equal circles where
    // points on cell edges and halfway between centres tie (the lowest id must win, as in the loop).
    void nearestGridMatchesTheLoop() {
        Random rng(7);
        for (int layout = 0; layout < 2; ++layout) {
            std::vector<ObstacleIndex::Circle> circles;
            if (layout == 0)
                for (int k = 0; k < 300; ++k) circles.push_back({{rng.uniform(0, 200), rng.uniform(0, 120)}, rng.uniform(0.2, 3.0)});
            else
                for (int y = 0; y < 12; ++y)
                    for (int x = 0; x < 20; ++x) circles.push_back({{5.0 + 10.0 * x, 5.0 + 10.0 * y}, 1.0});
            const NearestSurfaceGrid grid(circles, {0, 0}, {200, 120}, layout == 0 ? 3.7 : 5.0);
            QVERIFY(grid.cellCount() > 0);
            int inside = 0;
            for (int i = 0; i < 20000; ++i) {
                Eigen::Vector2d p(rng.uniform(-10, 210), rng.uniform(-10, 130));
                if (layout == 1 && i % 2) p = {2.5 * std::round(p.x() / 2.5), 2.5 * std::round(p.y() / 2.5)};  // ties
                const int id = grid.nearest(p);
                if (id < 0) {
                    QVERIFY(p.x() < 0 || p.y() < 0 || p.x() >= 200 || p.y() >= 120);
                    continue;
                }
                ++inside;
                QCOMPARE(id, nearestByLoop(circles, p));
            }
            QVERIFY(inside > 10000);
            // A few candidates a cell, not all of them.
            QVERIFY2(double(grid.storedIds()) / double(grid.cellCount()) < 12.0, qPrintable(QString::number(double(grid.storedIds()) / double(grid.cellCount()))));
        }
    }
    // Legs the random paths seldom give: stacked waypoints (no length), and lengths a hair under, at and over a
    // whole number of sample spacings (where the sample count steps: it comes from a four-legs-at-a-time pass),
    // for one to nine samples and a long leg, on the sample's DEM and on a farm's analytic ground: the reference's
    // sums bit for bit, and the sums move (so the legs were sampled at all).
    void altitudeOnOddLegs() {
        for (const Mission& m : {sampleMission(), makeFarmMission()}) {
            const auto ws = workspaceOf(m);
            const PathProblem problem(ws, m.waypoints);
            const double spacingM = altitudeSampleSpacingM(*ws);
            QVERIFY(spacingM > 0);
            const Eigen::Vector2d from = 0.5 * (ws->boxMinM + ws->boxMaxM);
            std::vector<std::vector<Eigen::Vector3d>> paths(3);
            Random rng(11);
            int legs = 0;
            for (auto& p : paths) {
                Eigen::Vector3d at(from.x(), from.y(), 4.5);
                p.push_back(at);
                p.push_back(at);  // a leg of no length
                for (int count = 1; count <= 10; ++count)
                    for (const double scale : {1.0 - 1e-15, 1.0, 1.0 + 1e-15}) {
                        const double lengthM = count == 10 ? 40.0 * spacingM : count * spacingM * scale;
                        const double headingRad = rng.uniform(0.0, 2.0 * M_PI);
                        at += Eigen::Vector3d(lengthM * std::sin(headingRad), lengthM * std::cos(headingRad), rng.uniform(-3.0, 3.0));
                        // Back towards the middle when a leg would leave the box.
                        if (!(at.head<2>().array() > ws->boxMinM.array()).all() || !(at.head<2>().array() < ws->boxMaxM.array()).all())
                            at.head<2>() = from + 0.1 * (at.head<2>() - from);
                        p.push_back(at);
                    }
                legs += int(p.size()) - 1;
            }
            QVERIFY(legs % 4 != 0);  // a last group of legs with lanes past the end
            const AltitudeResult fast = problem.cost().altitude().evaluate(paths), ref = problem.cost().altitude().evaluateReference(paths);
            QVERIFY2(fast.cost == ref.cost, qPrintable(QString("%1 vs %2").arg(fast.cost, 0, 'g', 17).arg(ref.cost, 0, 'g', 17)));
            QVERIFY(fast.outOfBandM == ref.outOfBandM);
            QVERIFY(fast.groundDepthM == ref.groundDepthM);
            QCOMPARE(fast.touchesGround, ref.touchesGround);
            QVERIFY(ref.cost > 0 && ref.outOfBandM > 0);
        }
    }
    // Waypoints above and beside a crown at slant distances on, a hair inside and a hair outside the inspection
    // band's edges, and well inside (where the term skips hypot): each one's deviation is the reference's bit for
    // bit, and those well inside add nothing.
    void inspectionAtTheBandEdges() {
        Mission m = sampleMission();
        const auto ws = workspaceOf(m);
        const InspectionTerm term(*ws);
        QVERIFY(term.hasTargets());
        const BandM band = ws->inspectionBandM;
        QVERIFY(band.minM > 0 && band.maxM > band.minM);
        Random rng(5);
        int inside = 0, outside = 0;
        for (size_t k = 0; k < ws->obstacles.size(); ++k) {
            const Obstacle& t = ws->obstacles[k];
            if (!t.inspect) continue;
            for (const double slantM : {band.minM, band.maxM, 0.5 * (band.minM + band.maxM)})
                for (const double scale : {1.0 - 4e-16, 1.0 - 2e-16, 1.0, 1.0 + 2e-16, 1.0 + 4e-16, 1.0 - 1e-13, 1.0 + 1e-13}) {
                    // Up from the crown's edge at an angle, a slant of slantM * scale, the waypoint nearest this
                    // target (outside the others' reach: skip it otherwise).
                    const double angleRad = rng.uniform(0.1, 1.4), headingRad = rng.uniform(0.0, 2.0 * M_PI);
                    const double r = slantM * scale;
                    const Eigen::Vector2d out(std::sin(headingRad), std::cos(headingRad));
                    const Eigen::Vector3d p((t.centerM + out * (t.radiusM + r * std::cos(angleRad))).x(),
                                            (t.centerM + out * (t.radiusM + r * std::cos(angleRad))).y(), t.topM + r * std::sin(angleRad));
                    const std::vector<std::vector<Eigen::Vector3d>> paths{{p - Eigen::Vector3d(1, 0, 0), p, p + Eigen::Vector3d(1, 0, 0)}};
                    const double fast = term.evaluate(paths), ref = term.evaluateReference(paths);
                    QVERIFY2(fast == ref, qPrintable(QString("target %1, slant %2: %3 vs %4").arg(k).arg(r, 0, 'g', 17).arg(fast, 0, 'g', 17).arg(ref, 0, 'g', 17)));
                    (ref == 0.0 ? inside : outside) += 1;
                }
        }
        QVERIFY2(inside > 30 && outside > 30, qPrintable(QString("%1 inside, %2 outside").arg(inside).arg(outside)));
    }
    // The sweep's east slice on layouts the scenes do not have: every obstacle at one east (one bucket), a single
    // obstacle, and two columns at the box's west and east (the buckets between them empty, a leg near one column
    // sweeping half): each way's sums are the reference's bit for bit on random and on short-hop paths, and some
    // legs meet obstacles.
    void sweepSliceOnOddLayouts() {
        const Mission m = sampleMission();
        const auto ws = workspaceOf(m);
        const PathProblem problem(ws, m.waypoints);
        std::vector<double> lo, hi;
        problem.bounds(lo, hi);
        const Eigen::Vector2d mid = 0.5 * (ws->boxMinM + ws->boxMaxM);
        for (int layout = 0; layout < 3; ++layout) {
            Workspace odd = *ws;
            if (layout == 1) odd.obstacles.resize(1);
            for (size_t k = 0; k < odd.obstacles.size(); ++k) odd.obstacles[k].centerM = {mid.x(), ws->boxMinM.y() + 2.0 + 1.5 * double(k)};
            if (layout == 1) odd.obstacles[0].centerM = mid;
            if (layout == 2)  // every other one in a second column at the far east: buckets between them empty
                for (size_t k = 1; k < odd.obstacles.size(); k += 2) odd.obstacles[k].centerM.x() = ws->boxMaxM.x() - 3.0;
            const SafetyTerm cheapest(odd), sweepOnly(odd, SafetySearch::Sweep), coarseOnly(odd, SafetySearch::CoarseIndex);
            Random rng(21 + std::uint64_t(layout));
            int meeting = 0;
            for (int i = 0; i < 200; ++i) {
                std::vector<double> x(problem.dimension());
                for (size_t k = 0; k < x.size(); ++k) x[k] = rng.uniform(lo[k], hi[k]);
                if (i % 2) {
                    const size_t n = size_t(m.waypoints);
                    for (size_t j = 1; j < n; ++j) {
                        x[j] = std::clamp((layout == 2 && i % 4 == 1 ? ws->boxMaxM.x() - 3.0 : mid.x()) + rng.uniform(-6, 6), lo[j], hi[j]);
                        x[n + j] = std::clamp(x[n] + rng.uniform(-6, 6), lo[n + j], hi[n + j]);
                    }
                }
                FormationPath path;
                problem.decode(x.data(), path);
                sameSafetyEveryWay(cheapest, {&cheapest, &sweepOnly, &coarseOnly}, path, QString("layout %1, path %2").arg(layout).arg(i), meeting);
                if (QTest::currentTestFailed()) return;
            }
            QVERIFY2(meeting > 20, qPrintable(QString("layout %1: %2 paths meet an obstacle").arg(layout).arg(meeting)));
        }
    }
    // The sweep tests the smaller of two slices, of the obstacles sorted by east or by north (the north one only
    // where it saves more than 64). The farm's 600 trees in one north-south column and in one east-west row: the
    // east (north) slice of a leg near the column (row) holds every tree, the other a few; random and short-hop
    // paths, each way against the reference bit for bit, many meeting trees.
    void sweepTakesTheSmallerSlice() {
        const Mission m = makeFarmMission();
        const auto ws = workspaceOf(m);
        const PathProblem problem(ws, m.waypoints);
        std::vector<double> lo, hi;
        problem.bounds(lo, hi);
        const Eigen::Vector2d mid = 0.5 * (ws->boxMinM + ws->boxMaxM), size = ws->boxMaxM - ws->boxMinM;
        for (int layout = 0; layout < 2; ++layout) {
            Workspace line = *ws;
            const double stepM = (layout == 0 ? size.y() : size.x()) / double(line.obstacles.size() + 1);
            for (size_t k = 0; k < line.obstacles.size(); ++k)
                line.obstacles[k].centerM = layout == 0 ? Eigen::Vector2d(mid.x(), ws->boxMinM.y() + stepM * double(k + 1))
                                                        : Eigen::Vector2d(ws->boxMinM.x() + stepM * double(k + 1), mid.y());
            const SafetyTerm cheapest(line), sweepOnly(line, SafetySearch::Sweep);
            Random rng(31 + std::uint64_t(layout));
            int meeting = 0;
            for (int i = 0; i < 200; ++i) {
                std::vector<double> x(problem.dimension());
                for (size_t k = 0; k < x.size(); ++k) x[k] = rng.uniform(lo[k], hi[k]);
                if (i % 2) {  // short hops across the line
                    const size_t n = size_t(m.waypoints);
                    const double e0 = layout == 0 ? mid.x() : x[0], n0 = layout == 1 ? mid.y() : x[n];
                    for (size_t j = 0; j < n; ++j) {
                        x[j] = std::clamp(e0 + rng.uniform(-8, 8), lo[j], hi[j]);
                        x[n + j] = std::clamp(n0 + rng.uniform(-8, 8), lo[n + j], hi[n + j]);
                    }
                }
                FormationPath path;
                problem.decode(x.data(), path);
                sameSafetyEveryWay(cheapest, {&cheapest, &sweepOnly}, path, QString("layout %1, path %2").arg(layout).arg(i), meeting);
                if (QTest::currentTestFailed()) return;
            }
            QVERIFY2(meeting > 60, qPrintable(QString("layout %1: %2 paths meet a tree").arg(layout).arg(meeting)));
        }
    }
    // The four-lane kernel takes the pairs of many legs at once (one stream to the end of the path without a stop,
    // leg by leg with one); a leg of no length goes to the scalar loop between them (which adds nothing for it).
    // Paths with stacked waypoints among their legs, drones flying different numbers of legs (each then finds its
    // own candidates), both modes: the reference's sums bit for bit, with and without AVX2.
    void pairStreamAroundZeroLengthLegs() {
        const Mission m = sampleMission();
        const auto ws = workspaceOf(m);
        const SafetyTerm term(*ws), sweepOnly(*ws, SafetySearch::Sweep), fineOnly(*ws, SafetySearch::FineIndex);
        Random rng(31);
        std::vector<int> scratch;
        int stacked = 0, meeting = 0;
        for (int i = 0; i < 300; ++i) {
            std::vector<std::vector<Eigen::Vector3d>> drones(ws->drones.size());
            const size_t points = 4 + size_t(i % 9);
            for (size_t d = 0; d < drones.size(); ++d) {
                const size_t count = i % 3 == 0 ? points + d : points;  // a third of the paths: unequal lengths
                for (size_t j = 0; j < count; ++j) {
                    if (j > 0 && rng.uniform(0, 1) < 0.3) {
                        drones[d].push_back(drones[d].back());  // stacked: a leg of no length
                        ++stacked;
                        continue;
                    }
                    drones[d].push_back({rng.uniform(ws->boxMinM.x(), ws->boxMaxM.x()), rng.uniform(ws->boxMinM.y(), ws->boxMaxM.y()),
                                         rng.uniform(-1.0, 12.0)});
                }
            }
            const SafetyResult exact = term.evaluateReference(drones, scratch);
            for (const bool avx2 : {true, false}) {
                allowCostAvx2(avx2);
                for (const SafetyTerm* way : {&term, &sweepOnly, &fineOnly})
                    for (const double limit : {HUGE_VAL, 1e300}) {  // no stop: one stream; a stop never met: leg by leg
                        SafetyStop stop;
                        stop.overViolationM = limit;
                        const SafetyResult r = way->evaluate(drones, scratch, stop);
                        QVERIFY2(r.cost == exact.cost, qPrintable(QString("path %1: %2 vs %3").arg(i).arg(r.cost, 0, 'g', 17).arg(exact.cost, 0, 'g', 17)));
                        QVERIFY(r.violationM == exact.violationM);
                        QCOMPARE(r.penetrates, exact.penetrates);
                        QVERIFY(!r.stoppedEarly);
                    }
            }
            allowCostAvx2(true);
            meeting += exact.penetrates;
        }
        QVERIFY2(stacked > 300 && meeting > 100, qPrintable(QString("%1 stacked, %2 meeting").arg(stacked).arg(meeting)));
    }
    void sameCostOnASparseFarm() {
        Mission m = makeFarmMission(10, 4);
        compareOn(m, 200, 4);
    }
};

QTEST_GUILESS_MAIN(TestCostFast)
#include "tst_cost_fast.moc"
