// DwellTracker, the one dwell rule: the spans it reports for known plans, fed whole or in odd batches as a
// live stream would, and positionMeans / dwellMask built on it.
#include "core/math/northfinding/dwell_tracker.h"
#include "core/math/northfinding/estimators.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace northseek;
using namespace northseek::northfinding;
using namespace nstest;

namespace {

// The spans of a stream fed in consecutive batches of `batch` samples (0: all at once), and the mask.
struct Fed {
    std::vector<DwellSpan> spans;
    std::vector<char> mask;
};
Fed feed(const std::vector<Sample>& samples, DwellRule rule, const DwellOptions& o, std::size_t batch) {
    Fed out;
    DwellTracker tracker(rule, o);
    const std::size_t step = batch == 0 ? samples.size() : batch;
    for (std::size_t b = 0; b < samples.size(); b += step) {
        const std::size_t end = std::min(samples.size(), b + step);
        for (std::size_t i = b; i < end; ++i) {
            if (auto span = tracker.push(samples[i]))
                out.spans.push_back(*span);
            out.mask.push_back(tracker.isDwellSample() ? 1 : 0);
        }
    }
    if (auto span = tracker.finish())
        out.spans.push_back(*span);
    return out;
}

bool sameSpan(const DwellSpan& a, const DwellSpan& b) {
    return a.first == b.first && a.last == b.last && a.samples == b.samples && a.t_first_s == b.t_first_s &&
           a.t_last_s == b.t_last_s && a.table_deg == b.table_deg && a.position == b.position;
}

// Bit for bit, NaN equal to NaN (mean_temp_c is NaN without a temperature).
bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameMean(const PositionMean& a, const PositionMean& b) {
    return sameBits(a.table_deg, b.table_deg) && sameBits(a.mean_rate_dps, b.mean_rate_dps) &&
           sameBits(a.sem_dps, b.sem_dps) && a.samples == b.samples && sameBits(a.t_mid_s, b.t_mid_s) &&
           sameBits(a.duration_s, b.duration_s) && sameBits(a.mean_temp_c, b.mean_temp_c) &&
           a.position == b.position;
}

// A noisy step plan at 8 Hz (sample times exact in binary), with temperature, so every PositionMean field
// carries a real number.
std::vector<Sample> noisyPlan(const std::vector<double>& angles, double settleS, double dwellS, bool phases) {
    noise::Random rng(17);
    auto rate = [&](double t, double th) {
        return 1e-3 * std::cos(units::degToRad(th)) + 1e-6 * t + 1e-4 * rng.gaussian();
    };
    auto s = stepPlanSamples(angles, settleS, dwellS, 8.0, rate, phases);
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i].temp_c = 20.0 + 1e-3 * static_cast<double>(i);
    return s;
}

} // namespace

class TestDwellTracker : public QObject {
    Q_OBJECT
private slots:
    void ruleFollowsThePhaseColumn() {
        auto s = noisyPlan({0.0, 90.0}, 1.0, 2.0, false);
        QCOMPARE(dwellRuleFor(s), DwellRule::ConstantAngle);
        s[5].phase = Phase::Move; // one marked sample is enough: the stream has a phase column
        QCOMPARE(dwellRuleFor(s), DwellRule::PhaseMarked);
        QCOMPARE(dwellRuleFor({}), DwellRule::ConstantAngle);
    }
    void phaseMarkedSpansAreTheDwellPhases() {
        // 1 s settle + 3 s dwell at 8 Hz: position k dwells on samples [32k + 8, 32k + 31].
        const auto s = noisyPlan({0.0, 90.0, 180.0, 270.0}, 1.0, 3.0, true);
        const Fed f = feed(s, DwellRule::PhaseMarked, {}, 0);
        QCOMPARE(f.spans.size(), std::size_t(4));
        for (std::size_t k = 0; k < 4; ++k) {
            const DwellSpan& d = f.spans[k];
            QCOMPARE(d.first, 32 * k + 8);
            QCOMPARE(d.last, 32 * k + 31);
            QCOMPARE(d.samples, 24L);
            QCOMPARE(d.t_first_s, static_cast<double>(32 * k + 8) / 8.0);
            QCOMPARE(d.t_last_s, static_cast<double>(32 * k + 31) / 8.0);
            QCOMPARE(d.table_deg, 90.0 * static_cast<double>(k));
            QCOMPARE(d.position, static_cast<int>(k));
        }
    }
    void constantAngleSkipsTheSettleTime() {
        // No phases, 4 s per angle at 8 Hz, settle_s 0.5: the run starts at 32k, dwell from 0.5 s after it.
        const auto s = noisyPlan({10.0, 20.0, 30.0}, 0.0, 4.0, false);
        DwellOptions o;
        o.settle_s = 0.5;
        const Fed f = feed(s, DwellRule::ConstantAngle, o, 0);
        QCOMPARE(f.spans.size(), std::size_t(3));
        for (std::size_t k = 0; k < 3; ++k) {
            QCOMPARE(f.spans[k].first, 32 * k + 4);
            QCOMPARE(f.spans[k].last, 32 * k + 31);
        }
        // Without settling, the first sample of a run is still not a dwell sample (the table may be
        // arriving).
        const Fed g = feed(s, DwellRule::ConstantAngle, {}, 0);
        QCOMPARE(g.spans.size(), std::size_t(3));
        QCOMPARE(g.spans[1].first, std::size_t(33));
    }
    void closingSampleIsReportedWhenItArrives() {
        const auto s = noisyPlan({0.0, 90.0}, 1.0, 3.0, true);
        DwellTracker t;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const auto closed = t.push(s[i]);
            QCOMPARE(t.fed(), i + 1);
            QCOMPARE(t.inDwell(), s[i].phase == Phase::Dwell);
            // The first settle sample of position 1 (index 32) closes the dwell of position 0.
            QCOMPARE(closed.has_value(), i == 32);
        }
        const auto last = t.finish();
        QVERIFY(last);
        QCOMPARE(last->last, s.size() - 1);
        QVERIFY(!t.finish()); // nothing left open
        QVERIFY(!t.inDwell());
    }
    void interruptedDwellIsTwoSpans() {
        for (DwellRule rule : {DwellRule::PhaseMarked, DwellRule::ConstantAngle}) {
            auto s = noisyPlan({45.0}, 1.0, 7.0, rule == DwellRule::PhaseMarked);
            const std::size_t cut = 40;
            if (rule == DwellRule::PhaseMarked)
                s[cut].phase = Phase::Move;
            else
                s[cut].rate_dps = std::nan(""); // a non-finite sample ends a dwell under either rule
            const Fed f = feed(s, rule, {}, 0);
            QCOMPARE(f.spans.size(), std::size_t(2));
            QCOMPARE(f.spans[0].last, cut - 1);
            QCOMPARE(f.mask[cut], char(0));
            // Phase marks resume the dwell at once; a constant-angle run restarts, its first sample not a
            // dwell.
            QCOMPARE(f.spans[1].first, rule == DwellRule::PhaseMarked ? cut + 1 : cut + 2);
            QCOMPARE(f.spans[0].table_deg, f.spans[1].table_deg);
            QCOMPARE(f.spans[0].samples, static_cast<long>(f.spans[0].last - f.spans[0].first + 1));
        }
    }
    void repeatedAngleAndNewPositionIndexAreNewSpans() {
        // 0, 90, 0: the repeat is a third dwell. Then the same angle under a new position index splits too.
        auto s = noisyPlan({0.0, 90.0, 0.0}, 1.0, 3.0, true);
        QCOMPARE(feed(s, DwellRule::PhaseMarked, {}, 0).spans.size(), std::size_t(3));
        for (std::size_t i = 20; i < 32; ++i)
            s[i].position = 7;
        const Fed f = feed(s, DwellRule::PhaseMarked, {}, 0);
        QCOMPARE(f.spans.size(), std::size_t(4));
        QCOMPARE(f.spans[0].last, std::size_t(19));
        QCOMPARE(f.spans[1].first, std::size_t(20));
        QCOMPARE(f.spans[1].position, 7);
    }
    void oddBatchesGiveTheSameSpansAsPositionMeans() {
        // Both rules, with the irregularities of real logs: NaN rates and angles, a stray Move, a position
        // change inside a dwell, missing temperatures, single-sample dwells.
        for (bool phases : {true, false}) {
            auto s = noisyPlan({0.0, 45.0, 90.0, 90.0, 45.0, 0.0, 180.0}, 1.0, 5.0, phases);
            for (std::size_t i = 3; i < s.size(); i += 61)
                s[i].rate_dps = std::nan("");
            for (std::size_t i = 11; i < s.size(); i += 97)
                s[i].table_deg = std::nan("");
            for (std::size_t i = 5; i < s.size(); i += 29)
                s[i].temp_c = std::nan("");
            s[100].position = 42;
            s[150].phase = phases ? Phase::Move : Phase::Unknown;
            s[152].table_deg = s[151].table_deg + 10.0; // a one-sample excursion
            DwellOptions o;
            o.settle_s = phases ? 0.0 : 0.25;
            const DwellRule rule = dwellRuleFor(s);
            const auto means = positionMeans(s, o);
            const auto mask = dwellMask(s, o);
            QVERIFY(means.size() > 7);
            const Fed whole = feed(s, rule, o, 0);
            for (std::size_t batch :
                 {std::size_t(1), std::size_t(3), std::size_t(7), std::size_t(13), std::size_t(97)}) {
                const Fed f = feed(s, rule, o, batch);
                QCOMPARE(f.mask, mask);
                QCOMPARE(f.spans.size(), whole.spans.size());
                for (std::size_t k = 0; k < f.spans.size(); ++k)
                    QVERIFY(sameSpan(f.spans[k], whole.spans[k]));
            }
            std::vector<PositionMean> fromSpans;
            for (const DwellSpan& d : whole.spans) {
                QCOMPARE(d.samples, static_cast<long>(d.last - d.first + 1));
                for (std::size_t i = d.first; i <= d.last; ++i)
                    QCOMPARE(mask[i], char(1));
                if (d.samples >= 2)
                    fromSpans.push_back(dwellMean(s, d));
            }
            QVERIFY(whole.spans.size() > fromSpans.size()); // the single-sample dwells are spans, not means
            QCOMPARE(fromSpans.size(), means.size());
            for (std::size_t k = 0; k < means.size(); ++k)
                QVERIFY2(sameMean(fromSpans[k], means[k]), qPrintable(QStringLiteral("dwell %1").arg(k)));
        }
    }
};

QTEST_GUILESS_MAIN(TestDwellTracker)
#include "tst_dwell_tracker.moc"
