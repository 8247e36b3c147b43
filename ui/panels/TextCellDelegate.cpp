#include "panels/TextCellDelegate.h"

#include <QLineEdit>

namespace fp {

QWidget* TextCellDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const {
    auto* e = new QLineEdit(parent);
    e->setFrame(false);
    return e;
}

void TextCellDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    auto* e = static_cast<QLineEdit*>(editor);
    const QString shown = index.data(Qt::DisplayRole).toString();
    e->setText(shown);
    e->setProperty("shownText", shown);
}

void TextCellDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
    auto* e = static_cast<QLineEdit*>(editor);
    const QString text = e->text().trimmed();
    if (text == e->property("shownText").toString()) return;  // untouched: the value stays exactly as it was
    model->setData(index, text, Qt::EditRole);
}

} // namespace fp
