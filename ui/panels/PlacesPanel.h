#pragma once

#include "geo/GeoPoint.h"

#include <QWidget>

class QLineEdit;

namespace fp {

class MissionDocument;

// The mission's places typed rather than clicked: the workspace box's corners, the take-off and the landing,
// each as "latitude, longitude" to 8 decimals (a pasted "12.233194, 109.114557" works), and "Go to" a position.
// A field left as it was changes nothing; a field that does not read as a place says why and changes nothing.
class PlacesPanel : public QWidget {
    Q_OBJECT
public:
    enum class Place { BoxSouthWest, BoxNorthEast, Takeoff, Landing };
    explicit PlacesPanel(MissionDocument* doc, QWidget* parent = nullptr);
    QLineEdit* field(Place p) const;
    QLineEdit* goToField() const { return goTo_; }

signals:
    void goToRequested(const fp::GeoPoint& where);

private:
    void refresh();
    void commit(Place p);
    MissionDocument* doc_;
    QLineEdit* fields_[4];
    QLineEdit* goTo_;
};

} // namespace fp
