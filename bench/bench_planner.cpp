// Cost evaluations per second, route searches and whole-plan wall time, on the orchard sample, a 600-obstacle farm
// and orchard blocks of 2,000, 5,000 and 20,000 trees (planner/study/SceneGenerator.h).
// Run: build/bench/bench_planner [--write-farm FILE] [--write-block TREES FILE] [--evaluations N] [Google Benchmark flags]
// --evaluations N: each evaluate/ benchmark makes exactly N calls (a multiple of its 100 paths weighs every path
// alike: tools/count-instructions.sh averages instructions over them).
#include "study/SceneGenerator.h"

#include "mission/MissionJson.h"
#include "base/Random.h"
#include "plan/FlightSchedule.h"
#include "plan/Planner.h"
#include "plan/StartPoints.h"

#include <benchmark/benchmark.h>
#include <cstring>
#include <iostream>
#include <vector>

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

std::shared_ptr<const Workspace> workspaceOf(const Mission& m) {
    Diagnostics d;
    return buildWorkspace(m, d);
}

// One thread: a population's worth of random candidate paths inside the bounds, scored one after another.
void evaluations(benchmark::State& state, const Mission& m) {
    PathProblem problem(workspaceOf(m), m.waypoints);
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

// The route search alone (the workspace built once, outside the timing).
void route(benchmark::State& state, const Mission& m) {
    PathProblem problem(workspaceOf(m), m.waypoints);
    for (auto _ : state) {
        const RouteResult r = findProblemRoute(problem);
        benchmark::DoNotOptimize(r.lengthM);
        state.counters["found"] = r.found ? 1 : 0;
        state.counters["length_m"] = r.lengthM;
        state.counters["expansions"] = double(r.expansions);
        state.counters["grid_m"] = r.cellM;
    }
}

void plan(benchmark::State& state, const Mission& m) {
    PlanOptions opt;
    opt.threads = int(state.range(0));
    for (auto _ : state) {
        PlanResult r = planMission(m, opt);
        benchmark::DoNotOptimize(r.cost.total);
        state.counters["safe"] = r.status == PlanStatus::ReadyToFly ? 1 : 0;
        state.counters["route_found"] = r.route.found ? 1 : 0;
        state.counters["evals_per_s"] = double(r.evaluations) / r.wallTimeS;
    }
}

// The flight schedule alone for a planned path (planned once, outside the timing): the stretches fitted with the
// flight model, the verdict's flights of the three drones, the remedies; what issue 29 added to every plan.
void schedule(benchmark::State& state, const Mission& m) {
    PlanOptions opt;
    opt.threads = 2;
    const PlanResult planned = planMission(m, opt);
    FlightScheduleOptions o;
    o.startSecondOfDay = 12 * 3600;
    for (auto _ : state) {
        const FlightSchedule s = scheduleFlight(*planned.workspace, planned.path, o);
        benchmark::DoNotOptimize(s.cruiseS);
        state.counters["cruise_factor"] = s.cruiseFactor;
        state.counters["stops"] = double(s.stops.size());
        double flownS = 0;
        for (const auto& f : s.flights) flownS += f.endS() - f.startS;
        state.counters["drone_s_flown"] = flownS;
    }
}

bool save(const Mission& m, const char* path) {
    std::string err;
    if (saveMissionFile(m, path, &err)) return true;
    std::cerr << err << "\n";
    return false;
}

} // namespace

int main(int argc, char** argv) {
    benchmark::IterationCount evaluationCalls = 0;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--write-farm") == 0) return save(makeFarmMission(), argv[i + 1]) ? 0 : 1;
        if (std::strcmp(argv[i], "--write-block") == 0 && i + 2 < argc)
            return save(makeOrchardBlockMission(std::atoi(argv[i + 1])), argv[i + 2]) ? 0 : 1;
        if (std::strcmp(argv[i], "--evaluations") == 0) {
            evaluationCalls = std::atoll(argv[i + 1]);
            if (evaluationCalls <= 0) {
                std::cerr << "bench_planner: --evaluations needs a positive count, not '" << argv[i + 1] << "'\n";
                return 2;
            }
            for (int k = i; k + 2 <= argc; ++k) argv[k] = argv[k + 2];  // not Google Benchmark's flag: drop it
            argc -= 2;
            --i;
        }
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
    // The same farm with 36 trees: the obstacle count's own effect, on the same box, terrain and leg lengths.
    static const Mission farm36Mission = makeFarmMission(36);
    static const Mission blocks[] = {makeOrchardBlockMission(2000), makeOrchardBlockMission(5000), makeOrchardBlockMission(20000)};
    std::vector<benchmark::internal::Benchmark*> evaluate = {
        benchmark::RegisterBenchmark("evaluate/orchard-36", evaluations, orchardMission),
        benchmark::RegisterBenchmark("evaluate/orchard-36-analytic", evaluations, orchardAnalytic),
        benchmark::RegisterBenchmark("evaluate/farm-36", evaluations, farm36Mission),
        benchmark::RegisterBenchmark("evaluate/farm-600", evaluations, farmMission)};
    for (const Mission& b : blocks)
        evaluate.push_back(benchmark::RegisterBenchmark(("evaluate/" + b.name).c_str(), evaluations, b));
    if (evaluationCalls > 0)
        for (benchmark::internal::Benchmark* b : evaluate) b->Iterations(evaluationCalls);
    benchmark::RegisterBenchmark("route/orchard-36", route, orchardMission)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("route/farm-600", route, farmMission)->Unit(benchmark::kMillisecond);
    for (const Mission& b : blocks)
        benchmark::RegisterBenchmark(("route/" + b.name).c_str(), route, b)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("schedule/orchard-36", schedule, orchardMission)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("schedule/farm-600", schedule, farmMission)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("schedule/orchard-block-2000", schedule, blocks[0])->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("plan/orchard-36", plan, orchardMission)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("plan/farm-600", plan, farmMission)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
    for (const Mission& b : blocks)
        benchmark::RegisterBenchmark(("plan/" + b.name).c_str(), plan, b)->Arg(2)->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
