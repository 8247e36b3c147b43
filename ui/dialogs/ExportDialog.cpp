#include "dialogs/ExportDialog.h"
#include "dialogs/SectionClickSelects.h"
#include "planning/ExportScheduler.h"
#include "text/ProblemText.h"

#include "interop/WaypointsFile.h"
#include "plan/PlanFolder.h"
#include "plan/Planner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTimeEdit>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace fp {

namespace {
// The options that change the flight (a start, a speed, a frame): the same ones need no new schedule.
bool sameExportOptions(const FlightCheckOptions& a, const FlightCheckOptions& b) {
    return a.cruiseSpeedMps == b.cruiseSpeedMps && a.startSecondOfDay == b.startSecondOfDay && a.frame == b.frame &&
           a.requireStartTime == b.requireStartTime;
}
} // namespace

ExportDialog::ExportDialog(std::shared_ptr<const PlanResult> plan, QWidget* parent, Clock utcNow)
    : QDialog(parent), plan_(std::move(plan)), now_(utcNow ? std::move(utcNow) : Clock([] { return QDateTime::currentDateTimeUtc(); })) {
    setWindowTitle(tr("Export the drones' missions"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    frame_ = new QComboBox;
    frame_->addItem(tr("Relative to home (frame 3)"));
    frame_->addItem(tr("Absolute, above sea level (frame 0)"));
    frame_->addItem(tr("Above terrain (frame 10)"));
    frame_->setToolTip(tr("Relative: heights above each drone's home ground (the default). Absolute needs the site's stated height above sea level. "
                          "Above terrain needs terrain data on the autopilot, and the .plan in QGroundControl."));
    useSpeed_ = new QCheckBox(tr("Another cruise speed (the legs are scheduled again)"));
    useSpeed_->setToolTip(tr("The centroid's ground speed; each drone's leg speeds (a DO_CHANGE_SPEED before every leg) follow from it."));
    speed_ = new QDoubleSpinBox;
    speed_->setRange(0.2, 20);
    speed_->setSingleStep(0.5);
    speed_->setValue(plan_ && plan_->workspace ? plan_->workspace->flight.cruiseSpeedMps : 2.0);
    speed_->setSuffix(" m/s");
    speed_->setEnabled(false);
    speed_->setToolTip(tr("The formation centre's cruise speed over the ground, metres a second (the plan's own speed to start with)"));
    auto* speedRow = new QHBoxLayout;
    speedRow->addWidget(useSpeed_);
    speedRow->addWidget(speed_);
    start_ = new QTimeEdit;
    start_->setObjectName("exportStart");
    start_->setDisplayFormat("HH:mm:ss");
    start_->setTimeSpec(Qt::UTC);
    SectionClickSelects::install(start_);  // one click on the hours, then the six digits
    // A few minutes ahead, on a whole minute: time to carry the controllers out and switch the drones on.
    const QTime now = now_().toUTC().time();
    start_->setTime(QTime(now.hour(), now.minute()).addSecs(5 * 60));
    start_->setToolTip(tr("The UTC time of day the formation leaves its take-off spots together. Each drone waits for it at its own "
                          "spot after its take-off (a NAV_DELAY), so switch them to AUTO one after another beforehand, each once it "
                          "has GPS time. A time already past today means tomorrow."));
    startNote_ = new QLabel;
    startNote_->setObjectName("exportStartNote");
    startNote_->setWordWrap(true);
    startNote_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    startClock_ = new QTimer(this);
    startClock_->setObjectName("exportStartClock");
    startClock_->setInterval(1000);
    connect(startClock_, &QTimer::timeout, this, &ExportDialog::updateStartNote);
    startClock_->start();
    folder_ = new QLineEdit;
    folder_->setObjectName("exportFolder");
    folder_->setToolTip(tr("The folder the files go into: one .waypoints and one .plan per drone, plan.kml and MANIFEST.txt; "
                           "files an earlier plan wrote there and this one does not are removed"));
    auto* browse = new QPushButton(tr("Choose..."));
    browse->setToolTip(tr("Choose the folder the mission files go into"));
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(folder_, 1);
    folderRow->addWidget(browse);
    drone_ = new QComboBox;
    if (plan_ && plan_->workspace)
        for (const auto& d : plan_->workspace->drones)
            drone_->addItem(QString::fromStdString(waypointsFileName(d.name)));
    drone_->setToolTip(tr("Whose file the preview below shows, row by row as it will be written"));
    form->addRow(tr("Altitude frame"), frame_);
    form->addRow(tr("Cruise speed"), speedRow);
    form->addRow(tr("Start (UTC)"), start_);
    form->addRow(startNote_);  // the whole row: QFormLayout gave a note in the field column more height than its lines
    form->addRow(tr("Export to folder"), folderRow);
    form->addRow(tr("Show the file of"), drone_);
    layout->addLayout(form);
    frameNote_ = new QLabel;
    frameNote_->setObjectName("exportFrameNote");
    frameNote_->setWordWrap(true);
    layout->addWidget(frameNote_);
    preview_ = new QPlainTextEdit;
    preview_->setReadOnly(true);
    preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
    preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    preview_->setObjectName("exportPreview");
    // It scrolls: it gives up height to the notes under it on a short screen rather than be overlapped by them.
    preview_->setMinimumSize(760, 140);
    preview_->setToolTip(tr("The chosen drone's .waypoints file exactly as it will be written (QGC WPL 110: index, current, frame, "
                            "command, four parameters, latitude, longitude, altitude, autocontinue)"));
    layout->addWidget(preview_, 1);
    flight_ = new QLabel;
    flight_->setObjectName("exportFlight");
    flight_->setWordWrap(true);
    layout->addWidget(flight_);
    fenceNote_ = new QLabel;
    fenceNote_->setObjectName("exportFenceNote");
    fenceNote_->setWordWrap(true);
    fenceNote_->setStyleSheet("color: #a05000");
    fenceNote_->setToolTip(tr("Each drone's .plan carries the box as its geofence and, as exclusion circles, the obstacles nearest the "
                              "drones' paths, as many as the autopilot's fence store holds; plan.kml draws those apart from the rest"));
    layout->addWidget(fenceNote_);
    warning_ = new QLabel;
    warning_->setObjectName("exportWarning");
    warning_->setWordWrap(true);
    warning_->setStyleSheet("color: #c02020");
    override_ = new QCheckBox(tr("Export this unsafe plan anyway (for inspection, not for flight)"));
    override_->setObjectName("exportOverride");
    override_->setToolTip(tr("Write the files even though the plan is not ready to fly, to look at them in a ground station; "
                             "do not fly them"));
    layout->addWidget(warning_);
    layout->addWidget(override_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
    ok_ = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    ok_->setObjectName("exportOk");
    ok_->setToolTip(tr("Write the files into the folder (as one change: all of them or none)"));
    buttons->button(QDialogButtonBox::Cancel)->setToolTip(tr("Close without writing anything"));
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(useSpeed_, &QCheckBox::toggled, speed_, &QWidget::setEnabled);
    for (QObject* o : {static_cast<QObject*>(frame_), static_cast<QObject*>(drone_)})
        connect(qobject_cast<QComboBox*>(o), &QComboBox::currentIndexChanged, this, &ExportDialog::refresh);
    connect(useSpeed_, &QCheckBox::toggled, this, &ExportDialog::refresh);
    connect(speed_, &QDoubleSpinBox::valueChanged, this, &ExportDialog::refresh);
    connect(start_, &QTimeEdit::timeChanged, this, &ExportDialog::refresh);
    connect(override_, &QCheckBox::toggled, this, &ExportDialog::refresh);
    connect(folder_, &QLineEdit::textChanged, this, &ExportDialog::refresh);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Export to"), folder_->text());
        if (!d.isEmpty()) folder_->setText(d);
    });
    scheduler_ = new ExportScheduler(this);
    connect(scheduler_, &ExportScheduler::scheduled, this, [this](std::shared_ptr<const ScheduledExport> s) {
        scheduled_ = *s;
        refresh();
    });
    refresh();
}

ExportDialog::~ExportDialog() = default;

bool ExportDialog::previewPending() const {
    return requestedFor_ && (!scheduled_.plan || !sameExportOptions(scheduled_.plan->flightOptions, *requestedFor_));
}

void ExportDialog::waitForPreview() { scheduler_->waitUntilIdle(); }

FlightCheckOptions ExportDialog::options() const {
    FlightCheckOptions o;
    o.frame = AltitudeFrame(frame_->currentIndex());
    if (useSpeed_->isChecked()) o.cruiseSpeedMps = speed_->value();
    const QTime t = start_->time();
    o.startSecondOfDay = t.hour() * 3600 + t.minute() * 60 + t.second();
    return o;
}

QString ExportDialog::startText() const { return startNote_->text(); }

QString ExportDialog::folder() const { return folder_->text(); }
void ExportDialog::setFolder(const QString& dir) { folder_->setText(dir); }
bool ExportDialog::overrideUnsafe() const { return override_->isChecked(); }
QString ExportDialog::flightText() const { return flight_->text(); }
QString ExportDialog::previewText() const { return preview_->toPlainText(); }
QString ExportDialog::frameNoteText() const { return frameNote_->isVisibleTo(const_cast<ExportDialog*>(this)) ? frameNote_->text() : QString(); }

QString ExportDialog::fenceNoteText() const { return fenceNote_->isVisibleTo(const_cast<ExportDialog*>(this)) ? fenceNote_->text() : QString(); }

QString ExportDialog::warningText() const { return warning_->isVisibleTo(const_cast<ExportDialog*>(this)) ? warning_->text() : QString(); }

void ExportDialog::refresh() {
    const bool have = plan_ && plan_->workspace && plan_->status != PlanStatus::Invalid;
    if (!have) {
        scheduled_ = {};
        requestedFor_.reset();
    } else if (!requestedFor_ || !sameExportOptions(*requestedFor_, options())) {
        // The flight as it will be flown: the rows these options write, flown with the model, judged again; only
        // when the options change (the folder, the override and the drone shown do not change the flight), and on
        // the scheduler's thread (a long path's flight takes seconds). Until it is back the figures shown are the
        // last options' and Export waits.
        requestedFor_ = options();
        scheduler_->request(plan_, options());
    }
    const bool pending = previewPending();
    const std::shared_ptr<const PlanResult>& flown = scheduled_.plan;
    if (have && !flown) {
        flight_->setText(tr("Flying the plan as these options fly it..."));
    } else if (have) {
        const PlanResult* e = flown.get();
        FlightCheck check{e->schedule, {}};
        for (const auto& f : e->verdict.findings)
            if (f.severity != FindingSeverity::Note) check.findings.push_back(f);
        flight_->setText((pending ? tr("Flying the plan again for the options changed... Until then, the last options': ") : QString()) +
                         appTerms(flightSummary(check)));
        const int drone = drone_->currentIndex();
        if (drone >= 0 && size_t(drone) < e->schedule.items.size())
            preview_->setPlainText(QString::fromStdString(formatWaypoints(e->schedule.items[size_t(drone)])));
        // The geofence these files will carry, chosen from the paths as these options fly them.
        fenceNote_->setText(appTerms(scheduled_.fence.note));
    }
    fenceNote_->setVisible(have && !fenceNote_->text().isEmpty());
    updateStartNote();
    const bool safe = flown && flown->status == PlanStatus::ReadyToFly;
    warning_->setVisible(have && flown && !safe);
    override_->setVisible(have && flown && !safe);
    if (have && flown && !safe) {
        // The same override as for an unsafe plan, saying which of the verdict's levels it overrides and why.
        const QString why = appTerms(flown->message);
        if (flown->status == PlanStatus::NotReady) {
            warning_->setText(why);
            override_->setText(tr("Export it anyway: I have read why it is not ready to fly"));
        } else if (flown->status == PlanStatus::Cancelled) {
            warning_->setText(tr("This plan was cancelled: %1").arg(why));
            override_->setText(tr("Export the best path so far anyway (for inspection, not for flight)"));
        } else {
            warning_->setText(tr("This plan is NOT safe: %1").arg(why));
            override_->setText(tr("Export this unsafe plan anyway (for inspection, not for flight)"));
        }
    }
    // What the frame means for the readers (docs/interop.md), and the absolute frame only on a stated datum.
    QString note;
    bool frameRefused = false;
    if (have && options().frame == AltitudeFrame::AboveTerrain) {
        note = tr("Frame 10 (above terrain): QGroundControl loads a frame-10 .waypoints but reads every row except the take-off as "
                  "altitude above sea level (its issue 10596), so 4.4 m above the ground would become 4.4 m above sea level. "
                  "In QGroundControl open the .plan instead (its AltitudeMode is right); MAVSDK too needs the .plan. "
                  "The autopilot needs terrain data (ArduPilot: TERRAIN_ENABLE).");
    } else if (have && options().frame == AltitudeFrame::Absolute) {
        const std::string problem = absoluteFrameProblem(*plan_->workspace);
        frameRefused = !problem.empty();
        note = frameRefused ? tr("Absolute altitudes refused: %1").arg(appTerms(problem))
                            : tr("Absolute altitudes from %1.").arg(appTerms(plan_->workspace->absoluteAltitudeBasis));
    }
    frameNote_->setText(note);
    frameNote_->setStyleSheet(frameRefused ? "color: #c02020" : "");
    frameNote_->setVisible(!note.isEmpty());
    ok_->setEnabled(have && !pending && !frameRefused && !folder_->text().isEmpty() && (safe || override_->isChecked()));
    keepTextsClear();
}

void ExportDialog::keepTextsClear() {
    if (fitting_ || !layout()) return;
    fitting_ = true;
    layout()->activate();
    const int need = layout()->hasHeightForWidth() ? layout()->totalHeightForWidth(width()) : layout()->totalMinimumSize().height();
    setMinimumHeight(need);
    if (height() < need) resize(width(), need);
    fitting_ = false;
}

void ExportDialog::showEvent(QShowEvent* e) {
    QDialog::showEvent(e);
    keepTextsClear();
}

void ExportDialog::resizeEvent(QResizeEvent* e) {
    QDialog::resizeEvent(e);
    keepTextsClear();  // a narrower dialog wraps the notes into more lines
}

void ExportDialog::updateStartNote() {
    startTooSoon_ = false;
    const std::shared_ptr<const PlanResult>& flown = scheduled_.plan;
    if (!flown) {
        startNote_->clear();
        startNote_->setStyleSheet("");
        return;
    }
    // When to switch the drones on, and whether the chosen time leaves enough for it. The schedule's figure is the
    // last drone's: switched to AUTO that long before the start, it is waiting at its slot in time.
    const FlightSchedule& s = flown->schedule;
    const int needS = int(std::ceil(s.takeoffNeedS + kSwitchOnMarginS));
    const int leadS = needS + kHandSwitchOnS;
    const QDateTime now = now_().toUTC();
    int leftS = now.time().secsTo(start_->time());
    if (leftS < 0) leftS += 86400;  // a time already past today is tomorrow's, as the autopilot reads it
    const int drones = int(s.items.size());
    QString note = tr("Switch each drone to AUTO, once it has GPS time, at least %1 s before the start (its take-off takes %2 s). "
                      "A drone switched on later waits for the next day's start: land it.")
                       .arg(needS)
                       .arg(s.takeoffNeedS, 0, 'f', 1);
    startTooSoon_ = leftS < leadS;
    if (startTooSoon_)
        note = tr("The start is %1 s from now: too soon. Switching %2 drones to AUTO one after another takes about a minute, and the last "
                  "needs %3 s before the start: choose %4 or later. ")
                   .arg(leftS)
                   .arg(drones)
                   .arg(needS)
                   .arg(now.time().addSecs(leadS).toString("HH:mm:ss")) +
               note;
    else if (leftS > 12 * 3600)
        note = tr("The start is %1 h from now (a time already past today is tomorrow's). ").arg(leftS / 3600.0, 0, 'f', 1) + note;
    // Each second: only what changed (a new style sheet restyles the label), and the height for its lines.
    const QString style = startTooSoon_ ? "color: #c02020; font-weight: bold" : "";
    if (startNote_->text() == note && startNote_->styleSheet() == style) return;
    startNote_->setText(note);
    startNote_->setStyleSheet(style);
    keepTextsClear();
}

} // namespace fp
