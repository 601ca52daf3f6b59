// The main window as the operator meets it on a small screen, in German, and replaying a session: it fits,
// it can be put back in order, replay draws every plot, readouts follow the UI locale, warnings and notes
// are not lost. Offscreen (the offscreen platform's screen is 800x600, smaller than the 1024x600 target).
#include "app/gui/main_window.h"
#include "app/gui/session_browser.h"
#include "widgets/compass/bubble_level.h"
#include "widgets/compass/compass_dial.h"
#include "widgets/panels/device_panel.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/allan_plot.h"
#include "widgets/plots/heading_convergence_plot.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProcess>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include <cmath>

using northseek::TiltEstimate;
using northseek::widgets::BubbleLevel;

class TestWindow : public QObject {
    Q_OBJECT
    QTemporaryDir work_;
    QString session_; // one short simulated four-position session, recorded once

private slots:
    void initTestCase() {
        QVERIFY(work_.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        const QString plan = work_.filePath(QStringLiteral("plan.json"));
        QFile f(plan);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "Four short", "scheme": "positions", "positions_deg": [0, 90, 180, 270],
                    "dwell_s": 60, "settle_s": 1, "sweeps": 1, "order": "forward", "warmup_s": 0})");
        f.close();
        session_ = work_.filePath(QStringLiteral("session"));
        QProcess cli;
        cli.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                  {QStringLiteral("simulate"), QStringLiteral("--plan"), plan, QStringLiteral("--heading"),
                   QStringLiteral("41.2"), QStringLiteral("--latitude"), QStringLiteral("29.5"),
                   QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--out"), session_});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    }

    // The whole window fits a 1024x600 screen, and opens no larger than the screen it is on.
    void fitsASmallScreen() {
        MainWindow w;
        const QSize min = w.minimumSizeHint();
        QVERIFY2(min.width() <= 1024 && min.height() <= 600,
                 qPrintable(QStringLiteral("minimum %1x%2").arg(min.width()).arg(min.height())));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QRect avail = w.screen()->availableGeometry();
        QVERIFY2(w.width() <= avail.width() && w.height() <= avail.height(),
                 qPrintable(QStringLiteral("window %1x%2 on a %3x%4 screen")
                                .arg(w.width())
                                .arg(w.height())
                                .arg(avail.width())
                                .arg(avail.height())));
        // Small: the bottom plots share one set of tabs instead of three narrow columns.
        QVERIFY(w.width() < MainWindow::kCompactWidth);
        auto* allanDock = w.allanPlot()->parentWidget();
        while (allanDock && !qobject_cast<QDockWidget*>(allanDock))
            allanDock = allanDock->parentWidget();
        QVERIFY(allanDock);
        QVERIFY(!w.tabifiedDockWidgets(static_cast<QDockWidget*>(allanDock)).isEmpty());
    }

    // View > Reset layout brings a closed or floating dock back.
    void resetLayoutRestoresTheDocks() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // The compass shares its dock with the bubble level.
        QWidget* dockOf = w.compass()->parentWidget();
        while (dockOf && !qobject_cast<QDockWidget*>(dockOf))
            dockOf = dockOf->parentWidget();
        auto* compassDock = qobject_cast<QDockWidget*>(dockOf);
        QVERIFY(compassDock);
        compassDock->hide();
        auto* notesDock = qobject_cast<QDockWidget*>(w.notes()->parentWidget());
        QVERIFY(notesDock);
        notesDock->setFloating(true);
        w.resetLayout();
        QVERIFY(compassDock->isVisibleTo(&w));
        QVERIFY(!notesDock->isFloating());
        const QRect avail = w.screen()->availableGeometry();
        QVERIFY(w.width() <= avail.width() && w.height() <= avail.height());
    }

    // --open: the Allan plot with its noise fit and the convergence plot are drawn, the devices are the
    // session's; in German the heading reads with a decimal comma and no event kind stays English.
    void replayDrawsEveryPlotInTheUiLocale() {
        const QLocale before;
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QString err;
        const bool opened = w.openSession(session_, &err);
        const bool done = opened && finished.wait(60000);
        const QString heading = w.compass()->headingText();
        const QString devices = w.devicePanel()->sessionDevicesText();
        const QString planText = w.planPanel()->sessionPlanText();
        QLocale::setDefault(before);
        QVERIFY2(opened, qPrintable(err));
        QVERIFY(done);
        QVERIFY(w.allanPlot()->curvePointCount() >= 4);
        QVERIFY(w.allanPlot()->hasNoiseModel());
        QVERIFY(w.convergencePlot()->estimateCount() >= 2);
        QVERIFY(w.hasResult());
        // "Heading 41,2°" (the translator is not loaded here; the number is the locale's).
        QVERIFY2(QRegularExpression(QStringLiteral("\\d+,\\d")).match(heading).hasMatch(),
                 qPrintable(heading));
        QVERIFY2(!heading.contains(QLatin1Char('.')), qPrintable(heading));
        // `simulate` records the model bench: its true heading, in the UI locale.
        QVERIFY2(devices.contains(QStringLiteral("41,20")), qPrintable(devices));
        // The plan panel shows the session's plan, its shape and caveats, in the UI locale; today's plan
        // (the default preset) stays below for the next run.
        QVERIFY2(planText.contains(QStringLiteral("Four short")), qPrintable(planText));
        QVERIFY2(planText.contains(QStringLiteral("4 positions (0°, 90°, 180°, 270°), 60 s each")),
                 qPrintable(planText));
        QVERIFY2(planText.contains(QStringLiteral("29,5000° N")), qPrintable(planText));
        QVERIFY2(planText.contains(QStringLiteral("forward then back cancels it")), qPrintable(planText));
        QVERIFY(w.planPanel()->plan() && w.planPanel()->plan()->name != QStringLiteral("Four short"));
        // Event kinds come through eventKindDisplayName (translated), one per kind.
        auto* log = w.findChild<QTreeWidget*>();
        QVERIFY(log && log->topLevelItemCount() > 4);
        const QStringList kinds = {MainWindow::eventKindDisplayName(northseek::stream::EventKind::State),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Move),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Position),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Estimate),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Info),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Error),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Fault),
                                   MainWindow::eventKindDisplayName(northseek::stream::EventKind::Recovery)};
        for (int i = 0; i < log->topLevelItemCount(); ++i)
            QVERIFY2(kinds.contains(log->topLevelItem(i)->text(1)),
                     qPrintable(log->topLevelItem(i)->text(1)));
    }

    // A static run's Allan fit saved as a sensor file: it loads as the gyro's sensor, with the simulated
    // gyro's angle random walk (scc1300: 0.45 deg/sqrt(h)) within the fit's reach of 30 min of data.
    // --open of a three-axis IMU session (issue 17): the rate plot has the x, y and z traces, the
    // rate-vs-angle plot y's means on their own sinusoid, and the bubble level the simulated 0.5 deg tilt
    // within its sigma; a single-axis session shows no level.
    void replayOfAnImuSessionDrawsEveryAxisAndTheTilt() {
        const QString sensor = work_.filePath(QStringLiteral("tilted-fog.json"));
        QFile f(sensor);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"preset": "fog", "tilt_deg": 0.5, "tilt_azimuth_deg": 30})");
        f.close();
        const QString dir = work_.filePath(QStringLiteral("imu-session"));
        QProcess cli;
        cli.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                  {QStringLiteral("simulate"), QStringLiteral("--imu"), QStringLiteral("--plan"),
                   work_.filePath(QStringLiteral("plan.json")), QStringLiteral("--sensor"), sensor,
                   QStringLiteral("--heading"), QStringLiteral("41.2"), QStringLiteral("--latitude"),
                   QStringLiteral("60"), QStringLiteral("--seed"), QStringLiteral("3"),
                   QStringLiteral("--out"), dir});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QString err;
        QVERIFY2(w.openSession(dir, &err), qPrintable(err));
        QVERIFY(finished.wait(60000));
        w.rateTimePlot()->replotNow();
        QCOMPARE(w.rateTimePlot()->axisCount(), 3);
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(w.rateTimePlot()->drawnAxisPoints(axis, false) > 0 &&
                    w.rateTimePlot()->drawnAxisPoints(axis, true) > 0);
        QCOMPARE(w.rateAnglePlot()->axisCount(), 2);
        QCOMPARE(w.rateAnglePlot()->positionCount(1), std::size_t(4));
        const BubbleLevel* level = w.bubbleLevel();
        QVERIFY(!level->isHidden() && level->hasTilt() && level->isLevelled());
        const TiltEstimate& t = level->tilt();
        QVERIFY2(std::fabs(t.deg - 0.5) <= std::max(3.0 * t.sigma_deg, 1e-3),
                 qPrintable(QStringLiteral("%1 +- %2").arg(t.deg).arg(t.sigma_deg)));
        QVERIFY2(std::fabs(t.azimuth_deg - 30.0) <= 3.0 * t.azimuth_sigma_deg + 0.5,
                 qPrintable(QStringLiteral("%1 +- %2").arg(t.azimuth_deg).arg(t.azimuth_sigma_deg)));
        QVERIFY2(level->magnitudeText().contains(QStringLiteral("0.5")) ||
                     level->magnitudeText().contains(QStringLiteral("0.49")),
                 qPrintable(level->magnitudeText()));

        MainWindow plain;
        QSignalSpy plainFinished(&plain, &MainWindow::runFinished);
        QVERIFY2(plain.openSession(session_, &err), qPrintable(err));
        QVERIFY(plainFinished.wait(60000));
        QVERIFY(plain.bubbleLevel()->isHidden());
        QCOMPARE(plain.rateTimePlot()->axisCount(), 1);
        QCOMPARE(plain.rateAnglePlot()->axisCount(), 1);
    }

    void staticRunSavesASensorFile() {
        const QString plan = work_.filePath(QStringLiteral("static.json"));
        QFile f(plan);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "Static short", "scheme": "static", "duration_s": 1800})");
        f.close();
        const QString dir = work_.filePath(QStringLiteral("static-session"));
        QProcess cli;
        cli.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                  {QStringLiteral("simulate"), QStringLiteral("--plan"), plan, QStringLiteral("--heading"),
                   QStringLiteral("0"), QStringLiteral("--latitude"), QStringLiteral("29.5"),
                   QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--out"), dir});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        MainWindow w;
        QString err;
        QVERIFY(!w.saveSensorFile(work_.filePath(QStringLiteral("none.json")), &err)); // no run yet
        QVERIFY(!err.isEmpty());
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QVERIFY2(w.openSession(dir, &err), qPrintable(err));
        QVERIFY(finished.wait(60000));
        const QString file = work_.filePath(QStringLiteral("my-gyro.json"));
        QVERIFY2(w.saveSensorFile(file, &err), qPrintable(err));
        QCOMPARE(w.devicePanel()->sensorName(), QFileInfo(file).absoluteFilePath());
        const double arw = w.devicePanel()->sensorNoise().arw_deg_per_sqrt_h;
        QVERIFY2(std::fabs(arw - 0.45) < 0.45 * 0.3, qPrintable(QString::number(arw)));
        QFile saved(file);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(saved.readAll()).object();
        QCOMPARE(o.value(QStringLiteral("name")).toString(), QStringLiteral("my-gyro"));
        QVERIFY(std::fabs(o.value(QStringLiteral("rate_hz")).toDouble() - 100.0) < 1e-6);
        QVERIFY(!w.saveSensorFile(work_.filePath(QStringLiteral("no/such/dir/x.json")), &err));
        QVERIFY2(err.startsWith(QStringLiteral("cannot write")), qPrintable(err));
    }

    // The session browser lists the recorded session with its plan, state and result; comparing it with a
    // copy of itself gives a difference of exactly 0.
    void sessionBrowserListsAndCompares() {
        const QString copy = work_.filePath(QStringLiteral("browse/copy"));
        QVERIFY(QDir().mkpath(copy));
        QFile::remove(QDir(copy).filePath(QStringLiteral("session.json")));
        QVERIFY(QFile::copy(QDir(session_).filePath(QStringLiteral("session.json")),
                            QDir(copy).filePath(QStringLiteral("session.json"))));
        QVERIFY(QDir().mkpath(work_.filePath(QStringLiteral("browse/not-a-session"))));
        SessionBrowser b({work_.filePath(QStringLiteral("browse"))}, {session_});
        QCOMPARE(b.sessionCount(), 2);
        SessionSummary s;
        QVERIFY(SessionBrowser::readSummary(session_, &s));
        QCOMPARE(s.plan, QStringLiteral("Four short"));
        QCOMPARE(s.state, QStringLiteral("done"));
        QVERIFY(s.start.isValid());
        QVERIFY(!s.results.isEmpty() && s.results[0].valid);
        QVERIFY2(s.resultText().endsWith(QStringLiteral("(fit)")), qPrintable(s.resultText()));
        QVERIFY(!SessionBrowser::readSummary(work_.filePath(QStringLiteral("browse/not-a-session")), &s));
        b.select({QDir(session_).absolutePath(), QDir(copy).absolutePath()});
        const QString text = b.comparison();
        QVERIFY2(text.contains(QStringLiteral("= 0.000° ± ")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("(0.0 σ)")), qPrintable(text));
    }

    // Notes typed after the run go into session.json; until then the window knows they are unsaved.
    void notesAfterTheRunAreSaved() {
        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QString err;
        QVERIFY2(w.openSession(session_, &err), qPrintable(err));
        QVERIFY(finished.wait(60000));
        QVERIFY(!w.hasUnsavedNotes());
        w.notes()->setPlainText(QStringLiteral("gyro warm, door open"));
        QVERIFY(w.hasUnsavedNotes());
        QVERIFY2(w.saveNotes(&err), qPrintable(err));
        QVERIFY(!w.hasUnsavedNotes());
        QFile sj(QDir(session_).filePath(QStringLiteral("session.json")));
        QVERIFY(sj.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(sj.readAll()).object();
        QCOMPARE(o.value(QLatin1String("notes")).toString(), QStringLiteral("gyro warm, door open"));
        QVERIFY(o.contains(QLatin1String("results"))); // the rest of the file is kept
        // Without a session the notes cannot be kept, and the window says so.
        MainWindow fresh;
        fresh.notes()->setPlainText(QStringLiteral("nowhere to go"));
        QVERIFY(fresh.hasUnsavedNotes());
        QVERIFY(!fresh.saveNotes(&err));
        QVERIFY(!err.isEmpty());
    }

    // A "warning:" event changes the result: replayed from events.csv, it becomes the banner and the
    // heading's caveat; a session without one shows neither.
    void warningEventIsABannerAndACaveat() {
        const QString copy = work_.filePath(QStringLiteral("warned"));
        QVERIFY(QDir().mkpath(copy));
        for (const char* name : {"session.json", "samples.csv", "events.csv"})
            QVERIFY(QFile::copy(QDir(session_).filePath(QLatin1String(name)),
                                QDir(copy).filePath(QLatin1String(name))));
        {
            QFile ev(QDir(copy).filePath(QStringLiteral("events.csv")));
            QVERIFY(ev.open(QIODevice::Append));
            ev.write(
                "1.5,2026-12-17T18:18:46.894Z,info,,\"warning: expect a heading bias of degrees that the "
                "sigma does not include\"\n");
        }
        MainWindow plain;
        QSignalSpy plainDone(&plain, &MainWindow::runFinished);
        QString err;
        QVERIFY2(plain.openSession(session_, &err), qPrintable(err));
        QVERIFY(plainDone.wait(60000));
        QVERIFY(plain.resultWarning().isEmpty());
        QVERIFY(plain.compass()->caveat().isEmpty());

        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QVERIFY2(w.openSession(copy, &err), qPrintable(err));
        QVERIFY(finished.wait(60000));
        QVERIFY2(w.resultWarning().startsWith(QStringLiteral("expect a heading bias")),
                 qPrintable(w.resultWarning()));
        QVERIFY(!w.compass()->caveat().isEmpty());
        QVERIFY(w.hasResult()); // the caveat goes with the heading, it does not replace it
    }

    // A run without Earth-rate signal (the gyro's scale factor -100 %: the table turns, the axis sees
    // nothing): the banner says "No heading" with the reason and the compass shows no heading (issue #15).
    void noSignalSessionIsANoHeadingBanner() {
        const QString sensor = work_.filePath(QStringLiteral("nosignal.json"));
        QFile f(sensor);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "no-signal", "rate_hz": 20, "scale_factor_ppm": -1000000,
                    "noise": {"arw_deg_per_sqrt_h": 0.45, "bias_instability_deg_per_h": 1.0}})");
        f.close();
        const QString dir = work_.filePath(QStringLiteral("nosignal"));
        QProcess cli;
        cli.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                  {QStringLiteral("simulate"), QStringLiteral("--plan"),
                   work_.filePath(QStringLiteral("plan.json")), QStringLiteral("--sensor"), sensor,
                   QStringLiteral("--heading"), QStringLiteral("41.2"), QStringLiteral("--latitude"),
                   QStringLiteral("29.5"), QStringLiteral("--out"), dir});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        MainWindow w;
        QSignalSpy finished(&w, &MainWindow::runFinished);
        QString err;
        QVERIFY2(w.openSession(dir, &err), qPrintable(err));
        QVERIFY(finished.wait(60000));
        QVERIFY2(w.resultWarning().startsWith(QStringLiteral("No heading: no Earth-rate signal")),
                 qPrintable(w.resultWarning()));
        QVERIFY(!w.hasResult());
        QVERIFY(!w.lastEstimate().valid);
        QVERIFY(w.allanPlot()->hasNoiseModel()); // the noise of the run is still shown
    }
};

QTEST_MAIN(TestWindow)
#include "tst_window.moc"
