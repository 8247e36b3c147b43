#include "flight/FlownTrack.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {

// Linear between the two samples about t (constant time steps: the index is computed, not searched).
Eigen::Vector3d sampleAt(const std::vector<Eigen::Vector3d>& samples, double startS, double dtS, double tS, const Eigen::Vector3d& before) {
    flightWork().samplesRead += 2;
    if (samples.empty() || tS <= startS) return samples.empty() || tS < startS ? before : samples.front();
    const double u = (tS - startS) / dtS;
    const size_t last = samples.size() - 1;
    if (u >= double(last)) return samples.back();
    const size_t k = size_t(u);
    const double f = u - double(k);
    return samples[k] + f * (samples[k + 1] - samples[k]);
}

} // namespace

FlightWork& flightWork() {
    thread_local FlightWork work;
    return work;
}

Eigen::Vector3d FlownTrack::positionAt(double tS) const { return sampleAt(positionsM, startS, dtS, tS, groundM); }

Eigen::Vector3d FlownTrack::velocityAt(double tS) const {
    if (tS > endS()) return Eigen::Vector3d::Zero();
    return sampleAt(velocitiesMps, startS, dtS, tS, Eigen::Vector3d::Zero());
}

} // namespace fp
