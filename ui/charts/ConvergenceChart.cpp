#include "charts/ConvergenceChart.h"

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QLineSeries>
#include <QLegend>
#include <QLegendMarker>
#include <QLogValueAxis>
#include <QPainter>
#include <QSvgGenerator>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fp {

ConvergenceChart::ConvergenceChart(QWidget* parent) : QWidget(parent) {
    chart_ = new QChart;
    // No title (the dock has one) and a legend at the side: in a dock 200 px high, Qt Charts otherwise elides
    // the axis labels to "...". The legend only once there are runs to tell apart (updateLegend).
    chart_->setMargins(QMargins(4, 4, 4, 4));
    chart_->legend()->setAlignment(Qt::AlignRight);
    chart_->legend()->setVisible(false);
    x_ = new QValueAxis;
    y_ = new QValueAxis;
    meanAxis_ = new QLogValueAxis;
    x_->setTitleText(tr("iteration"));
    x_->setLabelFormat("%d");
    y_->setLabelFormat("%.1f");
    y_->setTitleText(tr("best"));  // J, or metres outside the band or in collision: the terms line says which
    // The swarm's mean is usually orders of magnitude above the best (penalised particles): its own log axis on
    // the right keeps both readable.
    meanAxis_->setTitleText(tr("mean (log)"));  // short: the plot is about 100 px high in the dock at 1280 x 800
    meanAxis_->setLabelFormat("%.3g");
    meanAxis_->setBase(10);
    meanAxis_->setLabelsColor(kMeanColour);
    meanAxis_->setTitleBrush(kMeanColour);
    chart_->addAxis(x_, Qt::AlignBottom);
    chart_->addAxis(y_, Qt::AlignLeft);
    chart_->addAxis(meanAxis_, Qt::AlignRight);
    view_ = new QChartView(chart_);
    view_->setRenderHint(QPainter::Antialiasing);
    terms_ = new QLabel(tr("No run yet."));
    termsLines_ = {terms_->text()};
    // Its text changes ten times a second: a fixed height of kTermsLines lines and no width of its own keep that from
    // re-laying out the main window each time (8-14 ms a pass under Xvfb).
    terms_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    terms_->setFixedHeight(kTermsLines * terms_->fontMetrics().lineSpacing() + 4);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(view_, 1);
    // The lines the dock's whole width, the buttons under them: beside the buttons the lines had about 240 px at
    // 1280 x 800 and were cut to "Iteration 100 of 100, 10100 eval..." and "range 39.21, safe 0.00, altitude ...".
    layout->addWidget(terms_);
    auto* row = new QHBoxLayout;
    row->addStretch(1);
    auto* save = new QPushButton(tr("Export..."));
    save->setToolTip(tr("Save the chart as PNG or SVG, or its data as CSV"));
    row->addWidget(save);
    auto* clear = new QPushButton(tr("Clear"));
    clear->setToolTip(tr("Take the earlier runs off the chart"));
    row->addWidget(clear);
    connect(clear, &QPushButton::clicked, this, &ConvergenceChart::clearRuns);
    layout->addLayout(row);
    connect(save, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export the chart"), "convergence.png", tr("PNG (*.png);;SVG (*.svg);;CSV (*.csv)"));
        if (p.isEmpty()) return;
        QString err;
        const bool ok = p.endsWith(".csv", Qt::CaseInsensitive) ? exportCsv(p, &err) : exportImage(p, &err);
        if (!ok) QMessageBox::warning(this, tr("Export"), err);
    });
    timer_ = new QTimer(this);
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, &ConvergenceChart::flush);
    timer_->start();
}

void ConvergenceChart::beginRun(const QString& label, int plannedIterations) {
    flush();
    // Keep the last four runs, faded.
    while (runs_.size() >= 5) {
        chart_->removeSeries(runs_.front().best);
        chart_->removeSeries(runs_.front().mean);
        runs_.erase(runs_.begin());
    }
    for (auto& r : runs_) {
        QPen p = r.best->pen();
        p.setColor(QColor(150, 150, 150));
        r.best->setPen(p);
        r.mean->setVisible(false);
    }
    Run run;
    run.label = QString("%1. %2").arg(++runCount_).arg(label);
    run.plannedIterations = plannedIterations;
    run.best = new QLineSeries;
    run.best->setName(run.label + tr(" best"));
    run.mean = new QLineSeries;
    run.mean->setName(run.label + tr(" mean"));
    QPen meanPen(kMeanColour);
    meanPen.setStyle(Qt::DashLine);
    run.mean->setPen(meanPen);
    chart_->addSeries(run.best);
    run.best->attachAxis(x_);
    run.best->attachAxis(y_);
    chart_->addSeries(run.mean);
    run.mean->attachAxis(x_);
    run.mean->attachAxis(meanAxis_);
    runs_.push_back(run);
    updateLegend();
    startedMs_ = QDateTime::currentMSecsSinceEpoch();
}

void ConvergenceChart::updateLegend() {
    // One run: the axes' titles, in the curves' colours, say which is which, and a legend at the side took a third
    // of the dock's width (the mean axis's labels were elided to "1..."). Several: a line for each run's best,
    // named by the run (only the current run shows its mean, named by its axis).
    QLegend* legend = chart_->legend();
    legend->setVisible(runs_.size() >= 2);
    // Runs of the same optimiser and seed read alike ("gepso seed 1" each time the mission was edited and planned
    // again): each is told by where it ended.
    for (const Run& r : runs_) {
        QString label = r.label;
        if (!r.reports.empty()) {
            const Fitness& b = r.reports.back().best;
            label += b.rankedBy() == RankedBy::Cost           ? tr(": best %1").arg(b.rankedValue(), 0, 'f', 2)
                     : b.rankedBy() == RankedBy::BandViolation ? tr(": best %1 m outside the band").arg(b.rankedValue(), 0, 'f', 2)
                                                               : tr(": best %1 m in collision").arg(b.rankedValue(), 0, 'f', 2);
        }
        for (QLegendMarker* m : legend->markers(r.mean)) m->setVisible(false);
        for (QLegendMarker* m : legend->markers(r.best)) m->setLabel(label);
    }
}

QStringList ConvergenceChart::legendEntries() const {
    QStringList entries;
    if (!chart_->legend()->isVisible()) return entries;
    for (const Run& r : runs_)
        for (QLegendMarker* m : chart_->legend()->markers(r.best)) entries << m->label();
    return entries;
}

void ConvergenceChart::addReport(const IterationReport& r) { pending_.push_back(r); }

void ConvergenceChart::flush() {
    if (pending_.empty() || runs_.empty()) return;
    Run& run = runs_.back();
    run.reports.insert(run.reports.end(), pending_.begin(), pending_.end());
    pending_.clear();
    // One replace per redraw: QXYSeries::append updates the chart item point by point, which made each flush
    // cost more than the last (0.8 s after 2000 iterations, bench_gui). Beyond kMaxPlotted points the curves are
    // thinned to every k-th iteration, always keeping the latest.
    const size_t n = run.reports.size(), stride = std::max<size_t>(1, (n + kMaxPlotted - 1) / kMaxPlotted);
    // The best under the cost it is ranked by now (J, or metres outside the band or in collision), from the
    // iteration it reached that cost: it never rises there; numbers under an earlier cost are in other units.
    const RankedBy rankedBy = run.reports.back().best.rankedBy();
    size_t from = n - 1;
    while (from > 0 && run.reports[from - 1].best.rankedBy() == rankedBy) --from;
    QList<QPointF> best, mean;
    best.reserve(qsizetype(n / stride + 2));
    mean.reserve(qsizetype(n / stride + 2));
    for (size_t i = 0; i < n; i += stride) {
        const IterationReport& r = run.reports[i];
        if (i >= from) best.append(QPointF(r.iteration, r.best.rankedValue()));
        mean.append(QPointF(r.iteration, std::max(r.meanFitness, kLogFloor)));
    }
    if ((n - 1) % stride != 0) {
        const IterationReport& r = run.reports.back();
        best.append(QPointF(r.iteration, r.best.rankedValue()));
        mean.append(QPointF(r.iteration, std::max(r.meanFitness, kLogFloor)));
    }
    run.best->replace(best);
    run.mean->replace(mean);
    // Axes: the current run's (its budget, or its iterations if it ran past them); the cost from its lowest best
    // to a little above its highest, so the best curve's fall stays readable even when the mean is far above
    // it. Earlier runs are drawn clipped to that: a long earlier run must not squeeze this one against x = 0.
    double xMax = std::max(1.0, double(run.plannedIterations)), yMin = 1e300, yMax = -1e300, meanMin = 1e300, meanMax = 0;
    for (size_t i = 0; i < n; ++i) {
        const IterationReport& r = run.reports[i];
        xMax = std::max(xMax, double(r.iteration));
        if (i < from) continue;
        yMin = std::min(yMin, r.best.rankedValue());
        yMax = std::max(yMax, r.best.rankedValue());
    }
    for (const auto& r : run.reports) {
        meanMin = std::min(meanMin, std::max(r.meanFitness, kLogFloor));
        meanMax = std::max(meanMax, std::max(r.meanFitness, kLogFloor));
    }
    // A best that has not moved (or barely) still gets a readable span: a thousandth of its size each side, not
    // the microscopic one its own range gives (ticks read "77.869677, 77.869678, ...", and their width elided the
    // mean axis's title).
    const double pad = std::max({1e-6, (yMax - yMin) * 0.08, 1e-3 * std::max(std::abs(yMin), std::abs(yMax))});
    x_->setRange(0, xMax);
    // A cost is not negative: the axis stops at 0 rather than pad below a best near it.
    y_->setRange(yMin >= 0 ? std::max(0.0, yMin - pad) : yMin - pad, yMax + pad);
    y_->applyNiceNumbers();
    if (yMin >= 0 && y_->min() < 0) y_->setMin(0);
    // Decimals enough to tell the ticks apart as the best's range narrows.
    const double span = y_->max() - y_->min();
    y_->setLabelFormat(QString("%.%1f").arg(std::clamp(int(std::ceil(-std::log10(span / 4))), 0, 6)));
    meanAxis_->setRange(std::pow(10, std::floor(std::log10(meanMin))), std::pow(10, std::ceil(std::log10(meanMax * 1.0001))));
    const IterationReport& last = run.reports.back();
    const double seconds = std::max(1e-3, (QDateTime::currentMSecsSinceEpoch() - startedMs_) / 1000.0);
    const QString iteration = run.plannedIterations > 0 ? tr("%1 of %2").arg(last.iteration).arg(run.plannedIterations) : QString::number(last.iteration);
    termsLines_ = {tr("Iteration %1, %2 evaluations, %3 a second").arg(iteration).arg(last.evaluations).arg(double(last.evaluations) / seconds, 0, 'f', 0),
                   rankedBy == RankedBy::Cost            ? tr("Best %1 (feasible)").arg(last.best.rankedValue(), 0, 'f', 3)
                   : rankedBy == RankedBy::BandViolation ? tr("Best %1 m outside the band (cost %2)").arg(last.best.rankedValue(), 0, 'f', 3).arg(last.best.total, 0, 'f', 2)
                                                         : tr("Best %1 m in collision: UNSAFE (cost %2)").arg(last.best.rankedValue(), 0, 'f', 3).arg(last.best.total, 0, 'f', 2),
                   termsText(last.best.terms)};
    showTerms();
    updateLegend();
}

void ConvergenceChart::showTerms() {
    // A line each, cut with an ellipsis to the label's width (wrapped, the text ran past the label's fixed height
    // and lost its first and last lines); the whole in the tooltip.
    QStringList shown;
    for (const QString& line : termsLines_) shown << terms_->fontMetrics().elidedText(line, Qt::ElideRight, std::max(1, terms_->width()));
    terms_->setText(shown.join('\n'));
    terms_->setToolTip(termsLines_.join('\n'));
}

QString ConvergenceChart::termsShown() const { return terms_->text(); }

QString ConvergenceChart::termsText(const FitnessTerms& terms) {
    QStringList parts;
    for (const FitnessTerm& t : terms)
        parts << QString("%1 %2").arg(std::strcmp(t.name, "alt") == 0 ? tr("altitude") : QString::fromUtf8(t.name)).arg(t.value, 0, 'f', 2);
    return parts.join(", ");
}

void ConvergenceChart::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    showTerms();
}

double ConvergenceChart::xAxisMax() const { return x_->max(); }
double ConvergenceChart::yAxisMin() const { return y_->min(); }
double ConvergenceChart::yAxisMax() const { return y_->max(); }

void ConvergenceChart::clearRuns() {
    flush();
    for (auto& r : runs_) {
        chart_->removeSeries(r.best);
        chart_->removeSeries(r.mean);
        delete r.best;
        delete r.mean;
    }
    runs_.clear();
    pending_.clear();
    runCount_ = 0;
    updateLegend();
    termsLines_ = {tr("No run yet.")};
    showTerms();
}

int ConvergenceChart::pointCount() const { return runs_.empty() ? 0 : int(runs_.back().reports.size()); }

bool ConvergenceChart::exportCsv(const QString& path, QString* error) const {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error) *error = path + ": " + f.errorString();
        return false;
    }
    // best is under ranked_by (convergence.csv's columns).
    // One column per term, named as the first run's cost names them.
    FitnessTerms names;
    for (const auto& run : runs_)
        if (!run.reports.empty() && names.size() == 0) names = run.reports.front().best.terms;
    QString header = "run,iteration,evaluations,ranked_by,best,mean";
    for (const FitnessTerm& t : names) header += QString(",") + t.name;
    f.write((header + ",feasible\n").toUtf8());
    for (const auto& run : runs_)
        for (const auto& r : run.reports) {
            QString row = QString("%1,%2,%3,%4,%5,%6").arg(run.label).arg(r.iteration).arg(r.evaluations)
                              .arg(toString(r.best.rankedBy())).arg(r.best.rankedValue(), 0, 'f', 6).arg(r.meanFitness, 0, 'f', 6);
            for (const FitnessTerm& t : names) row += QString(",%1").arg(r.best.terms.value(t.name), 0, 'f', 6);
            f.write((row + QString(",%1\n").arg(r.best.feasible ? 1 : 0)).toUtf8());
        }
    return true;
}

bool ConvergenceChart::exportImage(const QString& path, QString* error) {
    flush();
    if (path.endsWith(".svg", Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(view_->size());
        svg.setViewBox(view_->rect());
        QPainter p(&svg);
        view_->render(&p);
        return true;
    }
    if (!view_->grab().save(path)) {
        if (error) *error = path + ": cannot be written";
        return false;
    }
    return true;
}

} // namespace fp
