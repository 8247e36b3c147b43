#include "optim/CmaEs.h"
#include "optim/Gepso.h"
#include "optim/Jde.h"
#include "optim/ParamsJson.h"
#include "optim/Pso.h"
#include "optim/Tlbo.h"
#include "optim/Optimizer.h"
#include "optim/ThreadPool.h"
#include "base/Diagnostic.h"

namespace fp {

void evaluateBatch(const Problem& problem, const std::vector<std::vector<double>>& points, std::vector<Fitness>& out,
                   const RunControl& control, const std::vector<Fitness>* bounds) {
    out.resize(points.size());
    const bool against = bounds && control.stopHopelessEvaluations;
    auto body = [&](size_t i) { out[i] = against ? problem.evaluateAgainst(points[i].data(), (*bounds)[i]) : problem.evaluate(points[i].data()); };
    if (control.pool)
        control.pool->parallelFor(points.size(), body);
    else
        for (size_t i = 0; i < points.size(); ++i) body(i);
}

std::vector<std::string> optimizerNames() {
    return {"gepso", "gepso-paper", "pso", "pso-ldw", "theta-pso", "tlbo", "cmaes", "jde"};
}

std::unique_ptr<Optimizer> makeOptimizer(const std::string& algorithm, int populationSize, int iterations,
                                         const std::string& paramsJson, std::string* error) {
    const std::string json = paramsJson.empty() ? "{}" : paramsJson;
    if (algorithm == "gepso" || algorithm == "gepso-paper") {
        GepsoParams base = algorithm == "gepso-paper" ? GepsoParams::paperLiteral() : GepsoParams{};
        base.particles = populationSize;
        base.iterations = iterations;
        auto p = GepsoParams::fromJson(json, base, error);
        if (!p) return nullptr;
        return std::make_unique<Gepso>(*p);
    }
    if (algorithm == "pso" || algorithm == "pso-ldw" || algorithm == "theta-pso") {
        PsoParams base;
        base.particles = populationSize;
        base.iterations = iterations;
        if (algorithm == "pso-ldw") base.inertia = PsoParams::Inertia::LinearDecreasing;
        auto p = PsoParams::fromJson(json, base, error);
        if (!p) return nullptr;
        if (algorithm == "theta-pso") return std::make_unique<ThetaPso>(*p);
        return std::make_unique<Pso>(*p, algorithm);
    }
    if (algorithm == "tlbo") {
        if (!readParams(json, {}, {}, "TLBO", error)) return nullptr;
        TlboParams p{populationSize, iterations};
        if (auto bad = p.validate()) {
            if (error) *error = *bad;
            return nullptr;
        }
        return std::make_unique<Tlbo>(p);
    }
    if (algorithm == "cmaes") {
        CmaEsParams base;
        base.population = populationSize;
        base.iterations = iterations;
        auto p = CmaEsParams::fromJson(json, base, error);
        if (!p) return nullptr;
        return std::make_unique<CmaEs>(*p);
    }
    if (algorithm == "jde") {
        JdeParams base;
        base.population = populationSize;
        base.iterations = iterations;
        auto p = JdeParams::fromJson(json, base, error);
        if (!p) return nullptr;
        return std::make_unique<Jde>(*p);
    }
    if (error) {
        std::string names;
        for (const auto& n : optimizerNames()) names += (names.empty() ? "" : ", ") + n;
        *error = "unknown algorithm \"" + shortQuote(algorithm) + "\" (known: " + names + ")";
    }
    return nullptr;
}

} // namespace fp
