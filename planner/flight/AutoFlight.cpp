#include "flight/AutoFlight.h"

#include "flight/WaypointNav.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <cmath>

namespace fp {

namespace {

using Kind = AutoCommand::Kind;

bool isNav(Kind k) { return k != Kind::ChangeSpeed && k != Kind::DoOther; }

// AP_Math's sqrt_controller: a proportional response that turns into a constant-deceleration one far away.
double sqrtController(double error, double p, double accelMax, double dtS) {
    double correction;
    const double linear = accelMax / (p * p);
    if (error > linear) correction = std::sqrt(2.0 * accelMax * (error - linear / 2.0));
    else if (error < -linear) correction = -std::sqrt(2.0 * accelMax * (-error - linear / 2.0));
    else correction = error * p;
    if (dtS > 0) correction = std::clamp(correction, -std::abs(error) / dtS, std::abs(error) / dtS);
    return correction;
}

// AP_RTC::get_time_utc with the milliseconds 0: how long until the given time of day (seconds of the day are the
// shared clock modulo a day), the next day's once it has passed. Fields of -1 are not matched (the first one that
// is not -1 and those after it count).
double secondsUntilTimeOfDay(double nowS, int hour, int minute, int second) {
    const double today = std::fmod(std::fmod(nowS, 86400.0) + 86400.0, 86400.0);
    const double nowMs = std::floor(today * 1000.0 + 1e-6);
    const long curH = long(nowMs / 3600000.0), curM = long(std::fmod(nowMs, 3600000.0) / 60000.0);
    const long curS = long(std::fmod(nowMs, 60000.0) / 1000.0), curMs = long(std::fmod(nowMs, 1000.0));
    int largest = hour != -1 ? 4 : minute != -1 ? 3 : second != -1 ? 2 : 1;
    long delay = -curMs;  // the target's milliseconds are 0
    if (largest == 1) return (delay < 0 ? delay + 1000 : delay) / 1000.0;
    delay += (long(second) - curS) * 1000;
    if (largest == 2 && delay < 0) return (delay + 60000) / 1000.0;
    if (largest >= 3) delay += (long(minute) - curM) * 60000;
    if (largest == 3 && delay < 0) return (delay + 3600000) / 1000.0;
    if (largest >= 4) delay += (long(hour) - curH) * 3600000;
    if (largest == 4 && delay < 0) delay += 86400000;
    return delay / 1000.0;
}

class Flight {
public:
    Flight(const AutoMission& m, const Eigen::Vector3d& ground, const VehicleParams& p, const AutoStart& s,
           const std::function<double(double, double)>& groundHeight)
        : m_(m), params_(p), start_(s), groundHeight_(groundHeight), nav_(p) {
        tr_.startS = s.switchOnS;
        stepS_ = s.dtS > 0 ? s.dtS : 0.0025;
        stride_ = std::max(1L, std::lround(s.recordStepS / stepS_));
        tr_.dtS = stepS_ * double(stride_);
        tr_.groundM = ground;
        tr_.commandStartS.assign(m.size(), FlownTrack::nan());
        tr_.commandDoneS.assign(m.size(), FlownTrack::nan());
        for (size_t i = 0; i < m.size(); ++i)
            if (m[i].kind == Kind::Waypoint) {
                tr_.waypointCommand.push_back(int(i));
                tr_.waypointReachedS.push_back(FlownTrack::nan());
                tr_.waypointStopped.push_back(false);
            }
        pos_ = ground;
        if (s.hoverAtM) {
            pos_ = *s.hoverAtM;
            mode_ = Mode::Waypoint;
            nav_.init(pos_);
            navActive_ = true;
            tr_.liftoffS = tr_.takeoffDoneS = tr_.startS;
        }
    }

    FlownTrack run() {
        const double dt = stepS_;
        const long steps = long(std::ceil(start_.maxDurationS / dt));
        record();
        if (!start_.hoverAtM && !startsWithTakeoff()) {
            tr_.notes.push_back("ArduCopter does not start a mission on the ground whose first navigation command is not a TAKEOFF: "
                                "the drone stays where it is");
            return std::move(tr_);
        }
        long k = 1;
        for (; k <= steps && !over_; ++k) {
            now_ = tr_.startS + double(k) * dt;
            ++flightWork().modelSteps;
            updateMission();
            if (over_) break;
            runController(dt);
            if (k % stride_ == 0) record();
        }
        if (k % stride_ != 0) record();  // the end (at rest), on the next sample's time
        if (!over_) tr_.notes.push_back("the flight had not ended after " + formatText("%.0f", start_.maxDurationS) + " s of simulation");
        return std::move(tr_);
    }

private:
    enum class Mode { Ground, Takeoff, Waypoint, Descend, Done };

    bool startsWithTakeoff() const {
        for (const auto& c : m_)
            if (isNav(c.kind)) return c.kind == Kind::Takeoff;
        return false;
    }

    void record() {
        tr_.positionsM.push_back(pos_);
        tr_.velocitiesMps.push_back(vel_);
    }

    void note(const AutoCommand& c, const std::string& what) {
        tr_.notes.push_back("row " + std::to_string(c.row) + ": " + what);
    }

    // AP_Mission::update, then the navigation commands' start and verify (ModeAuto::start_command / verify_command).
    void updateMission() {
        if (navLoaded_) {
            if (verifyNav()) {
                tr_.commandDoneS[size_t(nav_idx_)] = now_;
                navLoaded_ = false;
                if (m_[size_t(nav_idx_)].kind == Kind::Land) {
                    // Landed: the mission is complete (ArduCopter disarms).
                    tr_.completed = true;
                    over_ = true;
                    return;
                }
                advanceNav();
            }
        } else {
            advanceNav();
        }
        // The DO commands after the first of a scan run one a loop (AP_Mission::advance_current_do_cmd).
        if (!over_ && pendingDo_ >= 0) {
            const int i = pendingDo_;
            pendingDo_ = -1;
            for (int j = i + 1; j < int(m_.size()) && j < nav_idx_; ++j, ++flightWork().commandsScanned)
                if (!isNav(m_[size_t(j)].kind)) {
                    pendingDo_ = j;
                    break;
                }
            runDo(i);
        }
    }

    void advanceNav() {
        // AP_Mission::advance_current_nav_cmd: from the command after the one completed, the first DO command found
        // is started at once, then the next navigation command.
        bool doStarted = false;
        int firstLater = -1;
        for (int i = nav_idx_ + 1; i < int(m_.size()); ++i) {
            ++flightWork().commandsScanned;
            const AutoCommand& c = m_[size_t(i)];
            if (!isNav(c.kind)) {
                if (!doStarted) {
                    doStarted = true;
                    runDo(i);
                } else if (firstLater < 0) {
                    firstLater = i;
                }
                continue;
            }
            nav_idx_ = i;
            navLoaded_ = true;
            pendingDo_ = firstLater;
            tr_.commandStartS[size_t(i)] = now_;
            startNav(c);
            return;
        }
        // The end of the mission before a landing: the drone holds where it is (ArduCopter then waits for the pilot).
        if (mode_ != Mode::Done) tr_.notes.push_back("the mission ends without landing: the drone is left hovering");
        over_ = true;
    }

    void runDo(int i) {
        const AutoCommand& c = m_[size_t(i)];
        tr_.commandStartS[size_t(i)] = now_;
        tr_.commandDoneS[size_t(i)] = now_;
        if (c.kind == Kind::DoOther) {
            note(c, "command " + std::to_string(c.command) + " does not change the flight in the model");
            return;
        }
        // ModeAuto::do_change_speed: a speed <= 0 leaves the speed as it was.
        if (c.speedMps > 0) {
            if (c.speedType == 2) nav_.setSpeedUp(c.speedMps);
            else if (c.speedType == 3) nav_.setSpeedDown(c.speedMps);
            else {
                if (c.speedMps < kLeastChangeSpeedMps) note(c, "DO_CHANGE_SPEED of " + formatText("%.2f", c.speedMps) + " m/s is below ArduCopter's least speed and may be ignored");
                nav_.setSpeedXy(c.speedMps);
                speedOverrideMps_ = c.speedMps;
            }
        }
    }

    // The next navigation command's position, as ModeAuto::loc_from_cmd fills a missing one from the last.
    Eigen::Vector3d locationOf(const AutoCommand& c, const Eigen::Vector3d& fallback) const {
        Eigen::Vector3d p = c.positionM;
        if (!c.hasPosition) p.head<2>() = fallback.head<2>();
        if (!c.hasAltitude) p.z() = fallback.z();
        return p;
    }

    void wpStart(const Eigen::Vector3d& destination) {
        // ModeAuto::wp_start: the controller is initialised where the target is when it was not running, after a
        // take-off at the take-off's top (Mode::auto_takeoff_get_position).
        if (!navActive_) {
            Eigen::Vector3d from = pos_;
            if (mode_ == Mode::Takeoff) from.z() = takeoffTop_;
            nav_.init(from, speedOverrideMps_);
        }
        nav_.setDestination(destination);
        mode_ = Mode::Waypoint;
    }

    void startNav(const AutoCommand& c) {
        switch (c.kind) {
        case Kind::Takeoff: {
            if (mode_ != Mode::Ground) {
                // Airborne already: ArduCopter climbs from where it is (never down).
                takeoffTop_ = std::max(c.positionM.z(), pos_.z());
            } else {
                takeoffTop_ = std::max(c.positionM.z(), tr_.groundM.z());
            }
            takeoffFrom_ = pos_;
            const Eigen::Vector3d top(pos_.x(), pos_.y(), takeoffTop_);
            climb_.calculateTrack(takeoffFrom_, top, params_.wpnavSpeedMps, params_.wpnavSpeedUpMps, params_.wpnavSpeedDnMps, params_.wpnavAccelMps2,
                                  params_.wpnavAccelZMps2, params_.pscJerkZMps3 * M_PI / (2.0 * std::max(params_.atcInputTcS, 0.1)) * 0.5,
                                  params_.pscJerkZMps3);
            climbElapsedS_ = 0.0;
            liftoffAtS_ = now_ + (mode_ == Mode::Ground ? params_.motSpoolTimeS + params_.takeoffSlewTimeS : 0.0);
            mode_ = Mode::Takeoff;
            break;
        }
        case Kind::Waypoint: {
            const Eigen::Vector3d dest = locationOf(c, nav_.destinationM());
            wpStart(dest);
            holdStartS_ = FlownTrack::nan();
            // ModeAuto::set_next_wp: no next leg when this waypoint holds, or when the next navigation command is not
            // a waypoint (the drone then stops here).
            if (c.holdS <= 0) {
                for (size_t j = size_t(nav_idx_) + 1; j < m_.size(); ++j) {
                    if (!isNav(m_[j].kind)) continue;
                    if (m_[j].kind == Kind::Waypoint) nav_.setDestinationNext(locationOf(m_[j], dest));
                    break;
                }
            }
            if (std::isnan(tr_.firstLegS) && (dest - pos_).head<2>().norm() > 0.05) tr_.firstLegS = now_;
            break;
        }
        case Kind::Delay: {
            double waitS = 0.0;
            if (c.delayS > 0) waitS = c.delayS;
            else if (start_.gpsTime) waitS = secondsUntilTimeOfDay(now_, c.utcHour, c.utcMinute, c.utcSecond);
            else note(c, "NAV_DELAY to a time of day without GPS time does not wait");
            delayUntilS_ = now_ + std::floor(waitS * 1000.0 + 1e-6) / 1000.0;  // milliseconds, as the firmware counts
            break;
        }
        case Kind::Land: {
            if (c.hasPosition) {
                // ModeAuto::do_land: to the position at the present height, then down.
                Eigen::Vector3d p = c.positionM;
                p.z() = pos_.z();
                landGroundM_ = c.positionM.z();
                landFlying_ = true;
                wpStart(p);
            } else {
                landGroundM_ = groundHeight_ ? groundHeight_(pos_.x(), pos_.y()) : tr_.groundM.z();
                landFlying_ = false;
                startDescent();
            }
            break;
        }
        case Kind::ChangeSpeed:
        case Kind::DoOther:
        case Kind::Other:
            note(c, "command " + std::to_string(c.command) + " is not flown by the model: the simulated flight stops here");
            over_ = true;
            break;
        }
    }

    void startDescent() {
        mode_ = Mode::Descend;
        descentSpeedMps_ = 0.0;
        tr_.landingStartS = now_;
    }

    bool verifyNav() {
        const AutoCommand& c = m_[size_t(nav_idx_)];
        switch (c.kind) {
        case Kind::Takeoff: {
            if (mode_ != Mode::Takeoff || now_ < liftoffAtS_) return false;
            const SCurve::State s = climb_.stateAt(climbElapsedS_);
            const double climb = takeoffTop_ - takeoffFrom_.z();
            const bool high = s.distanceM >= 0.9 * climb - 1e-9;
            const bool slow = s.speed < params_.wpnavSpeedUpMps * 0.1;
            if (high && slow) {
                tr_.takeoffDoneS = now_;
                return true;
            }
            return false;
        }
        case Kind::Waypoint: {
            if (!nav_.reachedDestination()) return false;
            if (std::isnan(holdStartS_)) {
                holdStartS_ = now_;
                for (size_t w = 0; w < tr_.waypointCommand.size(); ++w)
                    if (tr_.waypointCommand[w] == nav_idx_) {
                        tr_.waypointReachedS[w] = now_;
                        tr_.waypointStopped[w] = !nav_.fastWaypoint();
                    }
                tr_.lastWaypointS = now_;
            }
            return now_ - holdStartS_ >= std::floor(c.holdS) - 1e-9;
        }
        case Kind::Delay:
            return now_ > delayUntilS_ + 1e-9;
        case Kind::Land:
            if (landFlying_) {
                if (nav_.reachedDestination()) {
                    landFlying_ = false;
                    startDescent();
                }
                return false;
            }
            return mode_ == Mode::Done && now_ >= landedAtS_ + 1.0 - 1e-9;  // the land detector's second
        default:
            return true;
        }
    }

    void runController(double dt) {
        navActive_ = false;
        switch (mode_) {
        case Mode::Ground:
        case Mode::Done:
            vel_.setZero();
            break;
        case Mode::Takeoff:
            if (now_ > liftoffAtS_) {
                if (std::isnan(tr_.liftoffS)) tr_.liftoffS = now_ - dt;
                climbElapsedS_ = std::min(climbElapsedS_ + dt, climb_.timeEnd());
                const SCurve::State s = climb_.stateAt(climbElapsedS_);
                pos_ = takeoffFrom_ + Eigen::Vector3d(0, 0, s.distanceM);
                vel_ = Eigen::Vector3d(0, 0, s.speed);
            }
            break;
        case Mode::Waypoint: {
            nav_.update(dt);
            navActive_ = true;
            Eigen::Vector3d target = nav_.targetPosM();
            Eigen::Vector3d velocity = nav_.targetVelMps();
            // The take-off's last tenth: the climb goes on to its top while the waypoint above the spot is held
            // (the position controller shapes the step the firmware's target makes there).
            if (climbElapsedS_ < climb_.timeEnd() && (target - Eigen::Vector3d(takeoffFrom_.x(), takeoffFrom_.y(), takeoffTop_)).norm() < 0.01) {
                climbElapsedS_ = std::min(climbElapsedS_ + dt, climb_.timeEnd());
                const SCurve::State s = climb_.stateAt(climbElapsedS_);
                target = takeoffFrom_ + Eigen::Vector3d(0, 0, s.distanceM);
                velocity = Eigen::Vector3d(0, 0, s.speed);
            } else {
                climbElapsedS_ = climb_.timeEnd();
            }
            pos_ = target;
            vel_ = velocity;
            break;
        }
        case Mode::Descend: {
            // Mode::land_run_vertical_control: towards LAND_ALT_LOW at LAND_SPEED_HIGH (or WPNAV_SPEED_DN), below it at
            // LAND_SPEED, the changes within WPNAV_ACCEL_Z (PSC_POSZ_P is 1).
            const double above = pos_.z() - landGroundM_;
            const double high = params_.landSpeedHighMps > 0 ? params_.landSpeedHighMps : params_.wpnavSpeedDnMps;
            const double fastest = std::max(high, params_.landSpeedMps);
            double wanted = -sqrtController(std::max(params_.landAltLowM, 1.0) - above, 1.0, params_.wpnavAccelZMps2, dt);
            wanted = std::clamp(wanted, params_.landSpeedMps, fastest);
            const double step = params_.wpnavAccelZMps2 * dt;
            descentSpeedMps_ = std::clamp(wanted, descentSpeedMps_ - step, descentSpeedMps_ + step);
            pos_.z() -= descentSpeedMps_ * dt;
            vel_ = Eigen::Vector3d(0, 0, -descentSpeedMps_);
            if (pos_.z() <= landGroundM_) {
                pos_.z() = landGroundM_;
                vel_.setZero();
                tr_.touchdownS = now_;
                landedAtS_ = now_;
                mode_ = Mode::Done;
            }
            break;
        }
        }
    }

    const AutoMission& m_;
    VehicleParams params_;
    AutoStart start_;
    std::function<double(double, double)> groundHeight_;
    WaypointNav nav_;
    FlownTrack tr_;
    Mode mode_ = Mode::Ground;
    Eigen::Vector3d pos_{0, 0, 0}, vel_{0, 0, 0};
    double now_ = 0.0, stepS_ = 0.0025;
    long stride_ = 1;
    int nav_idx_ = -1, pendingDo_ = -1;
    bool navLoaded_ = false, navActive_ = false, over_ = false;
    double speedOverrideMps_ = 0.0;
    // take-off
    SCurve climb_;
    Eigen::Vector3d takeoffFrom_{0, 0, 0};
    double takeoffTop_ = 0.0, climbElapsedS_ = 0.0, liftoffAtS_ = 0.0;
    // waypoint hold, delay, landing
    double holdStartS_ = FlownTrack::nan(), delayUntilS_ = 0.0;
    bool landFlying_ = false;
    double landGroundM_ = 0.0, descentSpeedMps_ = 0.0, landedAtS_ = 0.0;
};

} // namespace

FlownTrack flyAuto(const AutoMission& mission, const Eigen::Vector3d& groundM, const VehicleParams& params, const AutoStart& start,
                   const std::function<double(double, double)>& groundHeightM) {
    Flight f(mission, groundM, params, start, groundHeightM);
    return f.run();
}

} // namespace fp
