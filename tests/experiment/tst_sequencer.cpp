// The sequencer's state machine, driven by the model bench (GyroModel + TurntableModel on one simulated
// clock): phases and positions on every sample, dwell and settle counted in gyro samples, pause/fault/repeat,
// abort, failures with reasons, continuous rotation, warm-up, settle detection.
#include "core/experiment/experiment.h"
#include "core/experiment/model_bench.h"
#include "core/experiment/plan_analysis.h"
#include "core/experiment/sequencer.h"

#include <QRegularExpression>
#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <map>
#include <random>

using namespace northseek;
using namespace northseek::experiment;
using State = Sequencer::State;
using northseek::stream::Event;

namespace {

Plan positionsPlan(std::vector<double> angles, double dwell, double settle) {
    Plan p;
    p.name = "test";
    p.scheme = Scheme::Positions;
    p.positions_deg = std::move(angles);
    p.dwell_s = dwell;
    p.settle_s = settle;
    return p;
}

ModelBenchOptions benchOptions(double heading = 123.4) {
    ModelBenchOptions o;
    o.sensor = *sensorPreset("fog");
    o.heading_deg = heading;
    o.latitude_deg = 29.5;
    o.seed = 42;
    return o;
}

// Everything the sequencer emitted, for assertions.
struct Recorder {
    std::vector<Sample> samples;
    std::vector<Event> events;
    std::vector<State> states;
    size_t samplesAtFinish = 0; // what a recorder closing on finished() has seen
    explicit Recorder(Sequencer& seq) {
        QObject::connect(&seq, &Sequencer::finished,
                         [this](State, const QString&) { samplesAtFinish = samples.size(); });
        QObject::connect(&seq, &Sequencer::samplesReady, [this](const QVector<Sample>& b) {
            samples.insert(samples.end(), b.begin(), b.end());
        });
        QObject::connect(&seq, &Sequencer::eventRaised, [this](const Event& e) { events.push_back(e); });
        QObject::connect(&seq, &Sequencer::stateChanged, [this](State s, State) { states.push_back(s); });
    }
    std::map<int, long> dwellCount() const {
        std::map<int, long> n;
        for (const Sample& s : samples)
            if (s.phase == Phase::Dwell)
                ++n[s.position];
        return n;
    }
    long count(Phase ph, int position) const {
        long n = 0;
        for (const Sample& s : samples)
            n += (s.phase == ph && s.position == position);
        return n;
    }
    bool hasEvent(const QString& kind, const QString& text) const {
        for (const Event& e : events)
            if (stream::eventKindName(e.kind) == kind && e.message.contains(text))
                return true;
        return false;
    }
};

} // namespace

class TestSequencer : public QObject {
    Q_OBJECT
private slots:
    void fourPositionMarksEverySample() {
        Sequencer seq(positionsPlan({0, 90, 180, 270}, 3.0, 0.5));
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);

        // States in order: connecting, then per position moving -> settling -> dwelling, then computing,
        // done.
        std::vector<State> expected{State::Connecting};
        for (int i = 0; i < 4; ++i)
            expected.insert(expected.end(), {State::Moving, State::Settling, State::Dwelling});
        expected.insert(expected.end(), {State::Computing, State::Done});
        QCOMPARE(rec.states, expected);

        // Dwell and settle counted in gyro samples: 3 s and 0.5 s at 100 Hz.
        for (int k = 0; k < 4; ++k) {
            QCOMPARE(rec.count(Phase::Dwell, k), 300L);
            QCOMPARE(rec.count(Phase::Settle, k), 50L);
        }
        // Every dwell sample carries its position's table angle (encoder reading at the end of the move);
        // time is strictly increasing and nothing is dropped between batches.
        double lastT = -1;
        for (const Sample& s : rec.samples) {
            QVERIFY(s.t_s > lastT);
            if (lastT >= 0)
                QVERIFY(std::fabs(s.t_s - lastT - 0.01) < 1e-9);
            lastT = s.t_s;
            if (s.phase == Phase::Dwell)
                QVERIFY2(std::fabs(s.table_deg - 90.0 * s.position) < 1e-3,
                         qPrintable(QString::number(s.table_deg)));
            QVERIFY(s.phase != Phase::Unknown);
        }
        QVERIFY(rec.count(Phase::Move, 1) > 0); // 90 deg at 30 deg/s takes ~3 s
        QCOMPARE(seq.dataSamples().size(), size_t(1200));
        QCOMPARE(rec.samplesAtFinish, rec.samples.size()); // the last batch is out before finished()
        QVERIFY(rec.hasEvent("move", "move to 270.000 deg"));
        QVERIFY(rec.hasEvent("position", "position 4/4 at 270.000 deg done: 300 samples"));
        QCOMPARE(seq.remainingS(), 0.0);
    }

    // Dwell means follow A cos(psi + theta) + bias: the sequencer assigns samples to the right positions.
    void dwellMeansFollowTheEarthRate() {
        const double psi = 30.0;
        Sequencer seq(positionsPlan({0, 90, 180, 270}, 60.0, 1.0));
        ModelBench bench(benchOptions(psi));
        QCOMPARE(bench.run(seq), State::Done);
        std::map<int, double> sum;
        std::map<int, long> n;
        for (const Sample& s : seq.dataSamples()) {
            sum[s.position] += s.rate_dps;
            ++n[s.position];
        }
        const double A = 7.292115e-5 * 180.0 / M_PI * std::cos(29.5 * M_PI / 180.0);
        // Four-position differences cancel the bias: (w0 - w180) = 2 A cos psi, (w270 - w90) = 2 A sin psi.
        const double c = (sum[0] / n[0] - sum[2] / n[2]) / 2.0;
        const double s = (sum[3] / n[3] - sum[1] / n[1]) / 2.0;
        // FOG ARW 0.012 deg/sqrt(h) = 2e-4 deg/sqrt(s): mean of 60 s has sigma 2.6e-5 deg/s; allow 5 sigma.
        QVERIFY2(std::fabs(c - A * std::cos(psi * M_PI / 180.0)) < 1.5e-4, qPrintable(QString::number(c)));
        QVERIFY2(std::fabs(s - A * std::sin(psi * M_PI / 180.0)) < 1.5e-4, qPrintable(QString::number(s)));
    }

    void warmUpIsRecordedButNotData() {
        Plan p = positionsPlan({0, 180}, 1.0, 0.0);
        p.warmup_s = 2.0;
        Sequencer seq(p);
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);
        QCOMPARE(rec.states[1], State::WarmUp);
        QCOMPARE(rec.count(Phase::Unknown, -1), 200L);
        QCOMPARE(rec.count(Phase::Settle, 0), 0L);
        QCOMPARE(rec.count(Phase::Dwell, 1), 100L);
    }

    void forwardBackVisitsEveryStep() {
        Plan p = positionsPlan({0, 120, 240}, 0.5, 0.1);
        p.order = Order::ForwardBack;
        Sequencer seq(p);
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);
        const std::vector<double> angles{0, 120, 240, 240, 120, 0};
        const auto n = rec.dwellCount();
        QCOMPARE(n.size(), size_t(6));
        for (const Sample& s : seq.dataSamples())
            QVERIFY(std::fabs(s.table_deg - angles[static_cast<size_t>(s.position)]) < 1e-3);
    }

    // A gyro hang-up in the middle of a dwell: paused, the fault and the recovery are events, the position is
    // repeated in full after the reconnect, and the run goes on to done.
    void faultPausesAndRepeatsThePosition() {
        Sequencer seq(positionsPlan({0, 90, 180, 270}, 4.0, 0.5));
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        double lostAt = -1;
        int lostIn = -1;
        const State end = bench.run(seq, [&](double t) {
            if (lostAt < 0 && seq.state() == State::Dwelling && seq.currentPosition() == 2 &&
                seq.dataSamples().size() > 2 * 400 + 150) {
                lostAt = t;
                lostIn = seq.currentPosition();
                seq.deviceLost("gyro", "hang-up");
            }
            const bool silent = lostAt >= 0 && t < lostAt + 5.0;
            if (lostAt >= 0 && !silent && seq.state() == State::Paused)
                seq.deviceRestored("gyro");
            return !silent;
        });
        QCOMPARE(end, State::Done);
        QCOMPARE(lostIn, 2);
        QVERIFY(rec.hasEvent("fault", "gyro lost: hang-up"));
        QVERIFY(rec.hasEvent("recovery", "gyro reconnected"));
        QVERIFY(rec.hasEvent("info", "repeating position 3/4"));
        QVERIFY(std::find(rec.states.begin(), rec.states.end(), State::Paused) != rec.states.end());
        const auto n = rec.dwellCount();
        QCOMPARE(n.at(0), 400L);
        QCOMPARE(n.at(1), 400L);
        QVERIFY(n.at(2) > 400L + 100 && n.at(2) < 800L); // the partial dwell plus a full repeat
        QCOMPARE(n.at(3), 400L);
        // Samples are never marked with a position while the run is paused.
        for (const Sample& s : rec.samples)
            QVERIFY2(s.t_s <= lostAt || s.t_s > lostAt + 4.99 || s.phase != Phase::Dwell,
                     qPrintable(QStringLiteral("%1 %2").arg(s.t_s, 0, 'g', 17).arg(lostAt, 0, 'g', 17)));
    }

    // A hole in the stream that no driver reported (the sequencer sees t_s jump): the position is repeated,
    // so every dwell is one contiguous stretch.
    void silentGapRepeatsThePosition() {
        Sequencer seq(positionsPlan({0, 180}, 3.0, 0.2));
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        double gapAt = -1;
        QCOMPARE(bench.run(seq,
                           [&](double t) {
                               if (gapAt < 0 && seq.state() == State::Dwelling &&
                                   seq.currentPosition() == 1 && t > 0 &&
                                   seq.dataSamples().size() > 300 + 100)
                                   gapAt = t;
                               return !(gapAt >= 0 && t < gapAt + 2.0);
                           }),
                 State::Done);
        QVERIFY(gapAt > 0);
        QVERIFY(rec.hasEvent("fault", "gyro data gap of 2."));
        QVERIFY(rec.hasEvent("recovery", "repeating position 2/2"));
        const auto n = rec.dwellCount();
        QCOMPARE(n.at(0), 300L);
        QVERIFY(n.at(1) > 300 + 90 && n.at(1) < 300 + 200);
    }

    // A lossy link (1 % of the samples lost, fixed seed): every hole is an event and counted, no position is
    // repeated, and each dwell keeps its full length on the gyro clock with the samples that arrived.
    void lostSamplesAreGapsNotRepeats() {
        Sequencer seq(positionsPlan({0, 90, 180, 270}, 10.0, 0.5));
        Recorder rec(seq);
        ModelBenchOptions o = benchOptions();
        o.batchSamples = 1; // the tick decides per sample
        ModelBench bench(o);
        std::mt19937_64 rng(7);
        std::bernoulli_distribution lose(0.01);
        long dropped = 0;
        QCOMPARE(bench.run(seq,
                           [&](double) {
                               const bool drop = seq.state() == State::Dwelling && lose(rng);
                               dropped += drop;
                               return !drop;
                           }),
                 State::Done);
        QVERIFY(dropped > 20); // the draw really lost samples (40 s at 100 Hz, 1 %)
        const Sequencer::GapStats& g = seq.gapStats();
        QCOMPARE(g.repeats, 0);
        // Two losses in a row are one hole of 2 samples; a hole is counted once, its samples exactly.
        QCOMPARE(g.missedSamples, static_cast<qint64>(dropped));
        QVERIFY(g.gaps <= dropped && g.gaps >= dropped * 9 / 10);
        QVERIFY(std::fabs(g.missingS - 0.01 * static_cast<double>(dropped)) <
                1e-6 * static_cast<double>(dropped));
        // Said, not one fault per hole: one summary per position (each dwell is under 30 s), whose counts
        // add up to every hole.
        long said = 0, summaries = 0;
        for (const Event& e : rec.events) {
            QVERIFY(!e.message.startsWith("gyro data gap of"));
            const QRegularExpressionMatch m =
                QRegularExpression(QStringLiteral("^gyro: (\\d+) short data gap\\(s\\)")).match(e.message);
            if (e.kind == stream::EventKind::Fault && m.hasMatch()) {
                said += m.captured(1).toLong();
                ++summaries;
            }
        }
        QCOMPARE(said, static_cast<long>(g.gaps));
        QVERIFY(summaries >= 1 && summaries <= 8);
        QVERIFY(!rec.hasEvent("recovery", "repeating position"));
        // Each dwell spans its 10 s on the gyro clock; its sample count is the full 1000 less its losses.
        const auto n = rec.dwellCount();
        long total = 0;
        for (int k = 0; k < 4; ++k) {
            QVERIFY2(n.at(k) > 1000 - 40 && n.at(k) <= 1000, qPrintable(QString::number(n.at(k))));
            total += n.at(k);
            double t0 = 1e300, t1 = -1e300;
            for (const Sample& x : rec.samples)
                if (x.phase == Phase::Dwell && x.position == k) {
                    t0 = std::min(t0, x.t_s);
                    t1 = std::max(t1, x.t_s);
                }
            QVERIFY2(t1 - t0 > 9.97 && t1 - t0 < 10.02, qPrintable(QString::number(t1 - t0, 'g', 10)));
        }
        QCOMPARE(total, 4000L - dropped);
    }

    // A hole short against the dwell (0.25 s of a 3 s dwell, under the 10 % limit) is recorded; the dwell
    // goes on. With the limit lowered below it, the same hole repeats the position.
    void shortGapKeepsTheDwellLongGapRepeats() {
        for (const double fraction : {0.10, 0.05}) {
            Sequencer::Options so;
            so.gapRepeatFraction = fraction;
            Sequencer seq(positionsPlan({0, 180}, 3.0, 0.2), so);
            Recorder rec(seq);
            ModelBench bench(benchOptions());
            double gapAt = -1;
            QCOMPARE(bench.run(seq,
                               [&](double t) {
                                   if (gapAt < 0 && seq.state() == State::Dwelling &&
                                       seq.currentPosition() == 1 && seq.dataSamples().size() > 300 + 100)
                                       gapAt = t;
                                   return !(gapAt >= 0 && t < gapAt + 0.2); // one batch of 20 samples
                               }),
                     State::Done);
            QCOMPARE(seq.gapStats().gaps, qint64(1));
            QCOMPARE(seq.gapStats().missedSamples, qint64(20));
            const auto n = rec.dwellCount();
            // A short hole that is let be is said in the position's summary; one that repeats, on its own.
            if (fraction > 0.07)
                QVERIFY(rec.hasEvent("fault", "gyro: 1 short data gap(s)") &&
                        rec.hasEvent("fault", "(the longest interval 0.210 s)"));
            else
                QVERIFY(rec.hasEvent("fault", "gyro data gap of 0.210 s"));
            if (fraction > 0.07) {
                QCOMPARE(seq.gapStats().repeats, 0);
                QCOMPARE(n.at(1), 300L - 20);
            } else {
                QCOMPARE(seq.gapStats().repeats, 1);
                QVERIFY(rec.hasEvent("recovery", "repeating position 2/2 (repeat 1 of at most 3)"));
                QVERIFY(n.at(1) > 300 + 80);
            }
        }
    }

    // A link that keeps losing long stretches: the position is repeated at most maxGapRepeats times, then
    // the run fails and says why (instead of repeating for ever).
    void endlessGapsFailAfterTheRepeats() {
        Sequencer seq(positionsPlan({0, 180}, 3.0, 0.2));
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        double dwellStart = -1;
        const State end = bench.run(seq, [&](double t) {
            if (seq.state() != State::Dwelling) {
                dwellStart = -1;
                return true;
            }
            if (dwellStart < 0)
                dwellStart = t;
            return !(t > dwellStart + 0.5 && t < dwellStart + 1.5); // 1 s of every dwell lost
        });
        QCOMPARE(end, State::Failed);
        QCOMPARE(seq.gapStats().repeats, 3);
        QVERIFY2(seq.finishMessage().startsWith("gyro data gaps: position 1/2 lost 1.0"),
                 qPrintable(seq.finishMessage()));
        QVERIFY(seq.finishMessage().contains("after 3 repeat(s)"));
        QVERIFY(rec.hasEvent("error", "gyro data gaps"));
        QVERIFY(bench.timeS() < 60.0);
    }

    void operatorPauseAndResume() {
        Sequencer seq(positionsPlan({0, 180}, 2.0, 0.0));
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        bool paused = false, resumed = false, pausedState = false;
        const State end = bench.run(seq, [&](double t) -> bool {
            if (!paused && seq.state() == State::Dwelling && seq.dataSamples().size() >= 50) {
                seq.pause();
                paused = true;
                pausedState = seq.state() == State::Paused;
            } else if (paused && !resumed && t > 10.0) {
                seq.resume();
                resumed = true;
            }
            return true;
        });
        QCOMPARE(end, State::Done);
        QVERIFY(pausedState);
        QVERIFY(rec.hasEvent("info", "paused by the operator"));
        const auto n = rec.dwellCount();
        QVERIFY(n.at(0) >= 250 && n.at(0) <= 260);
        QCOMPARE(n.at(1), 200L);
        // Paused samples are recorded without phase or position.
        QVERIFY(rec.count(Phase::Unknown, -1) > 500);
    }

    void abortStopsAtOnce() {
        Sequencer seq(positionsPlan({0, 90, 180, 270}, 5.0, 0.0));
        Recorder rec(seq);
        QSignalSpy finished(&seq, &Sequencer::finished);
        ModelBench bench(benchOptions());
        const State end = bench.run(seq, [&](double t) {
            if (t > 6.0)
                seq.abort("SIGINT");
            return true;
        });
        QCOMPARE(end, State::Aborted);
        QCOMPARE(finished.size(), 1);
        QCOMPARE(finished[0][1].toString(), QStringLiteral("SIGINT"));
        QVERIFY(bench.timeS() < 6.5);
        QVERIFY(rec.samples.back().t_s < 6.5);
    }

    void moveErrorFailsWithTheReason() {
        Sequencer seq(positionsPlan({0, 90}, 1.0, 0.0));
        QSignalSpy finished(&seq, &Sequencer::finished);
        seq.start();
        seq.devicesConnected();
        QCOMPARE(seq.state(), State::Moving);
        seq.moveFailed("turntable did not reach 0.000 deg within 20.0 s (at 87.200 deg)");
        QCOMPARE(seq.state(), State::Failed);
        QCOMPARE(finished.size(), 1);
        QVERIFY(finished[0][1].toString().contains("did not reach 0.000 deg"));
    }

    void noReconnectFailsAfterTheTimeout() {
        Sequencer::Options o;
        o.reconnectTimeoutS = 0.2;
        Sequencer seq(positionsPlan({0, 90}, 1.0, 0.0), o);
        QSignalSpy finished(&seq, &Sequencer::finished);
        seq.start();
        seq.devicesConnected();
        seq.moveFinished(0.0);
        QCOMPARE(seq.state(), State::Dwelling);
        seq.deviceLost("gyro", "read error");
        QCOMPARE(seq.state(), State::Paused);
        QTRY_COMPARE_WITH_TIMEOUT(seq.state(), State::Failed, 3000);
        QCOMPARE(finished[0][1].toString(),
                 QStringLiteral("gyro did not come back within 0.2 s (read error)"));
    }

    void connectTimeoutFails() {
        Sequencer::Options o;
        o.connectTimeoutS = 0.1;
        Sequencer seq(positionsPlan({0, 90}, 1.0, 0.0), o);
        seq.start();
        QCOMPARE(seq.state(), State::Connecting);
        QTRY_COMPARE_WITH_TIMEOUT(seq.state(), State::Failed, 3000);
        QVERIFY(seq.finishMessage().contains("did not connect within 0.1 s"));
    }

    void continuousRotationAngleModel() {
        Plan p;
        p.scheme = Scheme::Continuous;
        p.positions_deg = {0};
        p.rate_dps = 20.0;
        p.revolutions = 2;
        p.settle_s = 2.0; // spin-up at 60 deg/s^2 takes 1/3 s
        Sequencer seq(p);
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);
        QCOMPARE(seq.dataSamples().size(), size_t(3600)); // 720 deg at 20 deg/s = 36 s at 100 Hz
        // The recorded angle is measured (issue #16): fitted through the encoder's readings (every 0.1 s) of
        // the 2 s either side, so it advances at the table's rate, sample by sample, to within an encoder
        // count (360 / 1536000 deg: the fit's window gains and loses a quantized reading from one sample to
        // the next), and two where the window's far end leaves the spin-up ramp (a quadratic follows a
        // ramp's kink only so far).
        const auto& d = seq.dataSamples();
        QCOMPARE(seq.tableAngleSource(), QStringLiteral("measured"));
        QVERIFY(seq.angleStats().readings > 300);
        for (size_t i = 1; i < d.size(); ++i) {
            double step = d[i].table_deg - d[i - 1].table_deg;
            if (step < -180)
                step += 360;
            QVERIFY2(std::fabs(step - 0.2) < 4.0 * 360.0 / 1536000.0,
                     qPrintable(QString::number(step, 'g', 12)));
        }
        QVERIFY(rec.hasEvent("move", "rotate at 20 deg/s"));
        QVERIFY(rec.hasEvent("move", "stop rotation"));
    }

    void settleDetectionEndsEarly() {
        Plan p = positionsPlan({0, 180}, 1.0, 30.0);
        p.settle_detect = true;
        Sequencer seq(p);
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);
        const long settle = rec.count(Phase::Settle, 1);
        QVERIFY2(settle >= 100 && settle < 3000, qPrintable(QString::number(settle)));
    }

    // The live estimate after every position (from the second on) and at the end; stop-at-target ends the run
    // as soon as the live sigma reaches the plan's target, with the time-to-target extrapolation reaching 0.
    void liveEstimateAndStopAtTarget() {
        std::vector<double> angles;
        for (int i = 0; i < 36; ++i)
            angles.push_back(10.0 * i);
        Plan p = positionsPlan(angles, 20.0, 1.0);
        p.target_sigma_deg = 3.0;
        Sequencer::Options o;
        o.estimator = [p](const std::vector<Sample>& d, bool) { return estimateForPlan(p, d, 29.5); };
        Sequencer seq(p, o);
        Recorder rec(seq);
        std::vector<HeadingEstimate> live;
        connect(&seq, &Sequencer::estimateUpdated, this,
                [&live](const HeadingEstimate& e) { live.push_back(e); });
        ModelBenchOptions bo = benchOptions(200.0);
        bo.sensor = *sensorPreset("adis16495"); // ARW limit: sigma = 3 deg after ~124 s (6-10 positions)
        ModelBench bench(bo);
        QCOMPARE(bench.run(seq), State::Done);
        QVERIFY(rec.hasEvent("info", "reached the target 3 deg: stopping early"));
        const int done = static_cast<int>(rec.dwellCount().size());
        QVERIFY2(done > 3 && done < 36, qPrintable(QString::number(done)));
        QCOMPARE(static_cast<int>(live.size()), done - 1 + 1); // positions 2..done, then the final one
        QVERIFY(live.back().valid);
        QVERIFY(live.back().sigma_deg <= 3.0);
        QVERIFY(live[live.size() - 3].sigma_deg > 3.0);
        QVERIFY(std::fabs(std::remainder(live.back().heading_deg - 200.0, 360.0)) <
                4.0 * live.back().sigma_deg);
        QCOMPARE(seq.timeToTargetS(), 0.0);
    }

    void staticPlanRecordsDuration() {
        Plan p;
        p.scheme = Scheme::Static;
        p.duration_s = 5.0;
        Sequencer seq(p);
        Recorder rec(seq);
        ModelBench bench(benchOptions());
        QCOMPARE(bench.run(seq), State::Done);
        QCOMPARE(rec.count(Phase::Dwell, 0), 500L);
        QCOMPARE(rec.count(Phase::Move, 0), 0L);
    }
};

QTEST_GUILESS_MAIN(TestSequencer)
#include "tst_sequencer.moc"
