#include "study/StudyReport.h"
#include "io/TextFormat.h"

#include "study/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fp {

namespace {

CurvePoint pointOf(double x, const std::vector<double>& values) {
    const Summary s = summarize(values);
    return {x, s.mean, s.stddev, s.min, s.max};
}

// Best so far of a run after e evaluations: the last report at or before e (the run's start if none yet).
double bestAt(const StudyRun& run, long e) {
    double v = run.bestFitness.empty() ? 0.0 : run.bestFitness.front();
    for (size_t i = 0; i < run.evaluations.size() && run.evaluations[i] <= e; ++i) v = run.bestFitness[i];
    return v;
}

std::string num(double v, int precision = 6) {
    return formatText("%.*f", precision, v);
}

} // namespace

std::vector<AlgorithmCurves> studyCurves(const StudyResult& study) {
    std::vector<AlgorithmCurves> out;
    long maxEvals = 0;
    for (const auto& a : study.algorithms)
        for (const auto& r : a.runs)
            if (!r.evaluations.empty()) maxEvals = std::max(maxEvals, r.evaluations.back());
    const long step = std::max<long>(1, study.particles);
    for (const auto& a : study.algorithms) {
        AlgorithmCurves c;
        c.algorithm = a.algorithm;
        size_t longest = 0;
        for (const auto& r : a.runs) longest = std::max(longest, r.bestFitness.size());
        for (size_t i = 0; i < longest; ++i) {
            std::vector<double> v;
            for (const auto& r : a.runs)
                if (!r.bestFitness.empty()) v.push_back(r.bestFitness[std::min(i, r.bestFitness.size() - 1)]);
            c.byIteration.push_back(pointOf(double(i), v));
        }
        for (long e = step; e <= maxEvals; e += step) {
            std::vector<double> v;
            for (const auto& r : a.runs)
                if (!r.bestFitness.empty()) v.push_back(bestAt(r, e));
            c.byEvaluations.push_back(pointOf(double(e), v));
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<AlgorithmSummary> studySummary(const StudyResult& study, const std::string& reference) {
    std::vector<AlgorithmSummary> out;
    const auto curves = studyCurves(study);
    auto finals = [](const AlgorithmStudy& a) {
        std::vector<double> v;
        for (const auto& r : a.runs) v.push_back(r.bestFitness.empty() ? 0.0 : r.bestFitness.back());
        return v;
    };
    const AlgorithmStudy* ref = nullptr;
    for (const auto& a : study.algorithms)
        if (a.algorithm == reference) ref = &a;
    if (!ref && !study.algorithms.empty()) ref = &study.algorithms.front();
    for (size_t k = 0; k < study.algorithms.size(); ++k) {
        const AlgorithmStudy& a = study.algorithms[k];
        AlgorithmSummary s;
        s.algorithm = a.algorithm;
        s.runs = int(a.runs.size());
        const std::vector<double> f = finals(a);
        const Summary st = summarize(f);
        s.mean = st.mean;
        s.stddev = st.stddev;
        s.best = st.min;
        s.worst = st.max;
        s.median = st.median;
        std::vector<double> meanCurve;
        for (const auto& p : curves[k].byIteration) meanCurve.push_back(p.mean);
        s.settleIteration = settleIndex(meanCurve);
        double evals = 0, settleEvals = 0, length = 0;
        for (const auto& r : a.runs) {
            s.safeRuns += r.safe ? 1 : 0;
            s.inBandRuns += r.inBand ? 1 : 0;
            evals += r.evaluations.empty() ? 0 : double(r.evaluations.back());
            if (!r.evaluations.empty()) settleEvals += double(r.evaluations[std::min(size_t(s.settleIteration), r.evaluations.size() - 1)]);
            length += r.centroidLengthM;
            s.wallTimeS += r.wallTimeS;
        }
        const double n = std::max(1.0, double(a.runs.size()));
        s.evaluationsMean = evals / n;
        s.settleEvaluations = long(std::llround(settleEvals / n));
        s.centroidLengthMean = length / n;
        s.pValueVsReference = ref ? rankSumPValue(f, finals(*ref)) : 1.0;
        out.push_back(s);
    }
    return out;
}

std::string curvesCsv(const std::vector<AlgorithmCurves>& curves) {
    std::ostringstream s;
    s << "algorithm,axis,x,mean,std,min,max\n";
    for (const auto& c : curves) {
        for (const auto& p : c.byIteration)
            s << c.algorithm << ",iteration," << long(p.x) << "," << num(p.mean) << "," << num(p.stddev) << "," << num(p.min) << "," << num(p.max) << "\n";
        for (const auto& p : c.byEvaluations)
            s << c.algorithm << ",evaluations," << long(p.x) << "," << num(p.mean) << "," << num(p.stddev) << "," << num(p.min) << "," << num(p.max) << "\n";
    }
    return s.str();
}

std::string summaryCsv(const std::vector<AlgorithmSummary>& summary) {
    std::ostringstream s;
    s << "algorithm,runs,safe_runs,in_band_runs,final_mean,final_std,final_best,final_worst,final_median,settle_iteration,"
         "settle_evaluations,evaluations_mean,centroid_length_mean_m,p_value_vs_reference,wall_time_s\n";
    for (const auto& a : summary)
        s << a.algorithm << "," << a.runs << "," << a.safeRuns << "," << a.inBandRuns << "," << num(a.mean) << "," << num(a.stddev) << "," << num(a.best)
          << "," << num(a.worst) << "," << num(a.median) << "," << a.settleIteration << "," << a.settleEvaluations << ","
          << num(a.evaluationsMean, 1) << "," << num(a.centroidLengthMean, 4) << "," << num(a.pValueVsReference, 8) << ","
          << num(a.wallTimeS, 3) << "\n";
    return s.str();
}

std::string summaryMarkdown(const StudyResult& study, const std::vector<AlgorithmSummary>& summary, const std::string& reference) {
    std::ostringstream s;
    s << "# Comparison on " << (study.missionName.empty() ? "the mission" : study.missionName) << "\n\n";
    s << study.algorithms.front().runs.size() << " runs per algorithm (seeds " << study.algorithms.front().runs.front().seed << " .. "
      << study.algorithms.front().runs.back().seed << "), population " << study.particles << ", budget ";
    if (study.evaluationBudget > 0) s << study.evaluationBudget << " evaluations per run (equal evaluations)";
    else s << study.iterations << " iterations (equal iterations)";
    s << ", start: " << (study.seedRoute ? "route-seeded (a collision-free route plus a cloud around it)" : "random (Eq. 20)") << ".\n\n";
    s << "Cost is the best fitness: J when safe, J + 1000 + violation when not. \"Settles\": the first iteration after which "
         "the mean curve stays within 0.5% of its final value. \"Safe\": no drone's leg enters a safety cylinder or touches the "
         "ground (audited); \"in band\": also inside the altitude band along every leg. p: two-sided Wilcoxon rank-sum of final costs against "
      << reference << ".\n\n";
    s << "| algorithm | mean | std | best | worst | median | safe runs | safe and in band | settles at iteration (evaluations) | mean evaluations | mean centroid m | p vs " << reference << " |\n";
    s << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& a : summary)
        s << "| " << a.algorithm << " | " << num(a.mean, 2) << " | " << num(a.stddev, 2) << " | " << num(a.best, 2) << " | "
          << num(a.worst, 2) << " | " << num(a.median, 2) << " | " << a.safeRuns << "/" << a.runs << " | " << a.inBandRuns << "/" << a.runs << " | " << a.settleIteration
          << " (" << a.settleEvaluations << ") | " << num(a.evaluationsMean, 0) << " | " << num(a.centroidLengthMean, 2) << " | "
          << (a.algorithm == reference ? std::string("-") : num(a.pValueVsReference, 4)) << " |\n";
    return s.str();
}

std::string convergenceSvg(const StudyResult& study, const std::vector<AlgorithmCurves>& curves, bool byEvaluations) {
    const double W = 900, H = 560, left = 90, right = 200, top = 50, bottom = 70;
    const double plotW = W - left - right, plotH = H - top - bottom;
    double xMax = 1, yMin = 1e300, yMax = -1e300;
    for (const auto& c : curves)
        for (const auto& p : byEvaluations ? c.byEvaluations : c.byIteration) {
            xMax = std::max(xMax, p.x);
            yMin = std::min(yMin, p.min);
            yMax = std::max(yMax, p.max);
        }
    if (!(yMin <= yMax)) { yMin = 0; yMax = 1; }
    const bool logScale = yMin > 0 && yMax / yMin > 20;
    auto ty = [&](double v) { return logScale ? std::log10(std::max(v, 1e-300)) : v; };
    double lo = ty(yMin), hi = ty(yMax);
    if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
    const double pad = 0.04 * (hi - lo);
    lo -= pad;
    hi += pad;
    auto X = [&](double x) { return left + plotW * x / xMax; };
    auto Y = [&](double v) { return top + plotH * (1 - (ty(v) - lo) / (hi - lo)); };
    const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
      << "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"13\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << left << "\" y=\"28\" font-size=\"16\">Mean best cost over " << study.algorithms.front().runs.size()
      << " runs" << (study.missionName.empty() ? "" : " on " + study.missionName) << " (band: min .. max)</text>\n";
    // Axes and ticks.
    s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plotW << "\" height=\"" << plotH << "\" fill=\"none\" stroke=\"#333\"/>\n";
    for (int i = 0; i <= 5; ++i) {
        const double x = xMax * i / 5;
        s << "<line x1=\"" << X(x) << "\" y1=\"" << top + plotH << "\" x2=\"" << X(x) << "\" y2=\"" << top + plotH + 5 << "\" stroke=\"#333\"/>";
        s << "<text x=\"" << X(x) << "\" y=\"" << top + plotH + 20 << "\" text-anchor=\"middle\">" << long(std::llround(x)) << "</text>\n";
    }
    s << "<text x=\"" << left + plotW / 2 << "\" y=\"" << H - 25 << "\" text-anchor=\"middle\">"
      << (byEvaluations ? "cost evaluations" : "iteration") << "</text>\n";
    // Ticks: round numbers. On a log axis the powers of ten and their 2 and 5 multiples inside the range; on a
    // linear axis a step of 1, 2 or 5 times a power of ten giving about six lines.
    std::vector<double> ticks;
    if (logScale) {
        for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
            for (double m : {1.0, 2.0, 5.0}) {
                const double v = m * std::pow(10.0, e);
                if (std::log10(v) >= lo && std::log10(v) <= hi) ticks.push_back(v);
            }
    } else {
        const double raw = (hi - lo) / 6, mag = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
        for (double v = std::ceil(lo / step) * step; v <= hi; v += step) ticks.push_back(v);
    }
    for (double v : ticks) {
        const double y = Y(v);
        s << "<line x1=\"" << left - 5 << "\" y1=\"" << y << "\" x2=\"" << left + plotW << "\" y2=\"" << y << "\" stroke=\"#ddd\"/>";
        s << "<text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
          << num(v, std::abs(v) < 10 && v != std::floor(v) ? 2 : (v != std::floor(v) ? 1 : 0)) << "</text>\n";
    }
    s << "<text transform=\"translate(22," << top + plotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">best cost"
      << (logScale ? " (log scale)" : "") << "</text>\n";
    for (size_t k = 0; k < curves.size(); ++k) {
        const auto& pts = byEvaluations ? curves[k].byEvaluations : curves[k].byIteration;
        if (pts.empty()) continue;
        const char* colour = colours[k % 8];
        s << "<path fill=\"" << colour << "\" fill-opacity=\"0.12\" stroke=\"none\" d=\"M";
        for (const auto& p : pts) s << " " << X(p.x) << "," << Y(p.max);
        for (auto it = pts.rbegin(); it != pts.rend(); ++it) s << " " << X(it->x) << "," << Y(it->min);
        s << " Z\"/>\n";
        s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
        for (const auto& p : pts) s << X(p.x) << "," << Y(p.mean) << " ";
        s << "\"/>\n";
        const double ly = top + 20 + 24 * double(k);
        s << "<line x1=\"" << left + plotW + 15 << "\" y1=\"" << ly << "\" x2=\"" << left + plotW + 40 << "\" y2=\"" << ly
          << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>";
        s << "<text x=\"" << left + plotW + 46 << "\" y=\"" << ly + 4 << "\">" << curves[k].algorithm << " " << num(pts.back().mean, 2) << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

} // namespace fp
