#pragma once

#include <QLabel>
#include <QPainter>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOption>

#include <algorithm>
#include <vector>

namespace fp {

// The window's status bar: its message (the verdict, "Ready to fly: ..." or "Not ready: ...") comes before the
// cursor readout. A QStatusBar draws its message in the room left of its permanent widgets and cuts it there, so
// at 1280 x 800 the readout (about 330 px) cut the verdict mid-word. Here the readout's parts, least useful first
// (the ground height, then the local metres, then the coordinates), are hidden while a message needs their room and
// come back when it is cleared; a message longer than the whole bar ends in "..." with its full text as the bar's
// tooltip (the Results panel has it whole too).
class VerdictStatusBar : public QStatusBar {
public:
    explicit VerdictStatusBar(QWidget* parent = nullptr) : QStatusBar(parent) {
        setObjectName("statusBar");
        connect(this, &QStatusBar::messageChanged, this, [this] { fit(); });
    }
    // A part of the cursor readout, added as a permanent widget; the first added is the last hidden.
    void addReadout(QLabel* label) {
        addPermanentWidget(label);
        readouts_.push_back(label);
    }
    // The room the message is drawn in, as QStatusBar gives it: from its left margin to the first readout shown.
    QRect messageRect() const {
        int right = width() - 12;
        for (const QLabel* l : readouts_)
            if (!l->isHidden()) right = std::min(right, l->x() - 2);
        return QRect(6, 0, std::max(0, right - 6), height());
    }
    // Shows the readout's parts that leave the message its full width; all of them when there is no message.
    void fit() {
        const QString message = currentMessage();
        const int need = message.isEmpty() ? 0 : fontMetrics().horizontalAdvance(message) + 8;
        // The bar's width less its margins and the size grip at the right.
        const int room = width() - 18 - (isSizeGripEnabled() ? 16 : 0);
        int used = need;
        bool full = false;
        for (QLabel* l : readouts_) {
            const int w = l->text().isEmpty() ? 0 : l->sizeHint().width() + 8;
            const bool show = message.isEmpty() || (!full && used + w <= room);
            full = full || !show;
            if (show) used += w;
            if (l->isHidden() == show) l->setVisible(show);
        }
        setToolTip(need > room ? message : QString());
        update();
    }

protected:
    void resizeEvent(QResizeEvent* e) override {
        QStatusBar::resizeEvent(e);
        fit();
    }
    // QStatusBar's own painting, the message elided to its room instead of cut.
    void paintEvent(QPaintEvent* e) override {
        const QString message = currentMessage();
        if (message.isEmpty()) {
            QStatusBar::paintEvent(e);
            return;
        }
        QPainter p(this);
        QStyleOption opt;
        opt.initFrom(this);
        style()->drawPrimitive(QStyle::PE_PanelStatusBar, &opt, &p, this);
        for (const QLabel* l : readouts_) {
            if (l->isHidden()) continue;
            QStyleOption frame(0);
            frame.rect = l->geometry().adjusted(-2, -1, 2, 1);
            frame.palette = palette();
            frame.state = QStyle::State_None;
            style()->drawPrimitive(QStyle::PE_FrameStatusBarItem, &frame, &p, l);
        }
        const QRect r = messageRect();
        p.setPen(palette().windowText().color());
        p.drawText(r, Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, fontMetrics().elidedText(message, Qt::ElideRight, r.width()));
    }

private:
    std::vector<QLabel*> readouts_;
};

} // namespace fp
