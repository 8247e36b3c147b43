#pragma once

#include "mission/Mission.h"

#include <QDialog>

#include <atomic>
#include <memory>

class QChartView;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace fp {

struct StudyResult;
class StudyController;

// The paper's comparison, from the app: choose the algorithms and their parameters (several readings of one
// algorithm side by side: a row each, as the CLI's "gepso+inertia=constant" tokens), the runs and the budget,
// watch the progress, read the mean curves and the summary (the same study as `formation-planner-cli compare`).
// The first checked row is the reference of the p-values. Runs on planning/StudyController's thread; Cancel stops
// between runs' iterations.
class ComparisonDialog : public QDialog {
    Q_OBJECT
public:
    ComparisonDialog(const Mission& mission, QWidget* parent = nullptr);
    ~ComparisonDialog() override;
    void setRuns(int runs);
    void setBudget(int roundsOrEvaluations);  // the "Rounds or evaluations a run" box
    // Rows for these algorithm tokens ("gepso", "gepso+inertia=constant"), all checked; other rows go.
    void setAlgorithms(const QStringList& tokens);
    // The checked rows as study tokens, in order; empty with *error naming the row and the parameter when one
    // is not valid for its algorithm.
    QStringList algorithmTokens(QString* error) const;
    // Starts the study; false (and the reason shown in the dialog) when the rows are not valid.
    bool start();
    QString errorText() const;
    bool isRunning() const;
    std::shared_ptr<const StudyResult> result() const { return result_; }
    QTableWidget* summaryTable() const { return table_; }
    // Save results...: into folder, the files `formation-planner-cli compare --out` writes, by the same writers
    // (summary.csv, curves.csv, summary.md), and the chart as shown, convergence.png and convergence.svg; each
    // file atomically. False with *error naming the file when one cannot be written or there is no result.
    bool saveResults(const QString& folder, QString* error);
    QString chartTitle() const;

signals:
    void finished();

private:
    void showResult();
    Mission mission_;
    void addRow(const QString& algorithm, const QString& parameters, bool checked);
    QTableWidget* variants_;
    QLabel* error_;
    QSpinBox *runs_, *budget_;
    QComboBox* mode_;
    QProgressBar* progress_;
    QPushButton *run_, *cancel_, *save_;
    QChartView* chart_;
    QTableWidget* table_;
    StudyController* study_;
    std::shared_ptr<const StudyResult> result_;
    QString reference_;
};

} // namespace fp
