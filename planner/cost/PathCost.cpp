#include "cost/PathCost.h"

#include "cost/RangeTerm.h"

namespace fp {

PathCost::PathCost(std::shared_ptr<const Workspace> ws)
    : ws_(std::move(ws)), safety_(*ws_), altitude_(*ws_->terrain, ws_->altitudeBandM), inspection_(*ws_), separation_(*ws_) {}

CostBreakdown PathCost::evaluate(const FormationPath& path) const {
    thread_local std::vector<int> near;
    const CostWeights& w = ws_->weights;
    CostBreakdown c;
    c.range = w.range * pathLengthM(path.centroid);
    const SafetyResult s = safety_.evaluate(path.drones, near);
    const SeparationResult apart = separation_.evaluate(path.drones);
    c.safe = w.safe * (s.cost + apart.deficitM);
    const AltitudeResult a = altitude_.evaluate(path.drones);
    c.alt = w.alt * a.cost;
    c.mission = w.mission * inspection_.evaluate(path.drones);
    c.total = c.range + c.safe + c.alt + c.mission;
    c.collisionFree = !s.penetrates && !a.touchesGround && !apart.overlaps;
    c.feasible = c.collisionFree;
    c.violation = s.violationM + a.groundDepthM + apart.violationM;
    c.unsafePenalty = w.unsafePenalty;
    return c;
}

} // namespace fp
