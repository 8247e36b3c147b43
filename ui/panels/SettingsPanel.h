#pragma once

#include "mission/Mission.h"

#include <QWidget>

#include <functional>
#include <vector>

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QTabWidget;

namespace fp {

class MissionDocument;
class NumberBox;

// Every setting of the mission that is not on the map, the Formation panel or the Vehicle parameters dialog, in
// five tabs (so the dock fits 1280 x 800): the mission's name and report references; altitude band,
// inspection distance, box height, terrain and its sea-level datum; flight (cruise speed, heading-change limit,
// ground headings, separation margin); cost weights; the optimiser (algorithm and its parameters, budget, seed,
// threads). Each control takes the range mission/Validation.cpp checks (mission/Limits.h), names its
// mission-file field in its tooltip, and changes its own field only, as one undoable step. Table 1's symbols are
// explained in docs/planner.md; the tooltips say what each means.
class SettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SettingsPanel(MissionDocument* doc, QWidget* parent = nullptr);

    QTabWidget* pages() const { return pages_; }
    QString paramsError() const;  // what the Algorithm parameters field refused, empty when it took the text

    // The page that holds a control (by its objectName), so a problem's control can be brought into view.
    void showControl(const QString& objectName);

signals:
    void demRequested();
    void vehicleParamsRequested();  // the Vehicle parameters... button: the window opens Mission > Vehicle parameters

private:
    // A number field bound to one mission field: read fills it from the mission, write puts its value into a copy.
    NumberBox* number(const char* name, double lo, double hi, int decimals, const QString& tip, std::function<double(const Mission&)> read,
                      std::function<void(Mission&, double)> write);
    void edit(const QString& what, const std::function<void(Mission&)>& change);
    void refresh();
    void commitParams();
    MissionDocument* doc_;
    QTabWidget* pages_;
    std::vector<std::function<void(const Mission&)>> refreshers_;
    QLabel* terrain_;
    QLabel* vehicle_;  // where the plan's ArduCopter parameters come from, in a few words
    QComboBox* algorithm_;
    QLineEdit* params_;
    QLabel* paramsError_;
    QGroupBox* gepso_;
    bool refreshing_ = false;
};

} // namespace fp
