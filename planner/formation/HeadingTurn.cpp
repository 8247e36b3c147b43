#include "formation/HeadingTurn.h"
#include "geometry/Angle.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace fp {

namespace {

double degrees(double rad) { return rad * 180.0 / M_PI; }

// The compass heading that best maps the body offsets onto the drones' positions about the centroid at waypoint j
// (the least-squares rotation in the plane), or none when the offsets leave no orientation.
std::optional<double> orientationRad(const Workspace& ws, const FormationPath& path, size_t j) {
    double dotSum = 0.0, crossSum = 0.0;
    for (size_t i = 0; i < ws.drones.size() && i < path.drones.size(); ++i) {
        if (j >= path.drones[i].size()) return std::nullopt;
        const Eigen::Vector2d body = rotateOffset(ws.drones[i].offsetM, 0.0).head<2>();
        const Eigen::Vector2d actual = (path.drones[i][j] - path.centroid[j]).head<2>();
        dotSum += body.dot(actual);
        crossSum += body.x() * actual.y() - body.y() * actual.x();
    }
    if (!std::isfinite(dotSum + crossSum) || std::hypot(dotSum, crossSum) < 1e-9) return std::nullopt;
    // Counter-clockwise in east/north is the compass turned the other way.
    return -std::atan2(crossSum, dotSum);
}

// The centroid path in plan view by arc length.
class PlanPolyline {
public:
    explicit PlanPolyline(const std::vector<Eigen::Vector3d>& c) {
        for (const auto& p : c) points_.push_back(p.head<2>());
        atM_.assign(points_.size(), 0.0);
        for (size_t j = 1; j < points_.size(); ++j) atM_[j] = atM_[j - 1] + (points_[j] - points_[j - 1]).norm();
    }
    double lengthM() const { return atM_.back(); }
    double atM(size_t j) const { return atM_[j]; }
    // The point s metres along (clamped to the ends).
    Eigen::Vector2d pointAt(double s) const {
        if (s <= 0) return points_.front();
        if (s >= lengthM()) return points_.back();
        const size_t k = size_t(std::upper_bound(atM_.begin(), atM_.end(), s) - atM_.begin());  // atM_[k - 1] <= s < atM_[k]
        const double legM = atM_[k] - atM_[k - 1];
        return legM > 0 ? Eigen::Vector2d(points_[k - 1] + (points_[k] - points_[k - 1]) * ((s - atM_[k - 1]) / legM)) : points_[k];
    }

private:
    std::vector<Eigen::Vector2d> points_;
    std::vector<double> atM_;
};

} // namespace

HeadingTurn measureHeadingTurn(const Workspace& ws, const FormationPath& path) {
    HeadingTurn t;
    const auto& c = path.centroid;
    if (c.size() < 2) return t;
    for (const auto& p : c)
        if (!p.allFinite()) return t;
    // The path's direction at the formation's scale (the chord from headingSpanM back to headingSpanM on), every
    // 5 cm and at every waypoint, from the take-off heading to the landing heading: the least the formation has to
    // turn to follow it, measured independently of how the planner chose its headings.
    const PlanPolyline line(c);
    const double spanM = headingSpanM(ws), stepM = 0.05;
    std::vector<double> at;
    const double lengthM = line.lengthM();
    const long samples = long(std::min(std::ceil(lengthM / stepM), 1e6));
    for (long q = 0; q <= samples; ++q) at.push_back(samples > 0 ? lengthM * double(q) / double(samples) : 0.0);
    for (size_t j = 0; j < c.size(); ++j) at.push_back(line.atM(j));
    std::sort(at.begin(), at.end());
    double previous = ws.takeoffHeadingRad;
    for (double s : at) {
        const Eigen::Vector2d chord = line.pointAt(s + spanM) - line.pointAt(s - spanM);
        if (chord.norm() < 1e-9) continue;
        const double dirRad = std::atan2(chord.x(), chord.y());
        t.pathDeg += std::abs(degrees(wrapPi(dirRad - previous)));
        previous = dirRad;
    }
    t.pathDeg += std::abs(degrees(wrapPi(ws.landingHeadingRad - previous)));
    if (!ws.turnWithHeading) return t;
    // The formation, waypoint by waypoint (a waypoint that leaves no orientation is skipped).
    std::optional<double> before = orientationRad(ws, path, 0);
    size_t beforeJ = 0;
    for (size_t j = 1; j < c.size(); ++j) {
        const std::optional<double> now = orientationRad(ws, path, j);
        if (!now) continue;
        if (before) {
            const double turnDeg = std::abs(degrees(wrapPi(*now - *before)));
            t.formationDeg += turnDeg;
            if (turnDeg > t.sharpestDeg) {
                t.sharpestDeg = turnDeg;
                t.sharpestLeg = int(beforeJ);
            }
        }
        before = now;
        beforeJ = j;
    }
    return t;
}

} // namespace fp
