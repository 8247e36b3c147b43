#pragma once

#include <QFileInfo>
#include <QString>
#include <QtTest>

// Where the tests find the repository's own files and the optional shared material (../shared beside the
// checkout; the environment's FP_SHARED_DIR puts it elsewhere, as tests/check_skips.py does to act a user's clone).
inline QString sourcePath(const QString& rel) { return QStringLiteral(FP_SOURCE_DIR "/") + rel; }
inline QString sharedPath(const QString& rel) {
    const QString dir = qEnvironmentVariableIsSet("FP_SHARED_DIR") ? qEnvironmentVariable("FP_SHARED_DIR") : QStringLiteral(FP_SHARED_DIR);
    return dir + "/" + rel;
}
inline bool sharedAvailable() { return QFileInfo::exists(sharedPath("scenes/orchard.json")); }

// A user's clone has no ../shared: say so plainly and skip just those checks (ctest reports the suite as skipped,
// tests/qtest.sh). CI has it and sets FP_REQUIRE_SHARED: there a missing shared file is a failure.
#define REQUIRE_SHARED_FILE(path)                                                                                  \
    do {                                                                                                           \
        const QString fpShared_ = (path);                                                                          \
        if (!QFileInfo::exists(fpShared_)) {                                                                       \
            if (qEnvironmentVariableIsSet("FP_REQUIRE_SHARED"))                                                    \
                QFAIL(qPrintable(fpShared_ + " is missing, and FP_REQUIRE_SHARED says this machine has ../shared")); \
            QSKIP(qPrintable(fpShared_ + " is not there: ../shared is not beside this checkout (only the team's machines have it)")); \
        }                                                                                                          \
    } while (0)
#define REQUIRE_SHARED() REQUIRE_SHARED_FILE(sharedPath("scenes/orchard.json"))
