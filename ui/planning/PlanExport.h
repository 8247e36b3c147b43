#pragma once

#include "plan/FlightCheck.h"
#include "plan/PlanFolder.h"
#include "plan/Planner.h"

#include <QString>

#include <memory>

namespace fp {

// A plan as an export's options fly it (a start time, a cruise speed, an altitude frame): its schedule, flight and
// verdict made again for them, and the geofence its files carry. Made once per set of options, by the export
// dialog's preview; the export writes that, so the flight is scheduled and the fence chosen once per export.
struct ScheduledExport {
    std::shared_ptr<const PlanResult> plan;
    ExportFence fence;
};
ScheduledExport scheduleExport(const PlanResult& plan, const FlightCheckOptions& options);

// What an export did: written, or why nothing was.
struct PlanExportOutcome {
    bool ok = false;
    QString error;    // when !ok, in the app's words
    QString summary;  // when ok: what was written, removed, recovered (for the status bar)
};

// File > Export: the scheduled plan into dir, refused without a start time, when it is not ready to fly unless
// overrideUnsafe, and in the absolute frame without a stated datum. The same files as the command line's plan
// (plan/PlanFolder.h, its one writer of a plan folder), put in the folder as one change (io/FolderTransaction.h):
// the folder holds this export's files or the earlier ones, never some of each.
PlanExportOutcome exportPlanFolder(const Mission& mission, const ScheduledExport& scheduled, const QString& dir, bool overrideUnsafe);

} // namespace fp
