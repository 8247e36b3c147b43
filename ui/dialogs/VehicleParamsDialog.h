#pragma once

#include "mission/VehicleParams.h"

#include <QDialog>
#include <QString>

class QLabel;
class QPushButton;
class QTableWidget;

namespace fp {

class MissionDocument;

// One of the flight model's parameters as the table shows it, split out of the core's table line
// ("waypoint horizontal speed, cm/s (0: ...)"): what it is, its unit in ArduPilot's terms, and any note.
struct VehicleParamText {
    QString what, unit, note;
};
VehicleParamText vehicleParamText(const VehicleParamInfo& info);

// Where the plan's value of one parameter comes from.
enum class VehicleParamSource { VehicleFile, Default, Mission };
VehicleParamSource vehicleParamSource(const VehicleParams& params, const VehicleParamInfo& info);

// Mission > Vehicle parameters: the ArduCopter parameters the plan assumes, each by its ArduPilot name, with its
// value in ArduPilot's units (as a .param file stores it and Mission Planner's Full Parameter List shows it), the
// unit, and whether it came from the vehicle's file or is ArduCopter's default; "Load .param file..." takes an
// operator's saved parameter list into the mission, "ArduCopter's defaults" goes back. Each is one undoable edit of
// the mission (so the plan is made again for it); the table follows undo and redo. Not modal: the operator can keep
// it open beside the map.
class VehicleParamsDialog : public QDialog {
    Q_OBJECT
public:
    explicit VehicleParamsDialog(MissionDocument* doc, QWidget* parent = nullptr);

    // What the Load button does after its file picker: true when the file was taken (message() then says what
    // it gave and lacks); false with the reader's errors, each naming the file and line, the mission untouched.
    bool loadFile(const QString& path);
    bool resetToDefaults();
    // A value typed into the Value column (ArduPilot's unit, a point or the locale's comma), as one undoable edit;
    // false, with message() naming the parameter and ArduCopter's range, when it is not a number or out of range.
    bool setValue(int row, const QString& text);

    QTableWidget* table() const { return table_; }
    QPushButton* loadButton() const { return load_; }
    QPushButton* defaultsButton() const { return defaults_; }
    QString message() const;  // the last load's or reset's outcome, as the dialog shows it
    bool messageIsError() const { return messageIsError_; }
    QString summary() const;  // the line over the table: where the values come from

    enum Column { Name, Value, Unit, Source, What, ColumnCount };

private:
    void refresh();
    void say(const QString& text, bool error);
    MissionDocument* doc_;
    QLabel* summary_;
    QTableWidget* table_;
    QLabel* message_;
    QPushButton *load_, *defaults_;
    bool messageIsError_ = false;
    bool refreshing_ = false;
};

} // namespace fp
