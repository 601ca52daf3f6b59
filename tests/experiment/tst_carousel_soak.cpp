// Issue #16, must show: carouseling through the real serial path (run --sim: emulated Zaber and GRBL tables
// with ramps, latency, a 0.1 % speed error and a once-per-revolution ripple) at 6 and 30 deg/s, --accel 50
// and 200, four headings: every heading within 3 sigma of the truth, and the rms of error / sigma at
// most 1.4. The table angle is measured (session.json table_angle.source) and every reply is in
// positions.csv. Soak: 32 runs of 20 minutes of gyro time each (about 15 minutes of wall time on a loaded
// 2-core host); each run's line says its error, sigma, angle sources and the host's load, and the end the
// rms of error / sigma and the largest |error| / sigma per rate, protocol and speed-up.
#include "cli_run.h"
#include "core/math/angles.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>

namespace {

// The host's load (1, 5, 15 min): every host delay is multiplied by the speed-up in gyro time.
QString loadAverage() {
    QFile f(QStringLiteral("/proc/loadavg"));
    if (!f.open(QIODevice::ReadOnly))
        return QStringLiteral("unknown");
    return QString::fromLatin1(f.readAll()).section(QLatin1Char(' '), 0, 2);
}

struct Case {
    double rateDps;
    QString protocol;
    double accel;
    double heading;
};

} // namespace

class TstCarouselSoak : public QObject {
    Q_OBJECT
private slots:
    void sweep() {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        // 20 minutes of rotation at each rate (20 and 100 revolutions), 5 s of spin-up counted as settling.
        for (const double rate : {6.0, 30.0}) {
            QFile f(tmp.filePath(QStringLiteral("c%1.json").arg(rate)));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QStringLiteral(
                        "{\"name\": \"carousel %1\", \"scheme\": \"continuous\", \"positions_deg\": [0], "
                        "\"rate_dps\": %1, \"revolutions\": %2, \"settle_s\": 5, \"warmup_s\": 0}")
                        .arg(rate)
                        .arg(rate * 20.0 * 60.0 / 360.0)
                        .toUtf8());
        }
        std::vector<Case> cases;
        for (const double rate : {6.0, 30.0})
            for (const QString& p : {QStringLiteral("zaber"), QStringLiteral("grbl")})
                for (const double accel : {50.0, 200.0})
                    for (const double heading : {30.0, 110.0, 200.0, 300.0})
                        cases.push_back({rate, p, accel, heading});
        double sumZ2 = 0.0;
        int n = 0, outside = 0;
        struct Group {
            double sumZ2 = 0.0, maxZ = 0.0;
            int n = 0;
        };
        std::map<QString, Group> groups;
        int seed = 1;
        for (const Case& c : cases) {
            const QString dir = tmp.filePath(QStringLiteral("s%1").arg(seed));
            const nstest::CliResult r = nstest::runCli(
                {QStringLiteral("run"), QStringLiteral("--plan"),
                 tmp.filePath(QStringLiteral("c%1.json").arg(c.rateDps)), QStringLiteral("--sim"),
                 QStringLiteral("--sim-turntable-protocol"), c.protocol, QStringLiteral("--accel"),
                 QString::number(c.accel), QStringLiteral("--sim-heading"), QString::number(c.heading),
                 QStringLiteral("--sim-seed"), QString::number(seed++), QStringLiteral("--latitude"),
                 QStringLiteral("29.5"), QStringLiteral("--session-dir"), dir, QStringLiteral("--json"),
                 QStringLiteral("--quiet")},
                600000);
            QVERIFY2(r.exitCode == 0, r.err.constData());
            const QJsonObject o = QJsonDocument::fromJson(r.out).object();
            const double err =
                northseek::angles::wrap180(o.value(QStringLiteral("heading_deg")).toDouble() - c.heading);
            const double sigma = o.value(QStringLiteral("sigma_deg")).toDouble();
            const QJsonObject angle = nstest::readJsonFile(dir + QStringLiteral("/session.json"))
                                          .value(QStringLiteral("table_angle"))
                                          .toObject();
            const double rotating = angle.value(QStringLiteral("measured_samples")).toDouble() +
                                    angle.value(QStringLiteral("extrapolated_samples")).toDouble() +
                                    angle.value(QStringLiteral("commanded_samples")).toDouble();
            auto share = [&](const char* key) {
                return rotating > 0.0 ? 100.0 * angle.value(QLatin1String(key)).toDouble() / rotating : 0.0;
            };
            qInfo("%5.1f deg/s %-5s x%3.0f heading %5.1f: error %+7.3f sigma %6.3f (%+5.2f sigma); angle %s "
                  "(fitted %.1f %%, interpolated %.1f %%, extrapolated %.1f %%, commanded %.1f %%), %lld "
                  "readings, "
                  "clock latency %.1f us; load %s",
                  c.rateDps, qPrintable(c.protocol), c.accel, c.heading, err, sigma, err / sigma,
                  qPrintable(angle.value(QStringLiteral("source")).toString()), share("fitted_samples"),
                  share("measured_samples") - share("fitted_samples"), share("extrapolated_samples"),
                  share("commanded_samples"),
                  static_cast<long long>(angle.value(QStringLiteral("readings")).toDouble()),
                  angle.value(QStringLiteral("clock"))
                          .toObject()
                          .value(QStringLiteral("latency_s"))
                          .toDouble() *
                      1e6,
                  qPrintable(loadAverage()));
            Group& g = groups[QStringLiteral("%1 deg/s %2 x%3").arg(c.rateDps).arg(c.protocol).arg(c.accel)];
            g.sumZ2 += (err / sigma) * (err / sigma);
            g.maxZ = std::max(g.maxZ, std::fabs(err / sigma));
            ++g.n;
            QCOMPARE(angle.value(QStringLiteral("source")).toString(), QStringLiteral("measured"));
            QVERIFY(QFile::exists(dir + QStringLiteral("/positions.csv")));
            QVERIFY(sigma > 0.0);
            sumZ2 += (err / sigma) * (err / sigma);
            ++n;
            if (std::fabs(err) > 3.0 * sigma)
                ++outside;
        }
        for (const auto& [name, g] : groups)
            qInfo("%s: rms error/sigma %.3f, max |error|/sigma %.2f (%d runs)", qPrintable(name),
                  std::sqrt(g.sumZ2 / g.n), g.maxZ, g.n);
        const double rms = std::sqrt(sumZ2 / n);
        qInfo("%d runs: rms error/sigma %.3f, %d outside 3 sigma", n, rms, outside);
        QCOMPARE(outside, 0);
        QVERIFY2(rms <= 1.4, qPrintable(QString::number(rms)));
    }
};

QTEST_GUILESS_MAIN(TstCarouselSoak)
#include "tst_carousel_soak.moc"
