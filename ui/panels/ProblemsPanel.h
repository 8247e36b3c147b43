#pragma once

#include <QListWidget>

namespace fp {

class MissionDocument;

// The mission's problems as validation finds them, refreshed as the operator edits; clicking one takes the operator
// to what it names: an obstacle is selected (the map outlines it in red), the take-off or landing centred on the
// map, the box fitted, the formation's or the settings' panel raised.
class ProblemsPanel : public QListWidget {
    Q_OBJECT
public:
    explicit ProblemsPanel(MissionDocument* doc, QWidget* parent = nullptr);

signals:
    void obstacleActivated(int index);
    void fieldActivated(const QString& jsonPointer);  // every click on a problem that names a field

private:
    void refresh();
    MissionDocument* doc_;
};

} // namespace fp
