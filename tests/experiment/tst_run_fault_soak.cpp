// Soak (make soak), issue #14: `run --sim` under random mixes of every fault the simulated bench injects
// (corrupt, dropped and garbage gyro lines, gyro and turntable hang-ups, rejected moves, a mid-run gyro rate
// change), twelve fixed seeds at varied headings. Each run must end either with exit 0 and a heading within
// 4 sigma of the truth, or with a clean error: exit 3 or 4 and exactly one line on stderr. Never a signal,
// another exit code or a hang, and never longer than 3x the wall time of the same run without faults.
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <random>

namespace {

struct Outcome {
    int exitCode = -1;
    bool crashed = false;
    bool finished = false;
    qint64 ms = 0;
    QByteArray out, err;
};

Outcome runCli(const QStringList& args, qint64 timeoutMs) {
    QTemporaryDir tmp;
    QProcess p;
    QElapsedTimer t;
    t.start();
    p.start(QStringLiteral(NORTHSEEK_CLI_EXE), QStringList(args) << "--out" << tmp.path() << "--json"
                                                                 << "--quiet");
    Outcome o;
    o.finished = p.waitForFinished(static_cast<int>(timeoutMs));
    o.ms = t.elapsed();
    if (!o.finished) {
        p.kill();
        p.waitForFinished(10000);
    }
    o.crashed = p.exitStatus() == QProcess::CrashExit;
    o.exitCode = p.exitCode();
    o.out = p.readAllStandardOutput();
    o.err = p.readAllStandardError();
    return o;
}

QStringList baseArgs(double heading, int seed) {
    return {"run",           "--plan",
            "four-position", "--sim",
            "--accel",       "400",
            "--sim-sensor",  "adis16495",
            "--latitude",    "45",
            "--sim-seed",    QString::number(seed),
            "--sim-heading", QString::number(heading)};
}

// A random mix: each fault present with probability 1/2 (at least one), its parameters drawn from ranges a
// real bench can meet (a four-position run lasts about 1,690 simulated seconds).
QStringList faultMix(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto within = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    QStringList f;
    while (f.isEmpty()) {
        if (u(rng) < 0.5)
            f << QStringLiteral("gyro-corrupt-lines=%1").arg(within(0.001, 0.02), 0, 'g', 3);
        if (u(rng) < 0.5)
            f << QStringLiteral("gyro-drop-lines=%1").arg(within(0.001, 0.02), 0, 'g', 3);
        if (u(rng) < 0.5)
            f << QStringLiteral("gyro-garbage=%1").arg(within(0.001, 0.01), 0, 'g', 3);
        if (u(rng) < 0.5)
            f << QStringLiteral("gyro-hangup-at=%1,for=%2")
                     .arg(int(within(60, 1500)))
                     .arg(int(within(1, 10)));
        if (u(rng) < 0.5)
            f << QStringLiteral("turntable-hangup-at=%1,for=%2")
                     .arg(int(within(60, 1500)))
                     .arg(int(within(1, 10)));
        if (u(rng) < 0.5)
            f << QStringLiteral("turntable-reject-moves=%1").arg(within(0.1, 0.5), 0, 'g', 2);
        if (u(rng) < 0.5)
            f << QStringLiteral("gyro-rate-hz-at=%1,hz=%2")
                     .arg(int(within(60, 1500)))
                     .arg(u(rng) < 0.5 ? 50 : 200);
    }
    return f;
}

} // namespace

class TestRunFaultSoak : public QObject {
    Q_OBJECT
private slots:
    void randomFaultMixes() {
        // The baseline: the same run without faults (best of two, so a busy moment does not loosen the
        // limit).
        qint64 cleanMs = 0;
        for (int i = 0; i < 2; ++i) {
            const Outcome c = runCli(baseArgs(0.0, 1), 600000);
            QVERIFY2(c.finished && !c.crashed && c.exitCode == 0, c.err.constData());
            cleanMs = i == 0 ? c.ms : std::min(cleanMs, c.ms);
        }
        const qint64 limitMs = 3 * cleanMs;
        qInfo("clean run %lld ms; limit %lld ms", static_cast<long long>(cleanMs),
              static_cast<long long>(limitMs));

        int headings = 0, errors = 0;
        QStringList failures;
        for (int seed = 1; seed <= 12; ++seed) {
            std::mt19937 rng(static_cast<unsigned>(1000 + seed));
            const double truth = std::uniform_int_distribution<int>(0, 359)(rng);
            const QStringList faults = faultMix(rng);
            QStringList args = baseArgs(truth, seed);
            for (const QString& f : faults)
                args << "--sim-fault" << f;
            // Wait a little past the limit so that an overrun is measured rather than cut off.
            const Outcome o = runCli(args, limitMs + 60000);
            const QString what =
                QStringLiteral("seed %1, heading %2, %3").arg(seed).arg(truth).arg(faults.join(' '));
            QString verdict;
            bool ok = false;
            if (!o.finished)
                verdict = QStringLiteral("HANG (killed after %1 ms)").arg(o.ms);
            else if (o.crashed)
                verdict = QStringLiteral("SIGNAL");
            else if (o.exitCode == 0) {
                const QJsonObject r = QJsonDocument::fromJson(o.out).object();
                const double err = std::remainder(r.value("heading_deg").toDouble() - truth, 360.0);
                const double sigma = r.value("sigma_deg").toDouble();
                verdict = QStringLiteral("heading %1 sigma %2 error %3 deg (%4 sigma)")
                              .arg(r.value("heading_deg").toDouble(), 0, 'f', 2)
                              .arg(sigma, 0, 'f', 2)
                              .arg(err, 0, 'f', 2)
                              .arg(std::fabs(err) / sigma, 0, 'f', 2);
                if (!r.value("valid").toBool() || !(std::fabs(err) <= 4.0 * sigma))
                    verdict.prepend(QStringLiteral("WRONG HEADING: "));
                else
                    ok = true, ++headings;
            } else if (o.exitCode == 3 || o.exitCode == 4) {
                const QByteArray e = o.err.trimmed();
                verdict = QStringLiteral("exit %1: %2").arg(o.exitCode).arg(QString::fromUtf8(e));
                if (e.isEmpty() || e.contains('\n'))
                    verdict.prepend(QStringLiteral("NOT ONE LINE: "));
                else
                    ok = true, ++errors;
            } else
                verdict =
                    QStringLiteral("UNEXPECTED EXIT %1: %2").arg(o.exitCode).arg(QString::fromUtf8(o.err));
            if (o.finished && o.ms > limitMs) {
                verdict.prepend(QStringLiteral("TOO SLOW (%1 ms > %2 ms): ").arg(o.ms).arg(limitMs));
                ok = false;
            }
            qInfo("%s\n    -> %lld ms, %s", qPrintable(what), static_cast<long long>(o.ms),
                  qPrintable(verdict));
            if (!ok)
                failures << what + QStringLiteral(": ") + verdict;
        }
        qInfo("%d correct headings, %d clean errors, %lld failures of 12", headings, errors,
              static_cast<long long>(failures.size()));
        QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1String("\n"))));
    }
};

QTEST_GUILESS_MAIN(TestRunFaultSoak)
#include "tst_run_fault_soak.moc"
