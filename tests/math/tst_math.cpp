// Units, constants, angle helpers and the closed-form noise model (core/math).
#include "core/math/angles.h"
#include "core/math/noise_model.h"
#include "core/math/units.h"

#include <QtTest>
#include <cmath>
#include <limits>

using namespace northseek;

class TestMath : public QObject {
    Q_OBJECT
private slots:
    // --- constants (METHOD.md section 1) ---
    void earthRateRadPerS() { QCOMPARE(units::earthRateRadPerS, 7.292115e-5); }
    void earthRateDegPerS() { QVERIFY(std::fabs(units::earthRateDegPerS - 4.178074e-3) < 5e-10); }
    void earthRateDegPerH() { QVERIFY(std::fabs(units::earthRateDegPerH - 15.041067) < 5e-7); }
    void earthRateIsNotSolarDay() {
        // 360 deg / 24 h = 15 deg/h is the common bug: 0.27 % low.
        const double solar = 360.0 / 24.0;
        const double ratio = (units::earthRateDegPerH - solar) / units::earthRateDegPerH;
        QVERIFY(ratio > 0.0026 && ratio < 0.0028);
    }
    void horizontalEarthRateAtPaperLatitude() {
        // METHOD.md section 2: at 29.5 N, A = 13.0911 deg/h = 3.6364e-3 deg/s.
        const double a = units::horizontalEarthRateDegPerS(29.5);
        QVERIFY(std::fabs(units::degPerSToDegPerH(a) - 13.0911) < 5e-5);
        QVERIFY(std::fabs(a - 3.6364e-3) < 5e-8);
    }
    void horizontalEarthRateSouthEqualsNorth() {
        QCOMPARE(units::horizontalEarthRateDegPerS(-45.0), units::horizontalEarthRateDegPerS(45.0));
    }
    void horizontalEarthRateAtPole() { QVERIFY(std::fabs(units::horizontalEarthRateDegPerS(90.0)) < 1e-18); }

    // --- conversions ---
    void degRadRoundTrip() {
        for (double d : {-720.0, -1.0, 0.0, 1e-9, 45.0, 359.999})
            QVERIFY(std::fabs(units::radToDeg(units::degToRad(d)) - d) < 1e-12 * std::max(1.0, std::fabs(d)));
    }
    void degToRadRightAngle() { QCOMPARE(units::degToRad(90.0), units::pi / 2.0); }
    void degPerSToDegPerH() { QCOMPARE(units::degPerSToDegPerH(1.0), 3600.0); }
    void degPerHToDegPerS() { QCOMPARE(units::degPerHToDegPerS(3600.0), 1.0); }
    void radPerSToDegPerS() { QVERIFY(std::fabs(units::radPerSToDegPerS(units::pi) - 180.0) < 1e-12); }
    void arwConversion() {
        // 1 deg/sqrt(h) = 1/60 deg/sqrt(s): the paper's 0.45 deg/sqrt(h) is 0.0075 deg/sqrt(s).
        QCOMPARE(units::degPerSqrtHToDegPerSqrtS(0.45), 0.0075);
        QCOMPARE(units::degPerSqrtSToDegPerSqrtH(0.0075), 0.45);
    }
    void rrwConversion() {
        const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(2.0);
        QVERIFY(std::fabs(k - 2.0 / 216000.0) < 1e-18);
        QVERIFY(std::fabs(units::degPerSPerSqrtSToDegPerHPerSqrtH(k) - 2.0) < 1e-12);
    }
    void rateRampConversion() {
        QVERIFY(std::fabs(units::degPerS2ToDegPerH2(units::degPerH2ToDegPerS2(5.0)) - 5.0) < 1e-12);
        QCOMPARE(units::degPerH2ToDegPerS2(12960000.0), 1.0);
    }
    void conversionsAreConstexpr() {
        static_assert(units::degPerSToDegPerH(2.0) == 7200.0);
        static_assert(units::degPerSqrtSToDegPerSqrtH(1.0) == 60.0);
        // The same conversions at run time (volatile: not folded), so that both paths give the same numbers.
        volatile double two = 2.0, one = 1.0;
        QCOMPARE(units::degPerSToDegPerH(two), 7200.0);
        QCOMPARE(units::degPerSqrtSToDegPerSqrtH(one), 60.0);
    }

    // --- angles ---
    void wrap360_data() {
        QTest::addColumn<double>("in");
        QTest::addColumn<double>("out");
        QTest::newRow("zero") << 0.0 << 0.0;
        QTest::newRow("360") << 360.0 << 0.0;
        QTest::newRow("720.5") << 720.5 << 0.5;
        QTest::newRow("-10") << -10.0 << 350.0;
        QTest::newRow("-360") << -360.0 << 0.0;
        QTest::newRow("-725") << -725.0 << 355.0;
        QTest::newRow("359.999") << 359.999 << 359.999;
    }
    void wrap360() {
        QFETCH(double, in);
        QFETCH(double, out);
        QVERIFY2(std::fabs(angles::wrap360(in) - out) < 1e-9,
                 qPrintable(QString::number(angles::wrap360(in))));
    }
    void wrap360TinyNegativeStaysBelow360() {
        const double r = angles::wrap360(-1e-17);
        QVERIFY(r >= 0.0 && r < 360.0);
    }
    void wrap360PassesNaN() {
        QVERIFY(std::isnan(angles::wrap360(std::numeric_limits<double>::quiet_NaN())));
    }
    void wrap180_data() {
        QTest::addColumn<double>("in");
        QTest::addColumn<double>("out");
        QTest::newRow("179") << 179.0 << 179.0;
        QTest::newRow("180") << 180.0 << -180.0;
        QTest::newRow("181") << 181.0 << -179.0;
        QTest::newRow("-181") << -181.0 << 179.0;
        QTest::newRow("540") << 540.0 << -180.0;
    }
    void wrap180() {
        QFETCH(double, in);
        QFETCH(double, out);
        QVERIFY(std::fabs(angles::wrap180(in) - out) < 1e-9);
    }
    void signedDifferenceAcrossNorth() {
        QCOMPARE(angles::signedDifference(10.0, 350.0), 20.0);
        QCOMPARE(angles::signedDifference(350.0, 10.0), -20.0);
    }
    void signedDifferenceIsAntisymmetric() {
        for (double a = -400.0; a < 400.0; a += 37.3)
            for (double b = -400.0; b < 400.0; b += 41.7) {
                const double d = angles::signedDifference(a, b);
                QVERIFY(d >= -180.0 && d < 180.0);
                if (std::fabs(std::fabs(d) - 180.0) > 1e-9)
                    QVERIFY(std::fabs(d + angles::signedDifference(b, a)) < 1e-9);
            }
    }
    void absoluteDifference() {
        QCOMPARE(angles::absoluteDifference(1.0, 359.0), 2.0);
        QCOMPARE(angles::absoluteDifference(90.0, 270.0), 180.0);
    }

    // --- closed-form noise model (IEEE Std 952) ---
    void whiteNoiseOnlyAdevIsNOverSqrtTau() {
        NoiseModel m;
        m.arw_deg_per_sqrt_h = 0.45;
        const double n = 0.45 / 60.0;
        for (double tau : {0.01, 1.0, 100.0})
            QVERIFY(std::fabs(allanDeviation(m, tau) - n / std::sqrt(tau)) < 1e-15);
    }
    void biasInstabilityFloor() {
        NoiseModel m;
        m.bias_instability_deg_per_h = 1.0;
        QVERIFY(std::fabs(units::degPerSToDegPerH(allanDeviation(m, 1000.0)) - 0.66428) < 1e-4);
        QVERIFY(std::fabs(biasInstabilityFloorFactor - std::sqrt(2.0 * std::log(2.0) / units::pi)) < 1e-5);
    }
    void rateRandomWalkReadAtThreeSeconds() {
        // K is read off the +1/2 line at tau = 3 s.
        NoiseModel m;
        m.rrw_deg_per_h_per_sqrt_h = 3.0;
        const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(3.0);
        QVERIFY(std::fabs(allanDeviation(m, 3.0) - k) < 1e-15);
    }
    void quantizationReadAtSqrt3() {
        NoiseModel m;
        m.quantization_deg = 0.02;
        QVERIFY(std::fabs(allanDeviation(m, std::sqrt(3.0)) - 0.02) < 1e-15);
    }
    void rateRampReadAtSqrt2() {
        NoiseModel m;
        m.rate_ramp_deg_per_h2 = 7.0;
        QVERIFY(std::fabs(allanDeviation(m, std::sqrt(2.0)) - units::degPerH2ToDegPerS2(7.0)) < 1e-18);
    }
    void termsAddInVariance() {
        NoiseModel a, b, both;
        a.arw_deg_per_sqrt_h = both.arw_deg_per_sqrt_h = 0.2;
        b.bias_instability_deg_per_h = both.bias_instability_deg_per_h = 0.5;
        for (double tau : {0.1, 10.0, 1e4})
            QVERIFY(std::fabs(allanVariance(both, tau) - allanVariance(a, tau) - allanVariance(b, tau)) <
                    1e-20);
    }
    void whiteNoiseSigmaPerSample() {
        NoiseModel m;
        m.arw_deg_per_sqrt_h = 0.45;
        // 100 Hz: sigma = N / sqrt(0.01 s) = 0.0075 * 10 = 0.075 deg/s.
        QVERIFY(std::fabs(whiteNoiseSigmaDegPerS(m, 0.01) - 0.075) < 1e-15);
    }
};

QTEST_GUILESS_MAIN(TestMath)
#include "tst_math.moc"
