#include "panels/ProblemsPanel.h"

#include "document/MissionDocument.h"
#include "text/ProblemText.h"

#include <QRegularExpression>

namespace fp {

ProblemsPanel::ProblemsPanel(MissionDocument* doc, QWidget* parent) : QListWidget(parent), doc_(doc) {
    setWordWrap(true);
    connect(doc_, &MissionDocument::changed, this, &ProblemsPanel::refresh);
    connect(this, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        static const QRegularExpression obstacle("^/obstacles/(\\d+)");
        const QString field = item->data(Qt::UserRole).toString();
        const auto m = obstacle.match(field);
        if (m.hasMatch()) emit obstacleActivated(m.captured(1).toInt());
        if (!field.isEmpty()) emit fieldActivated(field);
    });
    refresh();
}

void ProblemsPanel::refresh() {
    clear();
    for (const auto& d : doc_->problems().items) {
        // Named as the app shows it; the file's own field stays in the tooltip for those who edit the JSON.
        auto* item = new QListWidgetItem(problemText(d, doc_->mission()).line(), this);
        if (!d.field.empty()) item->setToolTip(tr("In the mission file: %1").arg(QString::fromStdString(d.field)));
        item->setData(Qt::UserRole, QString::fromStdString(d.field));
        item->setForeground(d.isError() ? QColor(200, 30, 30) : QColor(170, 120, 0));
    }
    if (count() == 0) addItem(tr("No problems: the mission can be planned."));
}

} // namespace fp
