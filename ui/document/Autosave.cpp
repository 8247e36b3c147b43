#include "document/Autosave.h"

#include "document/MissionDocument.h"

#include "mission/MissionJson.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>

namespace fp {

Autosave::Autosave(MissionDocument* doc, QObject* parent) : QObject(parent), doc_(doc), timer_(new QTimer(this)) {
    timer_->setInterval(60 * 1000);
    connect(timer_, &QTimer::timeout, this, [this] {
        QString error;
        if (!saveNow(&error)) emit failed(error);
    });
    timer_->start();
}

QString Autosave::path() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return dir + "/autosave.mission.json";
}

bool Autosave::exists() const { return QFileInfo::exists(path()); }

bool Autosave::saveNow(QString* error) {
    if (!doc_->isModified()) return true;
    // Map paths are written absolute (the autosave lives elsewhere), so a restored mission finds its DEM and tile.
    QSettings().setValue("autosave/origin", doc_->filePath());
    std::string err;
    if (saveMissionFile(doc_->missionWithPlan(), path().toStdString(), &err)) return true;
    if (error) *error = QString::fromStdString(err);
    return false;
}

QString Autosave::recoveryQuestion() const {
    const QFileInfo a(path());
    const QString origin = QSettings().value("autosave/origin").toString();
    const MissionLoad l = loadMissionFile(path().toStdString());
    const QString name = l.parsed && !l.mission.name.empty() ? tr(" (mission \"%1\")").arg(QString::fromStdString(l.mission.name)) : QString();
    const QString file = origin.isEmpty() ? tr("an untitled mission%1").arg(name)
                                          : tr("%1%2 in %3").arg(QFileInfo(origin).fileName(), name, QDir::toNativeSeparators(QFileInfo(origin).absolutePath()));
    return tr("Formation Planner did not close cleanly. Restore the unsaved changes to %1, autosaved at %2?")
        .arg(file, a.lastModified().toString(Qt::TextDate));
}

bool Autosave::restore(QString* error) {
    const MissionLoad l = loadMissionFile(path().toStdString());
    if (!l.parsed) {
        if (error) *error = QString::fromStdString(l.errorString());
        return false;
    }
    const QString origin = QSettings().value("autosave/origin").toString();
    QString loadError;
    if (origin.isEmpty() || !QFileInfo::exists(origin) || !doc_->load(origin, &loadError)) doc_->newMission();
    doc_->apply(l.mission, tr("Restore autosave"));
    return true;
}

void Autosave::discard() { QFile::remove(path()); }

} // namespace fp
