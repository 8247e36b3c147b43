#pragma once

#include <QObject>
#include <QStringList>

namespace fp {

// File > Open Recent: the last eight missions opened or saved, newest first, and the folder last used; kept in
// QSettings so they outlive the app.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    static constexpr int kMaxFiles = 8;
    QStringList files() const;
    QString lastFolder() const;
    void add(const QString& absolutePath);

signals:
    void changed();
};

} // namespace fp
