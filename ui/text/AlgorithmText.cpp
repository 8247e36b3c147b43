#include "text/AlgorithmText.h"

#include <QComboBox>
#include <QCoreApplication>

namespace fp {

QString algorithmDescription(const QString& name) {
    struct Text { const char* name; const char* text; };
    static const Text texts[] = {
        {"gepso", "GEPSO, the paper's generalized particle swarm, with the readings of docs/planner.md (the default)"},
        {"gepso-paper", "GEPSO read literally from the paper (Table 1's constriction, Eq. 19 and 21 as printed), for comparison"},
        {"pso", "Classic particle swarm (constriction constants w = 0.7298, c1 = c2 = 1.49618)"},
        {"pso-ldw", "Particle swarm whose inertia falls from 0.9 to 0.4 over the run"},
        {"theta-pso", "Theta-PSO: a particle swarm that moves by phase angles (one of the paper's comparisons)"},
        {"tlbo", "Teaching-learning-based optimisation (one of the paper's comparisons; two evaluations per learner a round)"},
        {"cmaes", "CMA-ES, an evolution strategy that learns the shape of the search, with restarts: the strongest here (docs/results.md)"},
        {"jde", "jDE, differential evolution that adapts its own parameters"}};
    for (const Text& t : texts)
        if (name == QLatin1String(t.name)) return QCoreApplication::translate("fp::AlgorithmText", t.text);
    return QCoreApplication::translate("fp::AlgorithmText", "The optimiser %1").arg(name);
}

void describeAlgorithms(QComboBox* box) {
    for (int i = 0; i < box->count(); ++i) box->setItemData(i, algorithmDescription(box->itemText(i)), Qt::ToolTipRole);
}

} // namespace fp
