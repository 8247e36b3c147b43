#pragma once

#include "plan/FlightCheck.h"
#include "planning/PlanExport.h"

#include <QDateTime>
#include <QDialog>

#include <functional>
#include <optional>
#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QTimeEdit;
class QPushButton;
class QLabel;
class QTimer;

namespace fp {

struct PlanResult;
class ExportScheduler;

// Export of a plan: one Mission Planner file per drone (named after the drone), the altitude frame, an optional
// cruise speed, the start time (UTC: the drones wait at their slots for it, so they can be switched to AUTO one by
// one beforehand), a preview of the rows exactly as they will be written and the flown figures of those rows; a
// plan not ready to fly is refused unless the operator ticks the override, and the dialog says why.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    // utcNow: the clock the dialog reads for its default start and for how far off the start is (the system's
    // UTC time unless a test gives its own).
    using Clock = std::function<QDateTime()>;
    ExportDialog(std::shared_ptr<const PlanResult> plan, QWidget* parent = nullptr, Clock utcNow = {});
    ~ExportDialog() override;
    FlightCheckOptions options() const;
    // The plan as these options export it (its schedule, flight and verdict made again for them) and the geofence
    // its files carry: made once for each set of options the operator chooses, on the scheduler's thread, and what
    // File > Export writes. While previewPending() it is the last options' (or null), and Export waits.
    std::shared_ptr<const PlanResult> exported() const { return scheduled_.plan; }
    const ScheduledExport& scheduled() const { return scheduled_; }
    bool previewPending() const;
    // Blocks until the preview for the options now has arrived and is shown (tests, the automation probe):
    // deterministic, no timeout.
    void waitForPreview();
    ExportScheduler* scheduler() const { return scheduler_; }
    QTimeEdit* startEdit() const { return start_; }
    QString startText() const;  // when to switch the drones on, and any warning about the chosen time
    QLabel* startNote() const { return startNote_; }
    bool startTooSoon() const { return startTooSoon_; }
    // The note again for the clock's time now: the open dialog does it every second (startClock()), so a start
    // that was far enough off when the dialog opened is warned about once it is not.
    void updateStartNote();
    QTimer* startClock() const { return startClock_; }
    // The least time between now and the start that the dialog does not warn about: the take-off and margin of
    // the schedule, and a minute for a person to switch the drones to AUTO one after another.
    static constexpr int kHandSwitchOnS = 60;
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
    // How many obstacles the .plan's geofence leaves out, how near the nearest of them is to the paths and why
    // that is safe (empty when the fence holds every obstacle): ExportFence::note, as the CLI says it.
    QString fenceNoteText() const;

protected:
    void showEvent(QShowEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    void refresh();
    // The least height at which the wrapped notes (start, frame, flight, verdict) have their lines: they need more
    // the narrower the dialog and the longer their text, which changes with the options. A dialog left at its
    // first size hint drew the flight figures and the verdict over the row preview at 1280x800.
    void keepTextsClear();
    bool fitting_ = false;
    std::shared_ptr<const PlanResult> plan_;
    ExportScheduler* scheduler_ = nullptr;
    ScheduledExport scheduled_;
    std::optional<FlightCheckOptions> requestedFor_;  // the options last sent to the scheduler
    QComboBox *frame_, *drone_;
    QCheckBox* useSpeed_;
    QDoubleSpinBox* speed_;
    QTimeEdit* start_;
    QLabel* startNote_;
    QTimer* startClock_;
    Clock now_;
    bool startTooSoon_ = false;
    QLineEdit* folder_;
    QPlainTextEdit* preview_;
    QCheckBox* override_;
    QLabel* warning_;
    QLabel* flight_;  // flight time and the flight model's verdict
    QLabel* frameNote_;
    QLabel* fenceNote_;
    QPushButton* ok_;
};

} // namespace fp
