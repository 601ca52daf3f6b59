// Gaps and spikes (core/math/allan/gaps.h, outliers.h; the log reader's allowGaps; `allan` end to end): with
// no gap the gap-aware estimator is the ordinary one; with gaps it pools exactly the terms a gap does not
// touch; scattered lost samples cost almost nothing; spikes are found without false alarms on Gaussian and on
// heavy-tailed noise.
#include "core/math/allan/allan.h"
#include "core/math/allan/gaps.h"
#include "core/math/allan/outliers.h"
#include "core/math/noise/random.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace northseek;
using namespace northseek::allan;

namespace {

std::vector<double> whiteNoise(std::size_t n, double sigma, std::uint64_t seed, double bias = 0.01) {
    noise::Random rng(seed);
    std::vector<double> y(n);
    for (double& v : y)
        v = bias + sigma * rng.gaussian();
    return y;
}

// Sum of squared Allan terms and their count of one gap-free stretch, straight from SP 1065 eq. 11 in
// cluster means (the pooling identity's reference, written independently of gaps.cpp).
void stretchSums(const std::vector<double>& y, long m, double* s, long* n) {
    std::vector<double> c(y.size() + 1, 0.0);
    for (std::size_t i = 0; i < y.size(); ++i)
        c[i + 1] = c[i] + y[i];
    for (std::size_t j = 0; j + 2 * static_cast<std::size_t>(m) <= y.size(); ++j) {
        const double a = (c[j + m] - c[j]) / m, b = (c[j + 2 * m] - c[j + m]) / m;
        *s += (b - a) * (b - a);
        ++*n;
    }
}

} // namespace

class TestAllanGaps : public QObject {
    Q_OBJECT
private slots:
    // No gap: the same numbers as the ordinary engine, for every kind the gap-aware estimator takes.
    void noGapIsTheOrdinaryEstimator() {
        const std::vector<double> y = whiteNoise(20000, 0.1, 1);
        const GappedRecord rec = gappedRecord(y, std::vector<long>(y.size(), 0));
        QCOMPARE(rec.missing(), std::size_t(0));
        const std::vector<long> m = {1, 2, 3, 5, 10, 37, 100, 1000};
        for (Deviation kind : {Deviation::OADEV, Deviation::ADEV, Deviation::OHDEV, Deviation::HDEV}) {
            const AllanCurve a = allanDeviation(y, 0.01, m, kind);
            const AllanCurve g = allanDeviationWithGaps(rec, 0.01, m, kind);
            QCOMPARE(g.m, a.m);
            QCOMPARE(g.terms, a.terms);
            for (std::size_t i = 0; i < a.dev.size(); ++i) {
                QVERIFY2(std::fabs(g.dev[i] / a.dev[i] - 1.0) < 1e-9, deviationName(kind).data());
                QVERIFY(std::fabs(g.edf[i] / a.edf[i] - 1.0) < 1e-9);
            }
        }
        QVERIFY(!gapsSupported(Deviation::MDEV) && !gapsSupported(Deviation::TOTDEV));
    }

    // A stall between two stretches A and B: for m < 10 (clusters must be complete) the variance is exactly
    // the pooled terms of A and of B, sum_A + sum_B over 2 (n_A + n_B): no term straddles the gap.
    void longGapPoolsTheStretches() {
        const std::vector<double> a = whiteNoise(3000, 0.1, 2), b = whiteNoise(5000, 0.1, 3, 0.05);
        std::vector<double> y = a;
        y.insert(y.end(), b.begin(), b.end());
        std::vector<long> before(y.size(), 0);
        before[a.size()] = 700; // 7 s lost at 100 Hz
        const GappedRecord rec = gappedRecord(y, before);
        QCOMPARE(rec.rate.size(), y.size() + 700);
        const AllanCurve g = allanDeviationWithGaps(rec, 0.01, {1, 2, 4, 9}, Deviation::OADEV);
        QCOMPARE(g.m.size(), std::size_t(4));
        for (std::size_t i = 0; i < g.m.size(); ++i) {
            double s = 0.0;
            long n = 0;
            stretchSums(a, g.m[i], &s, &n);
            stretchSums(b, g.m[i], &s, &n);
            QCOMPARE(g.terms[i], n);
            QVERIFY(std::fabs(g.dev[i] / std::sqrt(s / (2.0 * n)) - 1.0) < 1e-9);
        }
    }

    // 1 % of the samples lost one by one: the curve of what is left agrees with the full record's within its
    // own confidence interval at every tau, long ones included (they keep nearly all terms). A cluster short
    // of a sample averages fewer of them, so its term is a little noisier: the bias is below 1/0.9 in the
    // variance of those terms alone, ~0.4 % in the deviation here.
    void scatteredLossCostsLittle() {
        const std::vector<double> y = whiteNoise(200000, 0.1, 4);
        noise::Random rng(5);
        std::vector<double> kept;
        std::vector<long> before;
        long pending = 0;
        for (double v : y) {
            if (rng.uniform() < 0.01) {
                ++pending;
                continue;
            }
            kept.push_back(v);
            before.push_back(pending);
            pending = 0;
        }
        const GappedRecord rec = gappedRecord(kept, before);
        QVERIFY(rec.missing() > 1500 && rec.missing() < 2500);
        const std::vector<long> m = octaveGrid(maxClusterSize(Deviation::OADEV, y.size()));
        const AllanCurve full = oadev(y, 0.01, m), gap = allanDeviationWithGaps(rec, 0.01, m);
        QCOMPARE(gap.m, full.m);
        for (std::size_t i = 0; i < full.dev.size(); ++i) {
            const double halfWidth = 0.5 * (full.ciHigh[i] - full.ciLow[i]);
            QVERIFY2(std::fabs(gap.dev[i] - full.dev[i]) < halfWidth,
                     qPrintable(QStringLiteral("m %1: %2 vs %3 (ci half-width %4)")
                                    .arg(full.m[i])
                                    .arg(gap.dev[i])
                                    .arg(full.dev[i])
                                    .arg(halfWidth)));
            QVERIFY(gap.terms[i] > 0.9 * full.terms[i] || full.m[i] < 10);
        }
    }

    // Gaussian noise, 1 M samples, 50 spikes of 20 to 40 sigma: exactly those are found, nothing else.
    void spikesFoundOnGaussianNoise() {
        std::vector<double> y = whiteNoise(1000000, 0.1, 6);
        noise::Random rng(7);
        std::vector<std::size_t> where;
        for (int k = 0; k < 50; ++k) {
            const std::size_t i = 1000 + static_cast<std::size_t>(rng.uniform() * 998000.0);
            if (!where.empty() && i <= where.back() + 200)
                continue;
            where.push_back(i);
        }
        std::sort(where.begin(), where.end());
        where.erase(std::unique(where.begin(), where.end()), where.end());
        for (std::size_t i : where)
            y[i] += (rng.uniform() < 0.5 ? -1.0 : 1.0) * (2.0 + 2.0 * rng.uniform());
        const SpikeReport r = findSpikes(y.data(), y.size());
        QCOMPARE(r.indices, where);
        QVERIFY(std::fabs(r.robust_sigma / 0.1 - 1.0) < 0.03);   // block medians are a little noisy
        QVERIFY(r.threshold_dps > 0.9 && r.threshold_dps < 1.1); // 3 q999 = 9.9 sigma decides
        QCOMPARE(findSpikes(whiteNoise(1000000, 0.1, 8).data(), 1000000).indices.size(), std::size_t(0));
    }

    // Heavy tails as a real part has them (a tenth of the samples six times wider): the bulk is not
    // "spikes", a spike is, and a slow bias wander moves nothing.
    void heavyTailsAndWanderAreNotSpikes() {
        noise::Random rng(9);
        const std::size_t n = 500000;
        std::vector<double> y(n);
        for (std::size_t i = 0; i < n; ++i)
            y[i] = 0.05 * std::sin(2.0 * M_PI * static_cast<double>(i) / 200000.0) +
                   (rng.uniform() < 0.1 ? 0.6 : 0.1) * rng.gaussian();
        y[12345] += 15.0;
        y[400000] -= 12.0;
        const SpikeReport r = findSpikes(y.data(), y.size());
        QCOMPARE(r.indices, (std::vector<std::size_t>{12345, 400000}));
        QVERIFY(r.largest_dps > 14.0);
    }

    // The spike test against outliers.h's rule written out with std::nth_element (the block medians, the
    // MAD and the 99.9 % quantile of every n / 1e6-th deviation, the threshold), on continuous noise and on
    // quantized noise full of ties (a 0.02 deg/s step, as a real part's output), with a last partial block
    // and spikes in it: the same sigma and threshold to the bit, the same indices.
    void spikeTestIsItsRuleExactly() {
        const std::size_t n = 2000050, block = 101;
        auto check = [&](const std::vector<double>& y) {
            const std::size_t blocks = n / block;
            std::vector<double> level(blocks);
            for (std::size_t b = 0; b < blocks; ++b) {
                std::vector<double> s(y.begin() + static_cast<long>(b * block),
                                      b + 1 == blocks ? y.end()
                                                      : y.begin() + static_cast<long>((b + 1) * block));
                std::nth_element(s.begin(), s.begin() + static_cast<long>(s.size() / 2), s.end());
                level[b] = s[s.size() / 2];
            }
            auto dev = [&](std::size_t i) {
                return std::fabs(y[i] - level[std::min(i / block, blocks - 1)]);
            };
            std::vector<double> d;
            for (std::size_t i = 0; i < n; i += n / 1000000)
                d.push_back(dev(i));
            std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
            const double sigma = 1.4826 * d[d.size() / 2];
            const auto q = d.begin() + static_cast<long>(0.999 * static_cast<double>(d.size() - 1));
            std::nth_element(d.begin(), q, d.end());
            const double threshold = std::max(8.0 * sigma, 3.0 * *q);
            std::vector<std::size_t> expected;
            for (std::size_t i = 0; i < n; ++i)
                if (dev(i) > threshold)
                    expected.push_back(i);
            const SpikeReport r = findSpikes(y.data(), y.size());
            QVERIFY(r.robust_sigma == sigma); // exactly (QCOMPARE on doubles would allow a few ulps)
            QVERIFY(r.threshold_dps == threshold);
            QCOMPARE(r.indices, expected);
            QVERIFY(expected.size() >= 3);
        };
        noise::Random rng(11);
        std::vector<double> y(n);
        for (double& v : y)
            v = 0.15 * rng.gaussian();
        for (std::size_t i : {std::size_t(5), std::size_t(777777), n - 3})
            y[i] += 3.0;
        check(y);
        for (double& v : y)
            v = 0.02 * std::round(v / 0.02);
        check(y);
        // Ordered runs, the quickselect's classic worst cases: a ramp and an organ pipe, spikes on top.
        for (double& v : y)
            v = 0.15 * rng.gaussian();
        std::sort(y.begin(), y.end());
        std::reverse(y.begin() + static_cast<long>(n / 2), y.end());
        for (std::size_t i : {std::size_t(5), std::size_t(777777), n - 3})
            y[i] += 3.0;
        check(y);
    }

    // End to end: a log with lost lines is measured, not refused; the kinds that need the phase say why.
    void cliMeasuresAcrossLostLines() {
        QTemporaryDir dir;
        const std::vector<double> y = whiteNoise(30000, 0.1, 10);
        QByteArray csv = "t_s,rate_dps\n";
        noise::Random rng(11);
        int lost = 0;
        std::size_t last = 0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            if (i > 0 && rng.uniform() < 0.01) {
                ++lost;
                continue;
            }
            csv += QByteArray::number(0.01 * static_cast<double>(i), 'f', 2) + ',' +
                   QByteArray::number(y[i], 'g', 10) + '\n';
            last = i;
        }
        lost -= static_cast<int>(y.size() - 1 - last); // lines lost at the very end are not gaps
        // and a stall of 0.2 s after the last sample: 19 samples lost at once
        csv += QByteArray::number(0.01 * static_cast<double>(last + 20), 'f', 2) + ",0.01\n";
        QFile f(dir.filePath(QStringLiteral("lossy.csv")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(csv);
        f.close();
        auto run = [&](const QStringList& extra) {
            QProcess p;
            p.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                    QStringList{QStringLiteral("allan"), f.fileName(), QStringLiteral("--json")} + extra);
            if (!p.waitForFinished(60000))
                qFatal("northseek-cli allan did not finish");
            return std::make_tuple(p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError());
        };
        const auto [rc, out, err] = run({});
        QCOMPARE(rc, 0);
        QCOMPARE(err.count('\n'), 1); // one line: the gaps
        QVERIFY(err.contains("gaps in the record"));
        const QJsonObject o = QJsonDocument::fromJson(out).object();
        QCOMPARE(o.value(QStringLiteral("gaps")).toObject().value(QStringLiteral("missing_samples")).toInt(),
                 lost + 19);
        QCOMPARE(o.value(QStringLiteral("tau0_s")).toDouble(), 0.01);
        const auto [rc2, out2, err2] = run({QStringLiteral("--deviation"), QStringLiteral("mdev")});
        QCOMPARE(rc2, 3);
        QVERIFY(err2.contains("needs the phase across the record's gaps"));
        QCOMPARE(err2.count('\n'), 2); // the gap note, then the refusal
    }
};

QTEST_APPLESS_MAIN(TestAllanGaps)
#include "tst_allan_gaps.moc"
