#include "planning/PlanExport.h"

#include "text/ProblemText.h"

#include "export/WaypointsWriter.h"
#include "io/FolderTransaction.h"

#include <QCoreApplication>

#include <filesystem>

namespace fp {

namespace {
QString exportText(const char* text) { return QCoreApplication::translate("PlanExport", text); }

std::string joinFileNames(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}
} // namespace

ScheduledExport scheduleExport(const PlanResult& plan, const FlightCheckOptions& options) {
    ScheduledExport s;
    auto flown = std::make_shared<const PlanResult>(rescheduleFlight(plan, options));
    // The fence from the paths as these options fly them (the flown tracks are part of its distances).
    s.fence = exportFence(*flown);
    s.plan = std::move(flown);
    return s;
}

PlanExportOutcome exportPlanFolder(const Mission& mission, const ScheduledExport& scheduled, const QString& dir, bool overrideUnsafe) {
    PlanExportOutcome out;
    const PlanResult* r = scheduled.plan.get();
    if (!r || !r->workspace || r->status == PlanStatus::Invalid) {
        out.error = exportText("There is no plan to export.");
        return out;
    }
    if (!r->flightOptions.startSecondOfDay) {
        out.error = exportText("Give the start time: the drones wait for it at their take-off spots, so they can be switched on one by one.");
        return out;
    }
    if (r->status != PlanStatus::ReadyToFly && !overrideUnsafe) {
        // The verdict's sentence says what the plan is ("Collision-free but NOT ready to fly: ...", "No safe path
        // found: ..."): said once, not wrapped in another sentence saying it again (issue 32).
        out.error = exportText("%1 It is exported only with an explicit override (the export's \"... anyway\" box ticked).").arg(appTerms(r->message));
        return out;
    }
    if (r->flightOptions.frame == AltitudeFrame::Absolute && !absoluteFrameProblem(*r->workspace).empty()) {
        out.error = appTerms(absoluteFrameProblem(*r->workspace));
        return out;
    }
    // Composed in memory, the same files as the CLI's plan, with the fence the schedule was given.
    const PlanFolderFiles folder = planFolderFiles(mission, *r, true, &scheduled.fence);
    if (!folder.ok) {
        out.error = QString::fromStdString(folder.error);
        return out;
    }
    std::error_code ec;
    std::filesystem::create_directories(dir.toStdString(), ec);
    const FolderCommit commit = commitFolder(dir.toStdString(), folder.change);
    if (!commit.ok) {
        out.error = QString::fromStdString(commit.error);
        return out;
    }
    QString said = exportText("Exported %1 drones' missions to %2").arg(r->workspace->drones.size()).arg(dir);
    if (!commit.removed.empty())
        said += exportText(" (removed %1 from the earlier plan there)").arg(QString::fromStdString(joinFileNames(commit.removed)));
    if (!commit.whole)
        said += exportText("; the files were replaced one by one, not as one change, because %1").arg(QString::fromStdString(commit.notWholeReason));
    if (!commit.recovered.empty()) said += "; " + QString::fromStdString(commit.recovered);
    out.ok = true;
    out.summary = said;
    return out;
}

} // namespace fp
