#include "plan/FlightSchedule.h"

#include "flight/AutoFlight.h"
#include "flight/FlightMetrics.h"
#include "flight/SCurve.h"
#include "interop/AutoFromMission.h"
#include "io/TextFormat.h"
#include "terrain/Terrain.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace fp {

namespace {

FlownTrack flyItems(const Workspace& ws, const std::vector<MissionItem>& items, const std::string& name, double switchOnS, double dtS,
                    double maxDurationS = 4.0 * 3600.0) {
    const AutoFromMission m = autoFromMissionItems(ws, items, name);
    FlownTrack t;
    t.name = name;
    if (!m.ok) {
        t.notes.push_back(m.error);
        return t;
    }
    AutoStart start;
    start.switchOnS = switchOnS;
    start.dtS = dtS;
    start.maxDurationS = maxDurationS;
    const Terrain* terrain = ws.terrain.get();
    t = flyAuto(m.mission, m.homeGroundM, ws.flight.vehicle, start, [terrain](double x, double y) { return terrain->heightM(x, y); });
    t.name = name;
    return t;
}


// A stretch of a path flown alone from rest to rest: the drone hovers at point a as after a stop, then flies
// DO_CHANGE_SPEED and NAV_WAYPOINT to each point up to b, and stops there (a NAV_DELAY follows).
struct StretchFlight {
    std::vector<double> reachedS;  // per point a + 1 .. b, from the stretch's start
    double totalS = 0.0;           // to b
    bool ok = false;
};

StretchFlight flyStretch(const Workspace& ws, const std::vector<Eigen::Vector3d>& points, int a, int b, const std::vector<double>& speeds, double dtS) {
    AutoMission m;
    for (int k = a + 1; k <= b; ++k) {
        AutoCommand speed;
        speed.kind = AutoCommand::Kind::ChangeSpeed;
        speed.speedMps = speeds[size_t(k - a - 1)];
        m.push_back(speed);
        AutoCommand wp;
        wp.kind = AutoCommand::Kind::Waypoint;
        wp.positionM = points[size_t(k)];
        m.push_back(wp);
    }
    AutoCommand pause;
    pause.kind = AutoCommand::Kind::Delay;
    pause.delayS = 0.01;
    m.push_back(pause);
    AutoStart start;
    start.dtS = dtS;
    start.hoverAtM = points[size_t(a)];
    start.maxDurationS = 7200.0;
    const FlownTrack t = flyAuto(m, points[size_t(a)], ws.flight.vehicle, start);
    StretchFlight f;
    f.reachedS = t.waypointReachedS;
    f.ok = !f.reachedS.empty() && !std::isnan(f.reachedS.back());
    f.totalS = f.ok ? f.reachedS.back() : 0.0;
    return f;
}

// Each speed of a stretch for one drone, so that it passes the stretch's points at the reference's times
// (Levenberg-Marquardt on the flight model's passages; a speed takes effect on the leg after the waypoint where it
// is set, and on its own leg only where that has room, so both neighbours move). slowest: the largest time any
// drone so far takes over the stretch, raised by this one's.
std::vector<double> fitStretch(const Workspace& ws, const std::vector<Eigen::Vector3d>& points, int a, int b, const std::vector<double>& referenceSpeeds,
                               const std::vector<double>& targetS, const std::vector<Eigen::Vector3d>& centroid, double dtS, double* slowest) {
    const VehicleParams& vp = ws.flight.vehicle;
    const size_t m = size_t(b - a);
    std::vector<double> x(m);
    for (size_t q = 0; q < m; ++q) {
        const int k = a + int(q) + 1;
        const double own = (points[size_t(k)] - points[size_t(k - 1)]).head<2>().norm();
        const double theirs = (centroid[size_t(k)] - centroid[size_t(k - 1)]).head<2>().norm();
        x[q] = std::clamp(theirs > 1e-3 ? referenceSpeeds[q] * own / theirs : referenceSpeeds[q], kLeastChangeSpeedMps, vp.wpnavSpeedMps);
    }
    auto residuals = [&](const std::vector<double>& speeds, Eigen::VectorXd& res) {
        const StretchFlight f = flyStretch(ws, points, a, b, speeds, dtS);
        res.resize(Eigen::Index(m));
        for (size_t q = 0; q < m; ++q) res[Eigen::Index(q)] = (q < f.reachedS.size() && !std::isnan(f.reachedS[q]) ? f.reachedS[q] : 1e6) - targetS[q];
        return f.totalS;
    };
    Eigen::VectorXd res;
    double total = residuals(x, res);
    double cost = res.squaredNorm(), lambda = 1e-2;
    const Eigen::Index n = Eigen::Index(m);
    // The Jacobian by finite differences costs a flight per speed; after an accepted step it is carried on by
    // Broyden's rank-one update (no flight) and made again only when a step from it fails. On the sample this
    // flies the stretch about a third as often; on a long stretch of a poor path (an unsafe plan's) ten times less.
    auto differences = [&]() {
        Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n, n);
        for (size_t q = 0; q < m; ++q) {
            std::vector<double> y = x;
            const double h = y[q] + 0.05 <= vp.wpnavSpeedMps ? 0.05 : -0.05;
            y[q] += h;
            Eigen::VectorXd r2;
            residuals(y, r2);
            jac.col(Eigen::Index(q)) = (r2 - res) / h;
        }
        return jac;
    };
    Eigen::MatrixXd jac;
    bool fresh = false;
    int stalled = 0;
    for (int iter = 0; iter < 12 && res.cwiseAbs().maxCoeff() > 1.5 * dtS && stalled < 2; ++iter) {
        const double costBefore = cost;
        if (jac.size() == 0) {
            jac = differences();
            fresh = true;
        }
        const Eigen::MatrixXd jtj = jac.transpose() * jac;
        const Eigen::VectorXd g = jac.transpose() * res;
        bool improved = false;
        for (int tries = 0; tries < 6 && !improved; ++tries) {
            Eigen::MatrixXd a2 = jtj;
            for (Eigen::Index d = 0; d < a2.rows(); ++d) a2(d, d) += lambda * std::max(jtj(d, d), 1e-6);
            const Eigen::VectorXd step = a2.ldlt().solve(-g);
            std::vector<double> y = x;
            for (size_t q = 0; q < m; ++q) y[q] = std::clamp(y[q] + step[Eigen::Index(q)], kLeastChangeSpeedMps, vp.wpnavSpeedMps);
            Eigen::VectorXd r2;
            const double t2 = residuals(y, r2);
            if (r2.squaredNorm() < cost) {
                Eigen::VectorXd dx(n);
                for (size_t q = 0; q < m; ++q) dx[Eigen::Index(q)] = y[q] - x[q];
                if (dx.squaredNorm() > 1e-12) jac += ((r2 - res) - jac * dx) * dx.transpose() / dx.squaredNorm();
                fresh = false;
                x = y;
                res = r2;
                cost = r2.squaredNorm();
                total = t2;
                lambda = std::max(lambda / 3.0, 1e-6);
                improved = true;
            } else {
                lambda *= 10.0;
            }
        }
        // Two iterations in a row that take off less than a tenth: the speeds' limits hold the passages where they
        // are (on a poor path the fit would otherwise spend all its iterations on the last few hundredths).
        stalled = cost > 0.9 * costBefore ? stalled + 1 : 0;
        if (!improved) {
            if (fresh) break;
            jac = differences();  // the updated Jacobian led nowhere: measure it again before giving up
            fresh = true;
            lambda = 1e-2;
        }
    }
    if (slowest) *slowest = std::max(*slowest, total);
    return x;
}

// The stretch (between consecutive stops) the flight was in at time tS: the last stop any drone had left before it.
std::pair<int, int> stretchAt(const std::vector<FlownTrack>& flights, const std::vector<int>& ends, double tS) {
    size_t e = 0;
    for (size_t k = 1; k + 1 < ends.size(); ++k) {
        bool left = false;
        for (const auto& f : flights) {
            const size_t w = size_t(ends[k]);
            if (w < f.waypointReachedS.size() && !std::isnan(f.waypointReachedS[w]) && f.waypointReachedS[w] <= tS) left = true;
        }
        if (left) e = k;
    }
    return {ends[e], ends[e + 1]};
}

// When the first drone reached path point w.
double earliestReached(const std::vector<FlownTrack>& flights, size_t w) {
    double t = 1e300;
    for (const auto& f : flights)
        if (w < f.waypointReachedS.size() && !std::isnan(f.waypointReachedS[w])) t = std::min(t, f.waypointReachedS[w]);
    return t;
}

// The rows of drone i for the schedule so far.
std::vector<MissionItem> rowsFor(const Workspace& ws, const FormationPath& path, const FlightSchedule& s, size_t i) {
    WaypointsOptions o = s.exportOptions;
    o.legSpeedsMps = s.droneLegSpeedsMps[i];
    return droneMissionItems(ws, path, i, o);
}

// Index of the mission command of a path point's NAV_WAYPOINT in drone rows: rows are home, TAKEOFF, the slot,
// [the start's NAV_DELAY], then per point a DO_CHANGE_SPEED, its NAV_WAYPOINT and perhaps a stop.
} // namespace

int legFlownAt(const std::vector<FlownTrack>& flights, size_t points, double tS) {
    for (size_t w = 1; w < points; ++w)
        for (const auto& f : flights)
            if (w >= f.waypointReachedS.size() || std::isnan(f.waypointReachedS[w]) || f.waypointReachedS[w] > tS) return int(w) - 1;
    return int(points) - 2;
}

std::vector<MissionItem> scheduledMissionItems(const Workspace& ws, const FormationPath& path, const FlightSchedule& s, size_t drone) {
    if (drone < s.items.size()) return s.items[drone];
    return rowsFor(ws, path, s, drone);
}

FlightSchedule scheduleFlight(const Workspace& ws, const FormationPath& path, const FlightScheduleOptions& opt) {
    FlightSchedule r;
    const VehicleParams& vp = ws.flight.vehicle;
    const size_t nd = path.drones.size(), np = path.centroid.size();
    r.cruiseSpeedMps = opt.cruiseSpeedMps.value_or(ws.flight.cruiseSpeedMps);
    r.startGiven = opt.startSecondOfDay.has_value();
    r.startSecondOfDay = opt.startSecondOfDay.value_or(kPlaceholderStartSecondOfDay);
    if (nd == 0 || np < 2) {
        r.ok = false;
        r.problems.push_back("the path has no legs to schedule");
        return r;
    }
    const size_t legs = np - 1;
    auto name = [&](size_t i) { return i < ws.drones.size() ? ws.drones[i].name : "drone " + std::to_string(i + 1); };

    // The centroid's speed per leg: the cruise speed, lowered where a drone would exceed its horizontal limit
    // or its climb or descent rate at that pace.
    r.legSpeedMps.assign(legs, r.cruiseSpeedMps);
    r.legLimitedBy.assign(legs, "");
    r.legTurns.assign(legs, false);
    for (size_t j = 0; j < legs; ++j) {
        const double centroidXy = (path.centroid[j + 1] - path.centroid[j]).head<2>().norm();
        r.centroidHorizontalM += centroidXy;
        for (size_t i = 0; i < nd; ++i) {
            const Eigen::Vector3d d = path.drones[i][j + 1] - path.drones[i][j];
            const Eigen::Vector3d d0 = path.drones[0][j + 1] - path.drones[0][j];
            if ((d - d0).head<2>().norm() > kLegsEqualM) r.legTurns[j] = true;
            if (centroidXy < 1e-3) continue;  // a leg straight up or down: its pace is the climb's
            const double xyRatio = d.head<2>().norm() / centroidXy;
            if (xyRatio * r.legSpeedMps[j] > vp.wpnavSpeedMps) {
                r.legSpeedMps[j] = vp.wpnavSpeedMps / xyRatio;
                r.legLimitedBy[j] = name(i) + "'s WPNAV_SPEED";
            }
            const double vz = d.z() >= 0 ? vp.wpnavSpeedUpMps : vp.wpnavSpeedDnMps;
            if (std::abs(d.z()) > 1e-6 && std::abs(d.z()) * r.legSpeedMps[j] / centroidXy > vz) {
                r.legSpeedMps[j] = vz * centroidXy / std::abs(d.z());
                r.legLimitedBy[j] = name(i) + (d.z() >= 0 ? "'s climb rate (WPNAV_SPEED_UP)" : "'s descent rate (WPNAV_SPEED_DN)");
            }
        }
        r.legSpeedMps[j] = std::max(r.legSpeedMps[j], kLeastChangeSpeedMps);
        if (!r.legLimitedBy[j].empty())
            r.problems.push_back("leg " + std::to_string(j + 1) + " is flown at " + formatText("%.2f", r.legSpeedMps[j]) + " m/s for " + r.legLimitedBy[j]);
    }

    const std::vector<double> referenceLegSpeedMps = r.legSpeedMps;
    const std::vector<std::string> referenceLimitedBy = r.legLimitedBy;

    // Stops: none to begin with; the flight model then shows where the drones must stop (below).
    std::set<int> stopAt;
    std::vector<std::string> reasonAt(np);

    r.exportOptions.frame = opt.frame;
    r.droneLegSpeedsMps.assign(nd, std::vector<double>(legs, 0.0));
    std::vector<FlownTrack> flights;
    // A stretch's fit depends only on its ends and its legs' speeds: kept across rounds, so a new stop refits only
    // the stretch it splits, and a trial undone costs nothing.
    struct StretchFit {
        std::vector<std::vector<double>> speeds;  // [drone][leg of the stretch]
        double slowestS = 0.0;
    };
    std::map<std::pair<std::pair<int, int>, std::vector<double>>, StretchFit> fits;
    const double fitStepS = std::max(opt.dtS, kFitStepS);
    bool takeoffMeasured = false;
    std::vector<int> ends;

    // Flies the schedule of these stops and leg speeds: fits each stretch, sets the stops' seconds and the rows,
    // and flies every drone as switched on by hand. Leaves the rows and flights in r and flights.
    auto flySchedule = [&]() {
        // Each stretch between two stops (or the path's ends) is flown from rest to rest: its speeds are fitted with
        // the flight model so that every drone passes each of its waypoints when the centroid, flown the same way at
        // its speeds, passes them (the drones leave the stretch's first point together).
        ends = {0};
        for (int k : stopAt) ends.push_back(k);
        ends.push_back(int(np) - 1);
        std::vector<double> stretchS;  // per stretch: the slowest drone's time over it
        for (size_t e = 0; e + 1 < ends.size(); ++e) {
            const int a = ends[e], b = ends[e + 1];
            std::vector<double> referenceSpeeds;
            for (int k = a + 1; k <= b; ++k) referenceSpeeds.push_back(r.legSpeedMps[size_t(k - 1)]);
            const auto key = std::make_pair(std::make_pair(a, b), referenceSpeeds);
            auto cached = fits.find(key);
            if (cached == fits.end()) {
                StretchFit fit;
                const StretchFlight reference = flyStretch(ws, path.centroid, a, b, referenceSpeeds, fitStepS);
                fit.slowestS = reference.totalS;
                bool turns = false;
                for (int k = a; k < b; ++k) turns = turns || r.legTurns[size_t(k)];
                for (size_t i = 0; i < nd; ++i)
                    fit.speeds.push_back(turns ? fitStretch(ws, path.drones[i], a, b, referenceSpeeds, reference.reachedS, path.centroid, fitStepS, &fit.slowestS)
                                               : referenceSpeeds);
                cached = fits.emplace(key, std::move(fit)).first;
            }
            for (size_t i = 0; i < nd; ++i)
                for (int k = a + 1; k <= b; ++k) r.droneLegSpeedsMps[i][size_t(k - 1)] = cached->second.speeds[i][size_t(k - a - 1)];
            stretchS.push_back(cached->second.slowestS);
        }
        // Each stop's whole second: after the slowest drone's arrival, with the margin.
        double leaveS = 0.0;
        r.stops.clear();
        r.stopReasons.clear();
        size_t m = 0;
        for (int k : stopAt) {
            leaveS = std::ceil(leaveS + stretchS[m++] + kSyncMarginS);
            r.stops.push_back({k, int(leaveS)});
            r.stopReasons.push_back(reasonAt[size_t(k)]);
        }
        // The flight as exported: the start time, the stops' seconds; the drones switched on by hand, one after
        // another, the last with time to spare for its take-off.
        r.exportOptions.startSecondOfDay = r.startSecondOfDay;
        r.exportOptions.stops = r.stops;
        r.startS = double(r.startSecondOfDay) + 86400.0;  // the shared clock: a day's seconds, so a start just after midnight is not before 0
        r.items.assign(nd, {});
        flights.clear();
        for (size_t i = 0; i < nd; ++i) r.items[i] = rowsFor(ws, path, r, i);
        if (!takeoffMeasured) {
            // The take-off's time: a drone switched on long before the start, until it waits at its slot.
            double takeoffNeed = 0.0;
            // The first minute is flown (a take-off is done in seconds), the whole wait only for one that is not.
            for (size_t i = 0; i < nd; ++i) {
                for (const double flownS : {60.0, 600.0}) {
                    const FlownTrack early = flyItems(ws, r.items[i], name(i), r.startS - 600.0, 0.01, flownS);
                    if (early.commandDoneS.size() > 1 && !std::isnan(early.commandDoneS[1])) {
                        takeoffNeed = std::max(takeoffNeed, early.commandDoneS[1] - early.startS);
                        break;
                    }
                }
            }
            r.takeoffNeedS = takeoffNeed;
            takeoffMeasured = true;
        }
        const double lastOn = r.startS - std::ceil(r.takeoffNeedS + kSwitchOnMarginS);
        r.switchOnS.assign(nd, 0.0);
        for (size_t i = 0; i < nd; ++i) {
            r.switchOnS[i] = lastOn - double(nd - 1 - i) * kSwitchOnSkewS;
            flights.push_back(flyItems(ws, r.items[i], name(i), r.switchOnS[i], opt.dtS));
        }
        MeasureOptions mo;
        mo.separationMarginM = ws.flight.separationMarginM;
        r.metrics = measureFlight(ws, flights, mo);
        return r.metrics;
    };
    auto cutInto = [](const FlightMetrics& fm) { return fm.hasObstacles && fm.leastClearanceM < 0; };
    auto straysIn = [](const FlightMetrics& fm) { return fm.maxFormationErrorM > kStopFormationErrorM || fm.maxArrivalSpreadS > kStopArrivalSpreadS; };
    auto cruiseOf = [](const std::vector<FlownTrack>& fl) {
        double first = 1e300, last = -1e300;
        for (const auto& f : fl) {
            if (!std::isnan(f.firstLegS)) first = std::min(first, f.firstLegS);
            if (!std::isnan(f.lastWaypointS)) last = std::max(last, f.lastWaypointS);
        }
        return last > first ? last - first : 1e300;
    };

    static const std::string kCornerClearance = "the rounded corner's clearance";
    bool holds = false;
    for (int round = 0; round <= kMaxStopRounds; ++round) {
        // Where the flown track cuts a blended corner into an obstacle's safety cylinder, or the formation strays
        // by more than its tolerance, the drones stop at the waypoint nearest that moment, and all is flown again.
        const FlightMetrics fm = flySchedule();
        const bool cut = cutInto(fm);
        const bool strays = straysIn(fm);
        holds = !cut && !strays;
        if (holds || round == kMaxStopRounds) break;
        if (!opt.remedies) {
            r.problems.push_back("the path is unsafe as drawn, so it is flown once as written, without stops or slowed legs");
            break;
        }
        // Remedies, one a round: a corner whose rounded track cuts into an obstacle's safety cylinder becomes a stop;
        // where the formation strays (its legs differ only where it turns), the turning leg nearest the moment is
        // flown from a stop to a stop, and if it is already, it is flown slower (the drones' jerk-limited
        // accelerations differ less at a lower speed); a stretch that strays without turning is flown slower.
        auto nearestBlendedPoint = [&](double tS) {
            int best = -1;
            double bestGap = 1e300;
            for (const auto& f : flights)
                for (size_t w = 1; w < f.waypointReachedS.size() && w + 1 < np; ++w) {
                    if (stopAt.count(int(w)) || std::isnan(f.waypointReachedS[w])) continue;
                    const double gap = std::abs(f.waypointReachedS[w] - tS);
                    if (gap < bestGap) {
                        bestGap = gap;
                        best = int(w);
                    }
                }
            return best;
        };
        auto slow = [&](int from, int to) {  // legs from .. to - 1
            bool slowed = false;
            for (int k = from; k < to; ++k)
                if (r.legSpeedMps[size_t(k)] > kLeastStretchSpeedMps + 1e-9) {
                    r.legSpeedMps[size_t(k)] = std::max(kLeastStretchSpeedMps, r.legSpeedMps[size_t(k)] * 0.75);
                    r.legLimitedBy[size_t(k)] = "the formation's shape in flight";
                    slowed = true;
                }
            return slowed;
        };
        const double worstAtS = cut ? fm.leastClearanceAtS
                                : fm.maxFormationErrorM > kStopFormationErrorM ? fm.maxFormationErrorAtS
                                                                              : earliestReached(flights, size_t(std::max(1, fm.worstArrivalWaypoint - 1)));
        const std::pair<int, int> stretch = stretchAt(flights, ends, worstAtS);
        bool changed = false;
        if (cut) {
            // First the corner's legs slower (a slower corner's blend is tighter: it starts later and swings out
            // less), then a stop there.
            const int w = nearestBlendedPoint(worstAtS);
            if (w >= 0 && std::max(r.legSpeedMps[size_t(w - 1)], r.legSpeedMps[size_t(w)]) > kTurnThroughSpeedMps + 1e-9) {
                for (int k : {w - 1, w})
                    if (r.legSpeedMps[size_t(k)] > kTurnThroughSpeedMps + 1e-9) {
                        r.legSpeedMps[size_t(k)] = std::max(kTurnThroughSpeedMps, r.legSpeedMps[size_t(k)] * 0.75);
                        r.legLimitedBy[size_t(k)] = kCornerClearance;
                    }
                changed = true;
            } else if (w >= 0) {
                stopAt.insert(w);
                reasonAt[size_t(w)] = "the rounded corner would bring " + fm.clearanceDrone + " into " + obstacleName(ws, size_t(fm.clearanceObstacle)) +
                                      "'s safety cylinder";
                changed = true;
            }
        } else {
            // The leg flown at that moment, and the turning leg of its stretch nearest to it.
            const int leg = legFlownAt(flights, np, worstAtS);
            int turning = -1;
            for (int k = stretch.first; k < stretch.second; ++k)
                if (r.legTurns[size_t(k)] && (turning < 0 || std::abs(k - leg) < std::abs(turning - leg))) turning = k;
            if (turning >= 0) {
                // First slower, flown through (a stop costs about as much as flying a leg at three quarters of the
                // speed), then from a stop to a stop, then slower still.
                if (r.legSpeedMps[size_t(turning)] > kTurnThroughSpeedMps + 1e-9) changed = slow(turning, turning + 1);
                for (int k : {turning, turning + 1})
                    if (!changed && k > 0 && k + 1 < int(np) && stopAt.insert(k).second) {
                        reasonAt[size_t(k)] = "the formation turns on leg " + std::to_string(turning + 1);
                        changed = true;
                    }
                if (!changed) changed = slow(turning, turning + 1);
            }
        }
        if (!changed) changed = slow(stretch.first, stretch.second);
        if (!changed) break;
    }

    // The remedies are greedy, one a round, each for the worst moment then: a later one may make an earlier one
    // needless. Undo each (a stop, then each slowed leg back up a step at a time) where the schedule still holds
    // and the cruise is shorter; the schedule kept is flown last.
    if (holds && (!stopAt.empty() || std::any_of(r.legLimitedBy.begin(), r.legLimitedBy.end(), [&](const std::string& s) { return s == "the formation's shape in flight" || s == kCornerClearance; }))) {
        double bestCruiseS = cruiseOf(flights);
        int trials = 0;
        auto tryUndo = [&](auto&& change, auto&& revert) {
            if (trials++ >= kMaxUndoTrials) return false;
            change();
            const FlightMetrics fm = flySchedule();
            const double cruiseS = cruiseOf(flights);
            if (!cutInto(fm) && !straysIn(fm) && cruiseS < bestCruiseS - 0.05) {
                bestCruiseS = cruiseS;
                return true;
            }
            revert();
            return false;
        };
        const std::vector<int> stops(stopAt.rbegin(), stopAt.rend());
        for (int k : stops) {
            const std::string reason = reasonAt[size_t(k)];
            tryUndo([&] { stopAt.erase(k); }, [&] { stopAt.insert(k); reasonAt[size_t(k)] = reason; });
        }
        for (size_t j = 0; j < legs; ++j) {
            while ((r.legLimitedBy[j] == "the formation's shape in flight" || r.legLimitedBy[j] == kCornerClearance) &&
                   r.legSpeedMps[j] < referenceLegSpeedMps[j] - 1e-9) {
                const double before = r.legSpeedMps[j];
                const std::string limitedBy = r.legLimitedBy[j];
                if (!tryUndo([&] { r.legSpeedMps[j] = std::min(referenceLegSpeedMps[j], before / 0.75);
                                   if (r.legSpeedMps[j] >= referenceLegSpeedMps[j] - 1e-9) r.legLimitedBy[j] = referenceLimitedBy[j]; },
                             [&] { r.legSpeedMps[j] = before; r.legLimitedBy[j] = limitedBy; }))
                    break;
            }
        }
        if (trials > 0) flySchedule();  // the kept schedule's rows and flights (a refused trial left its own; the fits are cached)
    }
    r.flights = std::move(flights);
    for (size_t s = 0; s < r.stops.size(); ++s)
        r.problems.push_back("the drones stop at waypoint " + std::to_string(r.stops[s].pathPoint) + " and leave together " +
                             std::to_string(r.stops[s].secondsAfterStart) + " s after the start: " + r.stopReasons[s]);
    double first = 1e300, last = -1e300;
    for (const auto& f : r.flights) {
        if (!std::isnan(f.firstLegS)) first = std::min(first, f.firstLegS);
        if (!std::isnan(f.lastWaypointS)) last = std::max(last, f.lastWaypointS);
        if (!f.completed) {
            r.ok = false;
            r.problems.push_back(f.name + "'s flight does not end in a landing" + (f.notes.empty() ? std::string() : ": " + f.notes.back()));
        }
    }
    r.cruiseS = last > first ? last - first : 0.0;
    r.cruiseFactor = r.centroidHorizontalM > 1e-9 ? r.cruiseS / (r.centroidHorizontalM / r.cruiseSpeedMps) : 0.0;
    return r;
}

} // namespace fp
