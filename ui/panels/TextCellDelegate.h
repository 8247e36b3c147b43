#pragma once

#include <QStyledItemDelegate>

namespace fp {

// Table cells edited as the text they show: the editor opens with the cell's text (coordinates to 8 decimals),
// takes any number of decimals, and a commit that leaves the text as it was writes nothing, so opening and
// closing a cell never changes a value the operator did not change (a spin box would round to its decimals).
class TextCellDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

} // namespace fp
