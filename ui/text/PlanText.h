#pragma once

#include <QString>

namespace fp {

struct PlanResult;

// The Results panel's text for a plan (rich text): the verdict's headline in the colour of its level, its
// sentence and findings, the cost and its terms (termsText: as the convergence chart names them), the centroid
// path, the least clearance, the heights, the run.
QString planResultsText(const PlanResult& plan, const QString& termsText);

} // namespace fp
