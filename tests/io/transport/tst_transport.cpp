// SerialLink and CommandQueue over real pseudo-terminals: data flow, hang-up detection and reconnection
// through a re-pointed symlink, the no-data watchdog, giving up on a missing port, reply timeouts.
#include "core/io/transport/command_queue.h"
#include "core/io/transport/serial_link.h"
#include "tests/io/transport/pty_pair.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace northseek::io;
using northseek::testing::PtyPair;

class TestTransport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<DeviceState>(); }

    void dataFlowsBothWays() {
        PtyPair pty;
        QVERIFY(pty.open());
        SerialLink link(pty.path(), {});
        QSignalSpy opened(&link, &SerialLink::opened);
        QByteArray got;
        connect(&link, &SerialLink::dataReceived, this, [&](const QByteArray& b) { got += b; });
        link.open();
        QVERIFY(link.isOpen());
        QCOMPARE(opened.count(), 1);
        QCOMPARE(opened.at(0).at(0).toBool(), false);
        pty.write("hello\r\n");
        QTRY_COMPARE_WITH_TIMEOUT(got, QByteArray("hello\r\n"), 2000);
        link.write("/1 get pos\n");
        QCOMPARE(pty.readUntil("\n"), QByteArray("/1 get pos\n"));
    }

    void hangupDetectedWithinOneSecondAndReconnects() {
        QTemporaryDir dir;
        const QString linkPath = dir.filePath(QStringLiteral("gyro"));
        auto pty = std::make_unique<PtyPair>();
        QVERIFY(pty->open());
        QVERIFY(northseek::testing::pointLink(linkPath, pty->path()));
        LinkSettings s;
        s.reconnectMin_s = 0.05;
        s.reconnectMax_s = 0.2;
        SerialLink link(linkPath, s);
        QSignalSpy opened(&link, &SerialLink::opened);
        QSignalSpy lost(&link, &SerialLink::lost);
        QSignalSpy states(&link, &SerialLink::stateChanged);
        link.open();
        QVERIFY(link.isOpen());
        pty->write("x\n");
        QTest::qWait(50);

        QElapsedTimer t;
        t.start();
        pty->close(); // hang-up: Qt 6.4.2 reports ReadError (in a tight loop unless the port is closed)
        QTRY_VERIFY_WITH_TIMEOUT(lost.count() >= 1, 1000);
        const qint64 detectedMs = t.elapsed();
        QVERIFY2(detectedMs < 1000, qPrintable(QStringLiteral("hang-up seen after %1 ms").arg(detectedMs)));
        QVERIFY(!link.isOpen());
        QTest::qWait(300);
        QCOMPARE(lost.count(), 1); // one loss, not one per ReadError
        bool sawReconnecting = false;
        for (const auto& args : states)
            sawReconnecting = sawReconnecting || args.at(0).value<DeviceState>() == DeviceState::Reconnecting;
        QVERIFY(sawReconnecting);

        // The device comes back on a new pty; the link follows the symlink.
        pty = std::make_unique<PtyPair>();
        QVERIFY(pty->open());
        QVERIFY(northseek::testing::pointLink(linkPath, pty->path()));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 2000);
        QCOMPARE(opened.at(1).at(0).toBool(), true);
        QByteArray got;
        connect(&link, &SerialLink::dataReceived, this, [&](const QByteArray& b) { got += b; });
        pty->write("back\n");
        QTRY_COMPARE_WITH_TIMEOUT(got, QByteArray("back\n"), 2000);
    }

    void watchdogDeclaresSilentLinkLost() {
        PtyPair pty;
        QVERIFY(pty.open());
        SerialLink link(pty.path(), {});
        QSignalSpy lost(&link, &SerialLink::lost);
        link.open();
        link.setWatchdog(0.2);
        QElapsedTimer t;
        t.start();
        QTRY_VERIFY_WITH_TIMEOUT(lost.count() == 1, 2000);
        QVERIFY(t.elapsed() >= 180);
        QVERIFY(lost.at(0).at(0).toString().contains(QStringLiteral("no data")));
        // Port still exists: the reopen succeeds.
        QTRY_VERIFY_WITH_TIMEOUT(link.isOpen(), 2000);
    }

    void missingPortFailsAfterGiveUp() {
        LinkSettings s;
        s.reconnectMin_s = 0.05;
        s.reconnectMax_s = 0.1;
        s.giveUpAfter_s = 0.4;
        SerialLink link(QStringLiteral("/dev/does-not-exist-northseek"), s);
        QSignalSpy failed(&link, &SerialLink::failed);
        link.open();
        QVERIFY(!link.isOpen());
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 3000);
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("does not exist")));
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("gave up")));
    }

    void queueMatchesRepliesInOrderAndTimesOut() {
        PtyPair pty;
        QVERIFY(pty.open());
        SerialLink link(pty.path(), {});
        link.open();
        CommandQueue q(&link);
        QSignalSpy timedOut(&q, &CommandQueue::timedOut);
        QStringList log;
        auto cmd = [&](const char* bytes, const char* expect, bool optional) {
            CommandQueue::Command c;
            c.bytes = bytes;
            c.what = QString::fromLatin1(bytes).trimmed();
            c.timeout_s = 0.2;
            c.optional = optional;
            const std::string want = expect;
            c.onLine = [&log, want](std::string_view line) {
                if (line != want)
                    return CommandQueue::Match::NotMine;
                log << QString::fromLatin1(line.data(), int(line.size()));
                return CommandQueue::Match::Done;
            };
            c.onFail = [&log](const QString& why) { log << QStringLiteral("fail: ") + why; };
            q.send(std::move(c));
        };
        cmd("a\n", "A", false);
        cmd("b\n", "B", true);
        cmd("c\n", "C", false);
        QCOMPARE(pty.readUntil("\n"), QByteArray("a\n")); // one in flight at a time
        QVERIFY(!q.offer("unrelated"));
        QVERIFY(q.offer("A"));
        QCOMPARE(pty.readUntil("\n"), QByteArray("b\n"));
        // b is optional: its timeout fails only b.
        QCOMPARE(pty.readUntil("\n", 1000), QByteArray("c\n"));
        QCOMPARE(timedOut.count(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(timedOut.count(), 1, 1000); // c is required: the driver hears of it
        QCOMPARE(log.size(), 3);
        QCOMPARE(log[0], QStringLiteral("A"));
        QVERIFY(log[1].startsWith(QStringLiteral("fail: no reply to 'b'")));
        QVERIFY(log[2].startsWith(QStringLiteral("fail: no reply to 'c' within 0.2 s")));
        QVERIFY(q.idle());
    }
};

QTEST_GUILESS_MAIN(TestTransport)
#include "tst_transport.moc"
