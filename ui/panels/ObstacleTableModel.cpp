#include "panels/ObstacleTableModel.h"

#include "document/MissionDocument.h"
#include "text/UserNumber.h"

namespace fp {

ObstacleTableModel::ObstacleTableModel(MissionDocument* doc, QObject* parent) : QAbstractTableModel(parent), doc_(doc) {
    rows_ = int(doc_->mission().obstacles.size());
    // An edit that keeps the rows only changes data: a reset would destroy an open cell editor while the view
    // is closing it (Qt's closeEditor warnings) and lose the table's scroll position.
    connect(doc_, &MissionDocument::changed, this, [this] {
        const int n = int(doc_->mission().obstacles.size());
        if (n == rows_) {
            if (n > 0) emit dataChanged(index(0, 0), index(n - 1, ColumnCount - 1));
            return;
        }
        beginResetModel();
        rows_ = n;
        endResetModel();
    });
}

int ObstacleTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(doc_->mission().obstacles.size());
}

int ObstacleTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ObstacleTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const ObstacleSpec& o = doc_->mission().obstacles[size_t(index.row())];
    if (role == Qt::CheckStateRole && index.column() == Inspect) return o.inspect ? Qt::Checked : Qt::Unchecked;
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    switch (index.column()) {
    case Name: return QString::fromStdString(o.name);
    case Latitude: return role == Qt::EditRole ? QVariant(o.center.latDeg) : QVariant(QString::number(o.center.latDeg, 'f', 8));
    case Longitude: return role == Qt::EditRole ? QVariant(o.center.lonDeg) : QVariant(QString::number(o.center.lonDeg, 'f', 8));
    case Radius: return o.radiusM;
    case Height: return o.heightM;
    case Danger: return o.danger;
    default: return {};
    }
}

QVariant ObstacleTableModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal) return role == Qt::DisplayRole ? QVariant(section + 1) : QVariant();
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Name: return tr("The obstacle's name, as problems and the export name it");
        case Latitude: return tr("Latitude of the obstacle's centre, degrees north (8 decimals, about 1 mm)");
        case Longitude: return tr("Longitude of the obstacle's centre, degrees east (8 decimals, about 1 mm)");
        case Radius: return tr("Radius of the obstacle's footprint, metres (r_k of Eq. 10; the drones keep their safe radius beyond it)");
        case Height: return tr("Height above the ground at its centre, metres (h_k: the drones may pass over a lower obstacle)");
        case Danger: return tr("Danger level s_k of Eq. 10: weights its safety cost (1 ordinary, 2 a power pole)");
        case Inspect: return tr("A monitoring target: drones keep the inspection band to it (Eq. 14)");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole) return {};
    const char* names[] = {"Name", "Latitude", "Longitude", "Radius m", "Height m", "Danger", "Inspect"};
    return tr(names[section]);
}

Qt::ItemFlags ObstacleTableModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index) | Qt::ItemIsEditable;
    if (index.column() == Inspect) f = (f & ~Qt::ItemIsEditable) | Qt::ItemIsUserCheckable;
    return f;
}

bool ObstacleTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= rowCount()) return false;
    ObstacleSpec o = doc_->mission().obstacles[size_t(index.row())];
    bool ok = true;
    const double v = userNumber(value, &ok);
    switch (index.column()) {
    case Name: o.name = value.toString().toStdString(); ok = true; break;
    case Latitude: o.center.latDeg = v; break;
    case Longitude: o.center.lonDeg = v; break;
    case Radius: o.radiusM = v; break;
    case Height: o.heightM = v; break;
    case Danger: o.danger = v; break;
    case Inspect:
        if (role != Qt::CheckStateRole) return false;
        o.inspect = value.toInt() == Qt::Checked;
        ok = true;
        break;
    default: return false;
    }
    // A value that is not a number is refused here; one that is a number but wrong (a negative radius) is
    // accepted and shown as a problem, so the operator sees why rather than losing the edit.
    if (!ok) return false;
    doc_->setObstacle(index.row(), o, tr("Edit obstacle %1").arg(index.row() + 1));
    return true;
}

} // namespace fp
