#pragma once

#include "optim/Optimizer.h"

#include <QColor>
#include <QWidget>

#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QLogValueAxis;
class QLabel;
class QTimer;

namespace fp {

// Best cost (left axis) and the swarm's mean (right, log axis) per iteration as they arrive, batched on a timer so the GUI redraws ten times a second
// whatever the optimiser's pace; the axes follow the data; the best's cost terms and the pace are shown
// beside it. Earlier runs stay on the chart, faded, for comparison; the chart exports to PNG, SVG and CSV.
class ConvergenceChart : public QWidget {
    Q_OBJECT
public:
    explicit ConvergenceChart(QWidget* parent = nullptr);

    // plannedIterations: the run's budget, so the x axis spans the whole run from its start (0: follow the data).
    void beginRun(const QString& label, int plannedIterations = 0);
    void addReport(const IterationReport& r);   // queued until the next redraw
    void flush();                                // redraw now (the timer calls it)
    int pointCount() const;
    int runCount() const { return int(runs_.size()); }
    void clearRuns();
    // What the legend lists (nothing while it is hidden: a single run).
    QStringList legendEntries() const;
    // The text under the chart as shown (kTermsLines lines, each cut to the width) and in full (its tooltip).
    QString termsShown() const;
    static constexpr int kTermsLines = 3;
    // A cost's terms as the app shows them: "range 12.30, safe 0.00, altitude 1.25, mission 3.10" (the cost's
    // names, "alt" spelt out), in the cost's order.
    static QString termsText(const FitnessTerms& terms);
    double xAxisMax() const;
    double yAxisMin() const;
    double yAxisMax() const;
    bool exportCsv(const QString& path, QString* error) const;
    bool exportImage(const QString& path, QString* error);   // .png or .svg by extension

private:
    struct Run {
        QString label;
        std::vector<IterationReport> reports;
        QLineSeries* best = nullptr;
        QLineSeries* mean = nullptr;
        int plannedIterations = 0;
    };
    void updateLegend();
    void showTerms();
    void resizeEvent(QResizeEvent* e) override;
    QStringList termsLines_;
    QChart* chart_;
    QChartView* view_;
    QValueAxis *x_, *y_;
    QLogValueAxis* meanAxis_;
    int runCount_ = 0;
    static constexpr double kLogFloor = 1e-9;  // a log axis cannot show 0
    static constexpr size_t kMaxPlotted = 2000;  // points per curve; more than a dock's width in pixels
    inline static const QColor kMeanColour{90, 130, 200};
    QLabel* terms_;
    QTimer* timer_;
    std::vector<Run> runs_;
    std::vector<IterationReport> pending_;
    qint64 startedMs_ = 0;
};

} // namespace fp
