#include "cost/PathCost.h"

#include "cost/RangeTerm.h"
#include "cost/TurnTerm.h"

#include <cmath>

namespace fp {

PathCost::PathCost(std::shared_ptr<const Workspace> ws)
    : ws_(std::move(ws)), safety_(*ws_), altitude_(*ws_->terrain, ws_->altitudeBandM, 3, altitudeSampleSpacingM(*ws_), ws_->terrainCurvaturePerM),
      inspection_(*ws_), separation_(*ws_) {
    const CostWeights& w = ws_->weights;
    auto weight = [](double v) { return v >= 0 && std::isfinite(v); };
    stopsEarly_ = weight(w.range) && weight(w.safe) && weight(w.alt) && weight(w.mission) && weight(w.turn);
    withTurn_ = w.turn != 0.0;
    for (const Obstacle& o : ws_->obstacles) stopsEarly_ = stopsEarly_ && o.danger >= 0;
}

Fitness PathCost::evaluate(const FormationPath& path) const {
    thread_local std::vector<int> near;
    return combine(path, safety_.evaluate(path.drones, near), inspection_.evaluate(path.drones), altitude_.evaluate(path.drones));
}

Fitness PathCost::evaluateReference(const FormationPath& path) const {
    std::vector<int> near;
    return combine(path, safety_.evaluateReference(path.drones, near), inspection_.evaluateReference(path.drones),
                   altitude_.evaluateReference(path.drones));
}

double PathCost::rangeCost(const FormationPath& path) const { return ws_->weights.range * pathLengthM(path.centroid); }

double PathCost::turnCost(const FormationPath& path) const { return withTurn_ ? ws_->weights.turn * pathTurnDeg(path.centroid) : 0.0; }

Fitness PathCost::evaluateAgainst(FormationPath& path, const Fitness& bound,
                                  const std::function<void(FormationPath&)>& buildDrones) const {
    if (!stopsEarly_ || bound.abandoned) {
        if (buildDrones) buildDrones(path);
        return evaluate(path);
    }
    const Fitness hopeless = abandonedCost();
    // The terms cheapest first, near enough (separation costs less than safety but seldom decides). What each test
    // knows is a lower bound on the path's total (the sums as combine takes them: range + safe, then + alt, then
    // + mission) or on its violation ((safety + ground) + separation), or that it is infeasible; against a
    // feasible bound infeasible or a larger J loses, against an infeasible one more violation loses (a tie is
    // not a loss: jDE keeps a trial that ties). A NaN compares false and
    // goes on to the full evaluation, whose NaNs beat nothing either.
    const CostWeights& w = ws_->weights;
    const double range = rangeCost(path);
    if (bound.feasible && range > bound.total) return hopeless;
    if (buildDrones) buildDrones(path);
    // Infeasible against a feasible bound, or with more violation than an infeasible one: the safety term stops
    // at the leg where that becomes certain (its violation alone a lower bound on the path's), and so does this.
    // Separation after it: most hopeless paths are found by the safety term and never need it.
    SafetyStop stop;
    stop.overViolationM = bound.feasible ? -HUGE_VAL : bound.violation;
    thread_local std::vector<int> near;
    const SafetyResult s = safety_.evaluate(path.drones, near, stop);
    if (s.stoppedEarly) return hopeless;
    const SeparationResult apart = separation_.evaluate(path.drones);
    if (s.penetrates || apart.overlaps) {
        if (bound.feasible || s.violationM + apart.violationM > bound.violation) return hopeless;
    }
    const double rangeSafe = range + w.safe * (s.cost + apart.deficitM);
    if (bound.feasible && rangeSafe > bound.total) return hopeless;
    const AltitudeResult a = altitude_.evaluate(path.drones);
    // Everything but the mission term: exact but for the total, which the mission term can only raise (x + 0 is
    // x here), so if the bound beats this it beats the path.
    const double turn = turnCost(path);
    if (betterThan(bound, combine(range, turn, apart, s, 0.0, a))) return hopeless;
    return combine(range, turn, apart, s, inspection_.evaluate(path.drones), a);
}

Fitness PathCost::combine(const FormationPath& path, const SafetyResult& s, double inspection, const AltitudeResult& a) const {
    return combine(rangeCost(path), turnCost(path), separation_.evaluate(path.drones), s, inspection, a);
}

Fitness PathCost::combine(double range, double turn, const SeparationResult& apart, const SafetyResult& s, double inspection,
                          const AltitudeResult& a) const {
    const CostWeights& w = ws_->weights;
    Fitness c;
    const double safe = w.safe * (s.cost + apart.deficitM);
    const double alt = w.alt * a.cost;
    const double mission = w.mission * inspection;
    c.terms.add(kRangeTerm, range);
    c.terms.add(kSafeTerm, safe);
    c.terms.add(kAltTerm, alt);
    c.terms.add(kMissionTerm, mission);
    c.total = range + safe + alt + mission;
    if (withTurn_) {
        c.terms.add(kTurnTerm, turn);
        c.total += turn;
    }
    c.collisionFree = !s.penetrates && !a.touchesGround && !apart.overlaps;
    // The band as a constraint (the default): outside it a plan is infeasible, ranked after every collision-free
    // plan inside it; the soft reading (the paper's) leaves it to J_alt.
    c.bandViolationM = w.altitudeBandIsConstraint ? a.outOfBandM : 0.0;
    c.feasible = c.collisionFree && c.bandViolationM == 0.0;
    c.violation = s.violationM + a.groundDepthM + apart.violationM;
    c.unsafePenalty = w.unsafePenalty;
    return c;
}

} // namespace fp
