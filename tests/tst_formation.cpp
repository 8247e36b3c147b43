#include "formation/Formation.h"
#include "formation/HeadingTurn.h"

#include <QtTest>

using namespace fp;
using V3 = Eigen::Vector3d;

namespace {
Workspace triangleWorkspace(bool turn) {
    Workspace ws;
    ws.terrain = std::make_shared<FlatTerrain>(0.0);
    ws.drones = paperTriangle(0.5);
    ws.turnWithHeading = turn;
    ws.takeoffM = {0, 0};
    ws.landingM = {20, 20};
    ws.takeoffHeadingRad = 0.0;        // facing north
    ws.landingHeadingRad = M_PI / 2;   // facing east
    return ws;
}
} // namespace

class TestFormation : public QObject {
    Q_OBJECT
private slots:
    void heightsFollowEachDronesOwnGround() {
        Workspace ws = triangleWorkspace(true);
        SlopeHillParams hill{0.0, 0.05, 0.02, 6.0, 10.0, 10.0, 5.0};
        ws.terrain = std::make_shared<SlopeHillTerrain>(hill);
        ws.drones[1].offsetM.z() = 0.3;  // an up-offset becomes an offset of height above terrain
        FormationPath p;
        p.centroid = {V3(0, 0, 4.5), V3(8, 9, ws.terrain->heightM(8, 9) + 4.4), V3(20, 20, ws.terrain->heightM(20, 20) + 4.5)};
        for (bool follow : {false, true}) {
            ws.heightsFollowTerrain = follow;
            buildFormationPath(ws, p);
            double worst = 0.0;
            for (size_t i = 0; i < ws.drones.size(); ++i)
                for (size_t j = 0; j < p.centroid.size(); ++j) {
                    const V3& d = p.drones[i][j];
                    const V3& c = p.centroid[j];
                    const double wanted = c.z() - ws.terrain->heightM(c.x(), c.y()) + ws.drones[i].offsetM.z();
                    worst = std::max(worst, std::abs(d.z() - ws.terrain->heightM(d.x(), d.y()) - wanted));
                    // In plan view the formation is rigid either way.
                    QVERIFY((d - c).head<2>().isApprox(rotateOffset(ws.drones[i].offsetM, p.headingRad[j]).head<2>(), 1e-12));
                }
            if (follow) QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
            else QVERIFY(worst > 0.5);  // a level triangle on the hill's flank leaves the band
        }
    }

    void offsetsRotateWithTheHeading() {
        // [right, forward, up] = [0, 2, 0] is 2 m north when facing north, 2 m east when facing east.
        QVERIFY((rotateOffset({0, 2, 0}, 0.0) - V3(0, 2, 0)).norm() < 1e-12);
        QVERIFY((rotateOffset({0, 2, 0}, M_PI / 2) - V3(2, 0, 0)).norm() < 1e-12);
        QVERIFY((rotateOffset({2, -1, 0}, 0.0) - V3(2, -1, 0)).norm() < 1e-12);  // right of north is east
        QVERIFY((rotateOffset({2, -1, 0}, M_PI / 2) - V3(-1, -2, 0)).norm() < 1e-12);
        QVERIFY(std::abs(bearingRad({0, 0}, {1, 1}) - M_PI / 4) < 1e-12);
    }

    void headingsBisectTheCorners() {
        Workspace ws = triangleWorkspace(true);
        ws.flight.maxHeadingChangeDeg = 180;  // no heading-rate limit
        std::vector<double> h;
        computeHeadings(ws, {V3(0, 0, 5), V3(0, 10, 5), V3(10, 10, 5), V3(20, 20, 5)}, h);
        QCOMPARE(h.size(), size_t(4));
        QCOMPARE(h[0], 0.0);                         // take-off heading
        QVERIFY(std::abs(h[1] - M_PI / 4) < 1e-12);  // north then east: north-east (45 degrees from the take-off's)
        // East then north-east: the bisector, 67.5 degrees, is within kHeadingHoldRad (30) of the 45 before: held.
        QVERIFY(std::abs(h[2] - M_PI / 4) < 1e-12);
        QCOMPARE(h[3], M_PI / 2);                    // landing heading
    }

    // A path that wiggles by less than kHeadingHoldRad keeps the formation's heading: its drones' legs are then the
    // same vectors, which ArduCopter flies the same (no stop is needed to keep them together); a turn beyond it is
    // followed.
    void smallWigglesHoldTheHeading() {
        Workspace ws = triangleWorkspace(true);
        ws.flight.maxHeadingChangeDeg = 180;
        ws.landingHeadingRad = 0.0;
        std::vector<double> h;
        computeHeadings(ws, {V3(0, 0, 5), V3(2, 10, 5), V3(-1, 20, 5), V3(3, 30, 5), V3(0, 40, 5)}, h);
        for (double x : h) QCOMPARE(x, 0.0);
        FormationPath p;
        p.centroid = {V3(0, 0, 5), V3(2, 10, 5), V3(-1, 20, 5), V3(3, 30, 5), V3(0, 40, 5)};
        buildFormationPath(ws, p);
        for (size_t j = 0; j + 1 < p.centroid.size(); ++j)
            for (size_t i = 1; i < p.drones.size(); ++i)
                QVERIFY((p.drones[i][j + 1] - p.drones[i][j] - (p.drones[0][j + 1] - p.drones[0][j])).norm() < 1e-12);
        // A corner of 90 degrees is followed (the bisector at the corner, beyond the hold).
        ws.landingHeadingRad = M_PI / 2;
        computeHeadings(ws, {V3(0, 0, 5), V3(0, 20, 5), V3(20, 20, 5), V3(40, 20, 5)}, h);
        QVERIFY(std::abs(h[1] - M_PI / 4) < 1e-12);
        QVERIFY(std::abs(h[2] - M_PI / 2) < 1e-12);
    }

    void stackedWaypointsKeepThePreviousHeading() {
        const Workspace ws = triangleWorkspace(true);
        std::vector<double> h;
        computeHeadings(ws, {V3(0, 0, 5), V3(0, 10, 5), V3(0, 10, 5), V3(0, 0, 5), V3(20, 20, 5)}, h);
        QVERIFY(std::isfinite(h[2]));
        QVERIFY(std::isfinite(h[3]));
    }

    // Issue 30: the sample with its take-off typed as 12.2332, 109.11456 planned this centroid path (east/north from
    // the take-off): W_3 is 3 cm behind W_2. As bisectors the headings there swung round so far that UAV1's bearing
    // from the centroid went 71, 107, 143, ... 359, 35, 71 degrees: a full pirouette, the drones' tracks crossing.
    static std::vector<V3> pathWithAJog(double jogShare = 1.0) {
        std::vector<V3> c = {V3(0.000, 0.000, 4.5),   V3(6.684, 6.985, 4.5),   V3(15.351, 9.852, 4.5),  V3(15.325, 9.833, 4.5),
                             V3(19.777, 15.323, 4.5), V3(32.250, 17.021, 4.5), V3(36.894, 16.583, 4.5), V3(42.576, 17.417, 4.5),
                             V3(45.736, 17.051, 4.5), V3(51.755, 17.449, 4.5), V3(57.481, 17.276, 4.5), V3(68.213, 23.331, 4.5)};
        c[3] = c[2] + jogShare * (c[3] - c[2]);
        return c;
    }
    static Workspace sampleLikeWorkspace() {
        Workspace ws = triangleWorkspace(true);
        ws.takeoffM = {0, 0};
        ws.landingM = {68.213, 23.331};
        // The mission's default: both the bearing from take-off to landing.
        ws.takeoffHeadingRad = ws.landingHeadingRad = bearingRad(ws.takeoffM, ws.landingM);
        return ws;
    }

    void aJogOfCentimetresDoesNotSpinTheFormation() {
        const Workspace ws = sampleLikeWorkspace();
        FormationPath p;
        p.centroid = pathWithAJog();
        buildFormationPath(ws, p);
        // The heading, unwrapped step by step (each the short way round), stays within a quarter turn of where
        // it started: the path itself wanders between 39 and 95 degrees.
        double u = p.headingRad[0], lo = u, hi = u;
        for (size_t j = 1; j < p.headingRad.size(); ++j) {
            u += std::remainder(p.headingRad[j] - p.headingRad[j - 1], 2 * M_PI);
            lo = std::min(lo, u);
            hi = std::max(hi, u);
        }
        QVERIFY2(hi - lo < M_PI / 2, qPrintable(QString("the heading spans %1 degrees").arg((hi - lo) * 180 / M_PI)));
        // Measured from the drones' own positions, it turns no more than the path does.
        const HeadingTurn t = measureHeadingTurn(ws, p);
        QVERIFY2(t.formationDeg <= t.pathDeg + kHeadingTurnToleranceDeg, qPrintable(QString("%1 > %2").arg(t.formationDeg).arg(t.pathDeg)));
    }

    void theHeadingIsContinuousAsALegShrinksToNothing() {
        // The 3 cm leg of the path above shrunk step by step to none: no heading jumps on the way.
        const Workspace ws = sampleLikeWorkspace();
        std::vector<double> before;
        for (double share : {1.0, 0.5, 0.1, 0.01, 0.001, 0.0}) {
            std::vector<double> h;
            computeHeadings(ws, pathWithAJog(share), h);
            if (!before.empty())
                for (size_t j = 0; j < h.size(); ++j)
                    QVERIFY2(std::abs(std::remainder(h[j] - before[j], 2 * M_PI)) < 2.0 * M_PI / 180,
                             qPrintable(QString("waypoint %1 at %2 of the jog: %3 -> %4 degrees").arg(j).arg(share).arg(before[j] * 180 / M_PI).arg(h[j] * 180 / M_PI)));
            before = h;
        }
    }

    void triangleIsRigidAtEveryWaypoint() {
        const Workspace ws = triangleWorkspace(true);
        FormationPath p;
        p.centroid = {V3(0, 0, 4.5), V3(3, 7, 4.7), V3(11, 9, 4.2), V3(12, 18, 4.9), V3(20, 20, 4.5)};
        buildFormationPath(ws, p);
        QCOMPARE(p.drones.size(), size_t(3));
        for (size_t j = 0; j < p.centroid.size(); ++j) {
            QVERIFY(std::abs((p.drones[0][j] - p.drones[1][j]).norm() - std::sqrt(13.0)) < 1e-9);
            QVERIFY(std::abs((p.drones[1][j] - p.drones[2][j]).norm() - 4.0) < 1e-9);
            QVERIFY(std::abs((p.drones[0][j] - p.drones[2][j]).norm() - std::sqrt(13.0)) < 1e-9);
            // Eq. 5: the centroid is the mean of the drones.
            const V3 mean = (p.drones[0][j] + p.drones[1][j] + p.drones[2][j]) / 3.0;
            QVERIFY((mean - p.centroid[j]).norm() < 1e-9);
        }
        // The head drone leads: at take-off (facing north) it is 2 m north of the centroid.
        QVERIFY((p.drones[0][0] - V3(0, 2, 4.5)).norm() < 1e-9);
    }

    void fixedOrientationKeepsNorthUp() {
        const Workspace ws = triangleWorkspace(false);
        FormationPath p;
        p.centroid = {V3(0, 0, 4.5), V3(10, 0, 4.5), V3(20, 20, 4.5)};
        buildFormationPath(ws, p);
        for (size_t j = 0; j < p.centroid.size(); ++j) QVERIFY((p.drones[0][j] - p.centroid[j] - V3(0, 2, 0)).norm() < 1e-12);
    }

    void dronesTakeOffAndLandAtTheirOwnSpots() {
        const Workspace ws = triangleWorkspace(true);
        QVERIFY((droneGroundSpot(ws, 0, true) - Eigen::Vector2d(0, 2)).norm() < 1e-12);
        QVERIFY((droneGroundSpot(ws, 0, false) - Eigen::Vector2d(22, 20)).norm() < 1e-12);
        QVERIFY((droneGroundSpot(ws, 1, true) - Eigen::Vector2d(-2, -1)).norm() < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestFormation)
#include "tst_formation.moc"
