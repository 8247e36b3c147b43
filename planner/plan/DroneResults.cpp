#include "plan/DroneResults.h"

#include "interop/FrameHeight.h"

#include <cmath>

namespace fp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "NAV_WAYPOINT" from commandName's "NAV_WAYPOINT (16)".
std::string shortCommandName(int command) {
    if (const MavCommandInfo* info = mavCommandInfo(command)) return info->name;
    return "command " + std::to_string(command);
}

} // namespace

std::vector<DroneResult> droneResults(const PlanResult& plan) {
    std::vector<DroneResult> out;
    const FlightSchedule& s = plan.schedule;
    if (!plan.workspace || s.items.empty()) return out;
    const Workspace& ws = *plan.workspace;
    const FlightMetrics& m = s.metrics;  // measured on the flight the verdict judged
    for (size_t i = 0; i < s.items.size(); ++i) {
        DroneResult d;
        d.name = i < ws.drones.size() ? ws.drones[i].name : "drone " + std::to_string(i + 1);
        const FlownTrack* track = i < s.flights.size() ? &s.flights[i] : nullptr;
        const std::vector<Eigen::Vector3d>* p = i < plan.path.drones.size() ? &plan.path.drones[i] : nullptr;
        double speed = ws.flight.vehicle.wpnavSpeedMps;  // AUTO starts at WPNAV_SPEED until a DO_CHANGE_SPEED
        int nextPoint = 0;    // the NAV_WAYPOINT rows fly the drone's path points in order, the slot first
        int waypointNumber = 0;
        for (const MissionItem& it : s.items[i]) {
            DroneResultRow r;
            r.seq = it.seq;
            r.command = it.command;
            r.commandName = it.seq == 0 ? "HOME" : shortCommandName(it.command);
            r.hasPosition = it.seq == 0 || commandHasPosition(it.command);
            r.latDeg = it.latDeg;
            r.lonDeg = it.lonDeg;
            r.altM = it.altM;
            r.frame = it.frame;
            r.speedMps = kNaN;
            r.reachedS = kNaN;
            r.legClearanceM = kNaN;
            const size_t c = size_t(it.seq) - 1;  // the AutoMission's command index (home is not a command)
            auto at = [&](const std::vector<double>& v) { return track && it.seq > 0 && c < v.size() ? v[c] - s.startS : kNaN; };
            if (it.seq > 0 && it.command == mav::DoChangeSpeed) {
                speed = it.param2;
                r.speedMps = speed;
                r.reachedS = at(track ? track->commandStartS : std::vector<double>{});
            } else if (it.seq > 0 && it.command == mav::NavWaypoint) {
                r.speedMps = speed;
                r.pathPoint = nextPoint++;
                if (track && size_t(waypointNumber) < track->waypointReachedS.size()) r.reachedS = track->waypointReachedS[size_t(waypointNumber)] - s.startS;
                ++waypointNumber;
                if (p && r.pathPoint >= 1 && size_t(r.pathPoint) < p->size() && !ws.obstacles.empty()) {
                    const LegClearance lc = legClearance(ws, i, (*p)[size_t(r.pathPoint) - 1], (*p)[size_t(r.pathPoint)]);
                    r.legClearanceM = lc.clearanceM;
                    if (lc.obstacle >= 0) r.clearanceObstacle = obstacleName(ws, size_t(lc.obstacle));
                }
                r.editable = p && r.pathPoint >= 1 && size_t(r.pathPoint) + 1 < p->size();
            } else if (it.seq > 0 && it.command == mav::NavLand) {
                r.reachedS = track ? track->touchdownS - s.startS : kNaN;
            } else if (it.seq > 0) {
                r.reachedS = at(track ? track->commandDoneS : std::vector<double>{});
            }
            d.rows.push_back(std::move(r));
        }
        if (i < m.flightTimeS.size()) d.flightTimeS = m.flightTimeS[i];
        if (i < m.distanceM.size()) d.distanceM = m.distanceM[i];
        if (i < m.droneLeastClearanceM.size()) {
            d.leastClearanceM = m.droneLeastClearanceM[i];
            if (m.droneClearanceObstacle[i] >= 0) d.clearanceObstacle = obstacleName(ws, size_t(m.droneClearanceObstacle[i]));
        }
        if (i < m.droneLeastSeparationM.size()) {
            d.leastSeparationM = m.droneLeastSeparationM[i];
            d.nearestDrone = m.droneNearestDrone[i];
        }
        d.enduranceS = ws.flight.enduranceS;
        d.reservePct = ws.flight.batteryReservePct;
        if (d.enduranceS) {
            d.usableS = *d.enduranceS * (1.0 - d.reservePct / 100.0);
            d.batteryNeededPct = 100.0 * d.flightTimeS / *d.enduranceS;
            d.withinEndurance = d.flightTimeS <= d.usableS;  // the same test as the verdict's "endurance" finding
        }
        out.push_back(std::move(d));
    }
    return out;
}

std::vector<Eigen::Vector3d> centroidForDroneMove(const Workspace& ws, const FormationPath& path, size_t drone, int pathPoint,
                                                  const Eigen::Vector3d& targetM) {
    if (drone >= path.drones.size() || pathPoint < 1 || size_t(pathPoint) + 1 >= path.centroid.size() || !targetM.allFinite()) return {};
    const size_t w = size_t(pathPoint);
    FormationPath trial = path;
    // The offset moves the formation's waypoint; its heading there then follows the new path and turns the drone
    // about the centroid a little, so the offset is corrected from where the drone ended (a few rounds: the
    // heading changes far less than the move).
    for (int round = 0; round < 8; ++round) {
        const Eigen::Vector3d miss = targetM - trial.drones[drone][w];
        if (round > 0 && miss.norm() < 1e-5) break;
        trial.centroid[w] += miss;
        buildFormationPath(ws, trial);
    }
    return trial.centroid;
}

std::vector<Eigen::Vector3d> centroidForRowEdit(const PlanResult& plan, size_t drone, int seq, double latDeg, double lonDeg, double altM, std::string* why) {
    auto fail = [&](const std::string& w) {
        if (why) *why = w;
        return std::vector<Eigen::Vector3d>{};
    };
    const auto rows = droneResults(plan);
    if (!plan.workspace || drone >= rows.size()) return fail("there is no plan for that drone");
    const Workspace& ws = *plan.workspace;
    const DroneResultRow* row = nullptr;
    for (const auto& r : rows[drone].rows)
        if (r.seq == seq) row = &r;
    if (!row || !row->editable) return fail("only a waypoint between take-off and landing can be moved");
    if (!(std::abs(latDeg) <= 90 && std::abs(lonDeg) <= 180)) return fail("the latitude or longitude is out of range");
    const Eigen::Vector2d en = ws.frame.toLocal({latDeg, lonDeg});
    const Eigen::Vector2d home = droneGroundSpot(ws, drone, true);
    const auto z = localHeightInFrameM(ws, row->frame, en, altM, ws.terrain->heightM(home.x(), home.y()));
    if (!z || !std::isfinite(*z)) return fail("the altitude has no height in the row's frame");
    return centroidForDroneMove(ws, plan.path, drone, row->pathPoint, {en.x(), en.y(), *z});
}

} // namespace fp
