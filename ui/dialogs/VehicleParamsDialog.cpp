#include "dialogs/VehicleParamsDialog.h"

#include "document/MissionDocument.h"

#include "interop/ParamFile.h"
#include "text/UserNumber.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace fp {

VehicleParamText vehicleParamText(const VehicleParamInfo& info) {
    // The core's line is "what it is, unit" with an optional " (note)"; the unit is the part after the last
    // comma before the note (the parameters' own descriptions have no comma of their own).
    QString meaning = QString::fromUtf8(info.meaning);
    VehicleParamText t;
    const qsizetype open = meaning.indexOf(" (");
    if (open >= 0) {
        t.note = meaning.mid(open + 2);
        if (t.note.endsWith(')')) t.note.chop(1);
        meaning = meaning.left(open);
    }
    const qsizetype comma = meaning.lastIndexOf(", ");
    t.what = comma >= 0 ? meaning.left(comma) : meaning;
    t.unit = comma >= 0 ? meaning.mid(comma + 2) : QString();
    return t;
}

VehicleParamSource vehicleParamSource(const VehicleParams& p, const VehicleParamInfo& info) {
    if (std::find(p.fromFile.begin(), p.fromFile.end(), info.name) != p.fromFile.end()) return VehicleParamSource::VehicleFile;
    const VehicleParams defaults;
    return p.*info.member == defaults.*info.member ? VehicleParamSource::Default : VehicleParamSource::Mission;
}

namespace {

QString sourceText(VehicleParamSource s) {
    switch (s) {
    case VehicleParamSource::VehicleFile: return VehicleParamsDialog::tr("vehicle's file");
    case VehicleParamSource::Default: return VehicleParamsDialog::tr("ArduCopter's default");
    case VehicleParamSource::Mission: return VehicleParamsDialog::tr("mission file");
    }
    return {};
}

// A value as a .param file stores it and Mission Planner lists it (1000, 0.15), in the user's decimal mark and
// without group separators (1,000 reads as one in en_US and as 1.0 in de_DE).
QString valueText(double v) {
    QLocale l;
    l.setNumberOptions(QLocale::OmitGroupSeparator);
    return l.toString(v, 'g', 7);
}

} // namespace

VehicleParamsDialog::VehicleParamsDialog(MissionDocument* doc, QWidget* parent) : QDialog(parent), doc_(doc) {
    setWindowTitle(tr("Vehicle parameters"));
    setObjectName("VehicleParamsDialog");
    auto* layout = new QVBoxLayout(this);
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setObjectName("vehicleParamsSummary");
    layout->addWidget(summary_);
    table_ = new QTableWidget(0, ColumnCount);
    table_->setObjectName("vehicleParamsTable");
    table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Unit"), tr("From"), tr("What it is")});
    table_->horizontalHeaderItem(Name)->setToolTip(tr("The parameter's ArduPilot name, as Mission Planner's Full Parameter List shows it"));
    table_->horizontalHeaderItem(Value)->setToolTip(tr("The value the plan is made for, in ArduPilot's unit (as a .param file stores it); double-click to change it (one undoable edit)"));
    table_->horizontalHeaderItem(Unit)->setToolTip(tr("ArduPilot's unit for the parameter"));
    table_->horizontalHeaderItem(Source)->setToolTip(tr("Where the value comes from: the vehicle's .param file loaded here, ArduCopter's default, "
                                                        "or the mission file itself"));
    table_->verticalHeader()->setVisible(false);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);  // all 19 rows in view
    // Only the Value column edits (its cells alone are editable), as in Mission Planner's Full Parameter List.
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    for (int c : {Name, Value, Unit, Source}) table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(What, QHeaderView::Stretch);
    table_->setMinimumSize(720, 300);
    layout->addWidget(table_, 1);
    message_ = new QLabel;
    message_->setObjectName("vehicleParamsMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setVisible(false);
    layout->addWidget(message_);
    auto* buttons = new QHBoxLayout;
    load_ = new QPushButton(tr("Load .param file..."));
    load_->setObjectName("vehicleParamsLoad");
    load_->setToolTip(tr("Take the drones' own values from a parameter file saved by Mission Planner (Config > Full Parameter List > "
                         "Save to file), QGroundControl or MAVProxy; one undoable edit of the mission"));
    defaults_ = new QPushButton(tr("ArduCopter's defaults"));
    defaults_->setObjectName("vehicleParamsDefaults");
    defaults_->setToolTip(tr("Plan for ArduCopter's default values again, forgetting the vehicle's file; one undoable edit"));
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addWidget(load_);
    buttons->addWidget(defaults_);
    buttons->addStretch(1);
    buttons->addWidget(close);
    layout->addLayout(buttons);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(load_, &QPushButton::clicked, this, [this] {
        const QString start = doc_->filePath().isEmpty() ? QString() : QFileInfo(doc_->filePath()).absolutePath();
        const QString p = QFileDialog::getOpenFileName(this, tr("Load the vehicle's parameters"), start,
                                                       tr("Parameter files (*.param *.params *.parm *.txt);;All files (*)"));
        if (!p.isEmpty()) loadFile(p);
    });
    connect(defaults_, &QPushButton::clicked, this, &VehicleParamsDialog::resetToDefaults);
    // The table is the mission's, whatever changed it: a load here, Undo in the window, Open.
    connect(doc_, &MissionDocument::changed, this, &VehicleParamsDialog::refresh);
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        // After the signal: the edit rebuilds the table, which must not delete the item while it is reporting.
        if (!refreshing_ && item->column() == Value)
            QMetaObject::invokeMethod(this, [this, row = item->row(), text = item->text()] { setValue(row, text); }, Qt::QueuedConnection);
    });
    refresh();
    resize(860, 640);  // all 19 rows and the message under them at 1280x800
}

QString VehicleParamsDialog::message() const { return message_->text(); }
QString VehicleParamsDialog::summary() const { return summary_->text(); }

void VehicleParamsDialog::say(const QString& text, bool error) {
    messageIsError_ = error;
    message_->setText(text);
    message_->setStyleSheet(error ? "color: #c02020" : "");
    message_->setVisible(!text.isEmpty());
}

bool VehicleParamsDialog::loadFile(const QString& path) {
    const QString name = QFileInfo(path).fileName();
    Diagnostics d;
    bool changed = false;
    ParamFileRead read;
    if (!doc_->loadVehicleParams(path, &d, &changed, &read)) {
        QStringList lines;
        for (const Diagnostic& x : d.items)
            if (x.isError()) lines << QString::fromStdString(x.toString());
        say(tr("%1 was not loaded; the mission is unchanged.\n%2").arg(name, lines.join('\n')), true);
        return false;
    }
    // What the file gave the plan, what it lacks (the verdict names those), and anything the reader noticed.
    QStringList lacks;
    int given = 0;
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        if (read.values.count(info.name)) ++given;
        else lacks << QString::fromUtf8(info.name);
    }
    const int others = int(read.values.size()) - given;
    QString text = changed ? tr("Loaded %1 of the plan's %2 parameters from %3").arg(given).arg(vehicleParamTable().size()).arg(name)
                           : tr("%1 gives the values the mission already has: nothing changed").arg(name);
    text += others == 1 ? tr(" (its 1 other parameter does not change how AUTO flies these files).")
            : others > 1 ? tr(" (its %1 other parameters do not change how AUTO flies these files).").arg(others)
                         : QString(".");
    if (!lacks.isEmpty())
        text += ' ' + (lacks.size() == 1 ? tr("It lacks %1: the plan assumes ArduCopter's default for it, and its verdict says the plan is not "
                                              "ready to fly until it is given")
                                         : tr("It lacks %1: the plan assumes ArduCopter's defaults for them, and its verdict says the plan is "
                                              "not ready to fly until they are given"))
                          .arg(lacks.join(", ")) +
                tr(" (save the drones' full parameter list and load it with Load .param file...).");
    for (const Diagnostic& x : d.items)
        if (!x.isError()) text += '\n' + QString::fromStdString(x.toString());
    if (changed) text += ' ' + tr("Plan again (Ctrl+P): the plan is made for these values.");
    say(text, false);
    return true;
}

bool VehicleParamsDialog::resetToDefaults() {
    const bool changed = doc_->resetVehicleParams();
    say(changed ? tr("The plan assumes ArduCopter's defaults again. Plan again (Ctrl+P).") : tr("The plan already assumes ArduCopter's defaults."), false);
    return changed;
}

bool VehicleParamsDialog::setValue(int row, const QString& text) {
    const auto& infos = vehicleParamTable();
    if (row < 0 || row >= int(infos.size())) return false;
    const VehicleParamInfo& info = infos[size_t(row)];
    const QString name = QString::fromUtf8(info.name);
    const VehicleParamText t = vehicleParamText(info);
    bool ok = false;
    const double typed = userNumber(text, &ok);
    const double si = typed * info.fileToSi;
    if (!ok || !(si >= info.minSi && si <= info.maxSi)) {
        say(tr("%1: \"%2\" is not a value ArduCopter takes.\nFix: type %3 to %4 %5 in its Value cell.")
                .arg(name, text.left(40), valueText(info.minSi / info.fileToSi), valueText(info.maxSi / info.fileToSi), t.unit),
            true);
        refresh();  // the cell shows the value the plan keeps
        return false;
    }
    Mission m = doc_->mission();
    if (m.flight.vehicle.*info.member == si) return true;
    m.flight.vehicle.*info.member = si;
    // Typed here, it is no longer the vehicle file's value: the verdict must not vouch for it as the drones' own.
    auto& fromFile = m.flight.vehicle.fromFile;
    fromFile.erase(std::remove(fromFile.begin(), fromFile.end(), info.name), fromFile.end());
    doc_->apply(m, tr("Set %1").arg(name));
    say(tr("%1 is %2 %3 now. Plan again (Ctrl+P): the plan is made for it.").arg(name, valueText(typed), t.unit), false);
    return true;
}

void VehicleParamsDialog::refresh() {
    refreshing_ = true;
    const VehicleParams& p = doc_->mission().flight.vehicle;
    const auto& infos = vehicleParamTable();
    table_->setRowCount(int(infos.size()));
    int fromFile = 0, fromMission = 0;
    for (int r = 0; r < int(infos.size()); ++r) {
        const VehicleParamInfo& info = infos[size_t(r)];
        const VehicleParamText t = vehicleParamText(info);
        const VehicleParamSource s = vehicleParamSource(p, info);
        fromFile += s == VehicleParamSource::VehicleFile;
        fromMission += s == VehicleParamSource::Mission;
        const QString range = tr("ArduCopter takes %1 to %2 %3").arg(valueText(info.minSi / info.fileToSi), valueText(info.maxSi / info.fileToSi), t.unit);
        auto cell = [&](int c, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (c != Value) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            item->setToolTip(range);
            table_->setItem(r, c, item);
            return item;
        };
        cell(Name, QString::fromUtf8(info.name));
        QTableWidgetItem* value = cell(Value, valueText(p.*info.member / info.fileToSi));
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        // A value other than ArduCopter's default in bold: what makes this plan differ from a default vehicle's.
        if (p.*info.member != VehicleParams{}.*info.member) {
            QFont f = value->font();
            f.setBold(true);
            value->setFont(f);
            value->setToolTip(range + tr("; ArduCopter's default is %1").arg(valueText(VehicleParams{}.*info.member / info.fileToSi)));
        }
        cell(Unit, t.unit);
        cell(Source, sourceText(s));
        cell(What, t.note.isEmpty() ? t.what : t.what + " (" + t.note + ")");
    }
    const int defaults = int(infos.size()) - fromFile - fromMission;
    QString s = tr("The plan is made for these ArduCopter parameters (the flight model follows %1), and every export writes them as "
                   "vehicle.param beside the missions. ")
                    .arg(QString::fromUtf8(kFlightModelFirmware));
    if (fromFile == 0 && fromMission == 0) s += tr("All are ArduCopter's defaults; Load .param file... takes the drones' own.");
    else {
        QStringList parts;
        if (fromFile) parts << tr("%1 from the vehicle's file").arg(fromFile);
        if (fromMission) parts << tr("%1 set in the mission file").arg(fromMission);
        if (defaults) parts << (defaults == 1 ? tr("1 ArduCopter's default") : tr("%1 ArduCopter's defaults").arg(defaults));
        s += parts.join(", ") + '.';
    }
    summary_->setText(s);
    defaults_->setEnabled(fromFile > 0 || fromMission > 0);
    refreshing_ = false;
}

} // namespace fp
