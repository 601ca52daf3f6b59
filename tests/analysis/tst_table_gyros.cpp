// Several single-axis gyros on one table fused by analyze() (issue 17 Build 4, METHOD.md section 3.10): each
// gyro's own noise model weights it, so with white noise the fused sigma is the inverse-variance combination
// 1 / sigma^2 = sum 1 / sigma_i^2 of the gyros alone, each of which is the closed form ARW sqrt(2 / T) / A
// of a symmetric plan; a small Monte Carlo checks that the errors follow that sigma. Bad input is one line.
#include "tests/analysis/table_gyro_sim.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace northseek;
using namespace nstest;

namespace {

const std::vector<double> kFour{0.0, 90.0, 180.0, 270.0};

ImuSim xGyro(double heading) {
    ImuSim s;
    s.heading_deg = heading;
    s.latitude_deg = 30.0;
    s.arw_deg_per_sqrt_h = {0.45, 0.45, 0.45};
    s.rate_hz = 2.0;
    s.settle_s = 5.0;
    s.dwell_s = 900.0; // four positions: one hour of dwells
    return s;
}

analysis::AnalysisOptions options() {
    analysis::AnalysisOptions o;
    o.latitude_deg = 30.0;
    o.noise = whiteModel(0.45);
    o.drift = northfinding::DriftModel::None;
    return o;
}

// Four-position, T seconds of dwells: sigma = ARW sqrt(2 / T) / A.
double closedFormDeg(double arw, double dwellTotalS, double latitude) {
    return units::radToDeg(units::degPerSqrtHToDegPerSqrtS(arw) * std::sqrt(2.0 / dwellTotalS) /
                           units::horizontalEarthRateDegPerS(latitude));
}

} // namespace

class TstTableGyros : public QObject {
    Q_OBJECT
private slots:
    // 0.45 and 0.9 deg/sqrt h, 90 deg apart: each alone the closed form, fused 0.45 / sqrt(1.25) of it.
    void fusedSigmaIsTheInverseVarianceSum() {
        for (double gamma : {90.0, 45.0, 0.0}) {
            const TableGyroRun run = tableGyroRun(kFour, xGyro(40.0), {{"b", gamma, 0.9, 0.004}}, 11);
            const HeadingEstimate e = analysis::analyze(run.samples, options(), run.gyros).first();
            QVERIFY2(e.valid, e.error.c_str());
            QCOMPARE(e.axes, (std::vector<std::string>{"x", "b"}));
            QCOMPARE(e.axis_estimates.size(), std::size_t(2));
            const double sx = closedFormDeg(0.45, 3600.0, 30.0), sb = closedFormDeg(0.9, 3600.0, 30.0);
            const double fused = 1.0 / std::sqrt(1.0 / (sx * sx) + 1.0 / (sb * sb));
            // sigma is the (c, s) spread over min(fitted, true amplitude): at the true one, the closed form.
            const double atTrue = e.sigma_deg *
                                  std::min(e.amplitude_dps, units::horizontalEarthRateDegPerS(30.0)) /
                                  units::horizontalEarthRateDegPerS(30.0);
            QVERIFY2(std::fabs(atTrue / fused - 1.0) < 0.01,
                     qPrintable(QString("gamma %1: %2 vs %3").arg(gamma).arg(atTrue).arg(fused)));
            // Each alone: its own closed form within its amplitude's noise (about 10 % for b).
            QVERIFY(std::fabs(e.axis_estimates[0].sigma_deg / sx - 1.0) < 0.3);
            QVERIFY(std::fabs(e.axis_estimates[1].sigma_deg / sb - 1.0) < 0.3);
            QCOMPARE(e.axis_estimates[1].azimuth_deg, gamma);
            // Each gyro alone finds the heading of body x (its own fit's heading less its azimuth).
            QVERIFY(std::fabs(std::remainder(e.heading_deg - 40.0, 360.0)) < 4.0 * e.sigma_deg);
            QVERIFY(std::fabs(std::remainder(e.axis_estimates[1].heading_deg - 40.0, 360.0)) < 4.0 * sb);
        }
    }

    // A short Monte Carlo over headings and seeds: the fused heading's errors follow its sigma (rms of
    // error / sigma near 1; 120 runs: its 99 % range is about 0.83-1.17), and the fused sigma beats x alone
    // by sqrt(1.25).
    void monteCarloErrorsFollowSigma() {
        double z2 = 0.0, ratio = 0.0;
        const int runs = 120;
        for (int k = 0; k < runs; ++k) {
            const double heading = 3.0 * k;
            const TableGyroRun run = tableGyroRun(kFour, xGyro(heading), {{"b", 90.0, 0.9, -0.002}},
                                                  1000 + static_cast<unsigned>(k));
            const analysis::AnalysisResult r = analysis::analyze(run.samples, options(), run.gyros);
            const HeadingEstimate e = r.first();
            QVERIFY2(e.valid, e.error.c_str());
            const double z = std::remainder(e.heading_deg - heading, 360.0) / e.sigma_deg;
            z2 += z * z;
            ratio += e.axis_estimates[0].sigma_deg / e.sigma_deg;
        }
        const double rms = std::sqrt(z2 / runs);
        qInfo("%d runs: rms error / sigma %.3f, sigma of x alone / fused %.4f (closed form %.4f)", runs, rms,
              ratio / runs, std::sqrt(1.25));
        QVERIFY2(rms > 0.8 && rms < 1.2, qPrintable(QString("rms error / sigma %1").arg(rms)));
        QVERIFY(std::fabs(ratio / runs - std::sqrt(1.25)) < 0.01);
    }

    // Four-position on both gyros: each axis' atan2 components turned back by its azimuth and combined by
    // inverse covariance, the same closed form as the fit (white noise). Two-position on two gyros 90 deg
    // apart: x measures c, b measures s, so both are measured at any heading, with no mirror solution:
    // var(psi) = (sin^2 psi v_x + cos^2 psi v_b) / A^2, v = ARW^2 / (2 T) per axis (T the dwell); the
    // errors over the runs follow it.
    void classicMethodsFuseEveryAxis() {
        const double a = units::horizontalEarthRateDegPerS(30.0);
        analysis::AnalysisOptions o = options();
        o.method = analysis::Method::FourPosition;
        const TableGyroRun four = tableGyroRun(kFour, xGyro(40.0), {{"b", 90.0, 0.9, 0.004}}, 12);
        HeadingEstimate e = analysis::analyze(four.samples, o, four.gyros).first();
        QVERIFY2(e.valid, e.error.c_str());
        QCOMPARE(e.axes, (std::vector<std::string>{"x", "b"}));
        const double sx = closedFormDeg(0.45, 3600.0, 30.0), sb = closedFormDeg(0.9, 3600.0, 30.0);
        const double fused = 1.0 / std::sqrt(1.0 / (sx * sx) + 1.0 / (sb * sb));
        QVERIFY2(std::fabs(e.sigma_deg * std::min(e.amplitude_dps, a) / a / fused - 1.0) < 0.01,
                 qPrintable(QString::number(e.sigma_deg)));
        QCOMPARE(e.sigma_basis, std::string("noise model"));

        o.method = analysis::Method::TwoPosition;
        double z2 = 0.0;
        const int runs = 60;
        for (int k = 0; k < runs; ++k) {
            const double heading = 6.0 * k + 1.0;
            const TableGyroRun two = tableGyroRun({0.0, 180.0}, xGyro(heading), {{"b", 90.0, 0.9, -0.003}},
                                                  300 + static_cast<unsigned>(k));
            e = analysis::analyze(two.samples, o, two.gyros).first();
            QVERIFY2(e.valid, e.error.c_str());
            QCOMPARE(e.axes, (std::vector<std::string>{"x", "b"}));
            QVERIFY(e.alternative_headings_deg.empty());
            const double vx = std::pow(units::degPerSqrtHToDegPerSqrtS(0.45), 2) / (2.0 * 900.0);
            const double vb = std::pow(units::degPerSqrtHToDegPerSqrtS(0.9), 2) / (2.0 * 900.0);
            // The estimator evaluates it at its own heading (heading_components.cpp).
            const double p = units::degToRad(e.heading_deg);
            const double closed =
                units::radToDeg(std::sqrt(std::pow(std::sin(p), 2) * vx + std::pow(std::cos(p), 2) * vb) / a);
            QVERIFY2(std::fabs(e.sigma_deg * std::min(e.amplitude_dps, a) / a / closed - 1.0) < 0.01,
                     qPrintable(QString("heading %1: %2 vs %3").arg(heading).arg(e.sigma_deg).arg(closed)));
            const double z = std::remainder(e.heading_deg - heading, 360.0) / e.sigma_deg;
            z2 += z * z;
        }
        const double rms = std::sqrt(z2 / runs);
        qInfo("two-position on x and b, %d runs: rms error / sigma %.3f", runs, rms);
        QVERIFY2(rms > 0.7 && rms < 1.3, qPrintable(QString::number(rms))); // 60 runs: 99 % band ~0.76-1.23

        // Parallel gyros cannot separate c from s: x alone, and it says so.
        const TableGyroRun parallel = tableGyroRun({0.0, 180.0}, xGyro(70.0), {{"b", 180.0, 0.9, 0.0}}, 4);
        e = analysis::analyze(parallel.samples, o, parallel.gyros).first();
        QVERIFY(e.valid);
        QCOMPARE(e.axes, std::vector<std::string>{"x"});
        QVERIFY(std::any_of(e.diagnostics.begin(), e.diagnostics.end(), [](const std::string& d) {
            return d.find("axes are parallel") != std::string::npos;
        }));
    }

    // --axes x keeps to the x gyro, and a rotation is fitted on x alone: both say the gyros are left out.
    void explicitAxesLeaveTheGyrosOut() {
        const TableGyroRun run = tableGyroRun(kFour, xGyro(100.0), {{"b", 90.0, 0.9, 0.0}}, 5);
        analysis::AnalysisOptions o = options();
        o.axes = analysis::Axes::X;
        const HeadingEstimate e = analysis::analyze(run.samples, o, run.gyros).first();
        QVERIFY(e.valid);
        QCOMPARE(e.axes, std::vector<std::string>{"x"});
        QVERIFY(std::any_of(e.diagnostics.begin(), e.diagnostics.end(), [](const std::string& d) {
            return d.find("table gyros are not used: --axes x") != std::string::npos;
        }));
        const HeadingEstimate plain = analysis::analyze(run.samples, o).first();
        QCOMPARE(e.heading_deg, plain.heading_deg);
        // Under --method all the fit, two- and four-position fuse; the Kalman filter stays on x.
        o.axes = analysis::Axes::Auto;
        o.method = analysis::Method::All;
        const analysis::AnalysisResult all = analysis::analyze(run.samples, o, run.gyros);
        QCOMPARE(all.estimates.size(), std::size_t(4));
        for (std::size_t i = 0; i < 3; ++i)
            QCOMPARE(all.estimates[i].axes, (std::vector<std::string>{"x", "b"}));
        QCOMPARE(all.estimates[3].method, std::string("kalman"));
        QCOMPARE(all.estimates[3].axes, std::vector<std::string>{"x"});
    }

    // Without its own model a gyro is weighted by its dwells' scatter (the x gyro's model is not lent to
    // it); a gyro noisier than its model is weighted by the run's noise, and says so.
    void modelsAreEachGyrosOwn() {
        TableGyroRun run = tableGyroRun(kFour, xGyro(200.0), {{"b", 90.0, 0.9, 0.0}}, 8);
        run.gyros[0].noise.reset();
        HeadingEstimate e = analysis::analyze(run.samples, options(), run.gyros).first();
        QVERIFY2(e.valid, e.error.c_str());
        QVERIFY(e.axis_estimates[1].sigma_basis != "noise model");
        run.gyros[0].noise = whiteModel(0.3); // the column has 0.9
        e = analysis::analyze(run.samples, options(), run.gyros).first();
        QVERIFY(std::any_of(e.diagnostics.begin(), e.diagnostics.end(), [](const std::string& d) {
            return d.rfind("gyro b is noisier than its noise model", 0) == 0;
        }));
    }

    // A gyro's column is checked before any fit: one line each, naming the gyro.
    void badGyrosAreOneLineErrors() {
        const TableGyroRun run = tableGyroRun(kFour, xGyro(10.0), {{"b", 90.0, 0.9, 0.0}}, 3);
        auto errorOf = [&](analysis::TableGyro g) {
            return analysis::analyze(run.samples, options(), {g}).error;
        };
        analysis::TableGyro g = run.gyros[0];
        g.rates_dps.pop_back();
        QVERIFY(errorOf(g).find("table gyro 'b': ") == 0);
        g = run.gyros[0];
        g.rates_dps[100] = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(errorOf(g).find("sample 100") != std::string::npos);
        g = run.gyros[0];
        g.rates_dps[7] = 1e300;
        QVERIFY(errorOf(g).find("not in deg/s") != std::string::npos);
        g = run.gyros[0];
        g.name = "y";
        QVERIFY(errorOf(g).find("x, y and z are the IMU's axes") != std::string::npos);
        g = run.gyros[0];
        g.azimuth_deg = std::numeric_limits<double>::infinity();
        QVERIFY(errorOf(g).find("azimuth") != std::string::npos);
        const std::string twice =
            analysis::analyze(run.samples, options(), {run.gyros[0], run.gyros[0]}).error;
        QVERIFY(twice.find("given twice") != std::string::npos);
        for (const std::string& e : {errorOf(g), twice})
            QVERIFY(e.find('\n') == std::string::npos);
    }

    // A spike in a gyro's column is replaced as the x rate's are, and said.
    void spikesInAGyroAreReplaced() {
        TableGyroRun run = tableGyroRun(kFour, xGyro(60.0), {{"b", 90.0, 0.9, 0.0}}, 21);
        const HeadingEstimate clean = analysis::analyze(run.samples, options(), run.gyros).first();
        run.gyros[0].rates_dps[1000] += 17.0; // a real part's 17 deg/s spike, in a dwell
        const HeadingEstimate e = analysis::analyze(run.samples, options(), run.gyros).first();
        QVERIFY(e.valid);
        QVERIFY(std::any_of(e.diagnostics.begin(), e.diagnostics.end(),
                            [](const std::string& d) { return d.rfind("gyro b: 1 spike", 0) == 0; }));
        QVERIFY(std::fabs(e.heading_deg - clean.heading_deg) < 0.05 * clean.sigma_deg);
    }
};

QTEST_GUILESS_MAIN(TstTableGyros)
#include "tst_table_gyros.moc"
