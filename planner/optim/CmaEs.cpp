#include "optim/CmaEs.h"

#include "io/TextFormat.h"
#include "optim/ParamsJson.h"
#include "base/Random.h"
#include "optim/RunTracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fp {

std::optional<std::string> CmaEsParams::validate() const {
    if (population < 4) return "population must be >= 4 (got " + std::to_string(population) + ")";
    if (iterations < 1) return "iterations must be >= 1 (got " + std::to_string(iterations) + ")";
    if (!(initialSigma > 0 && initialSigma <= 1)) return "initial_sigma must be in (0, 1] (got " + decimalText(initialSigma) + ")";
    if (!(startSigma > 0 && startSigma <= 1)) return "start_sigma must be in (0, 1] (got " + decimalText(startSigma) + ")";
    if (!(tolX > 0)) return "tol_x must be > 0 (got " + decimalText(tolX) + ")";
    return std::nullopt;
}

std::optional<CmaEsParams> CmaEsParams::fromJson(const std::string& json, CmaEsParams p, std::string* error) {
    if (!readParams(json, {{"initial_sigma", &p.initialSigma}, {"start_sigma", &p.startSigma}, {"tol_x", &p.tolX}}, {}, "CMA-ES", error))
        return std::nullopt;
    if (auto bad = p.validate()) {
        if (error) *error = *bad;
        return std::nullopt;
    }
    return p;
}

CmaEs::CmaEs(CmaEsParams params) : p_(params) {
    if (auto bad = p_.validate()) throw std::invalid_argument("CMA-ES: " + *bad);
}

OptimizerResult CmaEs::run(const Problem& problem, const std::vector<std::vector<double>>& startPoints, std::uint64_t seed,
                           const RunControl& control) const {
    using Eigen::MatrixXd;
    using Eigen::VectorXd;
    const int n = int(problem.dimension());
    const int lambda = p_.population, mu = lambda / 2;
    std::vector<double> lo, hi;
    problem.bounds(lo, hi);
    Random rng(seed);

    VectorXd w(mu);
    for (int i = 0; i < mu; ++i) w[i] = std::log(mu + 0.5) - std::log(i + 1.0);
    w /= w.sum();
    const double muEff = 1.0 / w.squaredNorm();
    const double cc = (4.0 + muEff / n) / (n + 4.0 + 2.0 * muEff / n);
    const double cs = (muEff + 2.0) / (n + muEff + 5.0);
    const double c1 = 2.0 / ((n + 1.3) * (n + 1.3) + muEff);
    const double cmu = std::min(1.0 - c1, 2.0 * (muEff - 2.0 + 1.0 / muEff) / ((n + 2.0) * (n + 2.0) + muEff));
    const double damps = 1.0 + 2.0 * std::max(0.0, std::sqrt((muEff - 1.0) / (n + 1.0)) - 1.0) + cs;
    const double chiN = std::sqrt(double(n)) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
    const int stagnationLimit = 10 + int(std::ceil(30.0 * n / lambda));

    auto toX = [&](const VectorXd& u) {
        std::vector<double> x(static_cast<size_t>(n));
        for (int k = 0; k < n; ++k) x[size_t(k)] = lo[size_t(k)] + u[k] * (hi[size_t(k)] - lo[size_t(k)]);
        return x;
    };
    VectorXd mean(n), ps, pc;
    MatrixXd C, B, invSqrtC;
    VectorXd D;
    double sigma = 0;
    int sinceImprovement = 0;
    double restartBest = 0;
    // A run given a start point restarts locally, from the best point so far with the start's small step:
    // the start is a good corridor, and a random restart would throw it away. Otherwise restarts are random.
    auto restart = [&](const std::vector<double>* from) {
        if (from) {
            for (int k = 0; k < n; ++k) {
                const double range = hi[size_t(k)] - lo[size_t(k)];
                mean[k] = range > 0 ? std::clamp(((*from)[size_t(k)] - lo[size_t(k)]) / range, 0.0, 1.0) : 0.5;
            }
            sigma = p_.startSigma;
        } else {
            for (int k = 0; k < n; ++k) mean[k] = rng.uniform();
            sigma = p_.initialSigma;
        }
        ps = VectorXd::Zero(n);
        pc = VectorXd::Zero(n);
        C = MatrixXd::Identity(n, n);
        B = MatrixXd::Identity(n, n);
        D = VectorXd::Ones(n);
        invSqrtC = MatrixXd::Identity(n, n);
        sinceImprovement = 0;
        restartBest = std::numeric_limits<double>::infinity();
    };
    restart(startPoints.empty() ? nullptr : &startPoints[0]);

    RunTracker run(problem, control);
    std::vector<std::vector<double>> xs(static_cast<size_t>(lambda));
    std::vector<VectorXd> us(static_cast<size_t>(lambda), VectorXd(n));
    std::vector<Fitness> cost;
    // Generation 0 is the start point itself, so every optimiser's curve begins where its start was.
    {
        std::vector<std::vector<double>> first{toX(mean)};
        run.evaluate(first, cost);
        run.endIteration(0, cost[0].fitness());
    }
    for (int t = 1; t <= p_.iterations && run.mayContinue(size_t(lambda)); ++t) {
        for (int i = 0; i < lambda; ++i) {
            VectorXd z(n);
            for (int k = 0; k < n; ++k) z[k] = rng.normal();
            VectorXd u = mean + sigma * (B * D.asDiagonal() * z);
            for (int k = 0; k < n; ++k) u[k] = std::clamp(u[k], 0.0, 1.0);
            us[size_t(i)] = u;
            xs[size_t(i)] = toX(u);
        }
        run.evaluate(xs, cost);
        std::vector<int> order(static_cast<size_t>(lambda));
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return betterThan(cost[size_t(a)], cost[size_t(b)]); });
        const VectorXd oldMean = mean;
        mean = VectorXd::Zero(n);
        for (int i = 0; i < mu; ++i) mean += w[i] * us[size_t(order[size_t(i)])];
        const VectorXd step = (mean - oldMean) / sigma;
        ps = (1 - cs) * ps + std::sqrt(cs * (2 - cs) * muEff) * (invSqrtC * step);
        const double psNorm = ps.norm();
        const bool hsig = psNorm / std::sqrt(1 - std::pow(1 - cs, 2.0 * t)) / chiN < 1.4 + 2.0 / (n + 1);
        pc = (1 - cc) * pc + (hsig ? std::sqrt(cc * (2 - cc) * muEff) : 0.0) * step;
        MatrixXd rankMu = MatrixXd::Zero(n, n);
        for (int i = 0; i < mu; ++i) {
            const VectorXd y = (us[size_t(order[size_t(i)])] - oldMean) / sigma;
            rankMu += w[i] * y * y.transpose();
        }
        C = (1 - c1 - cmu) * C + c1 * (pc * pc.transpose() + (hsig ? 0.0 : cc * (2 - cc)) * C) + cmu * rankMu;
        sigma *= std::exp((cs / damps) * (psNorm / chiN - 1));
        C = 0.5 * (C + C.transpose());
        Eigen::SelfAdjointEigenSolver<MatrixXd> eig(C);
        B = eig.eigenvectors();
        D = eig.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
        invSqrtC = B * D.cwiseInverse().asDiagonal() * B.transpose();

        const double genBest = cost[size_t(order[0])].fitness();
        if (!std::isfinite(restartBest) || genBest < restartBest - 1e-12 * std::max(1.0, std::abs(restartBest))) {
            restartBest = genBest;
            sinceImprovement = 0;
        } else {
            ++sinceImprovement;
        }
        const bool collapsed = sigma * D.maxCoeff() < p_.tolX;
        const bool degenerate = D.maxCoeff() > 1e7 * D.minCoeff() || !std::isfinite(sigma) || sigma > 1e3;
        if (collapsed || degenerate || sinceImprovement > stagnationLimit) restart(startPoints.empty() ? nullptr : &run.bestX());
        run.endIteration(t, meanFitness(cost));
    }
    return run.finish();
}

} // namespace fp
