#include "ExportDialog.h"

#include "plan/Planner.h"

#include <QCheckBox>
#include <QComboBox>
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
#include <QVBoxLayout>

namespace fp {

ExportDialog::ExportDialog(std::shared_ptr<const PlanResult> plan, QWidget* parent) : QDialog(parent), plan_(std::move(plan)) {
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
    form->addRow(tr("Export to folder"), folderRow);
    form->addRow(tr("Show the file of"), drone_);
    layout->addLayout(form);
    frameNote_ = new QLabel;
    frameNote_->setWordWrap(true);
    layout->addWidget(frameNote_);
    preview_ = new QPlainTextEdit;
    preview_->setReadOnly(true);
    preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
    preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    preview_->setMinimumSize(760, 260);
    preview_->setToolTip(tr("The chosen drone's .waypoints file exactly as it will be written (QGC WPL 110: index, current, frame, "
                            "command, four parameters, latitude, longitude, altitude, autocontinue)"));
    layout->addWidget(preview_, 1);
    flight_ = new QLabel;
    flight_->setWordWrap(true);
    layout->addWidget(flight_);
    warning_ = new QLabel;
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
    connect(override_, &QCheckBox::toggled, this, &ExportDialog::refresh);
    connect(folder_, &QLineEdit::textChanged, this, &ExportDialog::refresh);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Export to"), folder_->text());
        if (!d.isEmpty()) folder_->setText(d);
    });
    refresh();
}

WaypointsOptions ExportDialog::options() const {
    WaypointsOptions o;
    o.frame = AltitudeFrame(frame_->currentIndex());
    if (useSpeed_->isChecked()) o.cruiseSpeedMps = speed_->value();
    return o;
}

QString ExportDialog::folder() const { return folder_->text(); }
void ExportDialog::setFolder(const QString& dir) { folder_->setText(dir); }
bool ExportDialog::overrideUnsafe() const { return override_->isChecked(); }
QString ExportDialog::flightText() const { return flight_->text(); }
QString ExportDialog::previewText() const { return preview_->toPlainText(); }
QString ExportDialog::frameNoteText() const { return frameNote_->isVisibleTo(const_cast<ExportDialog*>(this)) ? frameNote_->text() : QString(); }

QString ExportDialog::warningText() const { return warning_->isVisibleTo(const_cast<ExportDialog*>(this)) ? warning_->text() : QString(); }

void ExportDialog::refresh() {
    const bool have = plan_ && plan_->workspace && plan_->status != PlanStatus::Invalid;
    const bool safe = have && plan_->status == PlanStatus::ReadyToFly;
    if (have) {
        // The flight as it will be flown: the plan's own schedule, or one made again at the chosen speed.
        FlightCheck check;
        if (useSpeed_->isChecked()) check = checkFlightAt(*plan_->workspace, plan_->path, speed_->value());
        else check = {plan_->schedule, plan_->flight, {}};
        if (!useSpeed_->isChecked())
            for (const auto& f : plan_->verdict.findings)
                if (f.kind == "drones_too_close" || f.kind == "schedule" || f.kind == "formation_in_flight" || f.kind == "arrivals")
                    check.findings.push_back(f);
        flight_->setText(QString::fromStdString(flightSummary(check)));
        const int drone = drone_->currentIndex();
        if (drone >= 0) {
            WaypointsOptions o = options();
            if (size_t(drone) < check.schedule.drones.size()) o.legSpeedsMps = check.schedule.drones[size_t(drone)].legSpeedMps;
            preview_->setPlainText(QString::fromStdString(waypointsText(*plan_->workspace, plan_->path, size_t(drone), o)));
        }
    }
    warning_->setVisible(have && !safe);
    override_->setVisible(have && !safe);
    if (have && !safe) {
        // The same override as for an unsafe plan, saying which of the verdict's levels it overrides and why.
        const QString why = QString::fromStdString(plan_->message);
        if (plan_->status == PlanStatus::NotReady) {
            warning_->setText(tr("This plan is collision-free but NOT ready to fly: %1").arg(why));
            override_->setText(tr("Export it anyway: I have read why it is not ready to fly"));
        } else if (plan_->status == PlanStatus::Cancelled) {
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
        note = frameRefused ? tr("Absolute altitudes refused: %1").arg(QString::fromStdString(problem))
                            : tr("Absolute altitudes from %1.").arg(QString::fromStdString(plan_->workspace->absoluteAltitudeBasis));
    }
    frameNote_->setText(note);
    frameNote_->setStyleSheet(frameRefused ? "color: #c02020" : "");
    frameNote_->setVisible(!note.isEmpty());
    ok_->setEnabled(have && !frameRefused && !folder_->text().isEmpty() && (safe || override_->isChecked()));
}

} // namespace fp
