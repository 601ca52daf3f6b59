// The long Monte Carlo of several gyros on one table (issue 17 Build 4; the short one is tst_table_gyros):
// thousands of four-position runs over headings, gyro azimuths and seeds, two gyros of 0.45 and 0.9
// deg/sqrt h, each fused with its own model. The fused heading's error over its sigma has rms 1 (within
// its sampling error), and its mean sigma at the true amplitude is the inverse-variance closed form.
#include "tests/analysis/table_gyro_sim.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace northseek;
using namespace nstest;

class TstTableGyrosSoak : public QObject {
    Q_OBJECT
private slots:
    void errorsFollowSigma() {
        const std::vector<double> four{0.0, 90.0, 180.0, 270.0};
        const double lat = 45.0, a = units::horizontalEarthRateDegPerS(lat);
        const double closed = [&] {
            const double sx =
                units::radToDeg(units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(2.0 / 3600.0) / a);
            return sx / std::sqrt(1.25); // 1 / sigma^2 = 1 / sx^2 + 1 / (2 sx)^2
        }();
        const int runs = 3000;
        double z2 = 0.0, sigmaAtTrue = 0.0;
        for (int k = 0; k < runs; ++k) {
            ImuSim s;
            s.heading_deg = std::fmod(37.0 * k, 360.0);
            s.latitude_deg = lat;
            s.arw_deg_per_sqrt_h = {0.45, 0.45, 0.45};
            s.rate_hz = 1.0;
            s.settle_s = 2.0;
            s.dwell_s = 900.0;
            const double gamma = std::fmod(53.0 * k, 360.0);
            const TableGyroRun run =
                tableGyroRun(four, s, {{"b", gamma, 0.9, 0.001 * (k % 7)}}, 50000 + static_cast<unsigned>(k));
            analysis::AnalysisOptions o;
            o.latitude_deg = lat;
            o.noise = whiteModel(0.45);
            o.drift = northfinding::DriftModel::None;
            const HeadingEstimate e = analysis::analyze(run.samples, o, run.gyros).first();
            QVERIFY2(e.valid, e.error.c_str());
            const double z = std::remainder(e.heading_deg - s.heading_deg, 360.0) / e.sigma_deg;
            z2 += z * z;
            sigmaAtTrue += e.sigma_deg * std::min(e.amplitude_dps, a) / a;
        }
        const double rms = std::sqrt(z2 / runs);
        qInfo("%d runs: rms error / sigma %.3f, mean sigma at the true amplitude / closed form %.4f", runs,
              rms, sigmaAtTrue / runs / closed);
        // rms of 3000 unit normals: 1 +- 0.013 (1 sigma); the fit's sigma widens on rejected residuals, so a
        // little under 1 is expected, never over.
        QVERIFY2(rms > 0.9 && rms < 1.05, qPrintable(QString::number(rms)));
        QVERIFY2(std::fabs(sigmaAtTrue / runs / closed - 1.0) < 0.03,
                 qPrintable(QString::number(sigmaAtTrue / runs / closed)));
    }
};

QTEST_GUILESS_MAIN(TstTableGyrosSoak)
#include "tst_table_gyros_soak.moc"
