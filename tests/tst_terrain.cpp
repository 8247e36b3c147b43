#include "OrchardTerrain.h"
#include "terrain/AnalyticTerrain.h"
#include "terrain/GridTerrain.h"

#include <QtTest>

using namespace fp;

class TestTerrain : public QObject {
    Q_OBJECT
private slots:
    void flat() {
        FlatTerrain t(12.5);
        QCOMPARE(t.heightM(0, 0), 12.5);
        QCOMPARE(t.heightM(-1e4, 3e4), 12.5);
    }

    void slopeAndHillFollowTheSceneFormula() {
        SlopeHillTerrain t(orchardSceneTerrain());
        QVERIFY(std::abs(t.heightM(45, 20) - (0.015 * 45 + 1.2)) < 1e-12);
        // One sigma away the hill is exp(-1/2) of its height.
        QVERIFY(std::abs(t.heightM(55, 20) - (0.015 * 55 + 1.2 * std::exp(-0.5))) < 1e-12);
        QVERIFY(std::abs(t.heightM(0, 0) - 1.2 * std::exp(-(45.0 * 45 + 20.0 * 20) / 200.0)) < 1e-12);
    }

    void gridIsBilinear() {
        HeightGrid g;
        g.originEastM = 10;
        g.originNorthM = 20;
        g.spacingM = 2;
        g.cols = 3;
        g.rows = 2;
        g.heightsM = {0, 1, 2,    // south row
                      10, 11, 12};
        GridTerrain t(g);
        QCOMPARE(t.heightM(10, 20), 0.0);
        QCOMPARE(t.heightM(14, 22), 12.0);
        QVERIFY(std::abs(t.heightM(11, 21) - 5.5) < 1e-12);   // centre of the first cell
        QVERIFY(std::abs(t.heightM(13, 20) - 1.5) < 1e-12);
        // Outside the grid the edge holds.
        QCOMPARE(t.heightM(0, 0), 0.0);
        QCOMPARE(t.heightM(100, 100), 12.0);
    }

    void gridRejectsAMismatchedSize() {
        HeightGrid g;
        g.cols = 2;
        g.rows = 2;
        g.heightsM = {1, 2, 3};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, GridTerrain{g});
    }
};

QTEST_APPLESS_MAIN(TestTerrain)
#include "tst_terrain.moc"
