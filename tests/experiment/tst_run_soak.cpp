// Soak (make soak): the paper's full 36-position plan (36 x 180 s, about 2 h of gyro time) through
// `run --sim --accel 200` over the real serial path, at the paper's seven initial headings of its Table 3.
// run's result must equal analyze(session) exactly, and the error stay within 3 sigma.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

class TestRunSoak : public QObject {
    Q_OBJECT
private slots:
    void paperPlanAtSevenHeadings_data() {
        QTest::addColumn<double>("heading");
        for (int h = 0; h <= 180; h += 30)
            QTest::newRow(qPrintable(QString::number(h))) << double(h);
    }
    void paperPlanAtSevenHeadings() {
        QFETCH(double, heading);
        QTemporaryDir tmp;
        QProcess run;
        run.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                  {"run", "--plan", "thirty-six-position", "--sim", "--sim-heading", QString::number(heading),
                   "--sim-seed", QString::number(100 + heading), "--accel", "200", "--latitude", "29.5",
                   "--out", tmp.path(), "--json", "--quiet"});
        QVERIFY(run.waitForFinished(600000));
        QCOMPARE(run.exitCode(), 0);
        const QJsonObject res = QJsonDocument::fromJson(run.readAllStandardOutput()).object();
        QProcess an;
        an.start(QStringLiteral(NORTHSEEK_CLI_EXE),
                 {"analyze", res.value("session_dir").toString(), "--json"});
        QVERIFY(an.waitForFinished(120000));
        QCOMPARE(an.exitCode(), 0);
        const QJsonObject a = QJsonDocument::fromJson(an.readAllStandardOutput()).object();
        for (auto it = a.constBegin(); it != a.constEnd(); ++it)
            if (it.key() != QLatin1String("file") && it.key() != QLatin1String("session_dir"))
                QVERIFY2(res.value(it.key()) == it.value(), qPrintable(it.key()));
        const double err = std::remainder(res.value("heading_deg").toDouble() - heading, 360.0);
        const double sigma = res.value("sigma_deg").toDouble();
        qInfo("truth %6.1f  estimate %8.3f  sigma %6.3f  error %7.3f deg", heading,
              res.value("heading_deg").toDouble(), sigma, err);
        QVERIFY(std::fabs(err) <= 3.0 * sigma); // 7 headings: 3 sigma keeps a false alarm below 2 %
    }
};

QTEST_GUILESS_MAIN(TestRunSoak)
#include "tst_run_soak.moc"
