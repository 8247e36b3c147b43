#pragma once

#include "plan/FlightCheck.h"

#include <QDialog>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QTimeEdit;
class QPushButton;
class QLabel;

namespace fp {

struct PlanResult;

// Export of a plan: one Mission Planner file per drone (named after the drone), the altitude frame, an optional
// cruise speed, the start time (UTC: the drones wait at their slots for it, so they can be switched to AUTO one by
// one beforehand), a preview of the rows exactly as they will be written and the flown figures of those rows; a
// plan not ready to fly is refused unless the operator ticks the override, and the dialog says why.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(std::shared_ptr<const PlanResult> plan, QWidget* parent = nullptr);
    FlightCheckOptions options() const;
    // The plan as these options export it (its schedule, flight and verdict made again for them).
    std::shared_ptr<const PlanResult> exported() const { return exported_; }
    QTimeEdit* startEdit() const { return start_; }
    QString startText() const;  // when to switch the drones on, and any warning about the chosen time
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
    std::shared_ptr<const PlanResult> exported_;
    QComboBox *frame_, *drone_;
    QCheckBox* useSpeed_;
    QDoubleSpinBox* speed_;
    QTimeEdit* start_;
    QLabel* startNote_;
    QLineEdit* folder_;
    QPlainTextEdit* preview_;
    QCheckBox* override_;
    QLabel* warning_;
    QLabel* flight_;  // flight time and the flight model's verdict
    QLabel* frameNote_;
    QPushButton* ok_;
};

} // namespace fp
