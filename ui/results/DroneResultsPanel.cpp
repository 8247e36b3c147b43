#include "results/DroneResultsPanel.h"
#include "panels/WheelGuard.h"

#include "mission/Limits.h"

#include "panels/TextCellDelegate.h"
#include "text/ProblemText.h"
#include "text/UserNumber.h"

#include "interop/MissionItem.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>

#include <cmath>

namespace fp {

namespace {

QString frameWords(int frame) {
    switch (frame) {
    case mav::GlobalAbsolute: return DroneRowsModel::tr("above sea level");
    case mav::GlobalRelativeAlt: return DroneRowsModel::tr("relative to home");
    case mav::GlobalTerrainAlt: return DroneRowsModel::tr("above terrain");
    }
    return QString::fromStdString(frameName(frame));
}

QString number(double v, int decimals) { return std::isfinite(v) ? QLocale().toString(v, 'f', decimals) : QString(); }

QString clockText(double sAfterStart, int startSecondOfDay) {
    const long s = long(std::floor(std::fmod(std::fmod(startSecondOfDay + sAfterStart, 86400.0) + 86400.0, 86400.0)));
    return QString("%1:%2:%3 UTC").arg(s / 3600, 2, 10, QChar('0')).arg((s / 60) % 60, 2, 10, QChar('0')).arg(s % 60, 2, 10, QChar('0'));
}

} // namespace

void DroneRowsModel::setRows(const std::vector<DroneResultRow>& rows, bool startGiven, int startSecondOfDay) {
    startGiven_ = startGiven;
    startSecondOfDay_ = startSecondOfDay;
    // A typed waypoint comes back as the same rows with new values, while the cell's editor is still being
    // committed: a reset then destroyed the editor under the view, which warned "closeEditor called with an editor
    // that does not belong to this view" when the delegate closed it. The same number of rows only changes data.
    if (rows.size() == rows_.size() && !rows_.empty()) {
        rows_ = rows;
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    } else {
        beginResetModel();
        rows_ = rows;
        endResetModel();
    }
    emit headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
}

QVariant DroneRowsModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal) return {};
    int frame = mav::GlobalRelativeAlt;
    for (const auto& r : rows_)
        if (r.seq > 0 && r.hasPosition) {
            frame = r.frame;
            break;
        }
    if (role == Qt::DisplayRole) {
        switch (section) {
        case Row: return tr("Row");
        case Command: return tr("Command");
        case Latitude: return tr("Latitude");
        case Longitude: return tr("Longitude");
        case Altitude: return tr("Alt\nm");
        case Speed: return tr("Speed\nm/s");
        case Time: return tr("Time\ns");
        case Clearance: return tr("Clearance\nm");
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Row: return tr("The row's number in the drone's .waypoints file (0: home)");
        case Command: return tr("The row's MAVLink command, as Mission Planner lists it (NAV_TAKEOFF, NAV_WAYPOINT, DO_CHANGE_SPEED, NAV_DELAY, NAV_LAND)");
        case Altitude: return tr("The altitude as the file writes it: %1 (home's row: above sea level)").arg(frameWords(frame));
        case Speed: return tr("The ground speed: a DO_CHANGE_SPEED's own, or the one in effect on the leg to a waypoint");
        case Time: return tr("When the flight model reaches the waypoint (or ends the take-off, the delay, the landing), in seconds after the start");
        case Clearance: return tr("The straight leg to this waypoint: its least distance to any obstacle's safety cylinder (the obstacle's radius plus the drone's safe radius)");
        case Latitude:
        case Longitude: return tr("Type a free waypoint's position (8 decimals): the formation's waypoint moves with it");
        }
    }
    return {};
}

QVariant DroneRowsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || size_t(index.row()) >= rows_.size()) return {};
    const DroneResultRow& r = rows_[size_t(index.row())];
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
        case Row: return r.seq;
        case Command: return QString::fromStdString(r.commandName);
        case Latitude: return r.hasPosition ? QLocale().toString(r.latDeg, 'f', 8) : QString();
        case Longitude: return r.hasPosition ? QLocale().toString(r.lonDeg, 'f', 8) : QString();
        case Altitude: return r.hasPosition ? number(r.altM, 2) : QString();
        case Speed: return number(r.speedMps, 2);
        case Time: return std::isfinite(r.reachedS) ? QLocale().toString(r.reachedS, 'f', 1) : QString();
        case Clearance: return number(r.legClearanceM, 2);
        }
    }
    if (role == Qt::ToolTipRole) {
        if (index.column() == Altitude && r.hasPosition) return tr("%1 m %2").arg(number(r.altM, 2), frameWords(r.frame));
        if (index.column() == Time && std::isfinite(r.reachedS) && startGiven_) return clockText(r.reachedS, startSecondOfDay_);
        if (index.column() == Clearance && !r.clearanceObstacle.empty())
            return tr("%1 m from %2's safety cylinder").arg(number(r.legClearanceM, 3), appTerms(r.clearanceObstacle));
        if (r.editable && (index.column() == Latitude || index.column() == Longitude || index.column() == Altitude))
            return tr("Type to move this drone's waypoint: the formation's waypoint moves by the same offset (the formation stays rigid), "
                      "and the plan is judged again");
    }
    if (role == Qt::ForegroundRole && index.column() == Clearance && std::isfinite(r.legClearanceM) && r.legClearanceM < 0) return QColor(0xc0, 0x20, 0x20);
    if (role == Qt::TextAlignmentRole && index.column() != Command) return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

Qt::ItemFlags DroneRowsModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && size_t(index.row()) < rows_.size() && rows_[size_t(index.row())].editable &&
        (index.column() == Latitude || index.column() == Longitude || index.column() == Altitude))
        f |= Qt::ItemIsEditable;
    return f;
}

bool DroneRowsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable)) return false;
    const DroneResultRow& r = rows_[size_t(index.row())];
    bool ok = false;
    const double v = userNumber(value, &ok);
    if (!ok || !std::isfinite(v)) return false;
    double lat = r.latDeg, lon = r.lonDeg, alt = r.altM;
    if (index.column() == Latitude) lat = v;
    if (index.column() == Longitude) lon = v;
    if (index.column() == Altitude) alt = v;
    emit rowEdited(r.seq, lat, lon, alt);  // the window edits the plan; the rows come back from the core
    return true;
}

DroneResultsPanel::DroneResultsPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("DroneResultsPanel");
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    drones_ = new QComboBox;
    drones_->setObjectName("droneSelector");
    drones_->setToolTip(tr("Which drone's file the table shows"));
    top->addWidget(new QLabel(tr("Drone")));
    top->addWidget(drones_);
    endurance_ = new QDoubleSpinBox;
    endurance_->setObjectName("enduranceMin");
    endurance_->setRange(0.0, limits::kMaxEnduranceS / 60.0);
    endurance_->setDecimals(1);
    endurance_->setSpecialValueText(tr("not set"));
    endurance_->setToolTip(tr("How long a drone flies on a charge, in minutes (1 to 120; 0: not set, the battery is not judged). "
                              "A drone whose flight, from switch-on to touchdown, takes more than this less the reserve makes the plan not ready."));
    reserve_ = new QDoubleSpinBox;
    reserve_->setObjectName("reservePct");
    reserve_->setRange(0.0, limits::kMaxBatteryReservePct);
    reserve_->setDecimals(0);
    reserve_->setToolTip(tr("The share of the battery kept in reserve, in percent (0 to 80)"));
    // Two short rows rather than one long one: the panel shares the bottom with the Obstacles table, which needs
    // its columns' width at 1280x800.
    top->addStretch(1);
    v->addLayout(top);
    auto* batteryRow = new QHBoxLayout;
    batteryRow->addWidget(new QLabel(tr("Endurance min")));
    batteryRow->addWidget(endurance_);
    batteryRow->addWidget(new QLabel(tr("Reserve %")));
    batteryRow->addWidget(reserve_);
    batteryRow->addStretch(1);
    v->addLayout(batteryRow);
    summary_ = new QLabel(tr("No plan yet."));
    summary_->setObjectName("droneSummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(summary_);
    model_ = new DroneRowsModel(this);
    table_ = new QTableView;
    table_->setObjectName("droneRows");
    table_->setModel(model_);
    table_->setItemDelegate(new TextCellDelegate(table_));
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
    v->addWidget(table_, 1);
    auto* note = new QLabel(tr("Type or drag a drone's waypoint: the formation moves with it, rigid."));
    note->setToolTip(tr("Type a free waypoint's latitude, longitude or altitude (or drag it on the map): the formation's waypoint moves by "
                        "the same offset, so the formation stays rigid, and the plan is judged again as a hand edit."));
    note->setWordWrap(true);
    note->setObjectName("rigidNote");
    QFont small = note->font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    note->setFont(small);
    v->addWidget(note);
    connect(drones_, &QComboBox::currentIndexChanged, this, [this](int i) {
        chosen_ = std::max(0, i);
        showDrone();
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] { emitSelection(); });
    connect(model_, &DroneRowsModel::rowEdited, this, [this](int seq, double lat, double lon, double alt) { emit rowEdited(drone(), seq, lat, lon, alt); });
    auto battery = [this] {
        if (settingBattery_) return;
        const double minutes = endurance_->value();
        emit batteryEdited(minutes > 0 ? std::optional<double>(std::max(60.0, minutes * 60.0)) : std::nullopt, reserve_->value());
    };
    connect(endurance_, &QDoubleSpinBox::editingFinished, this, battery);
    connect(reserve_, &QDoubleSpinBox::editingFinished, this, battery);
    WheelGuard::install(this);
    setPlan(nullptr);
}

void DroneResultsPanel::setBattery(std::optional<double> enduranceS, double reservePct) {
    settingBattery_ = true;
    endurance_->setValue(enduranceS ? *enduranceS / 60.0 : 0.0);
    reserve_->setValue(reservePct);
    settingBattery_ = false;
}

int DroneResultsPanel::widthForAllColumns() const {
    const QMargins m = layout()->contentsMargins();
    return table_->horizontalHeader()->length() + 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width() + m.left() + m.right();
}

int DroneResultsPanel::drone() const { return std::max(0, drones_->currentIndex()); }

void DroneResultsPanel::setDrone(int d) { drones_->setCurrentIndex(d); }

QString DroneResultsPanel::summaryText() const { return summary_->text(); }

void DroneResultsPanel::setPlan(std::shared_ptr<const PlanResult> plan) {
    plan_ = std::move(plan);
    results_ = plan_ ? droneResults(*plan_) : std::vector<DroneResult>{};
    {
        // The drone chosen stays chosen across plans (an edit, a re-judged battery, a mission edit and its Undo).
        const QSignalBlocker block(drones_);
        drones_->clear();
        for (const auto& d : results_) drones_->addItem(QString::fromStdString(d.name));
        drones_->setCurrentIndex(chosen_ < drones_->count() ? chosen_ : 0);
    }
    showDrone();
}

void DroneResultsPanel::showDrone() {
    const int keepRow = table_->currentIndex().row();
    const int i = drones_->currentIndex();
    if (i < 0 || size_t(i) >= results_.size()) {
        model_->setRows({}, false, 0);
        summary_->setText(plan_ ? tr("This plan was not flown by the flight model (a cancelled run): Plan again for each drone's rows.")
                                : tr("No current plan: each drone's rows and totals show after a plan."));
        return;
    }
    const DroneResult& d = results_[size_t(i)];
    model_->setRows(d.rows, plan_->schedule.startGiven, plan_->schedule.startSecondOfDay);
    const QLocale l;
    QString clearance = d.clearanceObstacle.empty() ? tr("nothing within %1 m").arg(l.toString(kClearanceSearchM, 'f', 0))
                                                    : tr("%1 m (%2)").arg(l.toString(d.leastClearanceM, 'f', 2), appTerms(d.clearanceObstacle));
    QString battery;
    if (!d.enduranceS)
        battery = tr("Battery: set the endurance to judge it.");
    else
        battery = tr("<font color=\"%1\">Battery: %2 % of a %3 min charge; %4 min usable with the %5 % reserve%6.</font>")
                      .arg(d.withinEndurance ? "#1a7f1a" : "#c02020")
                      .arg(l.toString(d.batteryNeededPct, 'f', 0), l.toString(*d.enduranceS / 60.0, 'f', 1), l.toString(d.usableS / 60.0, 'f', 1),
                           l.toString(d.reservePct, 'f', 0), d.withinEndurance ? QString() : tr(": NOT enough"));
    summary_->setText(tr("<b>%1</b>: flight %2 s (%3 min) from switch-on to touchdown, %4 m flown; least clearance %5, least separation %6 m (%7), as flown. %8")
                          .arg(QString::fromStdString(d.name).toHtmlEscaped(), l.toString(d.flightTimeS, 'f', 1), l.toString(d.flightTimeS / 60.0, 'f', 1),
                               l.toString(d.distanceM, 'f', 1), clearance.toHtmlEscaped(), l.toString(d.leastSeparationM, 'f', 2),
                               QString::fromStdString(d.nearestDrone).toHtmlEscaped(), battery));
    // The row stays current. Only when it is not already: selectRow makes the row's first column current, and a
    // current cell that moves closes its open editor, so a typed cell's plan edit, arriving here while the
    // delegate commits it, had the view close the editor under the delegate (closeEditor's warning).
    if (keepRow >= 0 && keepRow < model_->rowCount() && table_->currentIndex().row() != keepRow) table_->selectRow(keepRow);
}

void DroneResultsPanel::emitSelection() {
    const int row = table_->currentIndex().row();
    const auto& rows = model_->rows();
    emit rowSelected(drone(), row >= 0 && size_t(row) < rows.size() ? rows[size_t(row)].pathPoint : -1);
}

} // namespace fp
