#include "panels/FormationPanel.h"

#include "document/MissionDocument.h"
#include "text/UserNumber.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

namespace fp {

FormationPanel::FormationPanel(MissionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);  // the right-hand column is short at 1280 x 800: rows, not margins
    layout->setSpacing(4);
    auto* row = new QHBoxLayout;
    presets_ = new QComboBox;
    presets_->setObjectName("formationPreset");
    // It names the shape the offsets have ("Custom" when they are no preset); choosing one replaces them.
    presets_->addItems({tr("Paper's triangle"), tr("Line abreast"), tr("V"), tr("Custom")});
    presets_->setToolTip(tr("The formation's shape. Choosing a preset replaces the offsets (one undo step); \"Custom\" means offsets of your own"));
    row->addWidget(new QLabel(tr("Shape:")));
    row->addWidget(presets_, 1);
    layout->addLayout(row);
    turn_ = new QCheckBox(tr("Offsets turn with the heading"));
    turn_->setObjectName("turnWithHeading");
    turn_->setToolTip(tr("Off: the formation keeps a fixed north-up orientation (survey patterns)"));
    layout->addWidget(turn_);
    table_ = new QTableWidget(0, 5);
    table_->setObjectName("formationTable");
    // Two lines each: in the dock's 1280 x 800 width one line clipped them ("orward m", "afe radius").
    table_->setHorizontalHeaderLabels({tr("Name"), tr("Right\nm"), tr("Forward\nm"), tr("Up\nm"), tr("Safe\nradius m")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);  // the names are short: the offsets get the room
    // Rows a line of text high, no row numbers (the names say which drone): the two-line headers would otherwise
    // leave one drone in sight in the dock's height at 1280 x 800.
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
    table_->verticalHeader()->hide();
    // Three drones in sight without scrolling (a fourth and more scroll): the dock is never made shorter than this.
    table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() + 3 * table_->verticalHeader()->defaultSectionSize() +
                             2 * table_->style()->pixelMetric(QStyle::PM_DefaultFrameWidth) + 4);
    const char* columnTips[5] = {
        "The drone's name: its mission file is NAME.waypoints",
        "How far the drone flies to the right of the formation's centre, metres (negative: left; part of its offset dT_n)",
        "How far the drone flies ahead of the formation's centre, metres (negative: behind; part of dT_n)",
        "How far the drone flies above the formation's centre, metres (negative: below; part of dT_n)",
        "The drone's own radius plus a margin, metres: obstacles and the other drones are kept at least this far away"};
    for (int c = 0; c < 5; ++c) table_->horizontalHeaderItem(c)->setToolTip(tr(columnTips[c]));
    layout->addWidget(table_);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add drone"));
    auto* remove = new QPushButton(tr("Remove drone"));
    add->setToolTip(tr("Another drone in the formation, 3 m behind the last one added (one undo step)"));
    remove->setToolTip(tr("Take the selected drone (else the last) out of the formation; one drone always stays (one undo step)"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    layout->addLayout(buttons);
    connect(presets_, &QComboBox::activated, this, [this] {
        if (presets_->currentText() != tr("Custom")) applyPreset(presets_->currentText());
    });
    connect(table_, &QTableWidget::cellChanged, this, [this] { if (!refreshing_) commitFromTable(); });
    connect(turn_, &QCheckBox::toggled, this, [this](bool on) {
        if (refreshing_) return;
        Mission m = doc_->mission();
        m.turnWithHeading = on;
        doc_->apply(m, tr("Formation orientation"));
    });
    connect(add, &QPushButton::clicked, this, [this] {
        auto drones = doc_->mission().drones;
        DroneSpec d;
        d.name = "UAV" + std::to_string(drones.size() + 1);
        d.offsetM = {0, -3.0 * double(drones.size()), 0};
        drones.push_back(d);
        doc_->setDrones(drones);
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        auto drones = doc_->mission().drones;
        const int r = table_->currentRow() >= 0 ? table_->currentRow() : int(drones.size()) - 1;
        if (r < 0 || drones.size() <= 1) return;
        drones.erase(drones.begin() + r);
        doc_->setDrones(drones);
    });
    connect(doc_, &MissionDocument::changed, this, &FormationPanel::refresh);
    refresh();
}

static std::vector<DroneSpec> preset(int which, double safe) {
    if (which == 1) return {{"UAV1", {-3, 0, 0}, safe}, {"UAV2", {0, 0, 0}, safe}, {"UAV3", {3, 0, 0}, safe}};
    if (which == 2) return {{"UAV1", {0, 2, 0}, safe}, {"UAV2", {-2.5, -1.5, 0}, safe}, {"UAV3", {2.5, -1.5, 0}, safe}};
    return paperTriangle(safe);
}

void FormationPanel::applyPreset(const QString& name) {
    const double safe = doc_->mission().drones.empty() ? 0.5 : doc_->mission().drones.front().safeRadiusM;
    const int which = name == tr("Line abreast") ? 1 : name == tr("V") ? 2 : 0;
    doc_->setDrones(preset(which, safe));
}

void FormationPanel::refresh() {
    refreshing_ = true;
    const auto& drones = doc_->mission().drones;
    table_->setRowCount(int(drones.size()));
    for (int r = 0; r < int(drones.size()); ++r) {
        const DroneSpec& d = drones[size_t(r)];
        const QString cells[5] = {QString::fromStdString(d.name), QString::number(d.offsetM.x()), QString::number(d.offsetM.y()),
                                  QString::number(d.offsetM.z()), QString::number(d.safeRadiusM)};
        for (int c = 0; c < 5; ++c) {
            auto* item = table_->item(r, c);
            if (!item) table_->setItem(r, c, item = new QTableWidgetItem);
            item->setText(cells[c]);
        }
    }
    turn_->setChecked(doc_->mission().turnWithHeading);
    int shape = 3;  // Custom unless the offsets are a preset's
    for (int which = 0; which < 3 && shape == 3; ++which) {
        const auto p = preset(which, 0.5);
        bool same = p.size() == drones.size();
        for (size_t i = 0; same && i < p.size(); ++i) same = (p[i].offsetM - drones[i].offsetM).norm() < 1e-6;
        if (same) shape = which;
    }
    presets_->setCurrentIndex(shape);
    refreshing_ = false;
}

void FormationPanel::commitFromTable() {
    std::vector<DroneSpec> drones = doc_->mission().drones;
    for (int r = 0; r < table_->rowCount() && r < int(drones.size()); ++r) {
        auto num = [&](int c, double fallback) {
            bool ok = false;
            const double v = table_->item(r, c) ? userNumber(table_->item(r, c)->text(), &ok) : 0;
            return ok ? v : fallback;
        };
        DroneSpec& d = drones[size_t(r)];
        if (table_->item(r, 0)) d.name = table_->item(r, 0)->text().toStdString();
        d.offsetM = {num(1, d.offsetM.x()), num(2, d.offsetM.y()), num(3, d.offsetM.z())};
        d.safeRadiusM = num(4, d.safeRadiusM);
    }
    doc_->setDrones(drones);
}

} // namespace fp
