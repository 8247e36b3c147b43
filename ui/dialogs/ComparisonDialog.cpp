#include "dialogs/ComparisonDialog.h"

#include "planning/StudyController.h"

#include "text/AlgorithmText.h"

#include "io/AtomicFile.h"
#include "optim/Optimizer.h"
#include "study/Study.h"
#include "study/StudyReport.h"

#include <QChart>
#include <QChartView>
#include <QBuffer>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QPainter>
#include <QSvgGenerator>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

namespace fp {

ComparisonDialog::ComparisonDialog(const Mission& mission, QWidget* parent) : QDialog(parent), mission_(mission) {
    study_ = new StudyController(this);
    setWindowTitle(tr("Compare optimisers on this mission"));
    auto* layout = new QVBoxLayout(this);
    // One row per algorithm reading: checked to run, the algorithm, its parameters (key=value, separated by
    // commas or spaces; empty for the defaults). The paper's four are checked to start with.
    variants_ = new QTableWidget(0, 3);
    variants_->setHorizontalHeaderLabels({tr("Run"), tr("Algorithm"), tr("Parameters (key=value, ...)")});
    variants_->horizontalHeaderItem(0)->setToolTip(tr("Ticked rows take part in the comparison"));
    variants_->horizontalHeaderItem(1)->setToolTip(tr("The optimiser (docs/planner.md describes each)"));
    variants_->horizontalHeaderItem(2)->setToolTip(tr("The optimiser's parameters as key=value, separated by commas; empty for its defaults "
                                                      "(GEPSO's are Table 1's symbols: psi, w1 .. w5, alpha1 .. alpha3, phi1 .. phi4, r1 .. r4)"));
    variants_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    variants_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
    variants_->verticalHeader()->setVisible(false);
    // Minimum heights that fit the dialog, with its title bar, on a 1280 x 800 screen (tst_gui_plan checks under Xvfb);
    // a taller window gives the room to the chart.
    variants_->setMinimumHeight(110);
    for (const auto& n : optimizerNames()) {
        const QString name = QString::fromStdString(n);
        addRow(name, QString(), name == "gepso" || name == "pso" || name == "theta-pso" || name == "tlbo");
    }
    layout->addWidget(variants_);
    auto* rowButtons = new QHBoxLayout;
    auto* addVariant = new QPushButton(tr("Add a variant"));
    addVariant->setToolTip(tr("Another row for the selected algorithm, to compare it with other parameters"));
    auto* removeVariant = new QPushButton(tr("Remove row"));
    removeVariant->setToolTip(tr("Take the selected row out of the comparison"));
    rowButtons->addWidget(addVariant);
    rowButtons->addWidget(removeVariant);
    rowButtons->addStretch();
    layout->addLayout(rowButtons);
    connect(addVariant, &QPushButton::clicked, this, [this] {
        const int r = std::max(0, variants_->currentRow());
        auto* box = qobject_cast<QComboBox*>(variants_->cellWidget(r, 1));
        addRow(box ? box->currentText() : QString("gepso"), QString(), true);
        variants_->setCurrentCell(variants_->rowCount() - 1, 2);
        variants_->editItem(variants_->item(variants_->rowCount() - 1, 2));
    });
    connect(removeVariant, &QPushButton::clicked, this, [this] {
        if (variants_->currentRow() >= 0) variants_->removeRow(variants_->currentRow());
    });
    error_ = new QLabel;
    error_->setWordWrap(true);
    error_->setStyleSheet("color: #b00020");
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(error_);
    auto* form = new QFormLayout;
    runs_ = new QSpinBox;
    runs_->setRange(1, 1000);
    runs_->setValue(30);
    runs_->setToolTip(tr("How many times each optimiser is run, with seeds 1, 2, .. (the same seeds and start points for all; the paper runs 30)"));
    mode_ = new QComboBox;
    mode_->addItems({tr("equal iterations"), tr("equal evaluations")});
    mode_->setToolTip(tr("Equal iterations: every optimiser runs as many rounds (the paper's way); equal evaluations: every optimiser "
                         "may compute the cost as many times (fairer to those that evaluate more a round)"));
    budget_ = new QSpinBox;
    budget_->setRange(1, 100000000);
    budget_->setValue(mission.optimizer.iterations);
    budget_->setToolTip(tr("How many rounds, or how many cost evaluations, each run may take"));
    connect(mode_, &QComboBox::currentIndexChanged, this, [this](int m) {
        budget_->setValue(m == 0 ? mission_.optimizer.iterations : mission_.optimizer.particles * (mission_.optimizer.iterations + 1));
    });
    form->addRow(tr("Runs of each (seeds 1 ..)"), runs_);
    form->addRow(tr("Compare at"), mode_);
    form->addRow(tr("Rounds or evaluations a run"), budget_);
    layout->addLayout(form);
    progress_ = new QProgressBar;
    layout->addWidget(progress_);
    chart_ = new QChartView(new QChart);
    chart_->setMinimumSize(700, 240);
    chart_->setRenderHint(QPainter::Antialiasing);
    layout->addWidget(chart_, 1);
    table_ = new QTableWidget(0, 7);
    table_->setHorizontalHeaderLabels({tr("Algorithm"), tr("Mean cost"), tr("Spread (std)"), tr("Best cost"), tr("Safe, in band"),
                                       tr("Settles at round"), tr("p vs first")});
    const char* resultTips[7] = {
        "The optimiser and its parameters",
        "The final cost averaged over the runs (lower is better; Eq. 15's sum of the four terms)",
        "The standard deviation of the final costs over the runs: how much a run's result depends on its seed",
        "The lowest final cost of any run",
        "Runs whose plan is clear of every obstacle and inside the altitude band, of all runs",
        "The first round after which the mean cost stays within 0.5% of its final value",
        "Wilcoxon rank-sum p-value of the final costs against the first row's (below 0.05: a real difference)"};
    for (int c = 0; c < 7; ++c) table_->horizontalHeaderItem(c)->setToolTip(tr(resultTips[c]));
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setMinimumHeight(110);
    layout->addWidget(table_);
    auto* buttons = new QHBoxLayout;
    run_ = new QPushButton(tr("Run"));
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setEnabled(false);
    save_ = new QPushButton(tr("Save results..."));
    save_->setObjectName("saveComparison");
    save_->setEnabled(false);
    save_->setToolTip(tr("Write the table and the chart into a folder: summary.csv, curves.csv and summary.md as formation-planner-cli "
                         "compare writes them, and the chart as convergence.png and convergence.svg"));
    auto* close = new QPushButton(tr("Close"));
    run_->setToolTip(tr("Run every ticked row on this mission, in parallel over the cores"));
    cancel_->setToolTip(tr("Stop the comparison after the runs under way"));
    close->setToolTip(tr("Close the comparison"));
    progress_->setToolTip(tr("Runs finished of all"));
    buttons->addStretch();
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addWidget(save_);
    buttons->addWidget(close);
    layout->addLayout(buttons);
    connect(run_, &QPushButton::clicked, this, &ComparisonDialog::start);
    connect(cancel_, &QPushButton::clicked, this, [this] { study_->cancel(); });
    connect(study_, &StudyController::progressed, progress_, [this](int done, int) { progress_->setValue(done); });
    connect(study_, &StudyController::finished, this, [this](std::shared_ptr<const StudyResult> r) {
        result_ = std::move(r);
        run_->setEnabled(true);
        cancel_->setEnabled(false);
        showResult();
        save_->setEnabled(result_ && result_->ok);
        emit finished();
    });
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    // Wide enough for the summary's headers, within a 1280 x 800 screen.
    resize(980, 720);
    connect(save_, &QPushButton::clicked, this, [this] {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Save the comparison's results into"), QDir::homePath());
        if (folder.isEmpty()) return;
        QString err;
        if (saveResults(folder, &err)) {
            error_->setStyleSheet(QString());
            error_->setText(tr("Saved summary.csv, curves.csv, summary.md, convergence.png and convergence.svg in %1").arg(QDir::toNativeSeparators(folder)));
        } else {
            error_->setStyleSheet("color: #b00020");
            error_->setText(err);
        }
    });
}

void ComparisonDialog::setBudget(int roundsOrEvaluations) { budget_->setValue(roundsOrEvaluations); }

QString ComparisonDialog::chartTitle() const { return chart_->chart()->title(); }

bool ComparisonDialog::saveResults(const QString& folder, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!result_ || !result_->ok) return fail(tr("There is no result to save yet: Run the comparison first."));
    if (!QDir().mkpath(folder)) return fail(tr("%1: the folder cannot be made; choose another.").arg(QDir::toNativeSeparators(folder)));
    const QDir dir(folder);
    auto write = [&](const QString& name, const std::string& bytes) {
        std::string why;
        if (writeFileAtomically(dir.filePath(name).toStdString(), bytes, &why)) return true;
        return fail(tr("%1 was not saved: %2").arg(QDir::toNativeSeparators(dir.filePath(name)), QString::fromStdString(why)));
    };
    // The command line's writers, so the files are the ones `compare --out` writes for the same study.
    const auto curves = studyCurves(*result_);
    const auto summary = studySummary(*result_, reference_.toStdString());
    if (!write("summary.csv", summaryCsv(summary)) || !write("curves.csv", curvesCsv(curves)) ||
        !write("summary.md", summaryMarkdown(*result_, summary, reference_.toStdString())))
        return false;
    // The chart as the dialog shows it (its own axes and legend), not the CLI's SVG drawing.
    QByteArray png;
    {
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        if (!chart_->grab().save(&buffer, "PNG")) return fail(tr("convergence.png could not be drawn."));
    }
    QByteArray svg;
    {
        QBuffer buffer(&svg);
        buffer.open(QIODevice::WriteOnly);
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(chart_->size());
        generator.setViewBox(chart_->rect());
        generator.setTitle(chart_->chart()->title());
        generator.setDescription(tr("Formation Planner: comparison of optimisers on %1").arg(QString::fromStdString(result_->missionName)));
        QPainter painter(&generator);
        chart_->render(&painter);
    }
    return write("convergence.png", png.toStdString()) && write("convergence.svg", svg.toStdString());
}

ComparisonDialog::~ComparisonDialog() = default;

bool ComparisonDialog::isRunning() const { return study_->isRunning(); }  // the controller cancels the study and waits for its thread

void ComparisonDialog::setRuns(int runs) { runs_->setValue(runs); }

void ComparisonDialog::addRow(const QString& algorithm, const QString& parameters, bool checked) {
    const int r = variants_->rowCount();
    variants_->insertRow(r);
    auto* run = new QTableWidgetItem;
    run->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    run->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    variants_->setItem(r, 0, run);
    auto* box = new QComboBox;
    for (const auto& n : optimizerNames()) box->addItem(QString::fromStdString(n));
    box->setCurrentText(algorithm);
    describeAlgorithms(box);
    box->setToolTip(tr("The optimiser this row runs: %1").arg(algorithmDescription(algorithm)));
    connect(box, &QComboBox::currentTextChanged, box, [box](const QString& t) {
        box->setToolTip(QObject::tr("The optimiser this row runs: %1").arg(algorithmDescription(t)));
    });
    variants_->setCellWidget(r, 1, box);
    auto* params = new QTableWidgetItem(parameters);
    params->setToolTip(tr("For example inertia=constant, psi=0.8 (GEPSO) or start_sigma=0.01 (CMA-ES); "
                          "a wrong key is named with the keys the algorithm knows"));
    variants_->setItem(r, 2, params);
}

void ComparisonDialog::setAlgorithms(const QStringList& tokens) {
    variants_->setRowCount(0);
    for (const QString& t : tokens) {
        const int plus = t.indexOf('+');
        addRow(plus < 0 ? t : t.left(plus), plus < 0 ? QString() : t.mid(plus + 1).replace('+', ", "), true);
    }
}

QStringList ComparisonDialog::algorithmTokens(QString* error) const {
    QStringList tokens;
    for (int r = 0; r < variants_->rowCount(); ++r) {
        if (variants_->item(r, 0)->checkState() != Qt::Checked) continue;
        const QString name = qobject_cast<QComboBox*>(variants_->cellWidget(r, 1))->currentText();
        QString token = name;
        const QStringList parts = variants_->item(r, 2)->text().split(QRegularExpression("[,;\\s+]+"), Qt::SkipEmptyParts);
        for (const QString& part : parts) token += "+" + part.trimmed();
        // The checks the study itself makes, before any run starts: the token's syntax, then the algorithm's own
        // validation of every parameter (it names the bad key or value).
        std::string parsedName, json, err;
        if (!parseAlgorithmToken(token.toStdString(), parsedName, json, &err) ||
            !makeOptimizer(parsedName, mission_.optimizer.particles, mission_.optimizer.iterations, json, &err)) {
            if (error) *error = tr("Row %1 (%2): %3").arg(r + 1).arg(name, QString::fromStdString(err));
            return {};
        }
        if (tokens.contains(token)) {
            if (error) *error = tr("Row %1 repeats %2: give it other parameters or remove it").arg(r + 1).arg(token);
            return {};
        }
        tokens << token;
    }
    if (tokens.isEmpty() && error) *error = tr("Check at least one row to run");
    return tokens;
}

QString ComparisonDialog::errorText() const { return error_->text(); }

bool ComparisonDialog::start() {
    if (study_->isRunning()) return false;
    QString err;
    const QStringList tokens = algorithmTokens(&err);
    error_->setText(err);
    if (tokens.isEmpty()) return false;
    StudySpec spec;
    spec.algorithms.clear();
    for (const QString& t : tokens) spec.algorithms.push_back(t.toStdString());
    reference_ = tokens.front();
    spec.runs = runs_->value();
    if (mode_->currentIndex() == 0) spec.iterations = budget_->value();
    else spec.evaluations = budget_->value();
    progress_->setRange(0, int(spec.algorithms.size()) * spec.runs);
    progress_->setValue(0);
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    save_->setEnabled(false);
    study_->start(mission_, spec);
    return true;
}

void ComparisonDialog::showResult() {
    QChart* chart = chart_->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* a : chart->axes()) chart->removeAxis(a);
    table_->setRowCount(0);
    if (!result_ || !result_->ok) {
        chart->setTitle(result_ ? QString::fromStdString(result_->error) : tr("No result"));
        return;
    }
    const bool byEvaluations = result_->evaluationBudget > 0;
    const auto curves = studyCurves(*result_);
    const auto summary = studySummary(*result_, reference_.toStdString());
    chart->setTitle(tr("Mean best cost over %1 runs").arg(result_->algorithms.front().runs.size()));
    auto* x = new QValueAxis;
    x->setTitleText(byEvaluations ? tr("evaluations") : tr("iteration"));
    x->setLabelFormat("%d");
    double lo = 1e300, hi = -1e300, xMax = 1;
    for (const auto& c : curves)
        for (const auto& p : byEvaluations ? c.byEvaluations : c.byIteration) {
            lo = std::min(lo, p.mean);
            hi = std::max(hi, p.mean);
            xMax = std::max(xMax, p.x);
        }
    // Log-scaled where the curves span more than a factor of 20, as in the study's SVG.
    QAbstractAxis* y;
    if (lo > 0 && hi / lo > 20) {
        auto* ly = new QLogValueAxis;
        ly->setRange(lo * 0.9, hi * 1.1);
        y = ly;
    } else {
        auto* vy = new QValueAxis;
        vy->setRange(lo - 0.05 * (hi - lo + 1e-9), hi + 0.05 * (hi - lo + 1e-9));
        y = vy;
    }
    y->setTitleText(tr("best cost"));
    x->setRange(0, xMax);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (const auto& c : curves) {
        auto* s = new QLineSeries;
        s->setName(QString::fromStdString(c.algorithm));
        for (const auto& p : byEvaluations ? c.byEvaluations : c.byIteration) s->append(p.x, p.mean);
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
    }
    for (const auto& a : summary) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        const QString cells[7] = {QString::fromStdString(a.algorithm), QString::number(a.mean, 'f', 2), QString::number(a.stddev, 'f', 2),
                                  QString::number(a.best, 'f', 2), QString("%1/%2").arg(a.inBandRuns).arg(a.runs),
                                  QString::number(a.settleIteration),
                                  QString::fromStdString(a.algorithm) == reference_ ? QString("-") : QString::number(a.pValueVsReference, 'g', 3)};
        for (int c = 0; c < 7; ++c) table_->setItem(r, c, new QTableWidgetItem(cells[c]));
    }
}

} // namespace fp
