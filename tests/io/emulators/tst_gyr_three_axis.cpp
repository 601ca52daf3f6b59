// The $GYR bridge's three-axis form (issue 17, PROTOCOLS.md): the emulator sends rx, ry, rz of the bench's
// three-axis model when asked (SimulatedBench::Options::gyrAxes 3, northseek-sim --gyro-axes 3), the codec
// the drivers use reads all three, and over the pty their means are the Earth rate in the body frame of
// METHOD.md section 2 (x = A cos psi, y = -A sin psi, z = -omega sin(lat) on a level table at 0).
#include "core/io/codecs/gyr.h"
#include "core/io/emulators/gyro_emulators.h"
#include "core/io/emulators/simulated_bench.h"
#include "core/math/units.h"

#include <QFile>
#include <QtTest>

#include <cmath>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

using namespace northseek;
using namespace northseek::emulators;

namespace {

// The next `n` lines from a pty (raw mode), or fewer when nothing arrives for 2 s.
QList<QByteArray> readLines(const QString& path, int n) {
    QList<QByteArray> lines;
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0)
        return lines;
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(fd, TCSANOW, &t);
    QByteArray buf;
    while (lines.size() < n) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 2000) <= 0)
            break;
        char tmp[4096];
        const ssize_t got = ::read(fd, tmp, sizeof tmp);
        if (got <= 0)
            break;
        buf.append(tmp, static_cast<qsizetype>(got));
        int nl;
        while ((nl = buf.indexOf('\n')) >= 0 && lines.size() < n) {
            lines << buf.left(nl).trimmed();
            buf.remove(0, nl + 1);
        }
    }
    ::close(fd);
    return lines;
}

} // namespace

class TestGyrThreeAxis : public QObject {
    Q_OBJECT
private slots:
    // The line itself: three rates with 6 decimals, the checksum the codec requires; one axis by default.
    void lineDecodes() {
        GyroSampleContext c;
        c.t_s = 1.5;
        c.rate_x_dps = 0.0036212;
        c.rate_y_dps = -0.0001234;
        c.rate_z_dps = -0.0041567;
        c.temperature_c = 25.31;
        GyrEmulator three(100.0, 3);
        QCOMPARE(three.axes(), 3);
        const QByteArray line = three.sampleLine(c);
        QVERIFY2(line.startsWith("$GYR,1500000,0.003621,-0.000123,-0.004157,25.31,0*"), line.constData());
        const auto d = codecs::decodeGyr(line.trimmed().toStdString());
        QVERIFY2(d.ok(), d.message().c_str());
        QCOMPARE(d.value->axes, 3);
        const double rates[3] = {c.rate_x_dps, c.rate_y_dps, c.rate_z_dps};
        for (int i = 0; i < 3; ++i)
            QVERIFY(std::fabs(d.value->rate_dps[i] - rates[i]) <= 0.5e-6 + 1e-15);
        QCOMPARE(d.value->temp_c, 25.31);
        const auto one = codecs::decodeGyr(GyrEmulator(100.0).sampleLine(c).trimmed().toStdString());
        QVERIFY(one.ok());
        QCOMPARE(one.value->axes, 1);
        QCOMPARE(GyrEmulator(100.0, 2).axes(), 1); // the bench offers the one- and three-axis forms only
    }

    // Over the bench's pty with a FOG-class model at 29.5 N, heading 30, the table at rest at 0: the means of
    // 400 lines (4 s) of each axis within 5 standard errors of the body-frame Earth rate.
    void benchSendsTheModelsAxes() {
        SimulatedBench::Options o;
        o.gyroProtocol = QStringLiteral("gyr");
        o.gyrAxes = 3;
        o.sensor = *sensorPreset("fog");
        o.heading_deg = 30.0;
        o.latitude_deg = 29.5;
        o.accel = 50.0;
        o.seed = 5;
        SimulatedBench bench(o);
        QString err;
        QVERIFY2(bench.start(&err), qPrintable(err));
        const QList<QByteArray> lines = readLines(bench.gyroPath(), 400);
        bench.stop();
        QCOMPARE(lines.size(), 400);
        double sum[3] = {0, 0, 0};
        for (const QByteArray& l : lines) {
            const auto d = codecs::decodeGyr(l.toStdString());
            QVERIFY2(d.ok(), l.constData());
            QCOMPARE(d.value->axes, 3);
            for (int i = 0; i < 3; ++i)
                sum[i] += d.value->rate_dps[i];
        }
        const double lat = units::degToRad(29.5), psi = units::degToRad(30.0);
        const double a = units::earthRateDegPerS * std::cos(lat);
        const double expected[3] = {a * std::cos(psi), -a * std::sin(psi),
                                    -units::earthRateDegPerS * std::sin(lat)};
        // One sample's white noise: ARW / sqrt(dt) at the preset's rate; the mean's 1 / sqrt(400) of it.
        const double sem = units::degPerSqrtHToDegPerSqrtS(o.sensor.noise.arw_deg_per_sqrt_h) *
                           std::sqrt(o.sensor.rate_hz) / std::sqrt(400.0);
        for (int i = 0; i < 3; ++i) {
            const double mean = sum[i] / 400.0;
            QVERIFY2(
                std::fabs(mean - expected[i]) < 5.0 * sem + 1e-6,
                qPrintable(QString("axis %1: %2 vs %3 (sem %4)").arg(i).arg(mean).arg(expected[i]).arg(sem)));
        }
    }

    // Asked for what the bench does not have: one line each.
    void badAxes() {
        for (const auto& [axes, protocol] :
             {std::pair{2, QStringLiteral("gyr")}, std::pair{3, QStringLiteral("vectornav")}}) {
            SimulatedBench::Options o;
            o.gyroProtocol = protocol;
            o.gyrAxes = axes;
            SimulatedBench bench(o);
            QString err;
            QVERIFY(!bench.start(&err));
            QVERIFY2(err.contains("gyro-axes"), qPrintable(err));
        }
    }
};

QTEST_GUILESS_MAIN(TestGyrThreeAxis)
#include "tst_gyr_three_axis.moc"
