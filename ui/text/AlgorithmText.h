#pragma once

#include <QString>

class QComboBox;

namespace fp {

// What each optimiser the planner offers is, in a sentence (docs/results.md has the study), for the lists that
// name them by their command-line token.
QString algorithmDescription(const QString& name);
// Gives every item of a list of optimiser names its sentence as a tooltip.
void describeAlgorithms(QComboBox* box);

} // namespace fp
