#include "document/RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace fp {

QStringList RecentFiles::files() const { return QSettings().value("recentFiles").toStringList(); }

QString RecentFiles::lastFolder() const { return QSettings().value("lastFolder").toString(); }

void RecentFiles::add(const QString& absolutePath) {
    QSettings s;
    s.setValue("lastFolder", QFileInfo(absolutePath).absolutePath());
    QStringList recent = files();
    recent.removeAll(absolutePath);
    recent.prepend(absolutePath);
    while (recent.size() > kMaxFiles) recent.removeLast();
    s.setValue("recentFiles", recent);
    emit changed();
}

} // namespace fp
