// The clock model (host time -> gyro time) against links with known latency, drift and jitter, and the angle
// interpolation against the simulated turntable's truth (issue #16).
#include "core/math/clock/angle_track.h"
#include "core/math/clock/clock_model.h"
#include "core/math/noise/random.h"
#include "core/math/noise/turntable_model.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace northseek;
using northseek::clock::AngleTrack;
using northseek::clock::ClockModel;

namespace {

// A gyro at rateHz whose clock runs `ratio` gyro seconds per host second, started at host time h0; each
// sample's bytes arrive latencyS + U(0, jitterS) later; `perRead` samples arrive together (one read, the
// host time of the newest).
struct Link {
    double ratio = 1.0, h0 = 100.0, latencyS = 0.003, jitterS = 0.015, rateHz = 100.0;
    int perRead = 1;
    // The host time at which the device's clock reads t.
    double hostOf(double t) const { return h0 + t / ratio; }
};

void feed(ClockModel& m, const Link& l, double fromT, double toT, noise::Random& rng) {
    const double dt = 1.0 / l.rateHz;
    std::vector<double> batch;
    for (double t = fromT; t < toT; t += dt) {
        batch.push_back(t);
        if (static_cast<int>(batch.size()) < l.perRead)
            continue;
        const double h = l.hostOf(batch.back()) + l.latencyS + l.jitterS * rng.uniform();
        for (double s : batch)
            m.addArrival(h, s);
        batch.clear();
    }
}

} // namespace

class TstClock : public QObject {
    Q_OBJECT
private slots:
    // Drift of 40 ppm and 15 ms of jitter over 3 ms of latency: the envelope finds the rate to a few ppm (a
    // few microseconds over the offset's +-2 s) and the
    // minimum-delay line to under a millisecond (from the 2 s after each query), where a least-squares line
    // of the same arrivals sits half the jitter (7.5 ms) lower.
    void envelopeRecoversDriftAndRejectsJitter() {
        Link l;
        l.ratio = 1.0 + 40e-6;
        ClockModel m;
        noise::Random rng(7);
        feed(m, l, 0.0, 60.0, rng);
        QVERIFY(m.ready());
        QVERIFY2(std::fabs(m.rate() - l.ratio) < 5e-6,
                 qPrintable(QString::number(m.rate() - l.ratio, 'g', 4)));
        double worst = 0.0, lsq = 0.0;
        int n = 0;
        for (double t = 45.0; t < 59.0; t += 0.37) {
            // Truth: the gyro time of a sample arriving with the smallest possible delay (the latency).
            const double h = l.hostOf(t) + l.latencyS;
            worst = std::max(worst, std::fabs(m.gyroTimeAt(h) - t));
            lsq += l.jitterS / 2.0; // what a mean fit would be off by, for comparison
            ++n;
        }
        QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst * 1e3) + " ms"));
        QVERIFY(worst < 0.15 * lsq / n);
    }

    // Latency reported: arrivals uniform in [0, J] above the envelope have a median delay of J/2 and a 95th
    // percentile of 0.95 J.
    void latencyIsTheDelayBehindTheEnvelope() {
        Link l;
        l.jitterS = 0.012;
        ClockModel m;
        noise::Random rng(11);
        feed(m, l, 0.0, 30.0, rng);
        QVERIFY(m.ready());
        QVERIFY2(std::fabs(m.latencyS() - 0.006) < 0.0006, qPrintable(QString::number(m.latencyS())));
        QVERIFY2(std::fabs(m.latency95S() - 0.0114) < 0.0008, qPrintable(QString::number(m.latency95S())));
    }

    // The simulated bench at --accel 200: 200 gyro seconds per host second, 20 samples per read.
    void acceleratedClock() {
        Link l;
        l.ratio = 200.0;
        l.latencyS = 50e-6;
        l.jitterS = 300e-6;
        l.perRead = 20;
        ClockModel m;
        noise::Random rng(3);
        feed(m, l, 0.0, 2000.0, rng);
        QVERIFY(m.ready());
        QVERIFY(std::fabs(m.rate() / 200.0 - 1.0) < 1e-4);
        const double t = 1900.0;
        const double err = m.gyroTimeAt(l.hostOf(t) + l.latencyS) - t;
        // 20 samples per read: the newest of each read bounds the envelope; 5 ms of gyro time is 25 us.
        QVERIFY2(std::fabs(err) < 0.02, qPrintable(QString::number(err)));
    }

    // A clock that steps forward (a source re-anchored its time base) restarts the fit instead of bending it.
    void clockStepRestartsTheFit() {
        Link l;
        ClockModel m;
        noise::Random rng(5);
        feed(m, l, 0.0, 20.0, rng);
        QCOMPARE(m.steps(), std::size_t(0));
        Link stepped = l;
        stepped.h0 = l.h0 - 5.0; // the same host times now read 5 s later on the gyro
        feed(m, stepped, 25.0, 45.0, rng);
        QCOMPARE(m.steps(), std::size_t(1));
        const double t = 40.0;
        QVERIFY(std::fabs(m.gyroTimeAt(stepped.hostOf(t) + l.latencyS) - t) < 1e-3);
    }

    void badInputIsIgnored() {
        ClockModel m;
        QVERIFY(!m.ready());
        QVERIFY(std::isnan(m.gyroTimeAt(1.0)));
        m.addArrival(std::nan(""), 1.0);
        m.addArrival(1.0, INFINITY);
        QCOMPARE(m.arrivals(), std::size_t(0));
        for (int i = 0; i < 30; ++i)
            m.addArrival(10.0 + i, 5.0 + i);
        m.addArrival(5.0, 100.0); // host time going back: ignored
        QCOMPARE(m.arrivals(), std::size_t(30));
        QVERIFY(std::fabs(m.gyroTimeAt(40.0) - 35.0) < 1e-9);
    }

    // The reading is placed half the smallest recent round trip after its query: a reply that waited longer
    // on its way back (an adapter's latency timer) does not move it.
    void readingAtHalfTheSmallestRoundTrip() {
        clock::ReplyTimer r(3);
        QCOMPARE(r.readingHostS(10.0, 10.004), 10.002);
        QCOMPARE(r.readingHostS(11.0, 11.016), 11.002); // 16 ms on the way back: still 2 ms after the query
        QCOMPARE(r.readingHostS(12.0, 12.002), 12.001);
        QCOMPARE(r.minRoundTripS(), 0.002);
        r.readingHostS(13.0, 13.010);
        r.readingHostS(14.0, 14.010);
        r.readingHostS(15.0, 15.010); // the 2 ms round trip has left the window
        QCOMPARE(r.minRoundTripS(), 0.010);
        QVERIFY(std::isnan(r.readingHostS(10.0, 9.0)));
        QVERIFY(std::isnan(r.readingHostS(std::nan(""), 9.0)));
        clock::ReplyTimer m(3, clock::ReplyTimer::Split::Midpoint); // a symmetric link: Cristian's midpoint
        QCOMPARE(m.readingHostS(10.0, 10.004), 10.002);
        QCOMPARE(m.readingHostS(11.0, 11.016), 11.008);
    }

    // Wrapped readings of a rotary stage (0..360) come out continuous; linear motion interpolates exactly;
    // no interpolation across a hole or outside the readings.
    void trackUnwrapsAndInterpolates() {
        AngleTrack a(1.0);
        for (int i = 0; i <= 40; ++i) {
            const double t = 0.1 * i, deg = 30.0 * t + 300.0; // passes 360 at t = 2 s
            QVERIFY(a.add(t, std::fmod(deg, 360.0)));
        }
        QVERIFY(std::fabs(*a.angleAt(2.55) - (300.0 + 30.0 * 2.55)) < 1e-9);
        QVERIFY(std::fabs(*a.angleAt(4.0) - 420.0) < 1e-9);
        // A later reply placed at or before the last reading replaces it (that one was placed too late).
        QVERIFY(a.add(4.0, 60.0));
        QVERIFY(a.add(3.95, 58.5));
        QCOMPARE(a.lastTimeS(), 3.95);
        QVERIFY(a.add(4.0, 60.0));
        QVERIFY(!a.angleAt(-0.1));
        QVERIFY(!a.angleAt(4.01));
        QVERIFY(std::fabs(*a.extrapolate(4.2, 0.5) - 426.0) < 1e-9);
        QVERIFY(!a.extrapolate(5.0, 0.5));
        QVERIFY(std::fabs(*a.extrapolate(3.93, 0.5) - (300.0 + 30.0 * 3.93)) <
                1e-9); // from the reading before
        QVERIFY(!a.extrapolate(-1.0, 0.5));
        QVERIFY(std::fabs(a.lastRateDps() - 30.0) < 1e-9);
        QVERIFY(a.add(6.0, 100.0)); // after a 2 s hole
        QVERIFY(!a.angleAt(5.0));
        a.dropBefore(3.0);
        // A reading placed 20 ms early would make the last segment say 7.5 deg/s; the rate over the last
        // second does not, and so the next reading, 3 s on, is not unwrapped a turn short.
        AngleTrack b(5.0);
        for (int i = 0; i <= 20; ++i)
            b.add(0.1 * i, 30.0 * 0.1 * i);
        b.add(2.02 + 0.06, 30.0 * 2.1); // a reading taken at 2.1 s placed at 2.08 s
        QVERIFY(std::fabs(b.lastRateDps() - 30.0) < 1.0);
        b.add(5.1, std::fmod(30.0 * 5.1, 360.0)); // 153 deg: 90 deg on
        QVERIFY(std::fabs(*b.angleAt(5.1) - 153.0) < 1e-9);
        QVERIFY(!a.angleAt(2.0));
        QVERIFY(a.angleAt(3.05));
    }

    // Against the simulated table's truth: spin-up at 60 deg/s^2 to 30 deg/s, 0.1 % fast and a 0.5 %
    // once-per-revolution ripple, polled at 20 Hz over a link whose reading is taken 1..7.5 ms after the
    // query and replied 1..7.5 ms later (the emulators' model). The interpolated angle stays within the
    // midpoint's time error times the rate (<= 3.25 ms x 30 deg/s) plus the ramp's curvature (a tau^2 / 8)
    // and one encoder count; the angle modelled from the command is off by degrees after a minute.
    void interpolationAgainstTheTableTruth() {
        noise::TurntableParams p;
        p.max_velocity_dps = 40.0;
        p.max_accel_dps2 = 60.0;
        p.speed_scale_error = 1e-3;
        p.speed_ripple_fraction = 5e-3;
        noise::TurntableModel table(p);
        noise::Random rng(21);
        AngleTrack track;
        clock::ReplyTimer timer;
        QVERIFY(table.moveVelocity(30.0));
        const double poll = 0.05;
        std::vector<double> gyroT, truth;
        double nextQuery = 0.0, pendingRead = -1.0, pendingReply = -1.0, sent = 0.0, reading = 0.0;
        const double tEnd = 60.0;
        for (int k = 0; k * 1e-3 < tEnd; ++k) {
            table.advance(1e-3);
            const double t = table.time_s();
            if (pendingRead < 0.0 && pendingReply < 0.0 && t >= nextQuery) {
                sent = t;
                pendingRead = t + 0.0005 + 0.001 * rng.uniform();
                nextQuery = t + poll;
            }
            if (pendingRead >= 0.0 && t >= pendingRead) {
                reading = table.position_deg();
                pendingReply = t + 0.0015 + 0.012 * rng.uniform();
                pendingRead = -1.0;
            }
            if (pendingReply >= 0.0 && t >= pendingReply) {
                track.add(timer.readingHostS(sent, t), reading); // host clock == gyro clock here
                pendingReply = -1.0;
            }
            if (k % 10 == 0) { // 100 Hz gyro
                gyroT.push_back(t);
                truth.push_back(table.true_position_deg());
            }
        }
        double worstRamp = 0.0, worstPlateau = 0.0, sum = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < gyroT.size(); ++i) {
            const auto a = track.angleAt(gyroT[i]);
            if (!a)
                continue;
            const double e = *a - truth[i];
            (gyroT[i] < 1.0 ? worstRamp : worstPlateau) =
                std::max(gyroT[i] < 1.0 ? worstRamp : worstPlateau, std::fabs(e));
            if (gyroT[i] >= 1.0) {
                sum += e;
                ++n;
            }
        }
        const double count = p.encoder_resolution_deg;
        // The model steps at 1 ms, so each delay is rounded up to the next millisecond: the reading is 1..2
        // ms after the query, the smallest round trip 3 ms, the placement 1.5 ms after it.
        const double timing = 1.0e-3 * 30.0 * (1.0 + 1e-3 + 5e-3);
        QVERIFY2(worstPlateau < timing + count + 1e-3, qPrintable(QString::number(worstPlateau)));
        QVERIFY2(worstRamp < timing + 60.0 * 0.06 * 0.06 / 8.0 + count + 1e-3,
                 qPrintable(QString::number(worstRamp)));
        QVERIFY2(std::fabs(sum / n) < 0.01,
                 qPrintable(QString::number(sum / n))); // symmetric halves: no bias
        // The model the sequencer used before: angle = rate x time from the command. The spin-up lag alone is
        // v^2 / (2 a) = 7.5 deg, and 0.1 % of 1800 deg adds 1.8 deg.
        const double modelled = 30.0 * gyroT.back();
        QVERIFY(std::fabs(modelled - truth.back()) > 5.0);
    }

    // Readings through a loaded host at --accel 200 (issue #16), against the simulated table's truth
    // (30 deg/s, 0.1 % fast, 0.5 % once-per-revolution ripple, wrapped 0..360 as a rotary stage says them).
    // One query in flight, the next at most 50 ms after the last: the reading is taken as the query
    // arrives, and placed at the round trip's midpoint with half the round trip as its uncertainty. 88 % of
    // the round trips take 0.3 ms; 12 % are held up 0.05..1 s of gyro time (a host stall x 200) on their way
    // back, so those readings sit up to 15 deg behind their placement. Interpolating between the readings
    // either side passes that on; the robust local fit through every reading of +-2 s, weighted by their
    // round trips, stays within a tenth of a degree of the truth.
    void localFitThroughMisplacedReadings() {
        noise::TurntableParams p;
        p.max_velocity_dps = 40.0;
        p.max_accel_dps2 = 60.0;
        p.speed_scale_error = 1e-3;
        p.speed_ripple_fraction = 5e-3;
        noise::TurntableModel table(p);
        QVERIFY(table.moveVelocity(30.0));
        table.advance(5.0); // past the spin-up
        noise::Random rng(16);
        AngleTrack track(10.0);
        std::vector<double> truthT, truthDeg;
        const double t0 = table.time_s();
        int misplaced = 0, readings = 0;
        double nextQuery = t0, replyAt = -1.0, sent = 0.0, reading = 0.0;
        for (int k = 0; k < 60000; ++k) { // 60 s in 1 ms steps
            table.advance(1e-3);
            const double t = table.time_s();
            truthT.push_back(t);
            truthDeg.push_back(table.true_position_deg());
            if (replyAt < 0.0 && t >= nextQuery) {
                sent = t;
                reading = std::fmod(table.true_position_deg(), 360.0);
                const bool held = rng.uniform() < 0.12;
                misplaced += held ? 1 : 0;
                replyAt = t + (held ? 0.05 + 0.95 * rng.uniform() : 0.0003);
                nextQuery = t + 0.05;
            }
            if (replyAt >= 0.0 && t >= replyAt) {
                track.add(0.5 * (sent + t), reading, 0.5 * (t - sent));
                ++readings;
                replyAt = -1.0;
            }
        }
        double worstFit = 0.0, worstInterp = 0.0, sum2 = 0.0;
        int n = 0, times = 0;
        for (std::size_t i = 0; i < truthT.size(); i += 10) {
            const double t = truthT[i];
            if (t < t0 + 5.0 || t > t0 + 55.0)
                continue;
            ++times;
            const auto f = track.fittedAt(t, 2.0, 10.0, 8);
            if (!f)
                continue; // too few readings of weight on a side (held replies in a row): interpolated
            const double e = std::remainder(f->deg - truthDeg[i], 360.0);
            worstFit = std::max(worstFit, std::fabs(e));
            sum2 += e * e;
            ++n;
            if (const auto a = track.angleAt(t))
                worstInterp = std::max(worstInterp, std::fabs(std::remainder(*a - truthDeg[i], 360.0)));
        }
        qInfo("%d of %d readings misplaced: local fit at %.1f %% of the times, worst %.3f deg, rms %.4f; "
              "interpolation worst %.1f deg",
              misplaced, readings, 100.0 * n / times, worstFit, std::sqrt(sum2 / n), worstInterp);
        QVERIFY(misplaced > readings / 10);
        QVERIFY(n > 0.9 * times);
        QVERIFY2(worstFit < 0.1, qPrintable(QString::number(worstFit)));
        QVERIFY(worstInterp > 3.0);
        // Not enough readings after a time yet: no fit (the caller waits); bad input: none either.
        QVERIFY(!track.fittedAt(truthT.back() + 1.0, 2.0, 10.0, 8));
        QVERIFY(!track.fittedAt(std::nan(""), 2.0, 10.0, 8));
        QVERIFY(!track.fittedAt(t0 + 30.0, 0.0, 10.0, 8));
    }

    // The fit itself: exact on a quadratic (a constant acceleration, a reversal's ramp), and a minority of
    // readings however far off (a whole turn, 40 deg) gets no weight.
    void localFitIsExactOnAQuadraticAndRejectsOutliers() {
        std::vector<double> t, deg;
        for (int i = -30; i <= 30; ++i) {
            const double x = 0.05 * i;
            t.push_back(100.0 + x);
            deg.push_back(500.0 + 30.0 * x - 30.0 * x * x); // 30 deg/s decelerating at 60 deg/s^2
        }
        deg[3] += 360.0;
        deg[10] -= 40.0;
        deg[40] += 25.0;
        deg[41] += 25.0;
        const auto f = clock::fitLocalAngle(t.data(), deg.data(), nullptr, t.size(), 100.0);
        QVERIFY(f);
        QVERIFY2(std::fabs(f->deg - 500.0) < 1e-6, qPrintable(QString::number(f->deg - 500.0, 'g', 10)));
        QVERIFY(std::fabs(f->rateDps - 30.0) < 1e-6);
        QCOMPARE(f->rejected, std::size_t(3)); // the whole turn is put back on its turn, the rest rejected
        QVERIFY(!clock::fitLocalAngle(t.data(), deg.data(), nullptr, 4, 100.0)); // all on one side
    }
};

QTEST_GUILESS_MAIN(TstClock)
#include "tst_clock.moc"
