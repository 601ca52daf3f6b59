// Codecs on byte streams: framing, resynchronisation after garbage, overlong lines, lost newlines, and
// counters.
#include "core/io/codecs/grbl.h"
#include "core/io/codecs/gyr.h"
#include "core/io/codecs/line_framer.h"
#include "core/io/codecs/vectornav.h"
#include "core/io/codecs/zaber.h"

#include <QtTest>
#include <random>
#include <string>
#include <vector>

using namespace northseek::codecs;

namespace {
std::string gyrLine(std::uint32_t t, double rate) {
    GyrFrame f;
    f.t_us = t;
    f.rate_dps[0] = rate;
    f.temp_c = 25.0;
    return encodeGyr(f);
}

struct GyrStream {
    LineFramer framer{256};
    FrameCounters counters;
    std::vector<GyrFrame> frames;
    void feed(std::string_view bytes) {
        framer.feed(bytes, [&](std::string_view line) {
            counters.droppedBytes += forEachSentence(line, [&](std::string_view s) {
                const auto d = decodeGyr(s);
                counters.count(d);
                if (d.ok())
                    frames.push_back(*d.value);
            });
        });
    }
};
} // namespace

class TestCodecStreams : public QObject {
    Q_OBJECT
private slots:
    void framerEndingsAndSplits() {
        LineFramer f(64);
        std::vector<std::string> lines;
        const auto sink = [&](std::string_view l) { lines.emplace_back(l); };
        f.feed("ok\r\nerr", sink);
        f.feed("or:9\n\n\rlast\r", sink);
        QCOMPARE(int(lines.size()), 3);
        QCOMPARE(QString::fromStdString(lines[1]), QStringLiteral("error:9"));
        QCOMPARE(QString::fromStdString(lines[2]), QStringLiteral("last"));
        QCOMPARE(int(f.pending()), 0);
    }
    void framerDropsOverlongLines() {
        LineFramer f(32);
        std::vector<std::string> lines;
        const auto sink = [&](std::string_view l) { lines.emplace_back(l); };
        f.feed(std::string(1000, 'x'), sink);
        QVERIFY(f.pending() <= 32);
        f.feed("tail of the long one\nok\n", sink);
        QCOMPARE(int(lines.size()), 1);
        QCOMPARE(QString::fromStdString(lines[0]), QStringLiteral("ok"));
        QCOMPARE(int(f.overlongLines()), 1);
        QCOMPARE(int(f.droppedBytes()), 1000 + 20);
    }
    void gyrGarbageBetweenFrames() {
        GyrStream s;
        std::string bytes;
        for (int i = 0; i < 10; ++i) {
            bytes += gyrLine(1000u * i, 0.001 * i);
            if (i == 3)
                bytes += "\x07\xff\x13garbage"; // glued to the front of frame 4
            if (i == 6)
                bytes += "noise without dollar\r\n"; // a whole line of junk
        }
        // Feed in awkward chunk sizes: framing must not depend on read boundaries.
        for (std::size_t pos = 0; pos < bytes.size(); pos += 7)
            s.feed(std::string_view(bytes).substr(pos, 7));
        QCOMPARE(int(s.frames.size()), 10);
        QCOMPARE(int(s.counters.good), 10);
        QCOMPARE(int(s.counters.bad), 0);
        QCOMPARE(int(s.counters.droppedBytes), 10 + 20);
        for (int i = 0; i < 10; ++i)
            QCOMPARE(s.frames[i].t_us, 1000u * i);
    }
    void gyrLostNewlineSplitsSentences() {
        GyrStream s;
        std::string a = gyrLine(1, 0.1), b = gyrLine(2, 0.2);
        a.resize(a.size() - 2); // lose the CRLF
        s.feed(a + b);
        QCOMPARE(int(s.counters.good), 2);
    }
    void gyrCorruptionIsCountedNeverAccepted() {
        // Flip one byte in each of 200 lines (fixed seed): every flip is detected (XOR8 catches any
        // single-byte change) or breaks the framing, and no corrupted value is ever delivered.
        std::mt19937 rng(42);
        GyrStream s;
        int corrupted = 0;
        for (int i = 0; i < 200; ++i) {
            std::string line = gyrLine(1000u * i, 0.000123 * i);
            if (i % 2 == 1) {
                std::uniform_int_distribution<std::size_t> pos(1, line.size() - 3);
                std::uniform_int_distribution<int> val(32, 126);
                const std::size_t p = pos(rng);
                char c;
                do
                    c = static_cast<char>(val(rng));
                while (c == line[p]);
                line[p] = c;
                ++corrupted;
            }
            s.feed(line);
        }
        QCOMPARE(int(s.counters.good), 100);
        QVERIFY(s.counters.bad + s.counters.ignored >= 1);
        for (const auto& f : s.frames)
            QCOMPARE(f.t_us % 2000u, 0u); // only the even (clean) lines came through
        QCOMPARE(int(s.counters.good + s.counters.bad) <= 200 + corrupted, true);
    }
    void countersByReason() {
        FrameCounters c;
        c.count(decodeGyr("$GYR,1,0.1,25,0*00"));
        c.count(decodeGyr("$GYR,1,0.1,25,0"));
        c.count(decodeGyr("# comment"));
        c.count(decodeGyr(gyrLine(5, 0.5)));
        QCOMPARE(int(c.good), 1);
        QCOMPARE(int(c.bad), 2);
        QCOMPARE(int(c.ignored), 1);
        QCOMPARE(int(c.errors(DecodeError::ChecksumMismatch)), 1);
        QCOMPARE(int(c.errors(DecodeError::MissingChecksum)), 1);
    }
    void randomBytesNeverCrash() {
        // Quick robustness pass (the fuzz targets run far longer): random bytes and mutated real lines
        // through every decoder; each result is either a value or an error, and errors have names.
        std::mt19937 rng(7);
        const std::string seeds[] = {
            "$GYR,123456,0.00362,-0.00012,25.31,0*55",        "@01 1 OK IDLE -- 1536000:5D",
            "<Idle|MPos:90.000,0.000,0.000|FS:0,0>",          "$VNRRG,01*E15F",
            "G:  -123 GS:0 AX:   12 AY:   -3 AZ: 1000 AS:1F", "12.5,0.001,25"};
        int decoded = 0, rejected = 0;
        for (int i = 0; i < 20000; ++i) {
            std::string s = seeds[i % 6];
            const int edits = 1 + int(rng() % 4);
            for (int e = 0; e < edits; ++e) {
                const std::size_t p = rng() % (s.size() + 1);
                switch (rng() % 3) {
                case 0:
                    if (p < s.size())
                        s[p] = static_cast<char>(rng() % 256);
                    break;
                case 1:
                    s.insert(s.begin() + long(p), static_cast<char>(rng() % 256));
                    break;
                default:
                    s.erase(p, 1 + rng() % 3);
                }
            }
            const auto count = [&](bool ok, const char* name) {
                QVERIFY(name != nullptr);
                (ok ? decoded : rejected)++;
            };
            auto g = decodeGyr(s);
            count(g.ok(), decodeErrorName(g.error));
            auto z = decodeZaber(s);
            count(z.ok(), decodeErrorName(z.error));
            auto r = decodeGrbl(s);
            count(r.ok(), decodeErrorName(r.error));
            auto v = decodeVn(s);
            count(v.ok(), decodeErrorName(v.error));
            if (v.ok()) {
                (void)parseVnYmr(*v.value);
                (void)parseVnImu(*v.value);
            }
            auto m = decodeMurata(s);
            count(m.ok(), decodeErrorName(m.error));
            auto c = decodeCsvGyro(s);
            count(c.ok(), decodeErrorName(c.error));
        }
        QVERIFY(rejected > decoded); // most mutations must be caught
        QVERIFY(decoded > 0);        // but some survive (e.g. edits in data that keep the line valid)
    }
};

int runStreamTests(int argc, char** argv) {
    TestCodecStreams t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_codec_streams.moc"
