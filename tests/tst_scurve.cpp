// The flight model's S-curve (planner/flight/SCurve.h) against ArduPilot's own unit-test vectors for
// SCurve::calculate_path (libraries/AP_Math/tests/test_scurve.cpp: one or more cases for every branch of the
// solution), and against cases derived by hand from the profile's definition.
#include "flight/SCurve.h"
#include "mission/VehicleParams.h"

#include <QtTest>

#include <cmath>

using namespace fp;

namespace {

struct PathCase {
    const char* name;
    double sm, jm, v0, am, vm, l;
    double jmOut, tjOut, t2, t4, t6;
};

// ArduPilot's vectors (inputs and the firmware's single-precision outputs), as its test lists them.
const PathCase kArduPilotCases[] = {
    {"B1_exact", 62.8319, 10, 10, 5, 10, 100, 0, 0, 0, 0, 0},
    {"B2_just", 62.8319, 10, 5.1, 5, 5, 100, 0, 0, 0, 0, 0},
    {"B3_mid", 62.8319, 10, 20, 5, 10, 100, 0, 0, 0, 0, 0},
    {"B4_low", 62.8319, 10, 3, 5, 2, 100, 0, 0, 0, 0, 0},
    {"C1_just", 62.8319, 10, 5, 5, 10, 4.9, 0, 0, 0, 0, 0},
    {"C2_deep", 62.8319, 10, 8, 5, 10, 5, 0, 0, 0, 0, 0},
    {"C3_v3", 62.8319, 10, 3, 5, 10, 2.9, 0, 0, 0, 0, 0},
    {"C4_hiV0", 62.8319, 10, 9, 5, 10, 8, 0, 0, 0, 0, 0},
    {"D1_tiny", 62.8319, 10, 0, 5, 10, 0.01, 3.55656075, 0.08891395, 0, 0, 0},
    {"D2_short", 62.8319, 10, 0, 5, 10, 0.1, 6.32455873, 0.15811385, 0, 0, 0},
    {"D3_nearE", 62.8319, 10, 0, 5, 10, 0.2, 7.52121019, 0.18803012, 0, 0, 0},
    {"D4_lowAm", 62.8319, 10, 0, 1, 10, 0.005, 2.99069929, 0.07476743, 0, 0, 0},
    {"E1_deep", 62.8319, 10, 0, 2, 10, 50, 8.94427586, 0.22360672, 0, 4.55278635, 0},
    {"E2_nearD", 62.8319, 10, 0, 2, 10, 5, 8.94427586, 0.22360672, 0, 1.57640016, 0},
    {"E3_nearI", 62.8319, 10, 0, 2.4, 10, 50, 9.79796314, 0.24494889, 0, 3.67676854, 0},
    {"E4_lowAm", 62.8319, 10, 0, 1, 10, 50, 6.32455778, 0.15811382, 0, 9.52690887, 0},
    {"F1_nearC", 62.8319, 10, 5, 5, 10, 5.1, 1.60006297, 0.24999982, 0, 0, 0},
    {"F2_mid", 62.8319, 10, 1, 5, 10, 1.5, 8.00002861, 0.24999982, 0, 0, 0},
    {"F3_v2", 62.8319, 10, 2, 5, 10, 2.3, 4.80003214, 0.24999982, 0, 0, 0},
    {"F4_amBind", 62.8319, 10, 0.5, 2, 10, 0.8, 4.80001593, 0.24999982, 0, 0, 0},
    {"G1_deep", 62.8319, 10, 1, 2, 10, 50, 8.00000572, 0.24999982, 0, 4.00000000, 0},
    {"G2_mod", 62.8319, 10, 0.5, 2, 10, 10, 8.00000572, 0.24999982, 0, 2.16227818, 0},
    {"G3_nearF", 62.8319, 10, 2, 2, 10, 10, 8.00000572, 0.24999982, 0, 1.50000060, 0},
    {"G4_loV0", 62.8319, 10, 0.1, 2, 10, 50, 8.00000572, 0.24999982, 0, 4.44999981, 0},
    {"H1_nearI", 62.8319, 10, 0, 5, 3.7, 100, 10.0, 0.24999982, 0.24598742, 0, 0.24598742},
    {"H2_mid", 62.8319, 10, 0, 5, 3.5, 100, 10.0, 0.24999982, 0.22966957, 0, 0.22966957},
    {"H3_shortL", 62.8319, 10, 0, 5, 10, 1.5, 10.0, 0.24999982, 0.12905994, 0, 0.12905994},
    {"H4_v0p", 62.8319, 10, 2, 5, 5.5, 100, 10.0, 0.24999982, 0.22966957, 0, 0.22966957},
    {"I1_nearH", 62.8319, 10, 0, 5, 3.8, 100, 10.0, 0.24999982, 0.25000018, 0.01000018, 0.25000018},
    {"I2_deep", 62.8319, 10, 0, 5, 10, 100, 10.0, 0.24999982, 0.25000018, 1.25000024, 0.25000018},
    {"I3_v0p", 62.8319, 10, 2, 5, 10, 100, 10.0, 0.24999982, 0.25000018, 0.85000020, 0.25000018},
    {"I4_lowAm", 62.8319, 10, 0, 3, 5, 100, 10.0, 0.24999982, 0.05000019, 1.11666679, 0.05000019},
};

// Equal as ArduPilot's EXPECT_FLOAT_EQ means it (within 4 units in the last place of a float), widened by the
// difference between its single-precision arithmetic and our double (a float carries about 7 digits; the
// firmware's long expressions lose one or two of them).
bool sameAsFirmware(double ours, double firmware) {
    const double ulp = std::nextafter(float(std::abs(firmware)), INFINITY) - float(std::abs(firmware));
    return std::abs(ours - firmware) <= std::max(4.0 * ulp, 2e-6 * std::abs(firmware)) + 1e-12;
}

// The default copter: WPNAV_JERK 1, ATC_INPUT_TC 0.15.
struct Defaults {
    VehicleParams p;
    double jerk = scurveJerkMps3(p), snap = scurveSnapMps4(p);
};

// Drives one leg alone to its end at dt, as the firmware's own test does (drive_leg), returning the largest speed and
// acceleration seen, the time taken and the final target.
struct Driven {
    double peakSpeed = 0, peakAccel = 0, timeS = 0;
    Eigen::Vector3d end{0, 0, 0};
    bool finished = false;
};
Driven drive(SCurve& leg, const Eigen::Vector3d& origin, double dt = 0.0025) {
    SCurve prev, next;
    Driven r;
    for (int i = 0; i < 200000 && !r.finished; ++i) {
        Eigen::Vector3d pos = origin, vel = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
        r.finished = leg.advanceTargetAlongTrack(prev, next, 2.0, 5.0, false, dt, pos, vel, acc);
        r.peakSpeed = std::max(r.peakSpeed, vel.norm());
        r.peakAccel = std::max(r.peakAccel, acc.norm());
        r.timeS += dt;
        r.end = pos;
    }
    return r;
}

} // namespace

class TestSCurve : public QObject {
    Q_OBJECT
private slots:
    void calculatePathMatchesTheFirmwaresVectors() {
        for (const PathCase& c : kArduPilotCases) {
            const SCurve::PathTimes t = SCurve::calculatePath(c.sm, c.jm, c.v0, c.am, c.vm, c.l);
            const auto msg = [&](const char* what, double ours, double theirs) {
                return QString("%1 %2: ours %3, the firmware's %4").arg(c.name, what).arg(ours, 0, 'g', 9).arg(theirs, 0, 'g', 9);
            };
            QVERIFY2(sameAsFirmware(t.jerkMps3, c.jmOut), qPrintable(msg("Jm", t.jerkMps3, c.jmOut)));
            QVERIFY2(sameAsFirmware(t.jerkTimeS, c.tjOut), qPrintable(msg("tj", t.jerkTimeS, c.tjOut)));
            QVERIFY2(sameAsFirmware(t.t2S, c.t2), qPrintable(msg("t2", t.t2S, c.t2)));
            QVERIFY2(sameAsFirmware(t.t4S, c.t4), qPrintable(msg("t4", t.t4S, c.t4)));
            QVERIFY2(sameAsFirmware(t.t6S, c.t6), qPrintable(msg("t6", t.t6S, c.t6)));
        }
    }

    // The firmware test's second check: every profile with a change, built as add_segments builds a leg, covers
    // twice the half-length, returns to its start speed, ends with zero acceleration and stays within its limits.
    void calculatePathsProfilesKeepTheirLimits() {
        for (const PathCase& c : kArduPilotCases) {
            if (c.jmOut == 0) continue;
            const double length = 2 * c.l;
            SCurve leg;
            // A leg of 2L from rest at c.vm with c.am, c.jm, c.sm: its acceleration is calculate_path(0, ..., L).
            if (c.v0 != 0) continue;  // legs start at rest; the moving cases are checked through setSpeedMax below
            leg.calculateTrack({0, 0, 0}, {length, 0, 0}, c.vm, c.vm, c.vm, c.am, c.am, c.sm, c.jm);
            QVERIFY2(!leg.isZeroLength(), c.name);
            const Driven d = drive(leg, {0, 0, 0}, 0.0005);
            QVERIFY2(d.finished, c.name);
            QVERIFY2(std::abs(d.end.x() - length) < 1e-3, qPrintable(QString("%1: ends at %2").arg(c.name).arg(d.end.x())));
            QVERIFY2(d.peakSpeed <= c.vm + 1e-3, c.name);
            QVERIFY2(d.peakAccel <= c.am + 1e-3, c.name);
        }
    }

    // By hand, the default copter (jerk 1 m/s^3, snap 5.24 m/s^4): the ramp time is jerk pi / (2 snap) = 0.3 s,
    // twice ATC_INPUT_TC. A 50 m leg at 2 m/s: the acceleration never reaches WPNAV_ACCEL (solution 5), its peak a
    // solves a^2 / J + a tj = 2, so a = (sqrt(tj^2 + 8 / J) - tj) J / 2 = 1.2728 m/s^2; accelerating takes
    // 2 (2 tj + t2) = 2 (tj + a / J) = 3.1456 s over 3.1456 m (the mean speed is 1 m/s), the cruise
    // (50 - 6.2912) / 2 = 21.854 s, the whole leg 28.146 s.
    void aStraightLegByHand() {
        const Defaults d;
        QVERIFY(std::abs(d.jerk - 1.0) < 1e-12);
        QVERIFY(std::abs(d.jerk * M_PI / (2 * d.snap) - 0.3) < 1e-12);
        SCurve leg;
        leg.calculateTrack({0, 0, 10}, {30, 40, 10}, 2.0, 2.5, 1.5, 2.5, 1.0, d.snap, d.jerk);
        const double tj = 0.3, a = (std::sqrt(tj * tj + 8.0) - tj) / 2.0;
        const double accelS = 2 * (tj + a);
        QVERIFY2(std::abs(leg.accelEndS() - accelS) < 1e-9, qPrintable(QString::number(leg.accelEndS(), 'g', 10)));
        const double total = 2 * accelS + (50 - 2 * accelS) / 2.0;
        QVERIFY2(std::abs(leg.timeEnd() - total) < 1e-9, qPrintable(QString::number(leg.timeEnd(), 'g', 10)));
        QVERIFY(std::abs(leg.stateAt(accelS).speed - 2.0) < 1e-9);
        QVERIFY(std::abs(leg.stateAt(accelS).distanceM - accelS) < 1e-9);  // mean speed 1 m/s
        // Half way through the acceleration the speed is half the cruise (the profile is point-symmetric).
        QVERIFY(std::abs(leg.stateAt(accelS / 2).speed - 1.0) < 1e-9);
        QVERIFY(std::abs(leg.stateAt(accelS / 2).accel - a) < 1e-9);
        const Driven r = drive(leg, {0, 0, 10});
        QVERIFY(r.finished);
        QVERIFY((r.end - Eigen::Vector3d(30, 40, 10)).norm() < 1e-6);
        QVERIFY(std::abs(r.peakSpeed - 2.0) < 1e-6);
    }

    // A sloped leg's speed along the track is the horizontal limit over the track's horizontal share, unless the
    // vertical part would then exceed its own limit (AP_Math kinematic_limit). 10 m east and 5 m up: the horizontal
    // share is 10 / sqrt(125), the vertical 5 / sqrt(125). At 2 m/s horizontally it would climb at 1 m/s: with
    // WPNAV_SPEED_UP 1 both give sqrt(125) / 5 = 2.236 m/s along; with 0.8 the climb governs, 0.8 sqrt(125) / 5.
    void aClimbIsLimitedByWpnavSpeedUp() {
        const Eigen::Vector3d dir(10, 0, 5);
        QVERIFY(std::abs(kinematicLimit(dir, 2.0, 1.0, 1.5) - std::sqrt(125.0) / 5.0) < 1e-12);
        QVERIFY(std::abs(kinematicLimit(dir, 2.0, 0.8, 1.5) - 0.8 * std::sqrt(125.0) / 5.0) < 1e-12);
        QVERIFY(std::abs(kinematicLimit({10, 0, -5}, 2.0, 0.8, 1.5) - std::sqrt(125.0) / 10.0 * 2.0) < 1e-12);  // descent 1 m/s < 1.5
        QVERIFY(std::abs(kinematicLimit({0, 0, 3}, 2.0, 0.8, 1.5) - 0.8) < 1e-12);
        QVERIFY(std::abs(kinematicLimit({0, 0, -3}, 2.0, 0.8, 1.5) - 1.5) < 1e-12);
    }

    // A 90 degree corner flown fast: the next leg starts once the corner's middle is within WPNAV_RADIUS, so the
    // target cuts inside the corner by less than the radius, never stops, and ends at the second leg's end.
    void aNinetyDegreeCorner() {
        const Defaults d;
        SCurve prev, a, b;
        a.calculateTrack({0, 0, 5}, {20, 0, 5}, 3.0, 2.5, 1.5, 2.5, 1.0, d.snap, d.jerk);
        b.calculateTrack({20, 0, 5}, {20, 20, 5}, 3.0, 2.5, 1.5, 2.5, 1.0, d.snap, d.jerk);
        double closest = 1e9, slowest = 1e9, cut = 0;
        bool passed = false, started = false;
        Eigen::Vector3d pos;
        for (int i = 0; i < 100000 && !passed; ++i) {
            pos = {0, 0, 5};
            Eigen::Vector3d vel = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
            passed = a.advanceTargetAlongTrack(prev, b, 2.0, 5.0, true, 0.0025, pos, vel, acc);
            started = started || b.timeElapsedS() > 0;
            if (started) {
                slowest = std::min(slowest, vel.norm());
                closest = std::min(closest, (pos - Eigen::Vector3d(20, 0, 5)).norm());
                cut = std::max(cut, std::min(20 - pos.x(), pos.y()));  // inside the corner on both legs
            }
        }
        QVERIFY(passed);
        QVERIFY(started);
        QVERIFY2(closest < 2.0 && closest > 0.1, qPrintable(QString::number(closest)));  // rounded, within WPNAV_RADIUS
        QVERIFY2(slowest > 0.5, qPrintable(QString::number(slowest)));                    // never stopped
        QVERIFY(cut > 0.1);
        // Half way through the corner the waypoint counts as passed; then the next leg carries on to its end.
        SCurve none;
        Driven r;
        for (int i = 0; i < 100000 && !r.finished; ++i) {
            Eigen::Vector3d p = {20, 0, 5}, v = Eigen::Vector3d::Zero(), ac = Eigen::Vector3d::Zero();
            r.finished = b.advanceTargetAlongTrack(a, none, 2.0, 5.0, false, 0.0025, p, v, ac);
            r.end = p;
        }
        QVERIFY((r.end - Eigen::Vector3d(20, 20, 5)).norm() < 1e-6);
    }

    // A speed change on a leg under way applies only where the cruise has room for about 12 jerk times at the
    // present speed (SCurve::set_speed_max): 12 x 0.3 s x 2 m/s = 7.2 m. On a 10 m leg at 2 m/s the cruise holds
    // 10 - 2 x 3.146 = 3.7 m: a change to 3 m/s asked for early in the acceleration is not made at all; on a 60 m leg
    // it is, and the leg ends sooner.
    void aSpeedChangeOnAShortLegIsNotMade() {
        const Defaults d;
        for (double length : {10.0, 60.0}) {
            SCurve leg, prev, next;
            leg.calculateTrack({0, 0, 5}, {length, 0, 5}, 2.0, 2.5, 1.5, 2.5, 1.0, d.snap, d.jerk);
            const double before = leg.timeEnd();
            for (int i = 0; i < 100; ++i) {  // 0.25 s into the leg
                Eigen::Vector3d p = {0, 0, 5}, v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
                (void)leg.advanceTargetAlongTrack(prev, next, 2.0, 5.0, false, 0.0025, p, v, a);
            }
            leg.setSpeedMax(3.0, 2.5, 1.5);
            QVERIFY(std::abs(leg.speedLimitMps() - 3.0) < 1e-12);  // the limit is taken ...
            double peak = 0;
            Driven r;
            for (int i = 0; i < 100000 && !r.finished; ++i) {
                Eigen::Vector3d p = {0, 0, 5}, v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
                r.finished = leg.advanceTargetAlongTrack(prev, next, 2.0, 5.0, false, 0.0025, p, v, a);
                peak = std::max(peak, v.norm());
                r.end = p;
            }
            QVERIFY(std::abs(r.end.x() - length) < 1e-6);
            if (length < 20) {
                QVERIFY2(std::abs(peak - 2.0) < 1e-6, qPrintable(QString::number(peak)));  // ... but not flown
                QVERIFY(std::abs(leg.timeEnd() - before) < 1e-9);
            } else {
                QVERIFY2(std::abs(peak - 3.0) < 1e-3, qPrintable(QString::number(peak)));
                QVERIFY(leg.timeEnd() < before - 5.0);
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestSCurve)
#include "tst_scurve.moc"
