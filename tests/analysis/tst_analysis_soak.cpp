// Issue #15 Build 3, by Monte Carlo (fixed seeds; `make soak`): every method of analyze() on the simulated
// paper gyro (scc1300: ARW 0.45 deg/sqrt h, bias instability 1 deg/h, 0.02 deg/s LSB), 36 positions x 200 s
// (2 h) at 29.5 N, without a noise model: each valid method's 95 % interval covers the truth 90-98 % of the
// time and its rms error over the mean sigma is 0.7-1.35.
#include "core/analysis/analysis.h"
#include "core/math/angles.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/parallel_for.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QtTest>

#include <cmath>
#include <map>
#include <mutex>

using namespace northseek;
using analysis::Method;

namespace {

// The paper's gyro on 36 positions x 200 s (5 s settled first), 100 Hz.
std::vector<Sample> paperRun(double headingDeg, std::uint64_t seed) {
    noise::GyroModel g(*sensorPreset("scc1300"), headingDeg, 29.5, seed);
    return nstest::stepPlanSamples(nstest::sweepAngles(36, 1), 5.0, 200.0, 100.0,
                                   [&](double t, double th) { return g.rateAt(t, th, 0.0); });
}

struct Tally {
    int runs = 0, valid = 0, covered = 0;
    double sumErr2 = 0.0, sumSigma = 0.0;
};

} // namespace

class TestAnalysisSoak : public QObject {
    Q_OBJECT
private slots:
    void paperGyroCoverageWithoutANoiseModel() {
        const int runs = 48;
        std::map<std::string, Tally> tally;
        std::mutex mu;
        parallelFor(static_cast<std::size_t>(runs), 2, [&](std::size_t k) {
            const double heading = 7.5 * static_cast<double>(k);
            analysis::AnalysisOptions o;
            o.method = Method::All;
            o.latitude_deg = 29.5;
            const auto r = analysis::analyze(paperRun(heading, 5000 + k), o);
            std::lock_guard<std::mutex> lock(mu);
            for (const auto& e : r.estimates) {
                Tally& t = tally[e.method];
                ++t.runs;
                if (!e.valid)
                    continue;
                ++t.valid;
                // Two-position cannot tell east from west: judge the solution nearer the truth.
                double err = angles::signedDifference(e.heading_deg, heading);
                for (double alt : e.alternative_headings_deg)
                    if (std::fabs(angles::signedDifference(alt, heading)) < std::fabs(err))
                        err = angles::signedDifference(alt, heading);
                t.covered += std::fabs(err) <= 1.959963984540054 * e.sigma_deg ? 1 : 0;
                t.sumErr2 += err * err;
                t.sumSigma += e.sigma_deg;
            }
        });
        for (const auto& [m, t] : tally) {
            const double cov = t.valid ? double(t.covered) / t.valid : 0.0;
            const double ratio = t.valid ? std::sqrt(t.sumErr2 / t.valid) / (t.sumSigma / t.valid) : 0.0;
            qInfo("%-14s valid %d/%d, coverage %.3f, rms error / mean sigma %.2f, mean sigma %.2f deg",
                  m.c_str(), t.valid, t.runs, cov, ratio, t.valid ? t.sumSigma / t.valid : 0.0);
        }
        for (const auto& [m, t] : tally) {
            QVERIFY2(t.valid >= t.runs * 9 / 10, m.c_str());
            const double cov = double(t.covered) / t.valid;
            const double ratio = std::sqrt(t.sumErr2 / t.valid) / (t.sumSigma / t.valid);
            QVERIFY2(cov >= 0.90 && cov <= 0.98, m.c_str());
            QVERIFY2(ratio >= 0.7 && ratio <= 1.35, m.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestAnalysisSoak)
#include "tst_analysis_soak.moc"
