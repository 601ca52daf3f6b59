// Drivers against the simulated bench over real ptys: four-position measurements through Zaber + $GYR and
// GRBL + VectorNav recover the simulated heading within its sigma; a gyro hang-up is detected within 1 s and
// the driver reconnects; a stalled table ends in a timeout error naming the target and the last position.
#include "core/io/devices.h"
#include "core/io/emulators/simulated_bench.h"
#include "core/math/units.h"

#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

using namespace northseek;
using namespace northseek::io;

namespace {

// White rate noise only (the FOG preset's ARW, no flicker): then the standard errors of the dwell means are
// the whole error budget and "within its sigma" is a sharp statement.
SensorSpec whiteFog(double rateHz) {
    SensorSpec s = *sensorPreset("fog");
    s.noise.bias_instability_deg_per_h = 0.0;
    s.noise.rrw_deg_per_h_per_sqrt_h = 0.0;
    s.noise.rate_ramp_deg_per_h2 = 0.0;
    s.noise.quantization_deg = 0.0;
    s.rate_hz = rateHz;
    return s;
}

struct Stream {
    QVector<GyroReading> readings;
    QStringList errors, warnings;
    QList<QPair<double, quint64>> gaps;
    void attach(GyroSource* g, QObject* ctx) {
        QObject::connect(g, &GyroSource::readingsReady, ctx,
                         [this](const QVector<GyroReading>& r) { readings += r; });
        QObject::connect(g, &GyroSource::error, ctx, [this](const QString& m) { errors << m; });
        QObject::connect(g, &GyroSource::warning, ctx, [this](const QString& m) { warnings << m; });
        QObject::connect(g, &GyroSource::gapDetected, ctx, [this](double t, quint64 n) {
            gaps.append({t, n});
        });
    }
    double lastT() const { return readings.isEmpty() ? -1.0 : readings.back().t_s; }
};

double wrap180(double d) {
    d = std::fmod(d + 180.0, 360.0);
    if (d < 0)
        d += 360.0;
    return d - 180.0;
}

} // namespace

class TestDriversBench : public QObject {
    Q_OBJECT
private:
    // Moves to 0/90/180/270, dwells `dwell_s` of gyro time after `settle_s`, returns heading and its sigma
    // from the dwell means' standard errors: psi = atan2(w270 - w90, w0 - w180) (METHOD.md section 3).
    void fourPosition(const QString& tableProto, const QString& gyroProto, double heading, double rateHz) {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = tableProto;
        o.gyroProtocol = gyroProto;
        o.heading_deg = heading;
        o.latitude_deg = 29.5;
        o.sensor = whiteFog(rateHz);
        o.rateHz = rateHz;
        o.seed = 11;
        o.accel = 40.0;
        o.linkDir = dir.path();
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));

        TurntableSettings ts;
        ts.pollHz = 20.0; // the bench runs 40x real time: poll often so a finished move is seen promptly
        GyroSettings gs;
        gs.rateHz = rateHz;
        auto table = makeTurntable(tableProto, dir.filePath(QStringLiteral("turntable")), ts, &err);
        auto gyro = makeGyroSource(gyroProto, dir.filePath(QStringLiteral("gyro")), gs, &err);
        QVERIFY2(table && gyro, qPrintable(err));
        QStringList tableErrors;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { tableErrors << m; });
        Stream s;
        s.attach(gyro.get(), this);
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        gyro->open();
        gyro->start();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(gyro->state() == DeviceState::Connected, 20000);
        QVERIFY(!table->identity().model.isEmpty());
        QVERIFY(!gyro->identity().model.isEmpty());

        const double settle = 2.0, dwell = 25.0;
        double mean[4], sem[4];
        const double angles[4] = {0, 90, 180, 270};
        for (int k = 0; k < 4; ++k) {
            const int before = finished.count();
            table->moveAbsolute(angles[k]);
            QTRY_VERIFY_WITH_TIMEOUT(finished.count() > before || !tableErrors.isEmpty(), 20000);
            QVERIFY2(tableErrors.isEmpty(), qPrintable(tableErrors.join(QLatin1Char('\n'))));
            QVERIFY2(
                std::fabs(wrap180(table->position() - angles[k])) < 0.01,
                qPrintable(QStringLiteral("table at %1, wanted %2").arg(table->position()).arg(angles[k])));
            // Dwell counted in gyro time from the first reading after the move ended.
            const int first = s.readings.size();
            QTRY_VERIFY_WITH_TIMEOUT(s.readings.size() > first, 20000);
            const double t0 = s.readings[first].t_s + settle;
            QTRY_VERIFY_WITH_TIMEOUT(s.lastT() > t0 + dwell, 30000);
            double sum = 0, sum2 = 0;
            long n = 0;
            for (int i = first; i < s.readings.size(); ++i) {
                const auto& r = s.readings[i];
                if (r.t_s > t0 && r.t_s <= t0 + dwell) {
                    sum += r.rate_dps;
                    sum2 += r.rate_dps * r.rate_dps;
                    ++n;
                }
            }
            // Lines are lost only if the bench drops a reader's backlog (this thread starved > 0.5 s on a
            // loaded machine); the accounting below must then still add up. bench_io measures loss properly.
            QVERIFY(n > long(0.5 * dwell * rateHz));
            mean[k] = sum / n;
            sem[k] = std::sqrt((sum2 / n - mean[k] * mean[k]) / (n - 1));
        }
        const double c = (mean[0] - mean[2]) / 2, sn = (mean[3] - mean[1]) / 2;
        const double vc = (sem[0] * sem[0] + sem[2] * sem[2]) / 4,
                     vs = (sem[1] * sem[1] + sem[3] * sem[3]) / 4;
        const double a2 = c * c + sn * sn;
        double psi = units::radToDeg(std::atan2(sn, c));
        if (psi < 0)
            psi += 360.0;
        const double sigma = units::radToDeg(std::sqrt((sn * sn * vc + c * c * vs) / (a2 * a2)));
        const double error = wrap180(psi - heading);
        qInfo("%s+%s: heading %.3f deg (true %.3f), sigma %.3f deg, error %.2f sigma; amplitude %.4e deg/s "
              "(expected %.4e)",
              qPrintable(tableProto), qPrintable(gyroProto), psi, heading, sigma, error / sigma,
              std::sqrt(a2), units::horizontalEarthRateDegPerS(29.5));
        QVERIFY2(sigma < 1.0, "sigma too large for the test to mean anything");
        QVERIFY2(std::fabs(error) < 3.0 * sigma,
                 qPrintable(QStringLiteral("error %1 deg, sigma %2").arg(error).arg(sigma)));
        QVERIFY(std::fabs(std::sqrt(a2) / units::horizontalEarthRateDegPerS(29.5) - 1.0) < 0.2);
        const GyroCounters cnt = gyro->counters();
        // A dropped backlog can cut one line in two (one bad line per gap); nothing else may be corrupt.
        QVERIFY(cnt.bad <= cnt.gaps);
        // Every sample is accounted for: delivered, or counted missing in a detected gap.
        QVERIFY(!s.readings.isEmpty());
        QCOMPARE(s.readings.back().seq - s.readings.front().seq + 1, quint64(s.readings.size()) + cnt.missed);
        if (cnt.gaps > 0)
            qInfo("%llu gap(s), %llu sample(s) missing (bench dropped a stalled reader's backlog)",
                  (unsigned long long)cnt.gaps, (unsigned long long)cnt.missed);
        QVERIFY(s.errors.isEmpty());
    }

private slots:
    void initTestCase() { qRegisterMetaType<DeviceState>(); }

    void fourPositionZaberGyr() {
        fourPosition(QStringLiteral("zaber"), QStringLiteral("gyr"), 123.4, 100.0);
    }
    void fourPositionGrblVectorNav() {
        fourPosition(QStringLiteral("grbl"), QStringLiteral("vectornav"), 301.7, 100.0);
    }

    void gyroHangupDetectedAndReconnected() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.gyroProtocol = QStringLiteral("gyr");
        o.sensor = whiteFog(200.0);
        o.rateHz = 200.0;
        o.accel = 5.0;
        o.linkDir = dir.path();
        o.faults = QStringList{QStringLiteral("gyro-hangup-at=4,for=3")};
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        GyroSettings gs;
        gs.reconnectMin_s = 0.05;
        gs.reconnectMax_s = 0.2;
        auto gyro = makeGyroSource(QStringLiteral("gyr"), dir.filePath(QStringLiteral("gyro")), gs, &err);
        QVERIFY(gyro);
        Stream s;
        s.attach(gyro.get(), this);
        QElapsedTimer clock;
        clock.start();
        qint64 closedAt = -1, lostAt = -1, backAt = -1;
        connect(&bench, &emulators::SimulatedBench::portClosed, this, [&](const QString& role) {
            if (role == QLatin1String("gyro"))
                closedAt = clock.elapsed();
        });
        connect(gyro.get(), &GyroSource::stateChanged, this, [&](DeviceState st, const QString&) {
            if (st == DeviceState::Reconnecting && lostAt < 0)
                lostAt = clock.elapsed();
            if (st == DeviceState::Connected && lostAt >= 0 && backAt < 0)
                backAt = clock.elapsed();
        });
        gyro->start();
        QTRY_VERIFY_WITH_TIMEOUT(gyro->state() == DeviceState::Connected, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(closedAt >= 0, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(lostAt >= 0, 1000);
        qInfo("hang-up noticed %lld ms after the port closed", lostAt - closedAt);
        QVERIFY(lostAt - closedAt < 1000);
        QTRY_VERIFY_WITH_TIMEOUT(backAt >= 0, 20000);
        const double tBack = s.lastT();
        QTRY_VERIFY_WITH_TIMEOUT(s.lastT() > tBack + 1.0, 20000); // readings flow again
        QCOMPARE(gyro->counters().reconnects, quint64(1));
        // The outage shows as one gap in device time, about 3 s * 200 Hz samples.
        QVERIFY(!s.gaps.isEmpty());
        quint64 missed = 0;
        for (const auto& g : s.gaps)
            missed += g.second;
        // At least the 3 s outage; more only if the bench also dropped a backlog while this thread was
        // starved.
        QVERIFY2(missed >= 590 && missed < 1000, qPrintable(QStringLiteral("missed %1").arg(missed)));
        QCOMPARE(s.readings.back().seq - s.readings.front().seq + 1, quint64(s.readings.size()) + missed);
        for (int i = 1; i < s.readings.size(); ++i)
            QVERIFY(s.readings[i].t_s > s.readings[i - 1].t_s && s.readings[i].seq > s.readings[i - 1].seq);
    }

    void rotationAndStop_data() {
        QTest::addColumn<QString>("protocol");
        QTest::newRow("zaber") << QStringLiteral("zaber");
        QTest::newRow("grbl") << QStringLiteral("grbl");
    }
    // Continuous rotation (Zaber `move vel`, GRBL jog) turns the table at the asked rate; stop() brings it to
    // rest with moveFinished; a G0 move interrupted by stop() (GRBL: feed hold + soft reset) ends without an
    // alarm.
    void rotationAndStop() {
        QFETCH(QString, protocol);
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = protocol;
        o.sensor = whiteFog(50.0);
        o.accel = 2.0;
        o.linkDir = dir.path();
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        TurntableSettings ts;
        ts.pollHz = 5.0;
        auto table = makeTurntable(protocol, dir.filePath(QStringLiteral("turntable")), ts, &err);
        QStringList errors;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { errors << m; });
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        QVERIFY(table->limits().max_rate_dps > 10.0);
        const double p0 = table->position();
        const double t0 = bench.simulatedTimeS();
        table->rotateAt(10.0);
        QTest::qWait(1500);
        const double p1 = table->position(), t1 = bench.simulatedTimeS();
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
        QVERIFY(table->status().rotating);
        double turned = p1 - p0;
        if (protocol == QLatin1String("zaber") && turned < 0)
            turned += 360.0; // Zaber reports positions within one turn
        // 10 deg/s for (t1 - t0) simulated seconds, less the acceleration ramp and one poll interval of lag.
        QVERIFY2(turned > 10.0 * (t1 - t0) * 0.5 && turned < 10.0 * (t1 - t0) + 1.0,
                 qPrintable(QStringLiteral("turned %1 deg in %2 s").arg(turned).arg(t1 - t0)));
        table->stop();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QVERIFY(!table->status().moving && !table->status().rotating);

        table->moveAbsolute(table->position() + 170.0);
        QTest::qWait(800);
        table->stop();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 20000);
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
        const double atRest = table->position();
        table->moveAbsolute(atRest + 5.0); // still usable after the stop (GRBL: no alarm after hold + reset)
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 3, 20000);
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
    }

    void rejectedMovesAreRetried_data() {
        QTest::addColumn<QString>("protocol");
        QTest::newRow("zaber") << QStringLiteral("zaber"); // RJ ... AGAIN
        QTest::newRow("grbl") << QStringLiteral("grbl");   // error:9
    }
    // Half the moves rejected as transient (issue #14): every move still ends where it was sent, after
    // bounded retries that are reported as warnings.
    void rejectedMovesAreRetried() {
        QFETCH(QString, protocol);
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = protocol;
        o.sensor = whiteFog(50.0);
        o.accel = 10.0;
        o.linkDir = dir.path();
        o.faults = QStringList{QStringLiteral("turntable-reject-moves=0.5")};
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        auto table =
            makeTurntable(protocol, dir.filePath(QStringLiteral("turntable")), TurntableSettings(), &err);
        QStringList errors, warnings;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { errors << m; });
        connect(table.get(), &Turntable::warning, this, [&](const QString& m) { warnings << m; });
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        const double targets[] = {90.0, 180.0, 270.0, 0.0};
        for (int i = 0; i < 4; ++i) {
            table->moveAbsolute(targets[i]);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), i + 1, 30000);
            QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
            QVERIFY(std::fabs(wrap180(table->position() - targets[i])) < 0.01);
        }
        QVERIFY(warnings.filter(QStringLiteral("retrying in")).size() >= 1);
    }

    // GRBL recovers from an alarm (issue #18): powered up locked with $22=1, a move unlocks with $X first;
    // with $22=0 there is no homing cycle, and home() takes the position as the reference instead of failing
    // on error:5.
    void grblAlarmRecovery() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = QStringLiteral("grbl");
        o.sensor = whiteFog(50.0);
        o.accel = 10.0;
        o.linkDir = dir.path();
        o.grbl.homingEnabled = true;
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        auto table = makeTurntable(QStringLiteral("grbl"), dir.filePath(QStringLiteral("turntable")),
                                   TurntableSettings(), &err);
        QStringList errors, warnings;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { errors << m; });
        connect(table.get(), &Turntable::warning, this, [&](const QString& m) { warnings << m; });
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        QVERIFY(!table->status().homed);
        table->moveAbsolute(45.0);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
        QVERIFY(std::fabs(table->position() - 45.0) < 0.01);
        QVERIFY(!warnings.filter(QStringLiteral("unlocking it with $X")).isEmpty());
        table->home(); // $22=1: a real homing cycle, back to 0
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 15000);
        QVERIFY(table->status().homed);
        QVERIFY(std::fabs(table->position()) < 0.01);
        QVERIFY2(errors.isEmpty(), qPrintable(errors.join(QLatin1Char('\n'))));
        bench.stop();

        o.grbl.homingEnabled = false;
        emulators::SimulatedBench plain(o);
        QVERIFY2(plain.start(&err), qPrintable(err));
        auto t2 = makeTurntable(QStringLiteral("grbl"), dir.filePath(QStringLiteral("turntable")),
                                TurntableSettings(), &err);
        QSignalSpy finished2(t2.get(), &Turntable::moveFinished);
        QStringList errors2, warnings2;
        connect(t2.get(), &Turntable::error, this, [&](const QString& m) { errors2 << m; });
        connect(t2.get(), &Turntable::warning, this, [&](const QString& m) { warnings2 << m; });
        t2->open();
        QTRY_VERIFY_WITH_TIMEOUT(t2->state() == DeviceState::Connected, 20000);
        t2->home();
        QTRY_COMPARE_WITH_TIMEOUT(finished2.count(), 1, 20000);
        QVERIFY2(errors2.isEmpty(), qPrintable(errors2.join(QLatin1Char('\n'))));
        QVERIFY(!warnings2.filter(QStringLiteral("homing disabled ($22=0)")).isEmpty());
        QVERIFY(t2->status().homed);
    }

    // Zaber: homed only once the homing has finished (issue #18), not when `home` is accepted.
    void zaberHomedWhenHomingEnds() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.sensor = whiteFog(50.0);
        o.accel = 2.0;
        o.linkDir = dir.path();
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        auto table = makeTurntable(QStringLiteral("zaber"), dir.filePath(QStringLiteral("turntable")),
                                   TurntableSettings(), &err);
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        QVERIFY(!table->status().homed);
        table->moveAbsolute(120.0);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        table->home(); // 120 deg at 20 deg/s: 6 s simulated, 3 s here
        QTest::qWait(600);
        QVERIFY(table->status().moving);
        QVERIFY(!table->status().homed);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 30000);
        QVERIFY(table->status().homed);
    }

    // Newport SMC100 + URS (issue #18): identified, NOT REFERENCED until homed, moves to the nearest
    // equivalent of a target, refusals (half the moves, TE 'D') retried; no velocity mode.
    void smc100HomeMoveAndRefusals() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = QStringLiteral("smc100");
        o.sensor = whiteFog(50.0);
        o.accel = 10.0;
        o.linkDir = dir.path();
        o.table.power_up_offset_deg = 40.0;
        o.faults = QStringList{QStringLiteral("turntable-reject-moves=0.5")};
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        TurntableSettings ts;
        ts.pollHz = 10.0;
        auto table =
            makeTurntable(QStringLiteral("smc100"), dir.filePath(QStringLiteral("turntable")), ts, &err);
        QVERIFY2(table, qPrintable(err));
        QStringList errors;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { errors << m; });
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        QCOMPARE(table->identity().model, QStringLiteral("Newport SMC100"));
        QCOMPARE(table->identity().serial, QStringLiteral("URS100BCC"));
        QVERIFY(!table->status().homed);
        table->moveAbsolute(90.0); // not referenced: refused with the manual's sentence
        QTRY_COMPARE_WITH_TIMEOUT(errors.size(), 1, 20000);
        QVERIFY2(errors[0].contains(QStringLiteral("not allowed in NOT REFERENCED state (TE H)")),
                 qPrintable(errors[0]));
        table->home();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY(table->status().homed);
        QVERIFY(std::fabs(table->position()) < 1e-3);
        const double targets[] = {90.0, 270.0, 180.0, 0.0};
        const double expected[] = {90.0, 270.0, 180.0, 0.0}; // 180 away is a tie: the positive way
        for (int i = 0; i < 4; ++i) {
            table->moveAbsolute(targets[i]);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), i + 2, 30000);
            QCOMPARE(errors.size(), 1);
            QVERIFY2(std::fabs(table->position() - expected[i]) < 1e-3,
                     qPrintable(QString::number(table->position())));
        }
        table->moveAbsolute(300.0); // the nearest equivalent: -60
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 6, 30000);
        QVERIFY2(std::fabs(table->position() + 60.0) < 1e-3, qPrintable(QString::number(table->position())));
        table->moveRelative(30.0);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 7, 30000);
        QVERIFY(std::fabs(table->position() + 30.0) < 1e-3);
        table->rotateAt(5.0);
        QTRY_COMPARE_WITH_TIMEOUT(errors.size(), 2, 2000);
        QVERIFY(errors[1].contains(QStringLiteral("no constant-velocity mode")));
    }

    void vectorNavHangupReconnects() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.gyroProtocol = QStringLiteral("vectornav");
        o.sensor = whiteFog(200.0);
        o.accel = 5.0;
        o.linkDir = dir.path();
        o.faults = QStringList{QStringLiteral("gyro-hangup-at=4,for=3")};
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        GyroSettings gs;
        gs.rateHz = 200.0;
        gs.reconnectMin_s = 0.05;
        gs.reconnectMax_s = 0.2;
        auto gyro =
            makeGyroSource(QStringLiteral("vectornav"), dir.filePath(QStringLiteral("gyro")), gs, &err);
        Stream s;
        s.attach(gyro.get(), this);
        gyro->start();
        QTRY_VERIFY_WITH_TIMEOUT(gyro->state() == DeviceState::Connected, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(gyro->state() == DeviceState::Reconnecting, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(gyro->state() == DeviceState::Connected, 20000);
        const double tBack = s.lastT();
        QTRY_VERIFY_WITH_TIMEOUT(s.lastT() > tBack + 1.0, 20000);
        QCOMPARE(gyro->counters().reconnects, quint64(1));
        QCOMPARE(gyro->identity().serial, QStringLiteral("0100012345"));
        // ASCII VectorNav output has no timestamps: the outage is estimated from host time (here 5x short,
        // since the bench runs 5x real time), but it is reported and time stays monotonic.
        QVERIFY(!s.gaps.isEmpty());
        for (int i = 1; i < s.readings.size(); ++i)
            QVERIFY(s.readings[i].t_s > s.readings[i - 1].t_s);
        QVERIFY2(s.errors.isEmpty(), qPrintable(s.errors.join(QLatin1Char('\n'))));
    }

    void stalledTableTimesOutWithNumbers() {
        QTemporaryDir dir;
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = QStringLiteral("zaber");
        o.sensor = whiteFog(100.0);
        o.accel = 2.0;
        o.linkDir = dir.path();
        o.faults = QStringList{QStringLiteral("turntable-stall-at=4")};
        emulators::SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        TurntableSettings ts;
        ts.moveTimeout_s = 2.0;
        ts.pollHz = 10.0;
        auto table =
            makeTurntable(QStringLiteral("zaber"), dir.filePath(QStringLiteral("turntable")), ts, &err);
        QVERIFY(table);
        QStringList errors;
        connect(table.get(), &Turntable::error, this, [&](const QString& m) { errors << m; });
        QSignalSpy finished(table.get(), &Turntable::moveFinished);
        table->open();
        QTRY_VERIFY_WITH_TIMEOUT(table->state() == DeviceState::Connected, 20000);
        table->moveAbsolute(180.0);
        QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), 6000);
        QCOMPARE(finished.count(), 0);
        const QString m = errors.first();
        qInfo("%s", qPrintable(m));
        QVERIFY(m.startsWith(QStringLiteral("turntable did not reach 180.000 deg within 2.0 s (at ")));
        const auto at = QRegularExpression(QStringLiteral("\\(at ([0-9.]+) deg")).match(m);
        QVERIFY(at.hasMatch());
        const double last = at.captured(1).toDouble();
        // Stalled part-way (normally ~60-90 deg; 0 if this loaded machine took 2 s to connect).
        QVERIFY2(last >= 0.0 && last < 179.0, qPrintable(m));
        QVERIFY(std::fabs(last - table->position()) < 0.5);
    }
};

QTEST_GUILESS_MAIN(TestDriversBench)

#include "tst_drivers_bench.moc"
