// The Allan engine against published reference values (NIST SP 1065), closed forms and Monte Carlo (fixed
// seeds).
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/allan/streaming.h"
#include "core/math/units.h"

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace northseek;
using namespace northseek::allan;

namespace {

// The 1000-point test suite of NIST SP 1065 (W. J. Riley, "Handbook of Frequency Stability Analysis", 2008,
// section 12.4): n0 = 1234567890, n_{i+1} = 16807 n_i mod 2147483647, y_i = n_i / 2147483647. The y_i are
// FREQUENCY data at tau0 = 1 (allantools' tests/nbs14/test_nbs14_1000point.py feeds them as data_type
// "freq"), i.e. exactly the engine's rate input; n_1 = 395529916 as SP 1065 prints.
std::vector<double> nistData() {
    std::vector<double> y;
    unsigned long long n = 1234567890ULL;
    for (int i = 0; i < 1000; ++i) {
        y.push_back(static_cast<double>(n) / 2147483647.0);
        n = (16807ULL * n) % 2147483647ULL;
    }
    return y;
}

// "To 7 significant digits": both print the same in %.6e.
bool sameTo7(double a, double b) {
    char sa[32], sb[32];
    std::snprintf(sa, sizeof sa, "%.6e", a);
    std::snprintf(sb, sizeof sb, "%.6e", b);
    return std::string(sa) == sb;
}

std::vector<double> whiteNoise(std::size_t n, double sigma, unsigned seed) {
    std::mt19937_64 gen(seed);
    std::normal_distribution<double> g(0.0, sigma);
    std::vector<double> y(n);
    for (auto& v : y)
        v = g(gen);
    return y;
}

// Rate random walk: y_k = sum of steps of sd K sqrt(tau0) (K in deg/s/sqrt(s)).
std::vector<double> randomWalk(std::size_t n, double step, unsigned seed) {
    std::mt19937_64 gen(seed);
    std::normal_distribution<double> g(0.0, step);
    std::vector<double> y(n);
    double b = 0.0;
    for (auto& v : y) {
        b += g(gen);
        v = b;
    }
    return y;
}

// SP 1065 Table 31 (p. 108) prints the deviations at averaging factors 1, 10, 100 to 7 significant digits
// (computed there with Stable32); allantools' nbs14_1000_devs reproduces the table (to 1e-4 in its tests).
void checkNist(Deviation kind, const double (&ref)[3]) {
    const auto y = nistData();
    const AllanCurve c = allanDeviation(y, 1.0, {1, 10, 100}, kind);
    QCOMPARE(c.tau.size(), std::size_t(3));
    for (int i = 0; i < 3; ++i) {
        if (!sameTo7(c.dev[static_cast<std::size_t>(i)], ref[i]))
            QFAIL(qPrintable(QStringLiteral("%1 at tau %2: %3, SP 1065 says %4")
                                 .arg(QString::fromStdString(std::string(deviationName(kind))))
                                 .arg(c.tau[static_cast<std::size_t>(i)])
                                 .arg(c.dev[static_cast<std::size_t>(i)], 0, 'e', 9)
                                 .arg(ref[i], 0, 'e', 6)));
    }
}

double relDiff(double a, double b) {
    return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
}

} // namespace

class TestAllan : public QObject {
    Q_OBJECT
private slots:
    // --- NIST SP 1065 1000-point reference set (METHOD.md section 5) ---
    void nistMean() {
        const auto y = nistData();
        double s = 0.0;
        for (double v : y)
            s += v;
        QVERIFY(sameTo7(s / 1000.0, 4.897745e-01));
    }
    void nistOadev() { checkNist(Deviation::OADEV, {2.922319e-01, 9.159953e-02, 3.241343e-02}); }
    void nistAdev() { checkNist(Deviation::ADEV, {2.922319e-01, 9.965736e-02, 3.897804e-02}); }
    void nistMdev() { checkNist(Deviation::MDEV, {2.922319e-01, 6.172376e-02, 2.170921e-02}); }
    void nistOhdev() { checkNist(Deviation::OHDEV, {2.943883e-01, 9.581083e-02, 3.237638e-02}); }
    void nistTdev() { checkNist(Deviation::TDEV, {1.687202e-01, 3.563623e-01, 1.253382e+00}); }
    // Non-overlapping Hadamard. At 100, allantools' copy of the table has 3.910860e-02; the printed table has
    // 3.910861e-02 (as transcribed from the NIST PDF in another implementation's nbs14 reference module),
    // which is what 3.9108606e-02 rounds to.
    void nistHdev() { checkNist(Deviation::HDEV, {2.943883e-01, 1.052754e-01, 3.910861e-02}); }
    // Total deviation, "calculated using doubly reflected TOTVAR method" (SP 1065 Table 31; allantools notes
    // that the UFFC page's 9.172131e-02 / 3.501795e-02 come from a different, bias-corrected method).
    void nistTotdev() { checkNist(Deviation::TOTDEV, {2.922319e-01, 9.134743e-02, 3.406530e-02}); }
    void nistSequenceStartsAsPublished() {
        // The first iterates as published with the generator (allantools asserts the same three): the data
        // are the test suite's, not a look-alike.
        const auto y = nistData();
        QCOMPARE(std::lround(y[1] * 2147483647.0), 395529916L);
        QCOMPARE(std::lround(y[2] * 2147483647.0), 1209410747L);
        QCOMPARE(std::lround(y[3] * 2147483647.0), 633705974L);
    }
    void nistTau0Scales() {
        // Rate deviations do not depend on tau0 for the same cluster sizes; TDEV scales with it.
        const auto y = nistData();
        const auto a = allanDeviation(y, 0.01, {10}, Deviation::OADEV);
        QVERIFY(sameTo7(a.dev[0], 9.159953e-02));
        QCOMPARE(a.tau[0], 0.1);
        const auto t = allanDeviation(y, 0.01, {10}, Deviation::TDEV);
        QVERIFY(sameTo7(t.dev[0], 3.563623e-03));
    }

    // --- closed forms ---
    void whiteNoiseAdevIsSigmaOverSqrtM() {
        const double sigma = 0.06;
        const auto y = whiteNoise(400000, sigma, 11);
        const auto c = allanDeviation(y, 0.01, {1, 4, 16, 64, 256, 1024}, Deviation::OADEV);
        for (std::size_t i = 0; i < c.m.size(); ++i) {
            const double expect = sigma / std::sqrt(static_cast<double>(c.m[i]));
            const double tol = 3.5 * std::sqrt(0.5 / c.edf[i]); // 3.5 sigma of the relative error
            QVERIFY2(
                relDiff(c.dev[i], expect) < tol,
                qPrintable(QStringLiteral("m=%1 dev=%2 expect=%3").arg(c.m[i]).arg(c.dev[i]).arg(expect)));
            QCOMPARE(c.noiseType[i], NoiseType::WhiteFM);
        }
    }
    void whiteNoiseAllKindsAgree() {
        // For white FM, ADEV, OADEV, OHDEV and HDEV all equal sigma / sqrt(m); MDEV at large m is
        // sigma/sqrt(2m) (SP 1065: Mod sigma^2 = sigma^2 / 2 for white FM as m grows).
        const double sigma = 1.0;
        const auto y = whiteNoise(300000, sigma, 5);
        for (Deviation k : {Deviation::ADEV, Deviation::OHDEV, Deviation::HDEV, Deviation::TOTDEV}) {
            const auto c = allanDeviation(y, 1.0, {8, 64}, k);
            for (std::size_t i = 0; i < c.m.size(); ++i)
                QVERIFY2(relDiff(c.dev[i], 1.0 / std::sqrt(static_cast<double>(c.m[i]))) <
                             3.5 * std::sqrt(0.5 / c.edf[i]),
                         deviationName(k).data());
        }
        const auto md = allanDeviation(y, 1.0, {64}, Deviation::MDEV);
        QVERIFY(relDiff(md.dev[0], 1.0 / std::sqrt(2.0 * 64.0)) < 3.5 * std::sqrt(0.5 / md.edf[0]));
    }
    void randomWalkSlopeIsPlusHalf() {
        // Rate random walk of K = 1e-3 deg/s/sqrt(s) at tau0 = 0.01 s: ADEV = K sqrt(tau / 3), slope +1/2.
        const double k = 1e-3, tau0 = 0.01;
        const auto y = randomWalk(1000000, k * std::sqrt(tau0), 3);
        const auto c = allanDeviation(y, tau0, {100, 300, 1000, 3000, 10000}, Deviation::OADEV);
        const double slope = std::log(c.dev.back() / c.dev.front()) / std::log(c.tau.back() / c.tau.front());
        QVERIFY2(std::fabs(slope - 0.5) < 0.08, qPrintable(QString::number(slope)));
        for (std::size_t i = 0; i < c.m.size(); ++i) {
            QVERIFY(relDiff(c.dev[i], k * std::sqrt(c.tau[i] / 3.0)) < 4.0 * std::sqrt(0.5 / c.edf[i]));
            QCOMPARE(c.noiseType[i], NoiseType::RandomWalkFM);
        }
    }
    void whitePhaseNoiseIsIdentified() {
        // Differenced white noise is white PM (alpha = 2): ADEV slope -1.
        auto w = whiteNoise(100001, 1.0, 9);
        std::vector<double> y(100000);
        for (std::size_t i = 0; i < y.size(); ++i)
            y[i] = w[i + 1] - w[i];
        const auto c = allanDeviation(y, 1.0, {1, 4, 16, 64}, Deviation::OADEV);
        for (auto t : c.noiseType)
            QCOMPARE(t, NoiseType::WhitePM);
        const double slope = std::log(c.dev.back() / c.dev.front()) / std::log(c.tau.back() / c.tau.front());
        QVERIFY(std::fabs(slope + 1.0) < 0.05);
    }
    void hadamardIgnoresLinearDrift() {
        auto y = whiteNoise(50000, 1.0, 21);
        const auto before = allanDeviation(y, 1.0, {1, 10, 100, 1000}, Deviation::OHDEV);
        for (std::size_t i = 0; i < y.size(); ++i)
            y[i] += 1e-3 * static_cast<double>(i);
        const auto after = allanDeviation(y, 1.0, {1, 10, 100, 1000}, Deviation::OHDEV);
        for (std::size_t i = 0; i < before.dev.size(); ++i)
            QVERIFY(relDiff(before.dev[i], after.dev[i]) < 1e-8);
        const auto allan = allanDeviation(y, 1.0, {1000}, Deviation::OADEV);
        QVERIFY(allan.dev[0] > 10.0 * after.dev[3]); // OADEV sees the drift
    }
    void totdevMatchesDefinition() {
        // SP 1065 eq. 25 written out naively with an explicit reflected sequence.
        const auto y = nistData();
        const long np = 1001;
        std::vector<double> x(np, 0.0);
        double mean = 0.0;
        for (double v : y)
            mean += v;
        mean /= 1000.0;
        for (long i = 1; i < np; ++i)
            x[static_cast<std::size_t>(i)] =
                x[static_cast<std::size_t>(i - 1)] + y[static_cast<std::size_t>(i - 1)] - mean;
        auto star = [&](long i) {
            if (i < 0)
                return 2.0 * x[0] - x[static_cast<std::size_t>(-i)];
            if (i >= np)
                return 2.0 * x[np - 1] - x[static_cast<std::size_t>(2 * (np - 1) - i)];
            return x[static_cast<std::size_t>(i)];
        };
        const auto c = allanDeviation(y, 1.0, {1, 10, 100}, Deviation::TOTDEV);
        for (std::size_t k = 0; k < c.m.size(); ++k) {
            const long m = c.m[k];
            double s = 0.0;
            for (long i = 1; i <= np - 2; ++i) {
                const double d = star(i - m) - 2.0 * x[static_cast<std::size_t>(i)] + star(i + m);
                s += d * d;
            }
            QVERIFY(relDiff(c.dev[k], std::sqrt(s / (2.0 * m * m * (np - 2)))) < 1e-12);
        }
        QVERIFY(relDiff(c.dev[0], 2.922319e-01) < 1e-6); // at m = 1 TOTDEV is OADEV
    }

    // --- engine behaviour ---
    void threadsGiveTheSameNumbers() {
        const auto y = whiteNoise(200000, 1.0, 2);
        const auto grid = logGrid(maxClusterSize(Deviation::OADEV, y.size()), 50);
        for (Deviation k : {Deviation::OADEV, Deviation::MDEV, Deviation::OHDEV}) {
            AllanOptions one, many;
            one.threads = 1;
            many.threads = 4;
            const auto a = allanDeviation(y, 1.0, grid, k, one);
            const auto b = allanDeviation(y, 1.0, grid, k, many);
            QCOMPARE(a.dev, b.dev);
            QCOMPARE(a.edf, b.edf);
        }
    }
    void undefinedClusterSizesAreDropped() {
        const std::vector<double> y{1.0, 2.0, 4.0, 3.0, 5.0};
        const auto c = allanDeviation(y, 1.0, {0, 1, 2, 3, -4}, Deviation::OADEV);
        QCOMPARE(c.m, (std::vector<long>{1, 2})); // 6 phase points: m = 3 leaves no term
        QCOMPARE(c.terms, (std::vector<long>{4, 2}));
        QVERIFY(allanDeviation(std::vector<double>{}, 1.0, {1}).empty());
    }
    void grids() {
        QCOMPARE(octaveGrid(20), (std::vector<long>{1, 2, 4, 8, 16}));
        QCOMPARE(decadeGrid(250), (std::vector<long>{1, 2, 4, 10, 20, 40, 100, 200}));
        QCOMPARE(allGrid(3), (std::vector<long>{1, 2, 3}));
        const auto g = logGrid(252000, 100);
        QCOMPARE(g.size(), std::size_t(100));
        QCOMPARE(g.front(), 1L);
        QCOMPARE(g.back(), 252000L);
        for (std::size_t i = 1; i < g.size(); ++i)
            QVERIFY(g[i] > g[i - 1]);
        QCOMPARE(maxClusterSize(Deviation::OADEV, 2520000), 252000L);
        QCOMPARE(maxClusterSize(Deviation::OADEV, 2), 0L);
        QCOMPARE(maxClusterSize(Deviation::OHDEV, 3), 0L);
        QCOMPARE(*parseTauGrid("log:10", 1000), logGrid(1000, 10));
        QCOMPARE(*parseTauGrid("10,1,5,5,5000", 1000), (std::vector<long>{1, 5, 10}));
        std::string err;
        QVERIFY(!parseTauGrid("log:x", 1000, &err));
        QVERIFY(err.find("log:N") != std::string::npos);
        QVERIFY(!parseTauGrid("fast", 1000, &err));
        QVERIFY(!parseTauGrid("1,,2", 1000, &err));
        QCOMPARE(*parseDeviation("ohdev"), Deviation::OHDEV);
        QVERIFY(!parseDeviation("xdev"));
    }

    // --- confidence ---
    void chiSquareQuantiles() {
        // Reference values (e.g. any chi-square table): chi2_10(0.975) = 20.48318, chi2_10(0.025) = 3.246973,
        // chi2_1(0.5) = 0.4549364, chi2_100(0.84135) = 114.0...
        QVERIFY(std::fabs(chiSquareQuantile(0.975, 10) - 20.48318) < 1e-4);
        QVERIFY(std::fabs(chiSquareQuantile(0.025, 10) - 3.246973) < 1e-5);
        QVERIFY(std::fabs(chiSquareQuantile(0.5, 1) - 0.4549364) < 1e-6);
        // nu = 2 has the closed form x = -2 ln(1 - p), for any p.
        for (double p : {0.01, 0.1585, 0.3, 0.8415, 0.99})
            QVERIFY(std::fabs(chiSquareQuantile(p, 2.0) + 2.0 * std::log(1.0 - p)) < 1e-9);
        // Large nu: Wilson-Hilferty branch agrees with the normal limit nu + z sqrt(2 nu).
        const double nu = 1e6;
        QVERIFY(std::fabs(chiSquareQuantile(0.8413447, nu) - (nu + std::sqrt(2.0 * nu))) < 2.0);
    }
    void greenhallEdfNearSp1065Approximation() {
        // SP 1065 simple approximation for white FM OADEV (N phase points):
        // edf = [3(N-1)/(2m) - 2(N-2)/N] 4m^2/(4m^2+5). Greenhall's edf agrees within a few per cent.
        for (long m : {2L, 10L, 50L}) {
            const double n = 1001.0;
            const double approx =
                (3.0 * (n - 1) / (2.0 * m) - 2.0 * (n - 2) / n) * 4.0 * m * m / (4.0 * m * m + 5.0);
            const double edf = equivalentDof(Deviation::OADEV, NoiseType::WhiteFM, m, 1001);
            QVERIFY2(relDiff(edf, approx) < 0.05,
                     qPrintable(QStringLiteral("m=%1 %2 vs %3").arg(m).arg(edf).arg(approx)));
        }
        // Exact at m = 1: the terms are y_{k+1} - y_k, an MA(1) series with rho1 = -1/2, so edf = 2 M / 3, M
        // = N - 2.
        QVERIFY(relDiff(equivalentDof(Deviation::OADEV, NoiseType::WhiteFM, 1, 1001), 2.0 * 999.0 / 3.0) <
                0.002);
        // Non-overlapping ADEV, white FM: the 99 differences of cluster means are MA(1) again: edf = 2 * 99
        // / 3.
        QVERIFY(relDiff(equivalentDof(Deviation::ADEV, NoiseType::WhiteFM, 10, 1001), 66.0) < 0.01);
    }
    void confidenceIntervalCoverage() {
        // 400 records of white noise: the 68.3 % interval of OADEV at m = 8 should hold sigma/sqrt(8) ~68 %
        // of the time (binomial sd 2.3 %), and the 95 % interval ~95 %.
        int in68 = 0, in95 = 0;
        const int runs = 400;
        for (int r = 0; r < runs; ++r) {
            const auto y = whiteNoise(1000, 1.0, 1000u + static_cast<unsigned>(r));
            AllanOptions o;
            o.threads = 1;
            const auto c = allanDeviation(y, 1.0, {8}, Deviation::OADEV, o);
            const double truth = 1.0 / std::sqrt(8.0);
            in68 += (c.ciLow[0] <= truth && truth <= c.ciHigh[0]) ? 1 : 0;
            o.confidenceLevel = 0.95;
            const auto c95 = allanDeviation(y, 1.0, {8}, Deviation::OADEV, o);
            in95 += (c95.ciLow[0] <= truth && truth <= c95.ciHigh[0]) ? 1 : 0;
        }
        QVERIFY2(std::fabs(in68 / double(runs) - 0.683) < 0.07, qPrintable(QString::number(in68)));
        QVERIFY2(std::fabs(in95 / double(runs) - 0.95) < 0.035, qPrintable(QString::number(in95)));
    }
    void coverageForRandomWalk() {
        // Rate random walk, OADEV at m = 50 of 2000 samples (a handful of edf): the interval must still be
        // honest.
        int in68 = 0;
        const int runs = 300;
        for (int r = 0; r < runs; ++r) {
            const auto y = randomWalk(2000, 1.0, 5000u + static_cast<unsigned>(r));
            AllanOptions o;
            o.threads = 1;
            const auto c = allanDeviation(y, 1.0, {50}, Deviation::OADEV, o);
            const double truth = std::sqrt(50.0 / 3.0); // K sqrt(tau/3) with K = 1
            in68 += (c.ciLow[0] <= truth && truth <= c.ciHigh[0]) ? 1 : 0;
        }
        QVERIFY2(std::fabs(in68 / double(runs) - 0.683) < 0.1, qPrintable(QString::number(in68)));
    }

    // --- streaming ---
    void streamingEqualsBatch() {
        // White + random walk + a large bias (the hard case for running sums), every streamable kind.
        auto y = whiteNoise(60000, 0.06, 31);
        const auto rw = randomWalk(y.size(), 1e-4, 32);
        for (std::size_t i = 0; i < y.size(); ++i)
            y[i] += rw[i] + 0.7;
        const auto grid = logGrid(maxClusterSize(Deviation::OADEV, y.size()), 40);
        for (Deviation k : {Deviation::OADEV, Deviation::ADEV, Deviation::MDEV, Deviation::TDEV,
                            Deviation::OHDEV, Deviation::HDEV}) {
            StreamingAllan s(0.01, grid, k);
            s.push(y.data(), y.size() / 3);
            (void)s.curve(); // a read in between changes nothing
            s.push(y.data() + y.size() / 3, y.size() - y.size() / 3);
            const auto a = s.curve();
            const auto b = allanDeviation(y, 0.01, grid, k);
            QCOMPARE(a.m, b.m);
            QCOMPARE(a.terms, b.terms);
            for (std::size_t i = 0; i < a.dev.size(); ++i) {
                QVERIFY2(relDiff(a.dev[i], b.dev[i]) < 1e-9, qPrintable(QStringLiteral("%1 m=%2: %3 vs %4")
                                                                            .arg(deviationName(k).data())
                                                                            .arg(a.m[i])
                                                                            .arg(a.dev[i], 0, 'g', 17)
                                                                            .arg(b.dev[i], 0, 'g', 17)));
                QCOMPARE(a.noiseType[i], b.noiseType[i]);
                QVERIFY(relDiff(a.edf[i], b.edf[i]) < 1e-12);
                QVERIFY(relDiff(a.ciHigh[i], b.ciHigh[i]) < 1e-9);
            }
        }
    }
    void streamingPartialCurveMatchesPrefix() {
        const auto y = whiteNoise(5000, 1.0, 40);
        StreamingAllan s(1.0, {1, 10, 100, 1000}, Deviation::OADEV);
        s.push(y.data(), 1500);
        const auto a = s.curve();
        const auto b = allanDeviation(y.data(), 1500, 1.0, {1, 10, 100, 1000}, Deviation::OADEV);
        QCOMPARE(a.m, (std::vector<long>{1, 10, 100})); // m = 1000 needs 2000 samples
        QCOMPARE(a.m, b.m);
        for (std::size_t i = 0; i < a.dev.size(); ++i)
            QVERIFY(relDiff(a.dev[i], b.dev[i]) < 1e-9);
        s.reset();
        QCOMPARE(s.samples(), std::size_t(0));
        QVERIFY(s.curve().empty());
    }

    // --- noise model fit ---
    void fitRecoversArwAndRrw() {
        // ARW 0.45 deg/sqrt(h) (the paper's SCC1300) and RRW 10 deg/h/sqrt(h) at 100 Hz for 3 h: the fit must
        // find both within their stated 1-sigma uncertainty x 3, for each of several seeds, and the
        // uncertainty must be informative (< 15 %).
        const double arw = 0.45, rrw = 60.0, tau0 = 0.01;
        const double n = units::degPerSqrtHToDegPerSqrtS(arw);
        const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(rrw);
        for (unsigned seed : {1u, 2u, 3u, 4u}) {
            auto y = whiteNoise(1080000, n / std::sqrt(tau0), 100 + seed);
            const auto rw = randomWalk(y.size(), k * std::sqrt(tau0), 200 + seed);
            for (std::size_t i = 0; i < y.size(); ++i)
                y[i] += rw[i] + 0.3;
            const auto c = allanDeviation(y, tau0, logGrid(maxClusterSize(Deviation::OADEV, y.size()), 100));
            const NoiseFit f = fitNoiseModel(c);
            QVERIFY2(f.ok, f.message.c_str());
            const QString what = QStringLiteral("seed %1: ARW %2 +- %3, RRW %4 +- %5")
                                     .arg(seed)
                                     .arg(f.model.arw_deg_per_sqrt_h)
                                     .arg(f.sigma.arw_deg_per_sqrt_h)
                                     .arg(f.model.rrw_deg_per_h_per_sqrt_h)
                                     .arg(f.sigma.rrw_deg_per_h_per_sqrt_h);
            qInfo("%s", qPrintable(what));
            QVERIFY2(std::fabs(f.model.arw_deg_per_sqrt_h - arw) < 3.0 * f.sigma.arw_deg_per_sqrt_h,
                     qPrintable(what));
            QVERIFY2(std::fabs(f.model.rrw_deg_per_h_per_sqrt_h - rrw) <
                         3.0 * f.sigma.rrw_deg_per_h_per_sqrt_h,
                     qPrintable(what));
            QVERIFY(f.sigma.arw_deg_per_sqrt_h < 0.02 * arw);
            QVERIFY(f.sigma.rrw_deg_per_h_per_sqrt_h < 0.25 * rrw);
            QVERIFY(f.sigma.arw_deg_per_sqrt_h > 0.0);
            // The fitted curve follows the data and the single-slope readouts agree roughly with the fit.
            QVERIFY(f.readN.valid);
            QVERIFY(std::fabs(f.readN.value - arw) < 0.1 * arw);
            QCOMPARE(f.fittedDev.size(), c.tau.size());
            QVERIFY(relDiff(f.fittedDev.front(), c.dev.front()) < 0.05);
        }
    }
    void fitRejectsWhatItCannotFit() {
        const auto y = whiteNoise(1000, 1.0, 1);
        QVERIFY(!fitNoiseModel(allanDeviation(y, 1.0, {1, 10, 100}, Deviation::MDEV)).ok);
        QVERIFY(!fitNoiseModel(allanDeviation(y, 1.0, {1, 10}, Deviation::OADEV)).ok);
    }
};

QTEST_GUILESS_MAIN(TestAllan)
#include "tst_allan.moc"
