#pragma once

#include <QLocale>
#include <QString>
#include <QVariant>

namespace fp {

// A number an operator typed into a table cell: "1.5" always, and "1,5" where the user's locale writes a comma
// (de_DE, fr_FR, vi_VN, ...). Group separators are refused in both ("1,500" is not 1500 in en_US, nor 1.5 there),
// so a typed coordinate is never read as a thousand times itself. Files never go through this: the core reads
// and writes them in the C locale (io/TextFormat.h).
inline double userNumber(const QString& text, bool* ok) {
    bool good = false;
    const QString t = text.trimmed();
    QLocale c = QLocale::c();  // Qt's C locale takes "1,500" as 1500 unless told not to
    c.setNumberOptions(QLocale::RejectGroupSeparator);
    double v = c.toDouble(t, &good);
    if (!good) {
        QLocale user;
        user.setNumberOptions(QLocale::RejectGroupSeparator);
        v = user.toDouble(t, &good);
    }
    if (ok) *ok = good;
    return good ? v : 0.0;
}

inline double userNumber(const QVariant& value, bool* ok) {
    if (value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Int || value.typeId() == QMetaType::Float)
        return value.toDouble(ok);
    return userNumber(value.toString(), ok);
}

} // namespace fp
