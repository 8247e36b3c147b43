// Every optimiser behind the one interface: sanity on standard functions, reproducibility, threads, cancel,
// budgets and parameter validation.
#include "BenchmarkFunctions.h"

#include "optim/Optimizer.h"
#include "base/Random.h"
#include "optim/ThreadPool.h"

#include <QtTest>

using namespace fp;

namespace {
// Budgets (population x iterations) per function, and the mean best of seeds 1-3 each algorithm must beat.
// A broken update rule does about as well as random search, so every limit is also checked to be one that
// random search with the same evaluations and seeds misses by a quarter or more (kRandomSearchMargin; it reaches
// about sphere-10 15, sphere-30 109, Rosenbrock-10 159, Rosenbrock-30 3135, Rastrigin-10 67, Rastrigin-30 342).
struct Case { BenchmarkFunction::Kind kind; size_t dim; int population, iterations; const char* name; };
const Case kCases[] = {{BenchmarkFunction::Sphere, 10, 40, 200, "sphere10"},       {BenchmarkFunction::Sphere, 30, 100, 300, "sphere30"},
                       {BenchmarkFunction::Rosenbrock, 10, 50, 400, "rosenbrock10"}, {BenchmarkFunction::Rosenbrock, 30, 100, 300, "rosenbrock30"},
                       {BenchmarkFunction::Rastrigin, 10, 50, 300, "rastrigin10"},   {BenchmarkFunction::Rastrigin, 30, 100, 300, "rastrigin30"}};
struct Limits { const char* algorithm; double limit[6]; };
// About three to five times what each reaches (docs/results.md lists the measured values); gepso-paper's
// Rastrigin limits closer (1.25 and 1.1 times), as it is only 1.9 and 1.5 times better than random search there.
const Limits kLimits[] = {
    {"gepso", {1e-2, 5e-2, 30, 100, 25, 70}},
    {"gepso-paper", {6, 50, 100, 1000, 45, 250}},
    {"pso", {1e-6, 1e-4, 15, 100, 20, 90}},
    {"pso-ldw", {1e-6, 1e-3, 15, 100, 20, 110}},
    {"theta-pso", {1e-6, 1e-3, 15, 200, 20, 110}},
    {"tlbo", {1e-10, 1e-10, 5, 80, 10, 40}},
    {"cmaes", {1e-8, 1e-8, 5, 80, 40, 200}},
    {"jde", {1e-5, 1e-2, 15, 100, 5, 100}},
};

// A limit at most this fraction of random search's mean best with the same evaluations and seeds.
constexpr double kRandomSearchMargin = 0.75;

// Random search, the yardstick of a broken update rule: the best of `evaluations` uniform points in the bounds.
double randomSearchBest(const Problem& f, long evaluations, std::uint64_t seed) {
    std::vector<double> lo, hi, x(f.dimension());
    f.bounds(lo, hi);
    Random rng(seed);
    double best = HUGE_VAL;
    for (long e = 0; e < evaluations; ++e) {
        for (size_t i = 0; i < x.size(); ++i) x[i] = rng.uniform(lo[i], hi[i]);
        best = std::min(best, f.evaluate(x.data()).total);
    }
    return best;
}

std::unique_ptr<Optimizer> make(const std::string& name, int population, int iterations) {
    std::string err;
    auto o = makeOptimizer(name, population, iterations, "{}", &err);
    if (!o) qFatal("%s", err.c_str());
    return o;
}
} // namespace

class TestOptimizers : public QObject {
    Q_OBJECT
private slots:
    void standardFunctions_data() {
        QTest::addColumn<QString>("algorithm");
        QTest::addColumn<int>("caseIndex");
        QTest::addColumn<double>("limit");
        for (const auto& l : kLimits)
            for (int c = 0; c < 6; ++c)
                QTest::newRow(qPrintable(QString("%1 %2").arg(l.algorithm, kCases[c].name))) << QString(l.algorithm) << c << l.limit[c];
    }

    void standardFunctions() {
        QFETCH(QString, algorithm);
        QFETCH(int, caseIndex);
        QFETCH(double, limit);
        const Case& c = kCases[caseIndex];
        const BenchmarkFunction f(c.kind, c.dim);
        double mean = 0, randomMean = 0;
        for (int seed = 1; seed <= 3; ++seed) {
            const OptimizerResult r = make(algorithm.toStdString(), c.population, c.iterations)->run(f, {}, seed, {});
            mean += r.best.total / 3;
            randomMean += randomSearchBest(f, r.evaluations, std::uint64_t(seed)) / 3;
        }
        // docs/results.md's table of standard functions is made from these lines (tools/standard-functions.sh).
        qInfo("standard-function %s %s mean %.3g random %.3g", qPrintable(algorithm), c.name, mean, randomMean);
        QVERIFY2(mean < limit, qPrintable(QString("mean best %1, limit %2").arg(mean).arg(limit)));
        // The limit tells an optimiser from random search (issue 30: random search nearly met gepso-paper's).
        QVERIFY2(limit <= kRandomSearchMargin * randomMean,
                 qPrintable(QString("limit %1, random search's mean best %2: a broken update rule would pass").arg(limit).arg(randomMean)));
    }

    void everyAlgorithmIsReproducibleAndThreadIndependent_data() {
        QTest::addColumn<QString>("algorithm");
        for (const auto& n : optimizerNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
    }

    void everyAlgorithmIsReproducibleAndThreadIndependent() {
        QFETCH(QString, algorithm);
        const BenchmarkFunction f(BenchmarkFunction::Rastrigin, 8);
        std::vector<double> reference;
        std::vector<double> curve;
        for (int threads : {1, 2, 5}) {
            ThreadPool pool(threads);
            RunControl control;
            control.pool = &pool;
            const auto r = make(algorithm.toStdString(), 20, 30)->run(f, {}, 11, control);
            std::vector<double> c;
            for (const auto& h : r.history) c.push_back(h.best.total);
            if (reference.empty()) { reference = r.bestX; curve = c; }
            QVERIFY(r.bestX == reference);
            QVERIFY(c == curve);
        }
        QVERIFY(make(algorithm.toStdString(), 20, 30)->run(f, {}, 12, {}).bestX != reference);
    }

    void progressCancelAndBudget_data() { everyAlgorithmIsReproducibleAndThreadIndependent_data(); }

    void progressCancelAndBudget() {
        QFETCH(QString, algorithm);
        const BenchmarkFunction f(BenchmarkFunction::Sphere, 6);
        // One report per iteration, best never rising, evaluations counted.
        std::vector<IterationReport> seen;
        RunControl control;
        control.onIteration = [&](const IterationReport& r) { seen.push_back(r); };
        const auto r = make(algorithm.toStdString(), 16, 20)->run(f, {}, 1, control);
        QCOMPARE(int(seen.size()), 21);
        for (size_t i = 1; i < seen.size(); ++i) {
            QCOMPARE(seen[i].iteration, int(i));
            QVERIFY(seen[i].best.total <= seen[i - 1].best.total);
            QVERIFY(seen[i].evaluations > seen[i - 1].evaluations);
        }
        QCOMPARE(r.evaluations, seen.back().evaluations);
        // Cooperative cancel between iterations, keeping the best so far.
        int n = 0;
        RunControl stop;
        stop.onIteration = [&](const IterationReport&) { ++n; };
        stop.shouldStop = [&] { return n >= 3; };
        const auto c = make(algorithm.toStdString(), 16, 500)->run(f, {}, 1, stop);
        QVERIFY(c.cancelled);
        QCOMPARE(c.iterations, 2);
        QVERIFY(!c.bestX.empty());
        // An evaluation budget is never exceeded.
        RunControl budget;
        budget.maxEvaluations = 500;
        const auto b = make(algorithm.toStdString(), 16, 10000)->run(f, {}, 1, budget);
        QVERIFY(b.evaluations <= 500);
        QVERIFY(b.evaluations > 400);
        QVERIFY(!b.cancelled);
    }

    void startPointIsNeverLost_data() { everyAlgorithmIsReproducibleAndThreadIndependent_data(); }

    void startPointIsNeverLost() {
        QFETCH(QString, algorithm);
        const BenchmarkFunction f(BenchmarkFunction::Rastrigin, 6);
        const auto r = make(algorithm.toStdString(), 12, 5)->run(f, {std::vector<double>(6, 0.0)}, 1, {});
        QCOMPARE(r.best.total, 0.0);
    }

    void feasibleBeatsInfeasible() {
        // A problem whose lowest cost is infeasible: every optimiser must return a feasible point.
        struct Trap : Problem {
            size_t dimension() const override { return 2; }
            void bounds(std::vector<double>& lo, std::vector<double>& hi) const override { lo = {-1, -1}; hi = {1, 1}; }
            Fitness evaluate(const double* x) const override {
                Fitness c;
                c.total = x[0] * x[0] + x[1] * x[1];
                c.feasible = x[0] > 0.5;  // the unconstrained optimum (0, 0) is forbidden
                c.violation = c.feasible ? 0 : 0.5 - x[0];
                return c;
            }
        } trap;
        for (const auto& name : optimizerNames()) {
            const auto r = make(name, 20, 40)->run(trap, {}, 2, {});
            QVERIFY2(r.best.feasible, name.c_str());
            QVERIFY2(r.bestX[0] > 0.5 && r.bestX[0] < 0.7, name.c_str());
        }
    }

    void parametersAreValidatedByName() {
        std::string err;
        QVERIFY(!makeOptimizer("pso", 20, 10, "{\"c1\": -1}", &err));
        QVERIFY(err.find("c1") != std::string::npos);
        QVERIFY(!makeOptimizer("pso", 20, 10, "{\"inertia\": \"sometimes\"}", &err));
        QVERIFY(err.find("inertia") != std::string::npos && err.find("linear_decreasing") != std::string::npos);
        QVERIFY(!makeOptimizer("cmaes", 20, 10, "{\"initial_sigma\": 3}", &err));
        QVERIFY(err.find("initial_sigma") != std::string::npos);
        QVERIFY(!makeOptimizer("jde", 20, 10, "{\"tau1\": 1.5}", &err));
        QVERIFY(err.find("tau1") != std::string::npos);
        QVERIFY(!makeOptimizer("tlbo", 20, 10, "{\"teachers\": 2}", &err));
        QVERIFY(err.find("teachers") != std::string::npos);
        QVERIFY(!makeOptimizer("tlbo", 2, 10, "{}", &err));
        QVERIFY(err.find("population") != std::string::npos);
        QVERIFY(!makeOptimizer("annealing", 20, 10, "{}", &err));
        QVERIFY(err.find("known:") != std::string::npos);
        QVERIFY(makeOptimizer("pso-ldw", 20, 10, "{\"w_start\": 0.8}", &err));
    }

    void tlboSpendsTwoEvaluationsPerLearnerPerIteration() {
        const BenchmarkFunction f(BenchmarkFunction::Sphere, 4);
        const auto r = make("tlbo", 10, 7)->run(f, {}, 1, {});
        QCOMPARE(r.evaluations, 10L + 7 * 2 * 10);
    }
};

QTEST_APPLESS_MAIN(TestOptimizers)
#include "tst_optimizers.moc"
