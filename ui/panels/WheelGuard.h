#pragma once

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace fp {

// The fields of a page that scrolls (Mission settings, the Drones panel): a wheel turned to scroll the page does
// not change the field that passes under the cursor, only one the operator has clicked or tabbed into. Qt's spin
// boxes and lists take the wheel without the focus (and take the focus from it): scrolling Mission settings turned
// the Take-off heading to -360 as it passed. Unfocused, the wheel goes on to the page, which scrolls.
class WheelGuard : public QObject {
public:
    using QObject::QObject;
    // Guards every spin box and list under root; the guard is root's child.
    static void install(QWidget* root) {
        auto* guard = new WheelGuard(root);
        for (QWidget* w : root->findChildren<QWidget*>())
            if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w)) {
                w->setFocusPolicy(Qt::StrongFocus);  // not Qt::WheelFocus: the wheel gives no focus
                w->installEventFilter(guard);
            }
    }
    bool eventFilter(QObject* o, QEvent* e) override {
        if (e->type() == QEvent::Wheel)
            if (auto* w = qobject_cast<QWidget*>(o); w && !w->hasFocus()) {
                e->ignore();  // handled here, not accepted: QApplication passes it on to the parent (the page)
                return true;
            }
        return QObject::eventFilter(o, e);
    }
};

} // namespace fp
