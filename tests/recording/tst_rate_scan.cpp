// The reader's fast paths (issue 20: rate_scan.h, fast_decimal.h, RowParser's recorder rows). They must be
// invisible: every decimal read is the double std::from_chars gives for the same text; a ratesOnly read of
// any file gives what the full read gives for the same columns (the same rates bit for bit, the same tau0, or
// the same FILE:LINE message), and a recorder's row what the general loop gives it, whatever the padding,
// line ends, signs, exponents, comments and damage.
#include "core/recording/fast_decimal.h"
#include "core/recording/gyro_log.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace northseek;
using namespace northseek::recording;

namespace {

std::uint64_t bits(double d) {
    std::uint64_t b = 0;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

} // namespace

class TestRateScan : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    int files_ = 0;

    std::string write(const QByteArray& content) {
        const QString p = dir_.filePath(QStringLiteral("f%1.csv").arg(files_++));
        QFile f(p);
        if (!f.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(p));
        f.write(content);
        return p.toStdString();
    }

    // A ratesOnly read against the full read of the same file (t_s and rate_dps only, so both check the same
    // fields): the same rates bit for bit and the same tau0, or the same message.
    void sameAsFullRead(const QByteArray& csv, const char* what) {
        const std::string p = write(csv);
        ReadOptions fast;
        fast.ratesOnly = true;
        const auto a = readGyroLog(p, fast);
        const auto b = readGyroLog(p);
        QVERIFY2(a.index() == b.index(), what);
        if (const auto* eb = std::get_if<LogError>(&b)) {
            QCOMPARE(std::get<LogError>(a).message, eb->message);
            return;
        }
        const GyroLog& ra = std::get<GyroLog>(a);
        const GyroLog& rb = std::get<GyroLog>(b);
        QVERIFY2(ra.samples.empty(), what);
        QCOMPARE(ra.rates_dps.size(), rb.samples.size());
        for (std::size_t i = 0; i < rb.samples.size(); ++i)
            QVERIFY2(bits(ra.rates_dps[i]) == bits(rb.samples[i].rate_dps), what);
        QCOMPARE(bits(ra.tau0_s), bits(rb.tau0_s));
    }

    // A log in the recorder's layout (RowParser's fast path) against the same rows with their fields in the
    // reverse order (the general loop, which the fast path must equal): every Sample field bit for bit, or
    // the same message.
    void recorderRowsAsTheGeneralLoop(const std::vector<QByteArray>& rows, const char* what) {
        QByteArray forward = "t_s,rate_dps,table_deg,temp_c,phase,position\n";
        QByteArray reverse = "position,phase,temp_c,table_deg,rate_dps,t_s\n";
        for (const QByteArray& row : rows) {
            QList<QByteArray> f = row.split(',');
            std::reverse(f.begin(), f.end());
            forward += row + '\n';
            reverse += f.join(',') + '\n';
        }
        const std::string pf = write(forward), pr = write(reverse);
        ReadOptions o;
        o.allowNonUniform = true;
        const auto a = readGyroLog(pf, o);
        const auto b = readGyroLog(pr, o);
        QVERIFY2(a.index() == b.index(), what);
        if (const auto* eb = std::get_if<LogError>(&b)) {
            const LogError& ea = std::get<LogError>(a);
            QCOMPARE(ea.line, eb->line);
            // With the fields reversed a row of the wrong length is misread from its other end: only the
            // line of the refusal can agree then.
            if (QByteArray(what).count(',') == 5)
                QVERIFY2(ea.problem == eb->problem, (ea.problem + " / " + eb->problem).c_str());
            return;
        }
        const std::vector<Sample>& sa = std::get<GyroLog>(a).samples;
        const std::vector<Sample>& sb = std::get<GyroLog>(b).samples;
        QCOMPARE(sa.size(), sb.size());
        for (std::size_t i = 0; i < sa.size(); ++i) {
            QVERIFY2(bits(sa[i].t_s) == bits(sb[i].t_s) && bits(sa[i].rate_dps) == bits(sb[i].rate_dps) &&
                         bits(sa[i].table_deg) == bits(sb[i].table_deg) &&
                         bits(sa[i].temp_c) == bits(sb[i].temp_c) && sa[i].phase == sb[i].phase &&
                         sa[i].position == sb[i].position && sa[i].seq == sb[i].seq,
                     what);
        }
    }

private slots:
    // With room behind it (a number inside a row) fastDecimal takes a short number without its character
    // loop: the same end and the same double as the loop gives the same text with nothing behind it, for
    // every terminator a field can meet (an exponent, a second dot and padding included) and whatever bytes
    // follow.
    void shortNumbersReadAsTheLoop() {
        std::mt19937_64 rng(21);
        const char terminators[] = {',', '\n', 'e', 'E', '.', ' ', '\r', 'x', '-'};
        int compared = 0;
        for (int k = 0; k < 500000; ++k) {
            std::string s = (rng() % 3 == 0) ? "-" : "";
            const int digits = 1 + static_cast<int>(rng() % 17);
            const int dot = static_cast<int>(rng() % static_cast<unsigned>(digits + 2)) - 1; // -1: none
            for (int i = 0; i < digits; ++i) {
                if (i == dot)
                    s += '.';
                s += static_cast<char>('0' + rng() % 10);
            }
            if (dot == digits)
                s += '.';
            s += terminators[rng() % sizeof terminators];
            std::string padded = s;
            if (s.back() == '.') // a dot ends a number only when it has one: else it is the number's own
                padded += ',';
            while (padded.size() < 48)
                padded += static_cast<char>("0123456789.,e-"[rng() % 14]);
            double a = 0.0, b = 0.0;
            const char* qa = detail::fastDecimal(padded.data(), padded.data() + padded.size(), a);
            const char* qb = detail::fastDecimal(s.data(), s.data() + s.size(), b);
            QVERIFY2((qa == nullptr) == (qb == nullptr), s.c_str());
            if (!qa)
                continue;
            QVERIFY2(qa - padded.data() == qb - s.data() && bits(a) == bits(b), s.c_str());
            ++compared;
        }
        QVERIFY(compared > 300000);
    }

    // The recorder's rows (RowParser's fast path) and their damaged or unusual variants: as the general
    // loop reads them.
    void recorderLayoutReadAsTheGeneralLoop() {
        std::vector<QByteArray> good;
        for (int i = 0; i < 20000; ++i) {
            const QByteArray t = QByteArray::number(i * 0.001, 'g', 17);
            const char* phases[] = {"dwell", "move", "settle", ""};
            good.push_back(t + ',' + QByteArray::number((i % 41 - 20) * 0.02, 'g', 17) + ',' +
                           (i % 3 ? QByteArray() : QByteArray::number(i % 360 * 1.5)) + ',' +
                           (i % 5 ? QByteArray("25") : QByteArray()) + ',' + phases[i % 4] + ',' +
                           (i % 7 ? QByteArray::number(i % 9 - 1) : QByteArray()));
        }
        recorderRowsAsTheGeneralLoop(good, "the recorder's rows");
        const char* odd[] = {
            "7,1,,25,dwell,0,",         "7,1,,25,dwell",     "7,1,,25,Dwell,0",  "7,1,,25,dwell,-2",
            "7,1,,25,dwell,1.5",        "7,1,,25, dwell,0",  "7,1,,25,dwell, 3", "7,1,x,25,dwell,0",
            "7,1,,25e0,dwell,0",        "7,1,,+25,dwell,0",  "7,1, ,25,dwell,0", "7,,,25,dwell,0",
            "7,1,,nan,dwell,0",         "7,1,,25,dwell,0\r", "7,1,,25,,",        "7,1,1e400,25,dwell,0",
            "7,1,,25,dwell,99999999999"};
        for (const char* row : odd) {
            std::vector<QByteArray> rows(good.begin(), good.begin() + 5);
            rows.push_back(row);
            recorderRowsAsTheGeneralLoop(rows, row);
        }
    }

    // The fast path claims the correctly rounded value whenever it answers (Clinger's up to a 2^53 mantissa,
    // the checked quotient up to 19 digits, at most 22 decimals): checked against std::from_chars (correctly
    // rounded by the standard) on a million random decimals of 1 to 20 significant digits, the 20-digit ones
    // refused rather than misread.
    void fastDecimalIsCorrectlyRounded() {
        std::mt19937_64 rng(20);
        int taken = 0, refused = 0;
        for (int k = 0; k < 1000000; ++k) {
            const int digits = 1 + static_cast<int>(rng() % 20);
            std::string s = (rng() & 1) ? "-" : "";
            std::string d;
            for (int i = 0; i < digits; ++i)
                d += static_cast<char>('0' + rng() % 10);
            const std::size_t dot = rng() % (d.size() + 1);
            s += d.substr(0, dot) + "." + d.substr(dot);
            if (s == "." || s == "-.")
                continue;
            double fast = 0.0, exact = 0.0;
            const char* end = detail::fastDecimal(s.data(), s.data() + s.size(), fast);
            const auto res = std::from_chars(s.data(), s.data() + s.size(), exact);
            QVERIFY(res.ec == std::errc());
            if (!end) {
                ++refused;
                continue;
            }
            ++taken;
            QCOMPARE(end, s.data() + s.size());
            if (bits(fast) != bits(exact))
                QFAIL(qPrintable(QString::fromStdString("fast path misread " + s)));
        }
        QVERIFY(taken > 900000);  // up to 19 digits: all but the rare ties and powers of two
        QVERIFY(refused > 40000); // the 20-digit ones
        // The edges: 2^53 itself is Clinger's, 2^53 + 1 (halfway between two doubles) is refused, and a
        // 20-digit mantissa that wraps a 64-bit sum to 0 is refused, not read as 0.
        double v = 0.0;
        const std::string top = "9007199254740992", over = "9007199254740993", wrap = "18446744073709551616";
        QVERIFY(detail::fastDecimal(top.data(), top.data() + top.size(), v));
        QCOMPARE(v, 9007199254740992.0);
        QVERIFY(!detail::fastDecimal(over.data(), over.data() + over.size(), v)); // a tie: from_chars decides
        QVERIFY(!detail::fastDecimal(wrap.data(), wrap.data() + wrap.size(), v));
        const std::string zeros = "0000000000000000000000012.5"; // leading zeros are not significant
        QVERIFY(detail::fastDecimal(zeros.data(), zeros.data() + zeros.size(), v));
        QCOMPARE(v, 12.5);
    }

    // The rows the fast path takes and the rows it leaves to the general parser, mixed in one large file
    // (several chunks and read buffers): the rates, every one, as the full read has them.
    void mixedSpellingsReadAsTheFullRead() {
        std::mt19937 rng(7);
        QByteArray csv = "# sensor: test\nt_s,rate_dps\n";
        for (int i = 0; i < 150000; ++i) {
            const double t = i * 0.001; // "0.009000000000000001": 16 and 17 significant digits among them
            const double r = (static_cast<int>(rng() % 2001) - 1000) * 0.00037;
            QByteArray ts = QByteArray::number(t, 'g', 17), rs = QByteArray::number(r, 'g', 17);
            switch (rng() % 12) {
            case 0:
                rs = QByteArray::number(r, 'e', 10);
                break; // exponent: std::from_chars
            case 1:
                rs = " " + rs + "\t";
                break; // padding: the general parser
            case 2:
                rs += '\r';
                break; // a CRLF line
            case 3:
                rs = (r >= 0 ? "+" : "") + rs;
                break; // a '+' sign
            case 4:
                rs = QByteArray::number(r, 'f', 21);
                break; // 21 decimals
            case 5:
                ts = "  " + ts;
                break;
            default:
                break;
            }
            csv += ts + ',' + rs + '\n';
            if (i % 40000 == 7)
                csv += "# a note among the rows\n\n   \n";
        }
        sameAsFullRead(csv, "mixed spellings");
        sameAsFullRead(csv.left(csv.size() - 1), "the last line without its newline");
    }

    // Damage and the border cases of a field: each as the full read takes it (the same value or message).
    void borderFieldsReadAsTheFullRead() {
        const char* rates[] = {"-0",
                               ".5",
                               "5.",
                               "-.25",
                               "1e-3",
                               "1.5E2",
                               "nan",
                               "inf",
                               "1.5x",
                               "",
                               " ",
                               "+",
                               "-",
                               "1e400",
                               "0x10",
                               "1,2",
                               "--1",
                               "1..2",
                               "0.1\r1",
                               "#1",
                               "1 2",
                               "2e",
                               "1.0e+2",
                               "00012.50",
                               "12345678901234567890",
                               "0.12345678901234567890123"};
        for (const char* r : rates) {
            QByteArray csv = "t_s,rate_dps\n";
            for (int i = 0; i < 6; ++i)
                csv +=
                    QByteArray::number(i * 0.5) + ',' + (i == 3 ? QByteArray(r) : QByteArray("0.25")) + '\n';
            sameAsFullRead(csv, r);
        }
        // The recorder's own layout (t_s, the rate, then four fields the ratesOnly read steps over).
        const char* recorderRows[] = {
            "1.5,4,,25,dwell,0",  "1.5,4,,25,dwell",     "1.5,4,,25,dwell,0,", "1.5,4x,,25,dwell,0",
            "1.5,4 ,,25,dwell,0", "1.5,4,,25,dwell,0\r", "1.5,,,25,dwell,0",   "1.5,4",
            "1.5,4e0,,25,dwell,0"};
        for (const char* row : recorderRows)
            sameAsFullRead(QByteArray("t_s,rate_dps,table_deg,temp_c,phase,position\n0,1,,25,dwell,0\n"
                                      "0.5,2,,25,dwell,0\n1,3,,25,dwell,0\n") +
                               row + "\n2,5,,25,dwell,0\n",
                           row);
        // Wrong field counts, an ignored column that holds text, the rate in front, comments and blank lines.
        sameAsFullRead("t_s,rate_dps\n0,1\n0.5,2,3\n1,3\n1.5,4\n", "a field too many");
        sameAsFullRead("t_s,rate_dps,x\n0,1,a\n0.5,2\n1,3,b\n1.5,4,c\n", "a field too few");
        sameAsFullRead("rate_dps,t_s\n1,0\n2,0.5\n3,1\n4,1.5\n", "the rate first");
        sameAsFullRead("t_s,rate_dps\n0,1\n#c\n \t\n\n0.5,2\n1,3\n  # c\n1.5,4\n", "comments and blanks");
        sameAsFullRead("x,t_s,rate_dps\na,0,1\n#b,0.5,2\nc,0.5,3\n  #d,1,4\ne,1,5\n",
                       "comments behind an ignored field");
        sameAsFullRead("t_s,rate_dps\r\n0,1\r\n0.5,2\r\n1,3\r\n1.5,4\r\n", "CRLF");
        sameAsFullRead("t_s,rate_dps\n0,1\n0.5,2\n0.5,3\n1.5,4\n", "time that does not increase");
    }
};

QTEST_GUILESS_MAIN(TestRateScan)
#include "tst_rate_scan.moc"
