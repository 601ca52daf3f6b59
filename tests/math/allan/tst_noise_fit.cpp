// The IEEE 952 noise fit where real parts differ from the five power laws (issue #15 Build 1): a real static
// Xsens MTi-G record (tests/data, with on-chip filtering, a bias hump and spikes) and a simulated part whose
// output passes a first-order low-pass, as an anti-alias filter does.
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/noise/random.h"
#include "core/math/noise_model.h"
#include "core/math/units.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace northseek;
using namespace northseek::allan;

namespace {

std::vector<double> readRates(const std::string& path) {
    std::ifstream in(path);
    std::vector<double> out;
    std::string line;
    while (std::getline(in, line))
        if (!line.empty() && (line[0] == '-' || (line[0] >= '0' && line[0] <= '9')))
            out.push_back(std::stod(line));
    return out;
}

AllanCurve octaveCurve(const std::vector<double>& y, double tau0) {
    return allanDeviation(y, tau0, octaveGrid(maxClusterSize(Deviation::OADEV, y.size())), Deviation::OADEV);
}

// IEEE Std 952 C.2: N is the -1/2 line read at tau = 1 s; the curve itself at 1 s (log-log interpolation
// between the octave points around it), in deg/sqrt(h).
double arwReadAtOneSecond(const AllanCurve& c) {
    for (std::size_t i = 0; i + 1 < c.tau.size(); ++i)
        if (c.tau[i] <= 1.0 && c.tau[i + 1] > 1.0) {
            const double slope = std::log(c.dev[i + 1] / c.dev[i]) / std::log(c.tau[i + 1] / c.tau[i]);
            return units::degPerSqrtSToDegPerSqrtH(c.dev[i] * std::pow(1.0 / c.tau[i], slope));
        }
    return std::nan("");
}

} // namespace

class TestNoiseFit : public QObject {
    Q_OBJECT
private slots:
    void realXsensExcerpt() {
        const auto y = readRates(NORTHSEEK_TEST_DATA "/xsens_mtig_gyro_x_excerpt.csv");
        QCOMPARE(y.size(), std::size_t(140000));
        const AllanCurve c = octaveCurve(y, 0.01);
        const NoiseFit f = fitNoiseModel(c);
        QVERIFY2(f.ok, f.message.c_str());
        const double n1 = arwReadAtOneSecond(c);
        const double floorB = units::degPerSToDegPerH(*std::min_element(c.dev.begin(), c.dev.end()) /
                                                      biasInstabilityFloorFactor);
        qInfo("ARW fit %.4g vs 1-s read-off %.4g deg/sqrt h; B fit %.4g vs floor %.4g deg/h; chi2/dof %.3g "
              "(%s, x%.3g); %s",
              f.model.arw_deg_per_sqrt_h, n1, f.model.bias_instability_deg_per_h, floorB, f.chi2PerDof,
              f.quality.c_str(), f.sigmaWidening, f.message.c_str());
        QVERIFY(std::fabs(f.model.arw_deg_per_sqrt_h / n1 - 1.0) < 0.06);
        QVERIFY(std::fabs(f.model.bias_instability_deg_per_h / floorB - 1.0) < 0.30);
        // chi2/dof <= 3, or every sigma widened by sqrt(chi2/dof) and said.
        if (f.chi2PerDof > 3.0) {
            QCOMPARE(f.quality, std::string("widened"));
            QVERIFY(std::fabs(f.sigmaWidening - std::sqrt(f.chi2PerDof)) < 1e-12);
            QVERIFY(f.message.find("widened") != std::string::npos);
        }
        // The flicker floor never above the curve's own upper confidence bound at any point.
        const double c0 = std::pow(
            biasInstabilityFloorFactor * units::degPerHToDegPerS(f.model.bias_instability_deg_per_h), 2);
        for (std::size_t i = 0; i < c.tau.size(); ++i)
            QVERIFY(c0 <= c.ciHigh[i] * c.ciHigh[i] * (1.0 + 1e-9));
    }

    // White rate noise N through a one-pole low-pass y_k = y_{k-1} + a (x_k - y_{k-1}), a = 1 - exp(-tau0/T):
    // the shortest clusters are averaged by the filter, so sigma sqrt(tau) rises to N over a few T. The fit
    // leaves those points out and says so, and finds N; kept in, they bias N low.
    void lowPassedPartExcludesTheFilteredTaus() {
        const double tau0 = 0.01, filterT = 0.05, nTrue = 0.5; // deg/sqrt h
        const double sigma = units::degPerSqrtHToDegPerSqrtS(nTrue) / std::sqrt(tau0);
        const double a = 1.0 - std::exp(-tau0 / filterT);
        noise::Random rng(42);
        std::vector<double> y(400000);
        double state = 0.0;
        for (double& v : y) {
            state += a * (sigma * rng.gaussian() - state);
            v = state;
        }
        const AllanCurve c = octaveCurve(y, tau0);
        const NoiseFit f = fitNoiseModel(c);
        QVERIFY2(f.ok, f.message.c_str());
        qInfo("low-passed: N %.4g +- %.2g (true %.3g), %d points below %.3g s excluded, chi2/dof %.3g; %s",
              f.model.arw_deg_per_sqrt_h, f.sigma.arw_deg_per_sqrt_h, nTrue, f.excludedShortTaus,
              f.excludedBelowTauS, f.chi2PerDof, f.message.c_str());
        QVERIFY(f.excludedShortTaus >= 2);
        // The slope is within 0.025 of white from about 30 T = 1.5 s on (octave points: 1.28 or 2.56 s).
        QVERIFY(f.excludedBelowTauS > 0.3 && f.excludedBelowTauS < 3.0);
        QVERIFY(f.message.find("excluded") != std::string::npos);
        // What is left of the filter at the first kept point: ADEV about 0.75 T / tau low (3 % at 1.28 s).
        QVERIFY(std::fabs(f.model.arw_deg_per_sqrt_h / nTrue - 1.0) < 0.05);
        FitOptions keep;
        keep.trimFilteredShortTaus = false;
        const NoiseFit all = fitNoiseModel(c, keep);
        QVERIFY(all.ok);
        QCOMPARE(all.excludedShortTaus, 0);
        qInfo("kept in: N %.4g, chi2/dof %.3g", all.model.arw_deg_per_sqrt_h, all.chi2PerDof);
        QVERIFY(all.chi2PerDof > 3.0 * f.chi2PerDof);
    }

    // Plain white noise has nothing to exclude: the fit range is the whole curve and the verdict good.
    void whiteNoiseKeepsTheWholeCurve() {
        const double tau0 = 0.01, nTrue = 0.5;
        const double sigma = units::degPerSqrtHToDegPerSqrtS(nTrue) / std::sqrt(tau0);
        noise::Random rng(7);
        std::vector<double> y(200000);
        for (double& v : y)
            v = sigma * rng.gaussian();
        const NoiseFit f = fitNoiseModel(octaveCurve(y, tau0));
        QVERIFY(f.ok);
        QCOMPARE(f.excludedShortTaus, 0);
        QCOMPARE(f.quality, std::string("good"));
        QVERIFY(f.resolved[AngleRandomWalk]);
        QVERIFY(!f.resolved[BiasInstability]);
        QVERIFY(f.upperLimit.bias_instability_deg_per_h > 0.0);
        QCOMPARE(f.upperLimit.arw_deg_per_sqrt_h, 0.0);
    }
};

QTEST_GUILESS_MAIN(TestNoiseFit)
#include "tst_noise_fit.moc"
