#pragma once

#include <QObject>
#include <QString>

class QTimer;

namespace fp {

class MissionDocument;

// A crash's work: the mission written each minute while it has unsaved changes, to one file in the app's data
// folder, with the file it was opened from (QSettings "autosave/origin"), so a restored mission comes back under
// its own name. Asking the operator is the window's job; this knows the file.
class Autosave : public QObject {
    Q_OBJECT
public:
    explicit Autosave(MissionDocument* doc, QObject* parent = nullptr);
    static QString path();
    bool exists() const;
    // Writes now if there are unsaved changes; false with the writer's message when it could not.
    bool saveNow(QString* error);
    // Which file the work was on, which mission, and when it was written: what the window asks at start-up.
    QString recoveryQuestion() const;
    // Back under the file's own name (Save writes it there), as one undoable step over the file as it was saved;
    // an untitled mission comes back untitled. False with the reader's message (file, field).
    bool restore(QString* error);
    // The work is saved or discarded: the autosave goes.
    void discard();

signals:
    // The minute's save failed (a full disk): the window says so.
    void failed(const QString& message);

private:
    MissionDocument* doc_;
    QTimer* timer_;
};

} // namespace fp
