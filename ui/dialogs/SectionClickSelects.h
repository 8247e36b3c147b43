#pragma once

#include <QDateTimeEdit>
#include <QEvent>
#include <QLineEdit>
#include <QPointer>
#include <QTimer>

namespace fp {

// A time field that takes typing after one click. QDateTimeEdit puts the text cursor where the click lands, inside
// a section ("1|7:08:00"), and a digit typed there makes a three-digit hour it refuses: the hours took typing only
// after a double-click selected them. Here a click (or the focus by mouse) selects the section under it, as a
// double-click does, so the digits typed replace it and each section, once typed whole, hands on to the next. A
// drag still selects what it drags over.
class SectionClickSelects : public QObject {
public:
    static void install(QDateTimeEdit* edit) {
        if (auto* line = edit->findChild<QLineEdit*>()) line->installEventFilter(new SectionClickSelects(edit));
    }

protected:
    bool eventFilter(QObject* watched, QEvent* e) override {
        if (e->type() == QEvent::MouseButtonRelease) {
            // After the line edit has placed its cursor, and the field has moved its current section there.
            QPointer<QDateTimeEdit> edit = edit_;
            QPointer<QLineEdit> line = qobject_cast<QLineEdit*>(watched);
            QTimer::singleShot(0, edit_, [edit, line] {
                if (edit && line && !line->hasSelectedText() && edit->currentSection() != QDateTimeEdit::NoSection)
                    edit->setSelectedSection(edit->currentSection());
            });
        }
        return false;
    }

private:
    explicit SectionClickSelects(QDateTimeEdit* edit) : QObject(edit), edit_(edit) {}
    QDateTimeEdit* edit_;
};

} // namespace fp
