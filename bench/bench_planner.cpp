// Cost evaluations per second and whole-plan wall time, on the orchard and on a 600-obstacle farm.
// Run: build/bench/bench_planner [--write-farm FILE] [Google Benchmark flags]
#include "study/SceneGenerator.h"

#include "mission/MissionJson.h"
#include "optim/Random.h"
#include "plan/Planner.h"

#include <benchmark/benchmark.h>
#include <cstring>
#include <iostream>

using namespace fp;

namespace {

Mission orchard() {
    const MissionLoad l = loadMissionFile(FP_SOURCE_DIR "/maps/orchard.mission.json");
    if (!l.ok) {
        std::cerr << l.errorString();
        std::exit(1);
    }
    return l.mission;
}

// One thread: a population's worth of random candidate paths inside the bounds, scored one after another.
void evaluations(benchmark::State& state, const Mission& m) {
    Diagnostics d;
    auto ws = buildWorkspace(m, d);
    PathProblem problem(ws, m.waypoints);
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(1);
    std::vector<std::vector<double>> xs(100, std::vector<double>(problem.dimension()));
    for (auto& x : xs)
        for (size_t k = 0; k < x.size(); ++k)
            x[k] = k >= size_t(2 * m.waypoints) ? rng.uniform(3.5, 5.5) : rng.uniform(lo[k], hi[k]);
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(problem.evaluate(xs[i].data()));
        i = (i + 1) % xs.size();
    }
    state.counters["evals_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void plan(benchmark::State& state, const Mission& m) {
    PlanOptions opt;
    opt.threads = int(state.range(0));
    for (auto _ : state) {
        PlanResult r = planMission(m, opt);
        benchmark::DoNotOptimize(r.cost.total);
        state.counters["safe"] = r.status == PlanStatus::ReadyToFly ? 1 : 0;
        state.counters["evals_per_s"] = double(r.evaluations) / r.wallTimeS;
    }
}

} // namespace

int main(int argc, char** argv) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--write-farm") == 0) {
            std::string err;
            if (!saveMissionFile(makeFarmMission(), argv[i + 1], &err)) {
                std::cerr << err << "\n";
                return 1;
            }
            return 0;
        }
    static const Mission orchardMission = orchard();
    // The same orchard over the scene's analytic terrain instead of the sample's DEM grid.
    static const Mission orchardAnalytic = [] {
        Mission m = orchard();
        m.terrain.kind = TerrainSpec::Kind::SlopeHill;
        m.terrain.slopeHill = {0.0, 0.015, 0.0, 1.2, 45.0, 20.0, 10.0};
        return m;
    }();
    static const Mission farmMission = makeFarmMission();
    benchmark::RegisterBenchmark("evaluate/orchard-36", evaluations, orchardMission);
    benchmark::RegisterBenchmark("evaluate/orchard-36-analytic", evaluations, orchardAnalytic);
    benchmark::RegisterBenchmark("evaluate/farm-600", evaluations, farmMission);
    benchmark::RegisterBenchmark("plan/orchard-36", plan, orchardMission)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("plan/farm-600", plan, farmMission)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
