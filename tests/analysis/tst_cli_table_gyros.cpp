// Issue 17 through the built northseek-cli: several single-axis gyros on one table (simulate --gyro writes
// their columns, analyze fuses them with their own noise models, --json lists each gyro), and the planner's
// axis count checked against simulate --imu runs. Usage and input errors are one line.
#include "tests/experiment/cli_run.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using nstest::runCli;

namespace {

// A white-noise gyro (no bias instability): its sigma follows from the plan alone, so the figures below are
// closed forms, not seeds.
QString writeSensor(const QString& dir, const QString& name, double arw) {
    const QJsonObject o{{"name", name},
                        {"rate_hz", 50},
                        {"noise", QJsonObject{{"arw_deg_per_sqrt_h", arw},
                                              {"bias_instability_deg_per_h", 0},
                                              {"rrw_deg_per_h_per_sqrt_h", 0},
                                              {"quantization_deg", 0},
                                              {"rate_ramp_deg_per_h2", 0}}}};
    const QString path = dir + "/" + name + ".json";
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QJsonDocument(o).toJson());
    return path;
}

QJsonObject jsonOf(const nstest::CliResult& r) {
    return QJsonDocument::fromJson(r.out).object();
}

double signedDiff(double a, double b) {
    return std::remainder(a - b, 360.0);
}

// The horizontal Earth rate (deg/s) at a latitude (WGS84 rate), and the four-position closed form with T
// seconds of dwells: sigma = ARW sqrt(2 / T) / A (METHOD.md section 4).
double horizontalEarthDps(double latDeg) {
    return 7.2921150e-5 * 180.0 / M_PI * std::cos(latDeg * M_PI / 180.0);
}
double closedFormDeg(double arwDegPerSqrtH, double dwellTotalS, double latDeg) {
    const double arw = arwDegPerSqrtH / 60.0 * M_PI / 180.0; // rad/sqrt s
    return arw * std::sqrt(2.0 / dwellTotalS) / (horizontalEarthDps(latDeg) * M_PI / 180.0) * 180.0 / M_PI;
}

bool oneLine(const QByteArray& err) {
    return !err.trimmed().isEmpty() && !err.trimmed().contains('\n');
}

} // namespace

class TstCliTableGyros : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        quiet_ = writeSensor(tmp_.path(), "quiet", 0.45);
        noisy_ = writeSensor(tmp_.path(), "noisy", 0.9);
        QVERIFY(!quiet_.isEmpty() && !noisy_.isEmpty());
    }

    // Two gyros of 0.45 and 0.9 deg/sqrt h, 90 deg apart on a four-position table: the log has rate_b_dps
    // and its azimuth line; analyze fuses both (from the metadata alone), each with its own model given,
    // and the fused sigma is the inverse-variance combination of the two alone.
    void twoGyrosFuseByInverseVariance() {
        const QString log = tmp_.path() + "/two.csv";
        const auto sim =
            runCli({"simulate", "--plan", "four-position", "--heading", "30", "--latitude", "30", "--sensor",
                    quiet_, "--gyro", "b=90," + noisy_, "--seed", "4", "--out", log});
        QVERIFY2(sim.exitCode == 0, sim.err.constData());
        QFile f(log);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains("# gyro_b_azimuth_deg: 90\n"));
        QVERIFY(text.contains("t_s,rate_dps,table_deg,temp_c,phase,position,rate_b_dps\n"));

        const auto fused = runCli({"analyze", log, "--sensor", quiet_, "--gyro", "b=90," + noisy_, "--json"});
        QVERIFY2(fused.exitCode == 0, fused.err.constData());
        const QJsonObject e = jsonOf(fused);
        QCOMPARE(e["axes"].toArray(), (QJsonArray{"x", "b"}));
        const QJsonArray per = e["per_axis"].toArray();
        QCOMPARE(per.size(), 2);
        QCOMPARE(per[1].toObject()["axis"].toString(), QString("b"));
        QCOMPARE(per[1].toObject()["azimuth_deg"].toDouble(), 90.0);
        // The estimator's sigma is the (c, s) spread across the fitted vector over the smaller of the fitted
        // and the true amplitude (heading_components.cpp); times that over the true one it is the closed
        // form: each gyro alone ARW sqrt(2 / T) / A, fused the inverse-variance sum, 0.45 / sqrt(1.25) of x
        // alone.
        const double t = e["total_time_s"].toDouble();
        const double sx = closedFormDeg(0.45, t, 30.0), sb = closedFormDeg(0.9, t, 30.0);
        const double combined = 1.0 / std::sqrt(1.0 / (sx * sx) + 1.0 / (sb * sb));
        const double sigma = e["sigma_deg"].toDouble();
        const double atTrueAmplitude = sigma *
                                       std::min(e["amplitude_dps"].toDouble(), horizontalEarthDps(30.0)) /
                                       horizontalEarthDps(30.0);
        QVERIFY2(std::fabs(atTrueAmplitude / combined - 1.0) < 0.01,
                 qPrintable(QString("%1 vs %2").arg(atTrueAmplitude).arg(combined)));
        QVERIFY(std::fabs(signedDiff(e["heading_deg"].toDouble(), 30.0)) < 4.0 * sigma);
        const QJsonObject g = e["gyros"].toArray().at(0).toObject();
        QCOMPARE(g["name"].toString(), QString("b"));
        QCOMPARE(g["column"].toString(), QString("rate_b_dps"));
        QCOMPARE(g["azimuth_from"].toString(), QString("--gyro"));
        QCOMPARE(g["noise"].toObject()["arw_deg_per_sqrt_h"].toDouble(), 0.9);

        // The metadata alone: b fused at 90 deg, weighted by its own scatter (no model given for it).
        const auto meta = runCli({"analyze", log, "--sensor", quiet_, "--json"});
        QVERIFY2(meta.exitCode == 0, meta.err.constData());
        QCOMPARE(jsonOf(meta)["axes"].toArray(), (QJsonArray{"x", "b"}));
        QCOMPARE(jsonOf(meta)["gyros"].toArray().at(0).toObject()["azimuth_from"].toString(),
                 QString("metadata"));
        QVERIFY(jsonOf(meta)["gyros"].toArray().at(0).toObject()["noise"].isNull());

        // --axes x: the x gyro alone, its own closed-form sigma, and a note that b was left out.
        const auto x = runCli({"analyze", log, "--sensor", quiet_, "--axes", "x", "--json"});
        QVERIFY2(x.exitCode == 0, x.err.constData());
        QCOMPARE(jsonOf(x)["axes"].toArray(), QJsonArray{"x"});
        const double xAlone = jsonOf(x)["sigma_deg"].toDouble() *
                              std::min(jsonOf(x)["amplitude_dps"].toDouble(), horizontalEarthDps(30.0)) /
                              horizontalEarthDps(30.0);
        QVERIFY2(std::fabs(xAlone / sx - 1.0) < 0.01, qPrintable(QString::number(xAlone / sx)));
        QVERIFY(x.out.contains("table gyros are not used"));
        // The readable form names every axis fused.
        const auto text2 = runCli({"analyze", log, "--sensor", quiet_, "--gyro", "b=90," + noisy_});
        QVERIFY(text2.out.contains("axes x+b fused (x alone"));
    }

    // The short Monte Carlo through the files (the long one: tst_table_gyros_soak): the fused heading's
    // error over its sigma has rms near 1 over seeds and headings (8 runs: a loose band; the numbers are
    // the analysis test's, this checks the path through the CSV).
    void monteCarloThroughTheFiles() {
        double z2 = 0.0;
        const int runs = 8;
        for (int k = 0; k < runs; ++k) {
            const double heading = 45.0 * k + 7.0;
            const QString log = tmp_.path() + QString("/mc%1.csv").arg(k);
            const auto sim =
                runCli({"simulate", "--plan", "four-position", "--heading", QString::number(heading),
                        "--latitude", "45", "--sensor", quiet_, "--gyro", "b=135," + noisy_, "--seed",
                        QString::number(100 + k), "--out", log});
            QVERIFY2(sim.exitCode == 0, sim.err.constData());
            const auto a =
                runCli({"analyze", log, "--sensor", quiet_, "--gyro", "b=135," + noisy_, "--json"});
            QVERIFY2(a.exitCode == 0, a.err.constData());
            const double z =
                signedDiff(jsonOf(a)["heading_deg"].toDouble(), heading) / jsonOf(a)["sigma_deg"].toDouble();
            z2 += z * z;
        }
        const double rms = std::sqrt(z2 / runs);
        qInfo("%d simulate/analyze runs: rms error / sigma %.3f", runs, rms);
        QVERIFY2(rms > 0.3 && rms < 1.9, qPrintable(QString::number(rms))); // chi2(8) 99.8 % band
    }

    // One-line refusals: a gyro column without an azimuth, a --gyro naming a column the log lacks, a
    // reserved or malformed name, --gyro into a session folder.
    void badGyrosAreOneLine() {
        // A two-gyro log without its azimuth line, the column renamed: nothing says where gyro c points.
        const QString two = tmp_.path() + "/src.csv", log = tmp_.path() + "/bare.csv";
        const auto sim = runCli({"simulate", "--plan", "four-position", "--heading", "10", "--latitude", "30",
                                 "--sensor", quiet_, "--gyro", "b=90", "--seed", "9", "--out", two});
        QVERIFY2(sim.exitCode == 0, sim.err.constData());
        {
            QFile in(two), out(log);
            QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            QByteArray text = in.readAll();
            text.replace("# gyro_b_azimuth_deg: 90\n", "").replace("rate_b_dps", "rate_c_dps");
            out.write(text);
        }
        const auto noAz = runCli({"analyze", log});
        QCOMPARE(noAz.exitCode, 3);
        QVERIFY2(noAz.err.contains("rate_c_dps is a gyro without an azimuth (give --gyro c=AZIMUTH_DEG"),
                 noAz.err.constData());
        QVERIFY(oneLine(noAz.err));
        QCOMPARE(runCli({"analyze", log, "--gyro", "c=90"}).exitCode, 0);
        const auto missing = runCli({"analyze", log, "--gyro", "c=90", "--gyro", "q=45"});
        QCOMPARE(missing.exitCode, 3);
        QVERIFY2(missing.err.contains("rate_q_dps"), missing.err.constData());
        QVERIFY(oneLine(missing.err));
        for (const QString& bad :
             {QString("x=0"), QString("b"), QString("b=east"), QString("b c=1"), QString("b=1,")}) {
            const auto r = runCli({"analyze", log, "--gyro", bad});
            QVERIFY2(r.exitCode == 2, qPrintable(bad));
            QVERIFY(oneLine(r.err));
        }
        const auto session = runCli({"simulate", "--plan", "four-position", "--heading", "0", "--latitude",
                                     "30", "--gyro", "b=90", "--out", tmp_.path() + "/dir"});
        QCOMPARE(session.exitCode, 2);
        QVERIFY(session.err.contains("FILE.csv only"));
        const auto sensor = runCli({"simulate", "--plan", "four-position", "--heading", "0", "--latitude",
                                    "30", "--gyro", "b=90,nosuch", "--out", tmp_.path() + "/s.csv"});
        QCOMPARE(sensor.exitCode, 3);
        QVERIFY(oneLine(sensor.err));
    }

    // plan --axes: two equal axes divide the joint-fit schemes' sigma by sqrt 2 and leave two-position (the
    // quietest axis at its best heading) and continuous (x alone) as they were; --axis-sensor combines
    // different models; the JSON says the count.
    void planKnowsTheAxes() {
        auto plan = [&](const QStringList& extra) {
            const auto r =
                runCli(QStringList{"plan", "--sensor", quiet_, "--latitude", "30", "--json"} + extra);
            return r.exitCode == 0 ? jsonOf(r) : QJsonObject{};
        };
        const QJsonObject one = plan({}), two = plan({"--axes", "2"}),
                          mixed = plan({"--axis-sensor", noisy_});
        QCOMPARE(one["axes"].toInt(), 1);
        QCOMPARE(two["axes"].toInt(), 2);
        QCOMPARE(mixed["axes"].toInt(), 2);
        for (int i = 0; i < one["schemes"].toArray().size(); ++i) {
            const QJsonObject a = one["schemes"].toArray()[i].toObject(),
                              b = two["schemes"].toArray()[i].toObject(),
                              m = mixed["schemes"].toArray()[i].toObject();
            const double s1 = a["sigma_deg_at_time"].toDouble();
            // Two-position: the quietest axis' best-heading figure (unchanged here); continuous: x alone.
            const bool fused =
                a["scheme"].toString() != "two-position" && a["scheme"].toString() != "continuous";
            QCOMPARE(b["axes"].toInt(), a["scheme"].toString() == "continuous" ? 1 : 2);
            QVERIFY(std::fabs(b["sigma_deg_at_time"].toDouble() / s1 - (fused ? 1.0 / std::sqrt(2.0) : 1.0)) <
                    1e-9);
            QVERIFY(std::fabs(m["sigma_deg_at_time"].toDouble() / s1 -
                              (fused ? 1.0 / std::sqrt(1.25) : 1.0)) < 1e-9);
        }
        const auto clash =
            runCli({"plan", "--sensor", quiet_, "--latitude", "30", "--axes", "3", "--axis-sensor", noisy_});
        QCOMPARE(clash.exitCode, 2);
        QVERIFY(oneLine(clash.err));
        QCOMPARE(runCli({"plan", "--sensor", quiet_, "--latitude", "30", "--axes", "0"}).exitCode, 2);
    }

    // The planner's two-axis prediction against simulate --imu runs of a four-position plan analysed with
    // the sensor's model: within 20 % of the reported sigma (white noise: it is the closed form, so much
    // closer), and the fused runs' rms error within the Monte Carlo band of it.
    void planPredictsImuRuns() {
        double z2 = 0.0;
        const int runs = 4;
        for (int k = 0; k < runs; ++k) {
            const double heading = 20.0 + 80.0 * k;
            const QString log = tmp_.path() + QString("/imu%1.csv").arg(k);
            const auto sim = runCli({"simulate", "--plan", "four-position", "--imu", "--heading",
                                     QString::number(heading), "--latitude", "30", "--sensor", quiet_,
                                     "--seed", QString::number(50 + k), "--out", log});
            QVERIFY2(sim.exitCode == 0, sim.err.constData());
            const auto a = runCli({"analyze", log, "--sensor", quiet_, "--json"});
            QVERIFY2(a.exitCode == 0, a.err.constData());
            const QJsonObject e = jsonOf(a);
            QCOMPARE(e["axes"].toArray(), (QJsonArray{"x", "y"}));
            // The plan's time: the dwells the fit used (moves cost nothing here).
            const auto p =
                runCli({"plan", "--sensor", quiet_, "--latitude", "30", "--axes", "2", "--overhead-s", "0",
                        "--time-s", QString::number(e["total_time_s"].toDouble()), "--json"});
            QVERIFY2(p.exitCode == 0, p.err.constData());
            const QJsonObject four = jsonOf(p)["schemes"].toArray()[1].toObject();
            QCOMPARE(four["scheme"].toString(), QString("four-position"));
            // At the true amplitude (the estimator divides by min(fitted, true)).
            const double predicted = four["sigma_deg_at_time"].toDouble();
            const double sigma = e["sigma_deg"].toDouble() *
                                 std::min(e["amplitude_dps"].toDouble(), horizontalEarthDps(30.0)) /
                                 horizontalEarthDps(30.0);
            QVERIFY2(std::fabs(sigma / predicted - 1.0) < 0.2,
                     qPrintable(QString("%1 vs %2").arg(sigma).arg(predicted)));
            const double z = signedDiff(e["heading_deg"].toDouble(), heading) / predicted;
            z2 += z * z;
            if (k == 0)
                qInfo("simulate --imu four-position: sigma %.4f deg, plan --axes 2 predicts %.4f", sigma,
                      predicted);
        }
        QVERIFY2(std::sqrt(z2 / runs) < 2.1,
                 qPrintable(QString::number(std::sqrt(z2 / runs)))); // chi2(4) 99.9 %
    }

private:
    QTemporaryDir tmp_;
    QString quiet_, noisy_;
};

QTEST_GUILESS_MAIN(TstCliTableGyros)
#include "tst_cli_table_gyros.moc"
