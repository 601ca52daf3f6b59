#include "app/gui/main_window.h"
#include "core/version.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>

#include <QFileInfo>
#include <QPlainTextEdit>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {
struct Result {
    int exitCode;
    QString out;
    QString err;
};
// display false: no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM at all, as over ssh or in a script.
Result runExe(const QString& exe, const QStringList& args, bool display = true) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    if (!display)
        for (const char* v : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
            env.remove(QLatin1String(v));
    p.setProcessEnvironment(env);
    p.start(exe, args);
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, QStringLiteral("timed out")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
} // namespace

class TestApp : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true); // QSettings go to a throw-away place
        QCoreApplication::setOrganizationName(QStringLiteral("NorthSeekTest"));
        QSettings().clear();
        QVERIFY(work_.isValid());
    }
    void versionLines_data() {
        QTest::addColumn<QString>("exe");
        QTest::addColumn<QString>("name");
        QTest::newRow("gui") << QStringLiteral(NORTHSEEK_GUI_EXE) << QStringLiteral("northseek");
        QTest::newRow("cli") << QStringLiteral(NORTHSEEK_CLI_EXE) << QStringLiteral("northseek-cli");
        QTest::newRow("sim") << QStringLiteral(NORTHSEEK_SIM_EXE) << QStringLiteral("northseek-sim");
    }
    void versionLines() {
        QFETCH(QString, exe);
        QFETCH(QString, name);
        const Result r = runExe(exe, {QStringLiteral("--version")}, false); // no display needed
        QCOMPARE(r.exitCode, 0);
        const QString expected = QString::fromStdString(northseek::versionLine(name.toStdString())) + "\n";
        QCOMPARE(r.out, expected);
        QVERIFY(r.out.contains(QString::fromLatin1(northseek::gitRevision())));
    }
    void helpTexts_data() { versionLines_data(); }
    void helpTexts() {
        QFETCH(QString, exe);
        const Result r = runExe(exe, {QStringLiteral("--help")}, false); // no display needed
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("Usage:")), qPrintable(r.out));
        QVERIFY(r.out.count(QLatin1Char('\n')) >= 4);
    }
    // Without a display the window cannot open: one line saying what to do, not Qt's plugin paragraph.
    void guiWithoutDisplaySaysWhatToDo() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_GUI_EXE), {QStringLiteral("--simulate")}, false);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith(QStringLiteral("northseek: no display")) && r.err.contains("xvfb-run") &&
                     r.err.count(QLatin1Char('\n')) == 1,
                 qPrintable(r.err));
    }
    void cliListsEveryCommand() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {QStringLiteral("--help")});
        for (const char* c : {"allan", "analyze", "plan", "run", "simulate", "report"})
            QVERIFY2(r.out.contains(QStringLiteral("  %1 ").arg(QLatin1String(c))), c);
    }
    void cliSubcommandHelp() {
        const Result r =
            runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {QStringLiteral("allan"), QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.startsWith(QStringLiteral("Usage: northseek-cli allan")), qPrintable(r.out));
    }
    void cliUnknownCommandIsUsageError() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {QStringLiteral("frobnicate")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.startsWith(QStringLiteral("northseek-cli frobnicate: unknown command")));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    }
    void cliNoArgumentsIsUsageError() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.contains(QStringLiteral("Commands:")));
    }
    void guiSavesScreenshot() {
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("shot.png"));
        const Result r = runExe(QStringLiteral(NORTHSEEK_GUI_EXE),
                                {QStringLiteral("--simulate"), QStringLiteral("--screenshot"), png,
                                 QStringLiteral("--screenshot-after-s"), QStringLiteral("0.5"),
                                 QStringLiteral("--quit-after-screenshot")});
        QCOMPARE(r.exitCode, 0);
        QImage img(png);
        QVERIFY(!img.isNull());
        QVERIFY(img.width() >= 800 && img.height() >= 500);
    }
    void guiOpenPrintsWhenTheSessionIsDrawn() {
        // --open --print-timings --quit-when-drawn (issue 20): the window reads the session, replays it into
        // every view, draws it and quits by itself, saying when on one stderr line whose phases add up.
        QTemporaryDir dir;
        const QString plan = dir.filePath(QStringLiteral("static.json"));
        QFile f(plan);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "Static", "scheme": "static", "duration_s": 120, "settle_s": 0, "warmup_s": 0})");
        f.close();
        const QString session = dir.filePath(QStringLiteral("s"));
        const Result sim =
            runExe(QStringLiteral(NORTHSEEK_CLI_EXE),
                   {QStringLiteral("simulate"), QStringLiteral("--plan"), plan, QStringLiteral("--heading"),
                    QStringLiteral("30"), QStringLiteral("--latitude"), QStringLiteral("29.5"),
                    QStringLiteral("--rate-hz"), QStringLiteral("200"), QStringLiteral("--out"), session});
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        const Result r = runExe(QStringLiteral(NORTHSEEK_GUI_EXE),
                                {QStringLiteral("--open"), session, QStringLiteral("--print-timings"),
                                 QStringLiteral("--quit-when-drawn")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QRegularExpression line(QStringLiteral(
            R"(northseek: opened (.+), drawn ([0-9.]+) s after start \(window ([0-9.]+) s, read ([0-9.]+) s, )"
            R"(replayed and analysed ([0-9.]+) s, drawn ([0-9.]+) s\), peak ([0-9]+) MB resident)"));
        const QRegularExpressionMatch m = line.match(r.err);
        QVERIFY2(m.hasMatch(), qPrintable(r.err));
        QCOMPARE(m.captured(1), session);
        double phases = 0.0;
        for (int i = 3; i <= 6; ++i)
            phases += m.captured(i).toDouble();
        // Each phase is printed to 0.01 s: their sum is the total within the rounding of five numbers.
        QVERIFY2(std::fabs(phases - m.captured(2).toDouble()) <= 0.03, qPrintable(r.err));
        QVERIFY(m.captured(7).toInt() > 10);
    }
    void guiRejectsBadOptions() {
        Result r =
            runExe(QStringLiteral(NORTHSEEK_GUI_EXE), {QStringLiteral("--accel"), QStringLiteral("-3")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("northseek: --accel must be a number > 0 (got \"-3\")")),
                 qPrintable(r.err));
        r = runExe(QStringLiteral(NORTHSEEK_GUI_EXE),
                   {QStringLiteral("--plan"), QStringLiteral("/no/such/plan.json")});
        QCOMPARE(r.exitCode, 3);
        // One line of ours (Qt may add its own warnings about the environment on other lines).
        const QStringList ours = r.err.split(QLatin1Char('\n')).filter(QStringLiteral("northseek: --plan"));
        QCOMPARE(ours.size(), 1);
        QVERIFY2(ours.first().startsWith(QStringLiteral("northseek: --plan /no/such/plan.json: ")),
                 qPrintable(r.err));
    }

    // A short four-position plan on the simulated bench at 200x: the window runs it end to end, records a
    // session and shows a heading that agrees with the simulated truth.
    void mainWindowRunsSimulatedPlan() {
        MainWindow w;
        runShortPlan(w);
        if (QTest::currentTestFailed())
            return;
        QVERIFY(!w.isRunning());
        QVERIFY(w.hasResult());
        QVERIFY(w.compass()->hasHeading());
        const double truth = w.devicePanel()->simulatedSettings().heading_deg;
        const northseek::HeadingEstimate e = w.lastEstimate();
        double diff = std::fmod(e.heading_deg - truth + 540.0, 360.0) - 180.0;
        QVERIFY2(std::fabs(diff) < 5.0 * e.sigma_deg + 0.5,
                 qPrintable(QStringLiteral("%1 +- %2 vs %3").arg(e.heading_deg).arg(e.sigma_deg).arg(truth)));
        QVERIFY(e.sigma_deg > 0.0 && e.sigma_deg < 30.0);
        QVERIFY(std::fabs(w.compass()->headingDeg() - std::fmod(e.heading_deg + 360.0, 360.0)) < 1e-9);
        QVERIFY(w.compass()->headingText().startsWith(QStringLiteral("Heading ")));
        // Every stream consumer saw the run.
        QVERIFY(w.rateTimePlot()->sampleCount() > 4 * 40 * 50);
        QVERIFY(w.convergencePlot()->estimateCount() >= 1);
        QCOMPARE(w.rateAnglePlot()->positionCount(), std::size_t(4));
        QVERIFY(w.stateText().startsWith(QStringLiteral("done")));
        // The session is on disk, with the operator's notes.
        const QString sessionDir = w.sessionDir();
        QVERIFY(QFileInfo::exists(QDir(sessionDir).filePath(QStringLiteral("samples.csv"))));
        QFile sj(QDir(sessionDir).filePath(QStringLiteral("session.json")));
        QVERIFY(sj.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(sj.readAll()).object().value(QLatin1String("notes")).toString(),
                 QStringLiteral("operator note: test run"));
        QVERIFY(w.recentSessions().contains(sessionDir));
        w.saveSettings(); // (closing would ask; tests don't click)
    }

    // Replaying that session shows the same heading through the same views.
    void replayShowsTheSameHeading() {
        const RecordedSession& recorded = recordedSession();
        if (QTest::currentTestFailed())
            return;
        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QString err;
        QVERIFY2(w.openSession(recorded.dir, &err), qPrintable(err));
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        QVERIFY(w.hasResult());
        QVERIFY2(
            std::fabs(w.lastEstimate().heading_deg - recorded.liveHeading_deg) < 1e-6,
            qPrintable(
                QStringLiteral("%1 vs %2").arg(w.lastEstimate().heading_deg).arg(recorded.liveHeading_deg)));
        QVERIFY(w.rateTimePlot()->sampleCount() > 4 * 40 * 50);
        QCOMPARE(w.notes()->toPlainText(), QStringLiteral("operator note: test run"));
        QString bad;
        QVERIFY(!w.openSession(work_.filePath(QStringLiteral("nothing-here")), &bad));
        QVERIFY(!bad.isEmpty());
    }

    void settingsRoundTrip() {
        {
            MainWindow w;
            w.setSimulated(false);
            w.planPanel()->setLatitudeDeg(-33.8688);
            w.planPanel()->setOutputDir(QStringLiteral("/tmp/ns-sessions"));
            QString err;
            QVERIFY2(w.loadPlan(QStringLiteral("two-position"), &err), qPrintable(err));
            QSettings s;
            s.setValue(QStringLiteral("devices/simulated"), false);
            s.setValue(QStringLiteral("devices/turntable/port"), QStringLiteral("/dev/pts/77"));
            s.setValue(QStringLiteral("devices/gyro/port"), QStringLiteral("/dev/ttyUSB3"));
            s.setValue(QStringLiteral("devices/gyro/protocol"), QStringLiteral("vectornav"));
            s.setValue(QStringLiteral("devices/sensor"), QStringLiteral("adis16495"));
            s.sync();
            w.devicePanel()->loadSettings(s); // typed values appear in the panel ...
            w.saveSettings();                 // ... and are written back with the rest
        }
        MainWindow w2;
        QVERIFY(!w2.devicePanel()->simulated());
        QCOMPARE(w2.planPanel()->latitudeDeg(), -33.8688);
        QCOMPARE(w2.planPanel()->outputDir(), QStringLiteral("/tmp/ns-sessions"));
        QCOMPARE(w2.planPanel()->presetId(), QStringLiteral("two-position"));
        const auto d = w2.devicePanel()->deviceSettings();
        QCOMPARE(d.turntablePort, QStringLiteral("/dev/pts/77"));
        QCOMPARE(d.gyroPort, QStringLiteral("/dev/ttyUSB3"));
        QCOMPARE(d.gyroProtocol, QStringLiteral("vectornav"));
        QCOMPARE(w2.devicePanel()->sensorName(), QStringLiteral("adis16495"));
        QVERIFY(w2.devicePanel()->validate().isEmpty());
        // A hardware run without ports says what to fix.
        QSettings s;
        s.setValue(QStringLiteral("devices/gyro/port"), QString());
        w2.devicePanel()->loadSettings(s);
        QVERIFY(w2.devicePanel()->validate().startsWith(QStringLiteral("Gyro: no port given")));
        QString err;
        QVERIFY(!w2.startRun(&err));
        QVERIFY(err.startsWith(QStringLiteral("Gyro: no port given")));
        QSettings().clear();
    }

    void mainWindowShows() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.windowTitle().contains(QStringLiteral("NorthSeek")));
    }

private:
    struct RecordedSession {
        QString dir;
        double liveHeading_deg = 0.0; // what the window showed when the run ended
    };

    // Runs the short four-position plan in `w`, shown, to its end ("done"); on success keeps the session it
    // recorded for the tests that read one back. Failures are reported in the calling test.
    // 120 s dwells: the simulated gyro's Earth-rate amplitude is then about 7 sigma, far above the d = 3.03
    // below which analyze() reports no signal (with 40 s dwells it was about 4 sigma: one run in ten had no
    // heading).
    void runShortPlan(MainWindow& w) {
        const QString planFile = work_.filePath(QStringLiteral("short.json"));
        QFile f(planFile);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "Short four-position", "scheme": "positions", "positions_deg": [0, 90, 180, 270],
                    "dwell_s": 120, "settle_s": 2, "sweeps": 1, "order": "forward"})");
        f.close();
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.planPanel()->setOutputDir(work_.filePath(QStringLiteral("sessions")));
        w.planPanel()->setLatitudeDeg(29.5);
        w.setSimulated(true);
        w.setAccel(200.0);
        QString err;
        QVERIFY2(w.loadPlan(planFile, &err), qPrintable(err));
        w.notes()->setPlainText(QStringLiteral("operator note: test run"));
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QVERIFY2(w.startRun(&err), qPrintable(err));
        QVERIFY(w.isRunning());
        QVERIFY(!w.startRun(&err)); // one run at a time
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        const QString why = finished.first().at(1).toString() + QStringLiteral(" / ") + w.stateText();
        QVERIFY2(finished.first().at(0).toString() == QStringLiteral("done"), qPrintable(why));
        QVERIFY2(w.hasResult(), qPrintable(why));
        QVERIFY(!w.sessionDir().isEmpty());
        recorded_ = RecordedSession{w.sessionDir(), w.lastEstimate().heading_deg};
    }

    // The session recorded by runShortPlan: the one mainWindowRunsSimulatedPlan left, or, when that test did
    // not run in this process (a single test function run alone), one recorded now.
    const RecordedSession& recordedSession() {
        if (recorded_.dir.isEmpty()) {
            MainWindow w;
            runShortPlan(w);
        }
        return recorded_;
    }

    QTemporaryDir work_;
    RecordedSession recorded_;
};

QTEST_MAIN(TestApp)
#include "tst_app.moc"
