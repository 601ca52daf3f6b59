// Checksums against every vector in PROTOCOLS.md.
#include "core/io/codecs/checksums.h"

#include <QtTest>
#include <string>

using namespace northseek::codecs;

namespace {
// Splits "/1 get pos:FD" into the LRC body "1 get pos" and the stated checksum.
std::pair<std::string, std::string> zaberParts(const std::string& line) {
    const auto colon = line.rfind(':');
    return {line.substr(1, colon - 1), line.substr(colon + 1)};
}
std::pair<std::string, std::string> nmeaParts(const std::string& line) {
    const auto star = line.rfind('*');
    return {line.substr(1, star - 1), line.substr(star + 1)};
}
} // namespace

class TestChecksums : public QObject {
    Q_OBJECT
private slots:
    void zaberVectors_data() {
        QTest::addColumn<QString>("line");
        for (const char* v :
             {"/1 get pos:FD", "/1 home:06", "/1 stop:E9", "/1 get limit.cycle.dist:10",
              "/1 1 move abs 1536000:D2", "/1 1 move vel 16384:1A", "@01 1 OK BUSY -- 0:67",
              "@01 1 OK IDLE -- 1536000:5D", "@01 0 RJ IDLE -- BADCOMMAND:F5", "@01 1 OK IDLE WR 0:3D"})
            QTest::newRow(v) << QString::fromLatin1(v);
    }
    void zaberVectors() {
        QFETCH(QString, line);
        const auto [body, cs] = zaberParts(line.toStdString());
        QCOMPARE(QString::fromStdString(hex(zaberLrc(body), 2)), QString::fromStdString(cs));
    }
    void zaberToolsEcho() { QCOMPARE(int(zaberLrc("01 tools echo")), 0x8F); }
    void zaberLrcMakesSumZero() {
        const std::string body = "01 1 OK IDLE -- 1536000";
        unsigned sum = zaberLrc(body);
        for (unsigned char c : body)
            sum += c;
        QCOMPARE(sum & 0xFFu, 0u);
    }
    void xorVectors_data() {
        QTest::addColumn<QString>("line");
        for (const char* v :
             {"$GYR,123456,0.00362,-0.00012,25.31,0*55", "$GYR,123556,0.00359,-0.00013,25.31,0*5D",
              "$VNRRG,01*72", "$VNWRG,06,14*59", "$VNWRG,07,40*59", "$VNASY,0*4F", "$VNERR,03*72",
              "$VNYMR,+006.380,+000.023,-001.953,+1.0640,-0.2531,+3.0614,+00.005,+00.344,-09.758,"
              "-0.001222,-0.000450,-0.001218*67"})
            QTest::newRow(v) << QString::fromLatin1(v);
    }
    void xorVectors() {
        QFETCH(QString, line);
        const auto [body, cs] = nmeaParts(line.toStdString());
        QCOMPARE(QString::fromStdString(hex(xor8(body), 2)), QString::fromStdString(cs));
    }
    void crc16Vector() {
        QCOMPARE(QString::fromStdString(hex(crc16Ccitt("VNRRG,01"), 4)), QStringLiteral("E15F"));
    }
    void crc16CheckValue() { QCOMPARE(int(crc16Ccitt("123456789")), 0x31C3); } // CRC-16/XMODEM check value
    void crc32Mpeg2CheckValue() { QCOMPARE(crc32Mpeg2("123456789"), 0x0376E6E7u); }
    void corruptedByteChangesXor() { QVERIFY(xor8("GYR,123456,0.00362") != xor8("GYR,123456,0.00372")); }
    void hexPadsAndUppercases() {
        QCOMPARE(QString::fromStdString(hex(0x5, 2)), QStringLiteral("05"));
        QCOMPARE(QString::fromStdString(hex(0xabcd, 4)), QStringLiteral("ABCD"));
    }
    void parseHexAcceptsBothCases() {
        QCOMPARE(parseHex("5d").value_or(0), 0x5Du);
        QCOMPARE(parseHex("E15F").value_or(0), 0xE15Fu);
    }
    void parseHexRejectsJunk() {
        QVERIFY(!parseHex("").has_value());
        QVERIFY(!parseHex("G1").has_value());
        QVERIFY(!parseHex("5 ").has_value());
        QVERIFY(!parseHex("123456789").has_value());
    }
};

int runChecksumTests(int argc, char** argv) {
    TestChecksums t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_checksums.moc"
