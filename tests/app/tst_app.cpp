#include "app/gui/main_window.h"
#include "core/version.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {
struct Result {
    int exitCode;
    QString out;
    QString err;
};
Result runExe(const QString& exe, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(exe, args);
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, QStringLiteral("timed out")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}
} // namespace

class TestApp : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true); // QSettings go to a throw-away place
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
        const Result r = runExe(exe, {QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
        const QString expected = QString::fromStdString(northseek::versionLine(name.toStdString())) + "\n";
        QCOMPARE(r.out, expected);
        QVERIFY(r.out.contains(QString::fromLatin1(northseek::gitRevision())));
    }
    void helpTexts_data() { versionLines_data(); }
    void helpTexts() {
        QFETCH(QString, exe);
        const Result r = runExe(exe, {QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(QStringLiteral("Usage:")), qPrintable(r.out));
        QVERIFY(r.out.count(QLatin1Char('\n')) >= 4);
    }
    void cliListsEveryCommand() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {QStringLiteral("--help")});
        for (const char* c : {"allan", "analyze", "plan", "run", "simulate", "report"})
            QVERIFY2(r.out.contains(QStringLiteral("  %1 ").arg(QLatin1String(c))), c);
    }
    void cliSubcommandHelp() {
        const Result r = runExe(QStringLiteral(NORTHSEEK_CLI_EXE), {QStringLiteral("allan"), QStringLiteral("--help")});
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
    void mainWindowShows() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.windowTitle().contains(QStringLiteral("NorthSeek")));
    }
};

QTEST_MAIN(TestApp)
#include "tst_app.moc"
