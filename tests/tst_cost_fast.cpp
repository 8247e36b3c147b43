// The fast cost path (index walk with stamps or a vectorised sweep for safety; density-sized cells and a tight ring
// bound for the nearest inspection target) against the scalar reference (PathCost::evaluateReference): the same
// cost to 1e-9 on random and on converged paths, on the sample, a farm, an orchard block and a sparse farm.
#include "TestPaths.h"

#include "mission/MissionJson.h"
#include "optim/Random.h"
#include "plan/PathCodec.h"
#include "study/SceneGenerator.h"

#include <QtTest>

using namespace fp;

namespace {

void compareOn(const Mission& m, int paths, std::uint64_t seed) {
    Diagnostics d;
    const auto ws = buildWorkspace(m, d);
    QVERIFY2(ws, d.toString().c_str());
    const PathProblem problem(ws, m.waypoints);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);
    int withCollisions = 0, withInspection = 0;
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
        const CostBreakdown fast = problem.cost().evaluate(path), ref = problem.cost().evaluateReference(path);
        QVERIFY2(std::abs(fast.safe - ref.safe) <= 1e-9 * std::max(1.0, std::abs(ref.safe)), qPrintable(QString("%1 vs %2").arg(fast.safe).arg(ref.safe)));
        QVERIFY(std::abs(fast.mission - ref.mission) <= 1e-9 * std::max(1.0, std::abs(ref.mission)));
        QVERIFY(std::abs(fast.total - ref.total) <= 1e-9 * std::max(1.0, std::abs(ref.total)));
        QVERIFY(std::abs(fast.violation - ref.violation) <= 1e-9 * std::max(1.0, std::abs(ref.violation)));
        QCOMPARE(fast.feasible, ref.feasible);
        QCOMPARE(fast.collisionFree, ref.collisionFree);
        withCollisions += ref.safe > 0;
        withInspection += ref.mission > 0;
    }
    // The comparison means something only where both terms are at work.
    QVERIFY2(withCollisions > paths / 4, qPrintable(QString::number(withCollisions)));
    if (m.obstacles.size() > 0) QVERIFY(withInspection > 0);
}

Mission sample() {
    const MissionLoad l = loadMissionFile(sourcePath("maps/orchard.mission.json").toStdString());
    if (!l.ok) qFatal("%s", l.errorString().c_str());
    return l.mission;
}

} // namespace

class TestCostFast : public QObject {
    Q_OBJECT
private slots:
    void sameCostOnTheSample() { compareOn(sample(), 400, 1); }
    void sameCostOnAFarm() { compareOn(makeFarmMission(), 200, 2); }
    void sameCostOnAnOrchardBlock() { compareOn(makeOrchardBlockMission(2000, 3), 100, 3); }
    void sameCostOnASparseFarm() {
        Mission m = makeFarmMission(10, 4);
        compareOn(m, 200, 4);
    }
};

QTEST_GUILESS_MAIN(TestCostFast)
#include "tst_cost_fast.moc"
