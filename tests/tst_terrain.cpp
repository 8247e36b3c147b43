#include "OrchardTerrain.h"
#include "terrain/AnalyticTerrain.h"
#include "terrain/GridTerrain.h"

#include <QtTest>
#include <cmath>
#include <cstring>
#include <vector>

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

    // The batch lookup (two at a time) gives heightAt's heights bit for bit, inside, outside and at the edges of
    // grids of one row, one column and many, for an odd count too (the last one alone) and a NaN position.
    void batchLookupIsHeightAt() {
        const std::pair<int, int> shapes[] = {{7, 5}, {1, 4}, {4, 1}, {1, 1}};
        for (const auto& [cols, rows] : shapes) {
            HeightGrid g;
            g.originEastM = -3.0;
            g.originNorthM = 5.0;
            g.spacingM = 1.5;
            g.cols = cols;
            g.rows = rows;
            for (int k = 0; k < cols * rows; ++k) g.heightsM.push_back(std::sin(0.7 * k) * 10.0 + 0.01 * k * k);
            const GridTerrain t(g);
            std::vector<double> east, north;
            for (int k = 0; k < 201; ++k) {  // odd
                east.push_back(-6.0 + 0.073 * k * (cols + 2));
                north.push_back(2.0 + 0.061 * ((k * 37) % 201) * (rows + 2));
            }
            east[17] = std::nan("");
            east.push_back(g.originEastM + 1.5 * (cols - 1));  // the far corner exactly
            north.push_back(g.originNorthM + 1.5 * (rows - 1));
            std::vector<double> batch(east.size());
            t.heightsAt(east.data(), north.data(), batch.data(), east.size());
            for (size_t k = 0; k < east.size(); ++k) {
                const double one = t.heightAt(east[k], north[k]);
                QVERIFY2(std::memcmp(&one, &batch[k], sizeof one) == 0,
                         qPrintable(QString("%1 x %2 grid, point %3: %4 vs %5").arg(cols).arg(rows).arg(k).arg(one, 0, 'g', 17).arg(batch[k], 0, 'g', 17)));
            }
        }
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
