#pragma once

#include "text/UserNumber.h"

#include <QDoubleSpinBox>

namespace fp {

// A spin box for a number typed as the operator writes it: "1.5" always, and "1,5" where the locale writes a
// comma (userNumber, text/UserNumber.h). A bare QDoubleSpinBox in de_DE reads "1.5" as 15: a typed altitude ten
// times itself.
class NumberBox : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;

    double valueFromText(const QString& text) const override {
        bool ok = false;
        const double v = userNumber(stripped(text), &ok);
        return ok ? v : value();
    }
    QValidator::State validate(QString& input, int&) const override {
        if (!specialValueText().isEmpty() && input == specialValueText()) return QValidator::Acceptable;
        const QString t = stripped(input);
        for (const QChar c : t)
            if (!c.isDigit() && !QStringLiteral(".,-+eE ").contains(c)) return QValidator::Invalid;
        bool ok = false;
        const double v = userNumber(t, &ok);
        // Out of range or half typed ("-", "1,"): wait for more; editing finished reverts to the last good value.
        return ok && v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
    }

private:
    QString stripped(QString t) const {
        if (!prefix().isEmpty() && t.startsWith(prefix())) t.remove(0, prefix().size());
        if (!suffix().isEmpty() && t.endsWith(suffix())) t.chop(suffix().size());
        return t.trimmed();
    }
};

} // namespace fp
