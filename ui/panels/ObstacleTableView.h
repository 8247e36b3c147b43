#pragma once

#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>

#include <algorithm>

namespace fp {

// The obstacle table: its columns sized to their contents, and asking its dock for the width that shows all of
// them (the dock's first width comes from this size hint; a bare QTableView asks for 256 px, which showed only
// the Name column at 1280 x 800).
class ObstacleTableView : public QTableView {
public:
    explicit ObstacleTableView(QWidget* parent = nullptr) : QTableView(parent) {
        setObjectName("obstacleTable");
        horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        horizontalHeader()->setStretchLastSection(false);
        // Longer names or coordinates widen the columns: the dock is asked again.
        connect(horizontalHeader(), &QHeaderView::sectionResized, this, [this] { updateGeometry(); });
    }
    // Every column, the row numbers, the frame and a vertical scroll bar.
    int widthForAllColumns() const {
        return horizontalHeader()->length() + verticalHeader()->sizeHint().width() + 2 * frameWidth() +
               verticalScrollBar()->sizeHint().width();
    }
    QSize sizeHint() const override { return {std::max(QTableView::sizeHint().width(), widthForAllColumns()), QTableView::sizeHint().height()}; }
};

} // namespace fp
