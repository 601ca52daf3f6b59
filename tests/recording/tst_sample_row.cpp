// samples.csv row formatting (issue 20): formatShortest writes exactly std::to_chars's shortest form (its
// fast road for short decimals included), and the session writer's chunked, parallel drain of a long queue
// gives the same file as formatting row by row.
#include "core/recording/sample_row_format.h"
#include "core/recording/session_writer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace northseek;
using namespace northseek::recording;

namespace {

std::string reference(double v) {
    if (!std::isfinite(v))
        return {};
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string fast(double v) {
    char buf[64];
    return std::string(buf, formatShortest(buf, v));
}

// The first value whose string differs from to_chars's, as "value: fast vs reference"; empty if none.
QString firstMismatch(const std::vector<double>& values) {
    for (const double v : values)
        for (const double x : {v, -v}) {
            const std::string a = fast(x), b = reference(x);
            if (a != b)
                return QStringLiteral("%1: '%2' vs to_chars '%3'")
                    .arg(QString::number(x, 'g', 17), QString::fromStdString(a), QString::fromStdString(b));
        }
    return {};
}

Sample sampleAt(std::uint64_t k) {
    Sample s;
    s.seq = k;
    s.t_s = static_cast<double>(k + 1) * (1.0 / 1000.0);
    s.rate_dps = static_cast<double>(static_cast<int>(k % 401) - 200) * 0.02 + 0.0;
    s.temp_c = k % 3 == 0 ? 25.0 : 25.0 + 1e-3 * static_cast<double>(k % 1000);
    s.table_deg = k % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : 90.0 * static_cast<double>(k % 4);
    s.phase = k % 7 == 0 ? Phase::Move : Phase::Dwell;
    s.position = static_cast<int>(k % 36) - 1;
    return s;
}

} // namespace

class TestSampleRow : public QObject {
    Q_OBJECT
private slots:
    void timeGrids() {
        // Gyro clocks k / rate, as ModelBench and the drivers make them, over a 7-hour run at 1 kHz.
        std::vector<double> v;
        for (const double rate : {1000.0, 100.0, 125.0, 200.0, 400.0, 500.0, 2000.0, 1024.0, 3.0}) {
            const double dt = 1.0 / rate;
            for (std::uint64_t k = 0; k < 200000; ++k)
                v.push_back(static_cast<double>(k + 1) * dt);
            for (std::uint64_t k = 200000; k < 25200000; k += 997)
                v.push_back(static_cast<double>(k + 1) * dt);
            v.push_back(1.0 + 25199999.0 * dt); // an offset start
        }
        QCOMPARE(firstMismatch(v), QString());
    }

    void rateGrids() {
        // Rates rounded to an output word (codes * LSB), as GyroModel writes them.
        std::vector<double> v;
        for (const double lsb : {0.02, 0.00625 / 65536.0, 0.001, 1.0 / 3.0, 0.1, 1e-5, 0.05})
            for (int code = -20000; code <= 20000; ++code)
                v.push_back(static_cast<double>(code) * lsb + 0.0);
        QCOMPARE(firstMismatch(v), QString());
    }

    void boundaries() {
        // Where to_chars switches to scientific notation, where the fast road stops (1e9, 6 decimals, 14
        // digits), and the doubles next to each.
        std::vector<double> v{0.0,     1.0,  25.0, 0.5,      0.001,   0.0001,
                              0.00001, 1e-6, 1e-7, 0.000123, 0.00123, 0.0123};
        for (int e = -12; e <= 16; ++e) {
            const double p = std::pow(10.0, e);
            for (const double m : {1.0, 1.5, 2.0, 9.0, 9.99, 9.999999, 1.234567, 1.2345678901234, 123456.789})
                v.push_back(m * p);
        }
        for (const double d :
             {99999999.5, 999999999.999999, 999999999.0, 1e9, 123456789.123456, 12345678.123456,
              1234567.1234567, 100000.0, 1000000.0, 10000000.0, 100000000.0, 20000.0, 25200.0,
              4503599627370496.0, 0.30000000000000004, 0.1 + 0.2, 1.0 / 3.0})
            v.push_back(d);
        const std::size_t n = v.size();
        for (std::size_t i = 0; i < n; ++i) {
            v.push_back(std::nextafter(v[i], 0.0));
            v.push_back(std::nextafter(v[i], 1e300));
        }
        v.push_back(std::numeric_limits<double>::min());
        v.push_back(std::numeric_limits<double>::denorm_min());
        v.push_back(std::numeric_limits<double>::max());
        QCOMPARE(firstMismatch(v), QString());
    }

    void randomValues() {
        std::mt19937_64 g(20);
        std::vector<double> v;
        for (int i = 0; i < 200000; ++i) { // any finite double
            const std::uint64_t bits = g();
            double x;
            std::memcpy(&x, &bits, sizeof x);
            if (std::isfinite(x))
                v.push_back(x);
        }
        for (int i = 0; i < 300000; ++i) { // short decimals k / 10^d of every length
            const int d = static_cast<int>(g() % 9);
            const std::uint64_t k = g() % (std::uint64_t(1) << (1 + g() % 52));
            v.push_back(static_cast<double>(k) / std::pow(10.0, d));
        }
        QCOMPARE(firstMismatch(v), QString());
    }

    void floatsAndEmptyFields() {
        char buf[64];
        for (const float f : {0.0f, -0.0f, 1.5f, 9.80665f, -1e-20f, 3.4e38f}) {
            char ref[64];
            const std::string want(ref, std::to_chars(ref, ref + sizeof ref, f).ptr);
            QCOMPARE(std::string(buf, formatShortest(buf, f)), want);
        }
        QCOMPARE(formatShortest(buf, std::numeric_limits<double>::quiet_NaN()), buf);
        QCOMPARE(formatShortest(buf, std::numeric_limits<double>::infinity()), buf);
        QCOMPARE(formatShortest(buf, std::numeric_limits<float>::quiet_NaN()), buf);
    }

    void rowsAsDocumented() {
        Sample s;
        s.t_s = 0.009000000000000001;
        s.rate_dps = -0.26;
        s.temp_c = 25.0;
        s.phase = Phase::Dwell;
        s.position = 0;
        QByteArray row;
        appendSampleRow(row, s);
        QCOMPARE(row, QByteArray("0.009000000000000001,-0.26,,25,dwell,0"));
        s.table_deg = 1e-5;
        s.position = -1;
        s.phase = Phase::Unknown;
        s.rate_y_dps = 1.5f;
        s.acc_z_g = -1.0f;
        row.clear();
        appendSampleRow(row, s, SampleAxes::Imu);
        QCOMPARE(row, QByteArray("0.009000000000000001,-0.26,1.5,,,,-1,1e-05,25,,"));
    }

    void longQueueWritesTheSameFile() {
        // One append of more rows than several chunk groups (SessionWriter formats 32768-row chunks on all
        // cores): the file is the rows in order, byte for byte, and every row is counted.
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString dir = tmp.filePath(QStringLiteral("s"));
        SessionWriter w;
        QString error;
        QVERIFY2(w.open(dir, QJsonObject{{"format", "northseek-session-1"}}, {}, &error), qPrintable(error));
        constexpr std::uint64_t kRows = 5 * 32768 + 123;
        QVector<Sample> all;
        QByteArray expected = QByteArray(kSamplesHeader).append('\n');
        for (std::uint64_t k = 0; k < kRows; ++k) {
            all.append(sampleAt(k));
            appendSampleRow(expected, all.back());
            expected.append('\n');
        }
        w.append(all.mid(0, 1000)); // a short batch first, then the long queue
        w.append(all.mid(1000));
        QVERIFY2(w.close(&error), qPrintable(error));
        QCOMPARE(w.stats().samples, qint64(kRows));
        QFile f(dir + QStringLiteral("/samples.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray got = f.readAll();
        QCOMPARE(got.size(), expected.size());
        QVERIFY(got == expected);
    }
};

QTEST_GUILESS_MAIN(TestSampleRow)
#include "tst_sample_row.moc"
