#include "plan/PathCodec.h"

#include "terrain/Terrain.h"

#include <algorithm>

namespace fp {

PathProblem::PathProblem(std::shared_ptr<const Workspace> ws, int freeWaypoints)
    : ws_(std::move(ws)), n_(freeWaypoints), cost_(ws_), takeoffGroundM_(ws_->terrain->heightM(ws_->takeoffM.x(), ws_->takeoffM.y())),
      landingGroundM_(ws_->terrain->heightM(ws_->landingM.x(), ws_->landingM.y())) {
    const double shrink = ws_->formationRadiusM;
    double e0 = ws_->boxMinM.x() + shrink, e1 = ws_->boxMaxM.x() - shrink;
    double n0 = ws_->boxMinM.y() + shrink, n1 = ws_->boxMaxM.y() - shrink;
    // Never so tight that take-off or landing fall outside, nor inverted for a tiny box.
    for (const Eigen::Vector2d& p : {ws_->takeoffM, ws_->landingM}) {
        e0 = std::min(e0, p.x()); e1 = std::max(e1, p.x());
        n0 = std::min(n0, p.y()); n1 = std::max(n1, p.y());
    }
    lower_.resize(dimension());
    upper_.resize(dimension());
    for (int j = 0; j < n_; ++j) {
        lower_[size_t(j)] = e0;           upper_[size_t(j)] = e1;
        lower_[size_t(n_ + j)] = n0;      upper_[size_t(n_ + j)] = n1;
        lower_[size_t(2 * n_ + j)] = 0.0; upper_[size_t(2 * n_ + j)] = ws_->maxHeightM;
    }
}

void PathProblem::bounds(std::vector<double>& lower, std::vector<double>& upper) const {
    lower = lower_;
    upper = upper_;
}

Eigen::Vector3d PathProblem::takeoffAtCruise() const { return {ws_->takeoffM.x(), ws_->takeoffM.y(), takeoffGroundM_ + ws_->cruiseHeightAboveGroundM()}; }

Eigen::Vector3d PathProblem::landingAtCruise() const { return {ws_->landingM.x(), ws_->landingM.y(), landingGroundM_ + ws_->cruiseHeightAboveGroundM()}; }

void PathProblem::decode(const double* x, FormationPath& out) const {
    // The ground under every centroid waypoint, looked up once: the waypoints' heights are above it, and the
    // formation's drones keep the centroid's height above their own ground.
    thread_local std::vector<double> ground;
    decodeCentroid(x, out, ground);
    buildFormationPath(*ws_, out, ground.data());
}

void PathProblem::decodeCentroid(const double* x, FormationPath& out, std::vector<double>& ground) const {
    ground.resize(size_t(n_ + 2));
    ground.front() = takeoffGroundM_;
    ground.back() = landingGroundM_;
    ws_->terrain->heightsAt(x, x + n_, ground.data() + 1, size_t(n_));
    out.centroid.resize(size_t(n_ + 2));
    out.centroid.front() = takeoffAtCruise();
    for (int j = 0; j < n_; ++j) out.centroid[size_t(j + 1)] = {x[j], x[n_ + j], ground[size_t(j + 1)] + x[2 * n_ + j]};
    out.centroid.back() = landingAtCruise();
}

std::vector<double> PathProblem::encode(const std::vector<Eigen::Vector3d>& w) const {
    std::vector<double> x(dimension());
    for (int j = 0; j < n_ && size_t(j) < w.size(); ++j) {
        x[size_t(j)] = w[size_t(j)].x();
        x[size_t(n_ + j)] = w[size_t(j)].y();
        x[size_t(2 * n_ + j)] = w[size_t(j)].z() - ws_->terrain->heightM(w[size_t(j)].x(), w[size_t(j)].y());
    }
    return x;
}

Fitness PathProblem::evaluate(const double* x) const {
    thread_local FormationPath path;
    decode(x, path);
    return cost_.evaluate(path);
}

Fitness PathProblem::evaluateAgainst(const double* x, const Fitness& bound) const {
    thread_local FormationPath path;
    thread_local std::vector<double> ground;
    decodeCentroid(x, path, ground);
    // The formation is built only if the centroid's range term leaves the path a chance against the bound.
    return cost_.evaluateAgainst(path, bound, [&](FormationPath& p) { buildFormationPath(*ws_, p, ground.data()); });
}

Fitness PathProblem::evaluatePath(FormationPath& path) const {
    buildFormationPath(*ws_, path);
    return cost_.evaluate(path);
}

} // namespace fp
