#include "cost/PathCost.h"

#include "cost/RangeTerm.h"

namespace fp {

PathCost::PathCost(std::shared_ptr<const Workspace> ws)
    : ws_(std::move(ws)), safety_(*ws_), altitude_(*ws_->terrain, ws_->altitudeBandM, 3, altitudeSampleSpacingM(*ws_), ws_->terrainCurvaturePerM),
      inspection_(*ws_), separation_(*ws_) {}

CostBreakdown PathCost::evaluate(const FormationPath& path) const {
    thread_local std::vector<int> near;
    return combine(path, safety_.evaluate(path.drones, near), inspection_.evaluate(path.drones), altitude_.evaluate(path.drones));
}

CostBreakdown PathCost::evaluateReference(const FormationPath& path) const {
    std::vector<int> near;
    return combine(path, safety_.evaluateReference(path.drones, near), inspection_.evaluateReference(path.drones),
                   altitude_.evaluateReference(path.drones));
}

CostBreakdown PathCost::combine(const FormationPath& path, const SafetyResult& s, double inspection, const AltitudeResult& a) const {
    const CostWeights& w = ws_->weights;
    CostBreakdown c;
    c.range = w.range * pathLengthM(path.centroid);
    const SeparationResult apart = separation_.evaluate(path.drones);
    c.safe = w.safe * (s.cost + apart.deficitM);
    c.alt = w.alt * a.cost;
    c.mission = w.mission * inspection;
    c.total = c.range + c.safe + c.alt + c.mission;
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
