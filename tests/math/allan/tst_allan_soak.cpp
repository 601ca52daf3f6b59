// Monte Carlo check that the noise fit's stated uncertainties are honest: over many seeds, the fitted ARW and
// RRW fall within 1 sigma of the truth about 68 % of the time and within 2 sigma about 95 %. Long: `make
// soak`.
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/units.h"

#include <QtTest>

#include <random>

using namespace northseek;
using namespace northseek::allan;

class TestAllanSoak : public QObject {
    Q_OBJECT
private slots:
    void fitUncertaintyCoverage() {
        const double arw = 0.45, rrw = 60.0, tau0 = 0.05; // 20 Hz, 2 h
        const double n = units::degPerSqrtHToDegPerSqrtS(arw);
        const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(rrw);
        const int runs = 120;
        int arw1 = 0, arw2 = 0, rrw1 = 0, rrw2 = 0;
        for (int r = 0; r < runs; ++r) {
            std::mt19937_64 gen(9000u + static_cast<unsigned>(r));
            std::normal_distribution<double> white(0.0, n / std::sqrt(tau0)), walk(0.0, k * std::sqrt(tau0));
            std::vector<double> y(144000);
            double b = 0.0;
            for (auto& v : y) {
                b += walk(gen);
                v = b + white(gen);
            }
            const auto c = allanDeviation(y, tau0, logGrid(maxClusterSize(Deviation::OADEV, y.size()), 60));
            const NoiseFit f = fitNoiseModel(c);
            QVERIFY(f.ok);
            const double ea = std::fabs(f.model.arw_deg_per_sqrt_h - arw) / f.sigma.arw_deg_per_sqrt_h;
            const double ek =
                std::fabs(f.model.rrw_deg_per_h_per_sqrt_h - rrw) / f.sigma.rrw_deg_per_h_per_sqrt_h;
            arw1 += ea < 1.0;
            arw2 += ea < 2.0;
            rrw1 += ek < 1.0;
            rrw2 += ek < 2.0;
        }
        qInfo("ARW within 1/2 sigma: %d/%d, %d/%d; RRW: %d/%d, %d/%d", arw1, runs, arw2, runs, rrw1, runs,
              rrw2, runs);
        // Binomial sd at 68 % over 120 runs is 4 %; allow for the approximations (Gaussian delta method).
        QVERIFY(arw1 > 0.55 * runs && arw1 < 0.85 * runs);
        QVERIFY(rrw1 > 0.55 * runs && rrw1 < 0.85 * runs);
        QVERIFY(arw2 > 0.88 * runs);
        QVERIFY(rrw2 > 0.88 * runs);
    }
};

QTEST_GUILESS_MAIN(TestAllanSoak)
#include "tst_allan_soak.moc"
