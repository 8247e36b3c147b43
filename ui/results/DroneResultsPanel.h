#pragma once

#include "plan/DroneResults.h"

#include <QAbstractTableModel>
#include <QWidget>

#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableView;

namespace fp {

struct PlanResult;

// One drone's rows of the plan (plan/DroneResults.h), as the core computed them: the file's command, position,
// altitude in the export's frame, speed, when the flight model reaches it and the leg's least clearance. A free
// waypoint's latitude, longitude and altitude can be typed (the window turns that into a plan edit).
class DroneRowsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    // The flight's figures before the position: at 1280x800 the panel shows them without scrolling.
    enum Column { Row, Command, Altitude, Speed, Time, Clearance, Latitude, Longitude, ColumnCount };
    using QAbstractTableModel::QAbstractTableModel;
    void setRows(const std::vector<DroneResultRow>& rows, bool startGiven, int startSecondOfDay);
    const std::vector<DroneResultRow>& rows() const { return rows_; }
    int rowCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : int(rows_.size()); }
    int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : ColumnCount; }
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

signals:
    // A typed cell of a free waypoint: the row's position with that cell changed.
    void rowEdited(int seq, double latDeg, double lonDeg, double altM);

private:
    std::vector<DroneResultRow> rows_;
    bool startGiven_ = false;
    int startSecondOfDay_ = 0;
};

// The Drones panel: a drone selector, that drone's totals (flight time, distance, least clearance and
// separation as flown, the battery it needs against the endurance the operator sets) and its rows.
class DroneResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit DroneResultsPanel(QWidget* parent = nullptr);
    void setPlan(std::shared_ptr<const PlanResult> plan);  // null: no current plan
    // The mission's battery settings, shown in the endurance fields (not a change of them).
    void setBattery(std::optional<double> enduranceS, double reservePct);
    int drone() const;
    void setDrone(int drone);
    QTableView* table() const { return table_; }
    // The panel's width that shows every column of the table (its margins, frame and vertical scroll bar too).
    int widthForAllColumns() const;
    DroneRowsModel* model() const { return model_; }
    QString summaryText() const;
    QDoubleSpinBox* enduranceField() const { return endurance_; }
    QDoubleSpinBox* reserveField() const { return reserve_; }
    const std::vector<DroneResult>& results() const { return results_; }

signals:
    // The row selected (its drone and the drone's path point, -1 for a row without one): the map and the profile show it.
    void rowSelected(int drone, int pathPoint);
    void rowEdited(int drone, int seq, double latDeg, double lonDeg, double altM);
    // The operator set the endurance (unset: nullopt) or the reserve.
    void batteryEdited(std::optional<double> enduranceS, double reservePct);

private:
    void showDrone();
    void emitSelection();
    QComboBox* drones_;
    QLabel* summary_;
    QDoubleSpinBox *endurance_, *reserve_;
    QTableView* table_;
    DroneRowsModel* model_;
    std::shared_ptr<const PlanResult> plan_;
    std::vector<DroneResult> results_;
    bool settingBattery_ = false;
    int chosen_ = 0;  // the drone the operator chose
};

} // namespace fp
