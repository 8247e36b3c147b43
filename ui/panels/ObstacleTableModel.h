#pragma once

#include <QAbstractTableModel>

namespace fp {

class MissionDocument;

// The obstacles as a table (name, latitude, longitude, radius, height, danger, inspect), edited in place; every
// edit is an undoable step of the document, so the map and the table always show the same mission.
class ObstacleTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Name, Latitude, Longitude, Radius, Height, Danger, Inspect, ColumnCount };
    explicit ObstacleTableModel(MissionDocument* doc, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    int rows_ = 0;  // the rows the views know about
    MissionDocument* doc_;
};

} // namespace fp
