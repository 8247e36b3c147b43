#include "geo/CoordinateText.h"
#include "geo/LocalFrame.h"

#include <QtTest>
#include <random>

using namespace fp;

class TestGeo : public QObject {
    Q_OBJECT
private slots:
    void roundTripUnderAMillimetreOverTheBox() {
        const GeoPoint sw{12.233106, 109.114506}, ne{12.233563, 109.115220};
        LocalFrame f(sw);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0, 1);
        double worst = 0;
        for (int i = 0; i < 500; ++i) {
            const GeoPoint p{sw.latDeg + u(rng) * (ne.latDeg - sw.latDeg), sw.lonDeg + u(rng) * (ne.lonDeg - sw.lonDeg)};
            const GeoPoint back = f.toGeo(f.toLocal(p));
            const Eigen::Vector2d err = f.toLocal(back) - f.toLocal(p);
            worst = std::max(worst, err.norm());
            QVERIFY(std::abs(back.latDeg - p.latDeg) < 1e-10);
            QVERIFY(std::abs(back.lonDeg - p.lonDeg) < 1e-10);
        }
        QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst)));
    }

    void roundTripOnAFarmSizedBox() {
        LocalFrame f({45.0, 7.0});
        for (double e : {-1200.0, 0.0, 1200.0})
            for (double n : {-800.0, 0.0, 800.0}) {
                const Eigen::Vector2d p(e, n);
                QVERIFY((f.toLocal(f.toGeo(p)) - p).norm() < 1e-3);
            }
    }

    void boxSizeMatchesThePaper() {
        // The paper's box is about 77.7 m east by 50.6 m north (../shared/paper/NOTES.md).
        LocalFrame f({12.233106, 109.114506});
        const Eigen::Vector2d ne = f.toLocal({12.233563, 109.115220});
        QVERIFY(std::abs(ne.x() - 77.7) < 0.2);
        QVERIFY(std::abs(ne.y() - 50.6) < 0.2);
        // A degree of latitude is about 110.6 km near the equator.
        QVERIFY(std::abs(f.toLocal({13.233106, 109.114506}).y() - 110640) < 300);
    }

    void copiesAreIndependent() {
        LocalFrame a({10, 10});
        LocalFrame b = a;
        a = LocalFrame({20, 20});
        QCOMPARE(b.origin().latDeg, 10.0);
        QVERIFY(b.toLocal({10, 10}).norm() < 1e-9);
    }

    void typedAndPastedPositionsAreRead() {
        GeoPoint g;
        QVERIFY(parseLatLon("12.233194, 109.114557", g));
        QCOMPARE(g.latDeg, 12.233194);
        QCOMPARE(g.lonDeg, 109.114557);
        QVERIFY(parseLatLon("  12.23319412 109.11455734 ", g));
        QCOMPARE(g.lonDeg, 109.11455734);
        QVERIFY(parseLatLon("-33.5;151.25", g));
        QCOMPARE(g.latDeg, -33.5);
        QVERIFY(parseLatLon("33.5\u00b0 S, 151.25\u00b0 W", g));
        QCOMPARE(g.latDeg, -33.5);
        QCOMPARE(g.lonDeg, -151.25);
        QVERIFY(parseLatLon("109.1 E 12.2 N", g));  // longitude first, said by its letter
        QCOMPARE(g.latDeg, 12.2);
        QCOMPARE(g.lonDeg, 109.1);
        std::string why;
        QVERIFY(!parseLatLon("12.23", g, &why));
        QVERIFY(why.find("two numbers") != std::string::npos);
        QVERIFY(!parseLatLon("109.11, 12.23 x", g, &why));
        QVERIFY(!parseLatLon("112.2, 10", g, &why));  // swapped: no latitude of 112
        QVERIFY(why.find("+-90") != std::string::npos);
        QCOMPARE(formatLatLon({12.23314997, 109.1145}), std::string("12.23314997, 109.11450000"));
        QVERIFY(parseLatLon(formatLatLon({12.23314997, -109.1145}), g));
        QCOMPARE(g.latDeg, 12.23314997);
    }
};

QTEST_APPLESS_MAIN(TestGeo)
#include "tst_geo.moc"
