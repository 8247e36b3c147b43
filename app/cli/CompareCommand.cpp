// formation-planner-cli compare: the paper's comparison (H. 9) rerun on any mission, with statistics.
#include "Commands.h"

#include "study/Study.h"
#include "study/StudyReport.h"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace fp::cli {

int runCompare(const Args& a) {
    if (a.positional.size() != 1) return usage("compare takes one mission or scene file");
    if (!a.has("out")) return usage("compare needs --out DIR");
    if (a.has("iterations") && a.has("evaluations")) return usage("give --iterations or --evaluations, not both");
    std::string err;
    StudySpec spec;
    auto integer = [&](const char* name, long long lo, long long hi) -> std::optional<long long> {
        return parseInteger(name, *a.get(name), lo, hi, &err);
    };
    if (a.has("runs")) { auto v = integer("runs", 1, 10000); if (!v) return usage(err); spec.runs = int(*v); }
    if (a.has("particles")) { auto v = integer("particles", 4, 100000); if (!v) return usage(err); spec.particles = int(*v); }
    if (a.has("iterations")) { auto v = integer("iterations", 1, 1000000); if (!v) return usage(err); spec.iterations = int(*v); }
    if (a.has("evaluations")) { auto v = integer("evaluations", 1, 1000000000); if (!v) return usage(err); spec.evaluations = long(*v); }
    if (a.has("seed")) { auto v = integer("seed", 0, static_cast<long long>(kMaxSeed)); if (!v) return usage(err); spec.baseSeed = std::uint64_t(*v); }
    if (a.has("threads")) { auto v = integer("threads", 0, 1024); if (!v) return usage(err); spec.threads = int(*v); }
    if (a.has("no-route-seed")) spec.seedRoute = false;
    if (a.has("algorithms")) {
        spec.algorithms.clear();
        std::stringstream list(*a.get("algorithms"));
        for (std::string name; std::getline(list, name, ',');)
            if (!name.empty()) spec.algorithms.push_back(name);
    }
    auto mission = load(a.positional[0]);
    if (!mission) return kExitBadInput;
    const std::filesystem::path out = *a.get("out");
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) {
        std::cerr << out.string() << ": cannot create the output folder: " << ec.message() << "\n";
        return kExitIo;
    }
    if (!a.has("quiet"))
        spec.onProgress = [](int done, int total) {
            if (done == total || done % 10 == 0) std::cerr << "runs done: " << done << " / " << total << "\n";
        };
    const StudyResult study = runStudy(*mission, spec);
    if (!study.ok) {
        std::cerr << a.positional[0] << ": " << study.error << (study.error.empty() || study.error.back() == '\n' ? "" : "\n");
        return study.cancelled ? kExitUnsafe : kExitUsage;
    }
    const std::string reference = "gepso";
    const auto curves = studyCurves(study);
    const auto summary = studySummary(study, reference);
    const bool byEvaluations = study.evaluationBudget > 0;
    const std::string mainSvg = convergenceSvg(study, curves, byEvaluations);
    const std::string otherSvg = convergenceSvg(study, curves, !byEvaluations);
    const std::string other = byEvaluations ? "convergence-by-iterations" : "convergence-by-evaluations";
    if (!writeOrSay((out / "curves.csv").string(), curvesCsv(curves)) || !writeOrSay((out / "summary.csv").string(), summaryCsv(summary)) ||
        !writeOrSay((out / "summary.md").string(), summaryMarkdown(study, summary, reference)) ||
        !writeOrSay((out / "convergence.svg").string(), mainSvg) || !writeOrSay((out / (other + ".svg")).string(), otherSvg))
        return kExitIo;
    if (!svgToPngs({{mainSvg, (out / "convergence.png").string()}, {otherSvg, (out / (other + ".png")).string()}}, 1350, &err))
        std::cerr << "PNG not written: " << err << " (the SVG files are)\n";
    std::cerr << summaryMarkdown(study, summary, reference);
    std::cerr << "study wall time " << study.wallTimeS << " s; wrote " << out.string() << "/{curves.csv,summary.csv,summary.md,convergence.svg,convergence.png}\n";
    return kExitOk;
}

} // namespace fp::cli
