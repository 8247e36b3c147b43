#pragma once

#include "export/WaypointsWriter.h"

#include <QDialog>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QLabel;

namespace fp {

struct PlanResult;

// Export of a plan: one Mission Planner file per drone (named after the drone), the altitude frame, an optional
// cruise speed, a preview of the rows exactly as they will be written; a plan not ready to fly (unsafe, or
// collision-free but outside the band) is refused unless the operator ticks the override, and the dialog says why.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(std::shared_ptr<const PlanResult> plan, QWidget* parent = nullptr);
    WaypointsOptions options() const;
    QString folder() const;
    void setFolder(const QString& dir);
    bool overrideUnsafe() const;
    QString previewText() const;
    QComboBox* frameBox() const { return frame_; }
    QCheckBox* speedBox() const { return useSpeed_; }
    QPushButton* exportButton() const { return ok_; }
    QCheckBox* overrideBox() const { return override_; }
    QString flightText() const;
    QString warningText() const;  // why the plan needs the override (empty for a plan ready to fly)
    QString frameNoteText() const;  // what the chosen altitude frame means for the ground stations (may be empty)

private:
    void refresh();
    std::shared_ptr<const PlanResult> plan_;
    QComboBox *frame_, *drone_;
    QCheckBox* useSpeed_;
    QDoubleSpinBox* speed_;
    QLineEdit* folder_;
    QPlainTextEdit* preview_;
    QCheckBox* override_;
    QLabel* warning_;
    QLabel* flight_;  // flight time and the flight model's verdict
    QLabel* frameNote_;
    QPushButton* ok_;
};

} // namespace fp
