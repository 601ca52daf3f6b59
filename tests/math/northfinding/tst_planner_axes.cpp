// Issue 17: the planner knows how many horizontal gyro axes the estimate fuses. Closed forms: independent
// axes add their information, 1 / sigma^2 = sum 1 / sigma_i^2 (two equal axes: sigma / sqrt 2), for the
// schemes whose estimator is the joint fit; two-position gets the quietest axis' best-heading figure, and
// continuous stays on the x axis.
#include "core/math/northfinding/planner.h"
#include "core/math/units.h"

#include <QtTest>

#include <cmath>

using namespace northseek;
using namespace northseek::northfinding;

namespace {

NoiseModel white(double arw) {
    NoiseModel m;
    m.arw_deg_per_sqrt_h = arw;
    return m;
}

constexpr double kLat = 30.0;

} // namespace

class TstPlannerAxes : public QObject {
    Q_OBJECT
private slots:
    // White noise, four-position: sigma = ARW sqrt(2 / T) / A (T the dwell time); two equal axes divide it
    // by sqrt 2 exactly.
    void twoEqualAxesDivideBySqrt2() {
        const SchemeParameters four{Scheme::FourPosition, 4, 1, 5.0, 6.0};
        PlanRequest one;
        one.noise = white(0.45);
        one.latitude_deg = kLat;
        PlanRequest two = one;
        two.axes = 2;
        const double t = 3600.0;
        const double a = units::horizontalEarthRateDegPerS(kLat);
        const double dwellS = t - 4 * 5.0;
        const double closed =
            units::radToDeg(units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(2.0 / dwellS) / a);
        QVERIFY(std::fabs(predictSigmaDeg(four, one, t) / closed - 1.0) < 1e-12);
        QVERIFY(std::fabs(predictSigmaDeg(four, two, t) * std::sqrt(2.0) / closed - 1.0) < 1e-12);
        QCOMPARE(axisCount(two), 2);
        QCOMPARE(predictScheme(four, two).axes, 2);
        QCOMPARE(predictScheme(four, two).method, std::string("closed form"));
    }

    // Different noise: 0.45 and 0.9 deg/sqrt h combine to 0.45 / sqrt(1.25); with bias instability too (the
    // covariance model) the same inverse-variance rule over each axis' own prediction.
    void differentAxesCombineByInverseVariance() {
        const SchemeParameters npos{Scheme::NPosition, 36, 2, 5.0, 6.0};
        PlanRequest r;
        r.latitude_deg = kLat;
        r.noise = white(0.45);
        r.axis_noise = {white(0.45), white(0.9)};
        QCOMPARE(axisCount(r), 2);
        const double s1 = predictSigmaDeg(npos, white(0.45), kLat, 7200.0);
        const double s2 = predictSigmaDeg(npos, white(0.9), kLat, 7200.0);
        QVERIFY(std::fabs(s2 / s1 - 2.0) < 1e-9); // white noise: sigma proportional to ARW
        QVERIFY(std::fabs(predictSigmaDeg(npos, r, 7200.0) * std::sqrt(1.25) / s1 - 1.0) < 1e-12);

        NoiseModel flicker = white(0.45);
        flicker.bias_instability_deg_per_h = 0.5;
        r.axis_noise = {flicker, white(0.9)};
        const double f1 = predictSigmaDeg(npos, flicker, kLat, 7200.0);
        const double expected = 1.0 / std::sqrt(1.0 / (f1 * f1) + 1.0 / (s2 * s2));
        QVERIFY(f1 > 1.01 * s1); // the flicker costs something, or this case tests nothing new
        QVERIFY(std::fabs(predictSigmaDeg(npos, r, 7200.0) / expected - 1.0) < 1e-12);
        QCOMPARE(predictScheme(npos, r).method, std::string("covariance model"));
    }

    // The continuous regression uses the x axis alone: more axes change nothing there, and the prediction
    // says it used one. Two-position on axes 90 deg apart: each measures one component, so its best heading
    // is the quietest axis' own figure (equal axes: unchanged, but at every heading).
    void twoPositionAndContinuous() {
        PlanRequest one;
        one.noise = white(0.45);
        one.latitude_deg = kLat;
        PlanRequest two = one;
        two.axes = 2;
        const SchemeParameters cont{Scheme::Continuous, 0, 0, 5.0, 6.0};
        QCOMPARE(predictSigmaDeg(cont, two, 3600.0), predictSigmaDeg(cont, one, 3600.0));
        QCOMPARE(predictScheme(cont, two).axes, 1);
        const SchemeParameters twoPos{Scheme::TwoPosition, 2, 1, 5.0, 6.0};
        QCOMPARE(predictSigmaDeg(twoPos, two, 3600.0), predictSigmaDeg(twoPos, one, 3600.0));
        QCOMPARE(predictScheme(twoPos, two).axes, 2);
        PlanRequest mixed = one;
        mixed.axis_noise = {white(0.9), white(0.45)};
        QCOMPARE(predictSigmaDeg(twoPos, mixed, 3600.0), predictSigmaDeg(twoPos, white(0.45), kLat, 3600.0));
        // The time to a target shrinks by half for a white-noise fit with two equal axes (sigma ~ 1/sqrt T).
        const SchemeParameters four{Scheme::FourPosition, 4, 1, 0.0, 6.0};
        one.target_deg = two.target_deg = 1.0;
        const double t1 = timeToTargetS(four, one), t2 = timeToTargetS(four, two);
        QVERIFY2(std::fabs(t2 / t1 - 0.5) < 1e-6, qPrintable(QString::number(t2 / t1)));
    }
};

QTEST_GUILESS_MAIN(TstPlannerAxes)
#include "tst_planner_axes.moc"
