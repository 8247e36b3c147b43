#pragma once

#include "cost/AltitudeTerm.h"
#include "base/Fitness.h"
#include "cost/InspectionTerm.h"
#include "cost/SafetyTerm.h"
#include "cost/SeparationTerm.h"
#include "formation/Formation.h"

#include <functional>
#include <memory>

namespace fp {

// The names of PathCost's terms in a Fitness, in the order they are summed: report.json's "cost" keys and
// convergence.csv's columns.
inline constexpr const char* kRangeTerm = "range";
inline constexpr const char* kSafeTerm = "safe";
inline constexpr const char* kAltTerm = "alt";
inline constexpr const char* kMissionTerm = "mission";
inline constexpr const char* kTurnTerm = "turn";  // only with cost_weights.turn != 0

// Eq. 6: J = p_range J_range + p_safe J_safe + p_alt J_alt + p_mission J_mission, on a formation path, plus
// p_turn J_turn (cost/TurnTerm.h) where the mission weights it.
// J_safe also carries the drones against each other (cost/SeparationTerm.h): p_safe times the metres by which
// pairs come inside their required separation, so the optimiser avoids formations that cross themselves.
// Thread-safe: const, with per-call scratch only.
class PathCost {
public:
    explicit PathCost(std::shared_ptr<const Workspace> ws);
    Fitness evaluate(const FormationPath& path) const;
    // evaluate(path) unless betterThan(bound, result): once that is certain, an abandoned fitness
    // (Problem::evaluateAgainst). Every term and violation is >= 0 and summed in one order, so a partial sum over
    // the bound's is final (rounding is monotone). With a weight or danger level < 0 or not finite (never
    // in a valid mission), or an abandoned bound, evaluate(path).
    // buildDrones, if given, fills path.drones after the first test (the range term, from the centroid alone), so
    // a path that fails it never has its formation built.
    Fitness evaluateAgainst(FormationPath& path, const Fitness& bound,
                            const std::function<void(FormationPath&)>& buildDrones = {}) const;
    // Whether evaluateAgainst may stop early (the weights and danger levels are >= 0).
    bool stopsEarly() const { return stopsEarly_; }
    // The same terms by the plain scalar code (every candidate obstacle through the term's own formula, the
    // nearest inspection target by a loop over all): the reference the fast path is tested against (1e-9).
    Fitness evaluateReference(const FormationPath& path) const;
    const Workspace& workspace() const { return *ws_; }
    // The altitude term as evaluate uses it (tests compare its fast samples with its reference bit for bit).
    const AltitudeTerm& altitude() const { return altitude_; }

private:
    // The range and turn terms alone, as evaluate computes them (from the centroid only).
    double rangeCost(const FormationPath& path) const;
    double turnCost(const FormationPath& path) const;
    // Range, turn and separation (one code for both paths) combined with the other terms.
    Fitness combine(const FormationPath& path, const SafetyResult& safety, double inspection, const AltitudeResult& altitude) const;
    Fitness combine(double range, double turn, const SeparationResult& apart, const SafetyResult& safety, double inspection,
                    const AltitudeResult& altitude) const;
    std::shared_ptr<const Workspace> ws_;
    SafetyTerm safety_;
    AltitudeTerm altitude_;
    InspectionTerm inspection_;
    SeparationTerm separation_;
    bool stopsEarly_;
    bool withTurn_;  // cost_weights.turn != 0: the term is in every Fitness; else it is not there at all
};

} // namespace fp
