#include "plan/Verdict.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace fp {

const char* toString(PlanStatus s) {
    switch (s) {
    case PlanStatus::ReadyToFly: return "ready_to_fly";
    case PlanStatus::NotReady: return "not_ready";
    case PlanStatus::Unsafe: return "unsafe";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::Invalid: return "invalid";
    }
    return "?";
}

const char* headline(PlanStatus s) {
    switch (s) {
    case PlanStatus::ReadyToFly: return "Ready to fly";
    case PlanStatus::NotReady: return "Collision-free but NOT ready to fly";
    case PlanStatus::Unsafe: return "UNSAFE";
    case PlanStatus::Cancelled: return "Cancelled";
    case PlanStatus::Invalid: return "Invalid mission";
    }
    return "?";
}

const char* toString(FindingSeverity s) {
    switch (s) {
    case FindingSeverity::Note: return "note";
    case FindingSeverity::Requirement: return "requirement";
    case FindingSeverity::Safety: return "safety";
    }
    return "?";
}

void Verdict::add(Finding f) {
    if (f.severity == FindingSeverity::Safety) level = PlanStatus::Unsafe;
    else if (f.severity == FindingSeverity::Requirement && level == PlanStatus::ReadyToFly) level = PlanStatus::NotReady;
    findings.push_back(std::move(f));
}

std::string Verdict::describe(FindingSeverity atLeast, size_t maxItems) const {
    std::vector<const Finding*> picked;
    for (const auto& f : findings)
        if (f.severity >= atLeast) picked.push_back(&f);
    std::ostringstream s;
    for (size_t i = 0; i < picked.size() && i < maxItems; ++i) s << (i ? "; " : "") << picked[i]->message;
    if (picked.size() > maxItems) s << "; and " << picked.size() - maxItems << " more (report.json lists them all)";
    return s.str();
}

namespace {
std::string metres(double v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << v << " m";
    return s.str();
}
} // namespace

Verdict judgePlan(const Workspace& ws, const AuditResult& a, const Fitness& cost, const RouteResult* route) {
    Verdict v;
    auto drone = [&](size_t i) { return i < ws.drones.size() ? ws.drones[i].name : "drone " + std::to_string(i + 1); };

    // A path with nothing to fly, or positions that are not numbers, is not safe whatever else it shows.
    if (a.legs == 0) v.add({FindingSeverity::Safety, "no_legs", "", -1, 0.0, "the path has no legs to fly"});
    if (a.nonFiniteLegs > 0)
        v.add({FindingSeverity::Safety, "not_a_number", "", -1, double(a.nonFiniteLegs),
               std::to_string(a.nonFiniteLegs) + " legs have a position that is not a number"});
    // Safety: the audit's penetrations, deepest first, then ground contact.
    std::vector<AuditPenetration> pen = a.penetrations;
    std::stable_sort(pen.begin(), pen.end(), [](const auto& x, const auto& y) { return x.depthM > y.depthM; });
    for (const auto& p : pen)
        v.add({FindingSeverity::Safety, "collision", drone(p.drone), p.leg, p.depthM,
               drone(p.drone) + " leg " + std::to_string(p.leg) + " enters " + obstacleName(ws, p.obstacle) + "'s safety cylinder by " +
                   metres(p.depthM)});
    for (const auto& e : a.bandExcursions)
        if (e.minHeightM <= 0)
            v.add({FindingSeverity::Safety, "ground_contact", drone(e.drone), e.leg, -e.minHeightM,
                   drone(e.drone) + " leg " + std::to_string(e.leg) + " touches the ground (" + metres(-e.minHeightM) + " below it)"});
    if (!cost.collisionFree && pen.empty() && !a.touchesGround)
        v.add({FindingSeverity::Safety, "collision", "", -1, cost.violation,
               "the cost function finds a leg inside a safety cylinder or the ground that the audit did not (" +
                   metres(cost.violation) + ")"});

    // Requirements: the altitude band along every leg, worst first.
    std::vector<AuditBandExcursion> out;
    for (const auto& e : a.bandExcursions)
        if (e.minHeightM > 0) out.push_back(e);
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& x, const auto& y) { return std::max(x.aboveM, x.belowM) > std::max(y.aboveM, y.belowM); });
    const BandM band = ws.altitudeBandM;
    for (const auto& e : out) {
        const bool above = e.aboveM >= e.belowM;
        std::ostringstream s;
        s << drone(e.drone) << " leg " << e.leg << " flies " << metres(above ? e.aboveM : e.belowM) << (above ? " above" : " below")
          << " the altitude band (" << metres(above ? e.maxHeightM : e.minHeightM) << " above the ground; band "
          << std::setprecision(3) << band.minM << " .. " << band.maxM << " m)";
        v.add({FindingSeverity::Requirement, "altitude_band", drone(e.drone), e.leg, above ? e.aboveM : e.belowM, s.str()});
    }
    // The formation's shape (plan view when heights follow the terrain).
    const double formationToleranceM = 0.1;
    if (a.maxFormationErrorM > formationToleranceM)
        v.add({FindingSeverity::Requirement, "formation", "", -1, a.maxFormationErrorM,
               "the formation's spacing changes by up to " + metres(a.maxFormationErrorM) + " (tolerance " +
                   metres(formationToleranceM) + ")"});

    // The formation's heading follows its path: turning more than the path does is a pirouette, the drones'
    // tracks crossing. The figure is the extra arc its outermost drone sweeps.
    if (const HeadingTurn& t = a.headingTurn; t.excessDeg() > kHeadingTurnToleranceDeg) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(0) << "the formation turns " << t.formationDeg << " degrees in all, "
          << t.excessDeg() << " more than its path (" << t.pathDeg
          << " from the take-off heading to the landing heading; most between waypoints " << t.sharpestLeg << " and "
          << t.sharpestLeg + 1 << ", " << t.sharpestDeg << ")";
        v.add({FindingSeverity::Requirement, "heading_turn", "", t.sharpestLeg, t.excessDeg() * M_PI / 180.0 * ws.formationRadiusM, s.str()});
    }

    // The route search's failure is said at every level: it explains a long or odd path even when it is clear.
    if (route && !route->found)
        v.add({FindingSeverity::Note, "route_search", "", -1, 0.0,
               "the route search found " + (route->reason.empty() ? std::string("no route") : route->reason) +
                   ", so the swarm started from random points"});
    return v;
}

} // namespace fp
