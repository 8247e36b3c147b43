#include "text/PlanText.h"

#include "text/ProblemText.h"

#include "plan/Planner.h"

#include <QCoreApplication>
#include <QStringList>

namespace fp {

namespace {
QString planText(const char* text) { return QCoreApplication::translate("MainWindow", text); }

// Every safety and requirement finding after the first, for the "and N more (Results lists them all)" of the
// verdict's sentence: one a line, at most 20 (the rest counted).
QString findingsList(const Verdict& v) {
    QStringList lines;
    int n = 0;
    for (const Finding& f : v.findings)
        if (f.severity != FindingSeverity::Note && n++ < 20) lines << QString::fromUtf8("\u2022 ") + appTerms(f.message);
    if (n <= 1) return QString();
    if (n > 20) lines << planText("and %1 more (the export's report.json lists them all)").arg(n - 20);
    return "\n\n" + planText("The verdict's findings:") + "\n" + lines.join("\n");
}
// The optimiser's run behind the plan; a plan opened with its mission had none in this session ("0 evaluations
// in 0.00 s" read as if nothing had been planned).
QString evaluationsText(const PlanResult& r) {
    if (r.evaluations == 0) return planText("Not optimised in this session: the plan came with the mission");
    return planText("%1 evaluations in %2 s").arg(r.evaluations).arg(r.wallTimeS, 0, 'f', 2);
}
} // namespace

QString planResultsText(const PlanResult& r, const QString& termsText) {
    const AuditResult& a = r.audit;
    const Fitness& c = r.cost;
    // The verdict's headline in the colour of its level: green ready, amber not ready, red unsafe.
    const char* colour = r.status == PlanStatus::ReadyToFly ? "#1a7f1a" : r.status == PlanStatus::NotReady ? "#b06000" : "#c02020";
    // J and its terms; an infeasible path is ranked first by what makes it so (the chart's best), named as the
    // verdict names it: outside the band is collision-free, not unsafe.
    const QString penalty = c.rankedBy() == RankedBy::Cost ? QString()
                            : c.rankedBy() == RankedBy::BandViolation
                                ? planText("; not feasible: ranked first by its %1 m outside the altitude band (summed over the samples)").arg(c.rankedValue(), 0, 'f', 3)
                                : planText("; not feasible: ranked first by its %1 m in collision (inside safety cylinders, under the ground, between drones)").arg(c.rankedValue(), 0, 'f', 3);
    return planText("<b><font color=\"%12\">%1</font></b><br>%2<br><br>Cost %3: %4%13<br>"
                    "Centroid path %5 m (horizontal %6 m)<br>Least clearance %7 m beyond the safe radius<br>Height above terrain %8 .. %9 m%10<br>"
                    "%11")
        .arg(QString(headline(r.status)).toUpper(), (appTerms(r.message) + findingsList(r.verdict)).toHtmlEscaped().replace("\n", "<br>"))
        .arg(c.total, 0, 'f', 3).arg(termsText)
        .arg(a.centroidLengthM, 0, 'f', 2).arg(a.centroidHorizontalLengthM, 0, 'f', 2).arg(a.minClearanceM, 0, 'f', 3)
        .arg(a.minHeightAboveTerrainM, 0, 'f', 2).arg(a.maxHeightAboveTerrainM, 0, 'f', 2)
        .arg(a.heightsInBand ? QString() : planText(" (outside the band)")).arg(evaluationsText(r)).arg(QString(colour))
        .arg(penalty);
}

} // namespace fp
