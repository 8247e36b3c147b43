// Evaluations stopped once hopeless (Problem::evaluateAgainst, RunControl::stopHopelessEvaluations): a path's
// cost against a bound is either the full evaluation bit for bit or abandoned, and abandoned only where the bound
// beats the full evaluation; the four algorithms of the study, and jDE, give the same runs either way.
#include "TestMissions.h"

#include "mission/MissionJson.h"
#include "optim/Optimizer.h"
#include "base/Random.h"
#include "optim/RunTracker.h"
#include "optim/ThreadPool.h"
#include "plan/PathCodec.h"
#include "plan/StartPoints.h"
#include "study/SceneGenerator.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <cstring>

using namespace fp;

namespace {

// Bit for bit, every field (a NaN equals a NaN with the same bits).
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameFitness(const Fitness& a, const Fitness& b) {
    if (a.terms.size() != b.terms.size()) return false;
    for (int i = 0; i < a.terms.size(); ++i)
        if (std::strcmp(a.terms[i].name, b.terms[i].name) != 0 || !sameBits(a.terms[i].value, b.terms[i].value)) return false;
    return sameBits(a.total, b.total) && sameBits(a.violation, b.violation) && sameBits(a.bandViolationM, b.bandViolationM) &&
           a.feasible == b.feasible && a.collisionFree == b.collisionFree && sameBits(a.unsafePenalty, b.unsafePenalty) &&
           a.abandoned == b.abandoned;
}

// Every point a problem is asked about, in order.
class Recording final : public Problem {
public:
    explicit Recording(const Problem& inner) : inner_(inner) {}
    size_t dimension() const override { return inner_.dimension(); }
    void bounds(std::vector<double>& lo, std::vector<double>& hi) const override { inner_.bounds(lo, hi); }
    Fitness evaluate(const double* x) const override {
        points.emplace_back(x, x + dimension());
        return inner_.evaluate(x);
    }
    mutable std::vector<std::vector<double>> points;

private:
    const Problem& inner_;
};

QString describe(const Fitness& c) {
    return QString("%1, violation %2 m, out of band %3 m, J %4")
        .arg(c.feasible ? "feasible" : "infeasible").arg(c.violation, 0, 'g', 17).arg(c.bandViolationM, 0, 'g', 17).arg(c.total, 0, 'g', 17);
}

// Decision vectors of every kind a run meets: what a short GEPSO run from the route asks about (the random first
// population, colliding and out of band; feasible ones far from and near the best), half of them feasible, taken
// evenly over the run; and an eighth random anywhere in the box.
std::vector<std::vector<double>> mixedPoints(const PathProblem& problem, int count, std::uint64_t seed) {
    RouteResult route;
    const std::vector<std::vector<double>> starts = routeStartPoints(problem, 30, seed, route);
    if (starts.empty()) qFatal("no route on the test scene");
    const Recording recorded(problem);
    std::string err;
    makeOptimizer("gepso", 30, 30, "{}", &err)->run(recorded, starts, seed, RunControl{});
    // Half feasible (the swarm finds few: most of its positions collide or leave the band), evenly over the run.
    std::vector<std::vector<double>> feasible, infeasible, out;
    for (const auto& x : recorded.points) (problem.evaluate(x.data()).feasible ? feasible : infeasible).push_back(x);
    const size_t wanted = size_t(count - count / 8), some = std::min(feasible.size(), wanted / 2);
    for (size_t i = 0; i < some; ++i) out.push_back(feasible[i * feasible.size() / some]);
    for (size_t i = 0, rest = wanted - some; i < rest; ++i) out.push_back(infeasible[i * infeasible.size() / rest]);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);
    while (out.size() < size_t(count)) {
        std::vector<double> x(lo.size());
        for (size_t k = 0; k < x.size(); ++k) x[k] = rng.uniform(lo[k], hi[k]);
        out.push_back(std::move(x));
    }
    return out;
}

// Every point against every other point's cost as the bound.
void everyPairOn(const Mission& m, int count, std::uint64_t seed) {
    const auto ws = workspaceOf(m);
    const PathProblem problem(ws, m.waypoints);
    QVERIFY(problem.cost().stopsEarly());
    const std::vector<std::vector<double>> points = mixedPoints(problem, count, seed);
    std::vector<Fitness> full;
    for (const auto& x : points) full.push_back(problem.evaluate(x.data()));
    int feasible = 0;
    for (const auto& c : full) feasible += c.feasible;
    // Bounds of both kinds, and paths that beat bounds of both kinds: else the test could pass by abandoning all.
    QVERIFY2(feasible >= count / 5 && feasible <= count - count / 5, qPrintable(QString::number(feasible)));
    int abandonedFeasible = 0, abandonedInfeasible = 0, beatFeasible = 0, beatInfeasible = 0;
    for (size_t i = 0; i < points.size(); ++i)
        for (size_t j = 0; j < points.size(); ++j) {
            const Fitness& bound = full[j];
            const Fitness r = problem.evaluateAgainst(points[i].data(), bound);
            const bool wins = betterThan(full[i], bound);
            if (r.abandoned) {
                QVERIFY2(betterThan(bound, full[i]), qPrintable(QString("path %1 abandoned against path %2's cost, which does not beat it: %3 vs %4")
                                                               .arg(i).arg(j).arg(describe(full[i]), describe(bound))));
                (bound.feasible ? abandonedFeasible : abandonedInfeasible) += 1;
                continue;
            }
            QVERIFY2(sameFitness(r, full[i]), qPrintable(QString("path %1 against %2: %3 vs %4").arg(i).arg(j)
                                                                  .arg(r.total, 0, 'g', 17).arg(full[i].total, 0, 'g', 17)));
            if (wins) (bound.feasible ? beatFeasible : beatInfeasible) += 1;
        }
    QVERIFY2(abandonedFeasible > 0 && abandonedInfeasible > 0 && beatFeasible > 0 && beatInfeasible > 0,
             qPrintable(QString("abandoned %1 / %2, beaten %3 / %4 (feasible / infeasible bounds)")
                            .arg(abandonedFeasible).arg(abandonedInfeasible).arg(beatFeasible).arg(beatInfeasible)));
}

// A problem that counts what evaluateAgainst abandons.
class Counting final : public Problem {
public:
    explicit Counting(const Problem& inner) : inner_(inner) {}
    size_t dimension() const override { return inner_.dimension(); }
    void bounds(std::vector<double>& lo, std::vector<double>& hi) const override { inner_.bounds(lo, hi); }
    Fitness evaluate(const double* x) const override { return inner_.evaluate(x); }
    Fitness evaluateAgainst(const double* x, const Fitness& bound) const override {
        const Fitness c = inner_.evaluateAgainst(x, bound);
        ++against;
        if (c.abandoned) ++abandoned;
        return c;
    }
    mutable std::atomic<long> against{0}, abandoned{0};

private:
    const Problem& inner_;
};

} // namespace

class TestStopEarly : public QObject {
    Q_OBJECT
private slots:
    void everyPairOnTheSample() { everyPairOn(sampleMission(), 60, 1); }
    void everyPairOnAnOrchardBlock() { everyPairOn(makeOrchardBlockMission(2000, 3), 40, 3); }
    // With the optional turn term weighted (the last of the sum), stopping early still loses nothing.
    void everyPairOnTheSampleWithTurnWeighted() {
        Mission m = sampleMission();
        m.weights.turn = 0.5;
        everyPairOn(m, 60, 2);
    }
    void everyPairOnTheAnalyticOrchard() {
        REQUIRE_SHARED();
        const MissionLoad l = loadMissionFile(sharedPath("scenes/orchard.json").toStdString());
        QVERIFY2(l.ok, l.errorString().c_str());
        everyPairOn(l.mission, 40, 3);
    }

    // A weight below zero (the validator refuses it; a workspace built in code may hold it) would let a later
    // term lower the total: then nothing stops early.
    void aNegativeWeightNeverStops() {
        Workspace ws = *workspaceOf(sampleMission());
        ws.weights.mission = -1.0;
        const PathProblem problem(std::make_shared<const Workspace>(ws), sampleMission().waypoints);
        QVERIFY(!problem.cost().stopsEarly());
        for (const auto& x : mixedPoints(problem, 8, 4)) {
            Fitness bound;  // feasible, total 0: every path is hopeless against it
            QVERIFY(!problem.evaluateAgainst(x.data(), bound).abandoned);
        }
        // And an abandoned bound (no cost known) is never taken for one.
        const PathProblem fine(workspaceOf(sampleMission()), sampleMission().waypoints);
        const Fitness unknown = abandonedCost();
        for (const auto& x : mixedPoints(fine, 8, 5)) QVERIFY(sameFitness(fine.evaluateAgainst(x.data(), unknown), fine.evaluate(x.data())));
    }

    void abandonedNeverWins() {
        const Fitness hopeless = abandonedCost();
        Fitness worst;
        worst.feasible = false;
        worst.violation = 1e300;
        worst.total = 1e300;
        QVERIFY(!betterThan(hopeless, worst));
        QVERIFY(betterThan(worst, hopeless));  // what jDE asks of its target against an abandoned trial
        QVERIFY(std::isnan(hopeless.fitness()));
        // Nothing in it reads as a result to a caller that looks past the flag.
        QVERIFY(!hopeless.feasible && !hopeless.collisionFree && std::isnan(hopeless.total) && std::isnan(hopeless.violation));
        QVERIFY(std::isnan(meanFitness({worst, hopeless})));
    }

    // The study's four algorithms and jDE from the study's start points: the same bests, positions and evaluation
    // counts with and without stopping early (and on one thread or two), while a good part of the evaluations
    // stopped.
    void sameRunsEitherWay_data() {
        QTest::addColumn<QString>("algorithm");
        for (const char* a : {"gepso", "pso", "theta-pso", "tlbo", "jde"}) QTest::newRow(a) << QString(a);
    }
    void sameRunsEitherWay() {
        QFETCH(QString, algorithm);
        const Mission m = sampleMission();
        const PathProblem problem(workspaceOf(m), m.waypoints);
        RouteResult route;
        const auto starts = routeStartPoints(problem, 40, 11, route);
        QVERIFY(!starts.empty());
        std::string err;
        const auto optimizer = makeOptimizer(algorithm.toStdString(), 40, 40, "{}", &err);
        QVERIFY2(optimizer, err.c_str());
        const Counting counted(problem);
        // The early run on two threads: the per-thread scratch of evaluateAgainst must not mix points.
        ThreadPool pool(2);
        RunControl plain, early;
        early.stopHopelessEvaluations = true;
        early.pool = &pool;
        const OptimizerResult a = optimizer->run(problem, starts, 11, plain);
        const OptimizerResult b = optimizer->run(counted, starts, 11, early);
        QCOMPARE(b.evaluations, a.evaluations);
        QCOMPARE(b.history.size(), a.history.size());
        for (size_t t = 0; t < a.history.size(); ++t) {
            QVERIFY2(sameFitness(b.history[t].best, a.history[t].best), qPrintable(QString("iteration %1").arg(t)));
            QVERIFY(std::isfinite(a.history[t].meanFitness));
        }
        QVERIFY(sameFitness(b.best, a.best));
        QVERIFY(b.bestX == a.bestX);
        QVERIFY(a.best.feasible);
        // Every evaluation after the first population went through evaluateAgainst; a fair share stopped early,
        // and the iterations' mean may be unknown then (NaN), as RunControl says.
        QCOMPARE(counted.against.load(), a.evaluations - 40);
        QVERIFY2(counted.abandoned > counted.against / 4 && counted.abandoned < counted.against,
                 qPrintable(QString("%1 of %2").arg(counted.abandoned.load()).arg(counted.against.load())));
        // The PSO family's mean is over where the particles are now, TLBO's and jDE's over what they kept.
        QCOMPARE(bool(std::isnan(b.history.back().meanFitness)), algorithm != "tlbo" && algorithm != "jde");
    }
};

QTEST_GUILESS_MAIN(TestStopEarly)
#include "tst_stop_early.moc"
