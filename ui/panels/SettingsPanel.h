#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QSpinBox;
class QComboBox;
class QLabel;

namespace fp {

class MissionDocument;

// The mission's numbers that are not on the map: altitude and inspection bands, terrain source, cost weights
// (Eq. 6's p's), the optimiser and its budget, the number of waypoints. Table 1's symbols are explained in
// docs/planner.md; the tooltips say what each means.
class SettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SettingsPanel(MissionDocument* doc, QWidget* parent = nullptr);

signals:
    void demRequested();
    void vehicleParamsRequested();  // the Vehicle parameters... button: the window opens Mission > Vehicle parameters

private:
    void refresh();
    void commit();
    MissionDocument* doc_;
    QDoubleSpinBox *altMin_, *altMax_, *inspMin_, *inspMax_, *maxHeight_;
    QDoubleSpinBox *pRange_, *pSafe_, *pAlt_, *pMission_;
    QSpinBox *waypoints_, *particles_, *iterations_, *seed_;
    QComboBox* algorithm_;
    QLabel* terrain_;
    // The ground's height above sea level at take-off (site_elevation_amsl_m), for absolute altitudes on a terrain
    // that does not state its datum; its minimum means "not stated". Disabled where the terrain states it.
    QDoubleSpinBox* siteElevation_;
    QLabel* vehicle_;  // where the plan's ArduCopter parameters come from, in a few words
    QList<QDoubleSpinBox*> gepsoFields_;
    bool refreshing_ = false;
};

} // namespace fp
