#pragma once

#include "formation/Formation.h"

namespace fp {

// How far a formation turns over its path, against how far the path itself turns (issue 30): the formation's
// heading follows the path, so it never needs to turn more than the path does between the take-off and landing
// headings. A formation that turns more pirouettes: its drones' tracks cross.
struct HeadingTurn {
    // The formation's orientation at each waypoint, from the drones' positions about the centroid (plan view; not
    // the heading the planner meant), the turn between consecutive waypoints the short way round, summed.
    double formationDeg = 0.0;
    // The path's own turning at the formation's scale (headingSpanM): its direction, the chord from that far back
    // along it to that far on, followed from the take-off heading along the whole path to the landing heading, each
    // step the short way round, summed. A jog or a leg that doubles back over less than that is not counted.
    double pathDeg = 0.0;
    // Where the formation turns most between two waypoints (the leg from it to the next), and by how much.
    int sharpestLeg = -1;
    double sharpestDeg = 0.0;
    double excessDeg() const { return formationDeg - pathDeg; }
};

// What the formation may turn beyond its path before the verdict says so (rounding of exported positions).
inline constexpr double kHeadingTurnToleranceDeg = 1.0;

// With a fixed (north-up) formation, or offsets that leave no orientation (all on the centroid), the formation turns 0.
HeadingTurn measureHeadingTurn(const Workspace& ws, const FormationPath& path);

} // namespace fp
