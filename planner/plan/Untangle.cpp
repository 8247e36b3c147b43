#include "plan/Untangle.h"

#include "plan/SafetyAudit.h"
#include "plan/StackedWaypoints.h"

#include <optional>

namespace fp {

namespace {

// Where segments ab and cd cross (strictly inside both), as the parameter along ab.
std::optional<double> crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
    const Eigen::Vector2d r = b - a, s = d - c;
    const double den = r.x() * s.y() - r.y() * s.x();
    if (std::abs(den) < 1e-12) return std::nullopt;
    const Eigen::Vector2d q = c - a;
    const double t = (q.x() * s.y() - q.y() * s.x()) / den, u = (q.x() * r.y() - q.y() * r.x()) / den;
    if (t <= 1e-9 || t >= 1 - 1e-9 || u <= 1e-9 || u >= 1 - 1e-9) return std::nullopt;
    return t;
}

// The first crossing: legs i (W_i W_i+1) and k > i + 1.
bool firstCrossing(const std::vector<Eigen::Vector3d>& c, size_t& i, size_t& k, double& t) {
    for (i = 0; i + 1 < c.size(); ++i)
        for (k = i + 2; k + 1 < c.size(); ++k)
            if (auto x = crossing(c[i].head<2>(), c[i + 1].head<2>(), c[k].head<2>(), c[k + 1].head<2>())) {
                t = *x;
                return true;
            }
    return false;
}

size_t firstDoubleBack(const std::vector<Eigen::Vector3d>& c, double cosLimit) {
    for (size_t j = 1; j + 1 < c.size(); ++j) {
        const Eigen::Vector2d in = (c[j] - c[j - 1]).head<2>(), out = (c[j + 1] - c[j]).head<2>();
        const double n = in.norm() * out.norm();
        if (n > 1e-12 && in.dot(out) / n < cosLimit) return j;
    }
    return 0;
}

} // namespace

bool hasSelfCrossing(const std::vector<Eigen::Vector3d>& c) {
    size_t i = 0, k = 0;
    double t = 0;
    return firstCrossing(c, i, k, t);
}

bool hasBackAndForth(const std::vector<Eigen::Vector3d>& c, double cosLimit) { return firstDoubleBack(c, cosLimit) != 0; }

int untanglePath(const PathProblem& problem, FormationPath& path, Fitness& cost) {
    const Workspace& ws = problem.workspace();
    const size_t count = path.centroid.size();
    AuditResult audit = auditPlan(ws, path);
    int kept = 0;
    for (int pass = 0; pass < problem.freeWaypoints(); ++pass) {
        FormationPath trial = path;
        auto& c = trial.centroid;
        size_t i = 0, k = 0;
        double t = 0;
        if (firstCrossing(c, i, k, t)) {
            // Cut the loop W_i+1 .. W_k at the crossing point.
            const Eigen::Vector3d x = c[i] + t * (c[i + 1] - c[i]);
            c.erase(c.begin() + long(i + 1), c.begin() + long(k + 1));
            c.insert(c.begin() + long(i + 1), x);
        } else if (const size_t j = firstDoubleBack(c, -0.866)) {
            c.erase(c.begin() + long(j));
        } else {
            break;
        }
        splitLongestLegs(ws, c, count);
        const Fitness trialCost = problem.evaluatePath(trial);
        const bool asGood = !betterThan(cost, trialCost) || (trialCost.feasible && cost.feasible && trialCost.total <= cost.total + 0.05);
        if (!asGood) break;
        if (cost.collisionFree && !trialCost.collisionFree) break;
        const AuditResult trialAudit = auditPlan(ws, trial);
        if ((audit.safe && !trialAudit.safe) || (audit.heightsInBand && !trialAudit.heightsInBand)) break;
        path = std::move(trial);
        cost = trialCost;
        audit = trialAudit;
        ++kept;
    }
    return kept;
}

} // namespace fp
