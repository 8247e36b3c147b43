#pragma once

#include <QWidget>

class QTableWidget;
class QComboBox;
class QCheckBox;

namespace fp {

class MissionDocument;

// The formation: one row per drone (name, offsets right/forward/up, safe radius), presets (the paper's
// triangle, a line abreast, a V), and whether the offsets turn with the path's heading.
class FormationPanel : public QWidget {
    Q_OBJECT
public:
    explicit FormationPanel(MissionDocument* doc, QWidget* parent = nullptr);
    QTableWidget* table() const { return table_; }
    void applyPreset(const QString& name);

private:
    void refresh();
    void commitFromTable();
    MissionDocument* doc_;
    QTableWidget* table_;
    QComboBox* presets_;
    QCheckBox* turn_;
    bool refreshing_ = false;
};

} // namespace fp
