// core/analysis: analyze() on streams with a known answer, and end to end: one session, every method, the
// same heading from `northseek-cli analyze --method all`, session.json "results" and `northseek-cli report
// --json` (issue #13).
#include "core/analysis/analysis.h"
#include "core/experiment/plan.h"
#include "core/experiment/plan_analysis.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/units.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>

using namespace northseek;
using analysis::Method;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Noise-free dwells of w = A cos(psi + theta) + b (docs/METHOD.md section 2, table angle theta clockwise):
// moves between them, 10 Hz.
std::vector<Sample> positionsStream(double headingDeg, double latitudeDeg,
                                    const std::vector<double>& angles) {
    const double a = units::earthRateDegPerS * std::cos(latitudeDeg * kPi / 180.0);
    std::vector<Sample> out;
    double t = 0.0;
    for (std::size_t k = 0; k < angles.size(); ++k) {
        for (int i = 0; i < 300; ++i) {
            Sample s;
            s.t_s = t;
            t += 0.1;
            s.table_deg = angles[k];
            s.phase = i < 20 ? Phase::Move : Phase::Dwell;
            s.position = static_cast<int>(k);
            // A tiny deterministic ripple so the dwells have a scatter (the fit infers its noise from it).
            s.rate_dps = a * std::cos((headingDeg + angles[k]) * kPi / 180.0) + 0.002 + 1e-6 * ((i % 7) - 3);
            s.seq = out.size();
            out.push_back(s);
        }
    }
    return out;
}

// A static record relabelled as a turntable run (issue #15 "no signal"): the gyro never turned, so the Earth
// rate on its axis is a constant the fit takes for bias and nothing is modulated; the table column claims
// `positions` dwells of dwellS at 0, 360/positions, ... deg with moveS of Move before each.
std::vector<Sample> relabelledStatic(const std::vector<double>& rates, double rateHz, int positions,
                                     double moveS, double dwellS) {
    std::vector<Sample> out;
    const long perMove = std::lround(moveS * rateHz), perDwell = std::lround(dwellS * rateHz);
    std::size_t i = 0;
    for (int k = 0; k < positions && i < rates.size(); ++k)
        for (long j = 0; j < perMove + perDwell && i < rates.size(); ++j, ++i) {
            Sample s;
            s.t_s = static_cast<double>(i) / rateHz;
            s.rate_dps = rates[i];
            s.table_deg = 360.0 / positions * k;
            s.phase = j < perMove ? Phase::Move : Phase::Dwell;
            s.position = k;
            s.seq = i;
            out.push_back(s);
        }
    return out;
}

// The simulated paper gyro (scc1300: ARW 0.45 deg/sqrt h, bias instability 1 deg/h, 0.02 deg/s LSB), static
// at heading `headingDeg`, n samples at its 100 Hz.
std::vector<double> staticScc1300(double headingDeg, long n, std::uint64_t seed) {
    const auto spec = sensorPreset("scc1300");
    noise::GyroModel g(*spec, headingDeg, 29.5, seed);
    std::vector<double> r(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i)
        r[static_cast<std::size_t>(i)] = g.rateAt(static_cast<double>(i) / spec->rate_hz, 0.0, 0.0);
    return r;
}

struct CliResult {
    int code = -1;
    QByteArray out, err;
};

CliResult cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(NORTHSEEK_CLI_EXE), args);
    CliResult r;
    if (!p.waitForFinished(180000)) {
        p.kill();
        p.waitForFinished();
        r.err = "timed out";
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

std::map<QString, QJsonObject> byMethod(const QJsonArray& methods) {
    std::map<QString, QJsonObject> m;
    for (const QJsonValue& v : methods)
        m[v.toObject().value(QLatin1String("method")).toString()] = v.toObject();
    return m;
}

} // namespace

class TestAnalysis : public QObject {
    Q_OBJECT
private slots:
    // Issue #15 Build 4: no method may claim a heading (sigma < 60 deg) on more than 5 % of static records
    // relabelled as turntable runs, with and without the sensor's noise model; every refusal says why.
    void noSignalIsSaidNotShown_data() {
        QTest::addColumn<bool>("withSensor");
        QTest::newRow("no noise model") << false;
        QTest::newRow("sensor noise model") << true;
    }
    void noSignalIsSaidNotShown() {
        QFETCH(bool, withSensor);
        const int logs = 40;
        bool shown = false;
        std::map<std::string, int> claimed, refused;
        std::map<std::string, double> amp2, ampSigma; // sums over the logs
        for (int k = 0; k < logs; ++k) {
            // 36 positions x (2 s move + 18 s dwell) = 12 min at 100 Hz.
            const auto rates = staticScc1300(9.0 * k, 72000, 1000 + static_cast<std::uint64_t>(k));
            const auto samples = relabelledStatic(rates, 100.0, 36, 2.0, 18.0);
            analysis::AnalysisOptions o;
            o.method = Method::All;
            o.latitude_deg = 29.5;
            if (withSensor)
                o.noise = sensorPreset("scc1300")->noise;
            const auto r = analysis::analyze(samples, o);
            QVERIFY2(r.error.empty(), r.error.c_str());
            QCOMPARE(r.estimates.size(), std::size_t(4));
            for (const auto& e : r.estimates) {
                if (e.valid && e.sigma_deg < 60.0)
                    ++claimed[e.method];
                if (!e.valid) {
                    QVERIFY2(!e.error.empty(), e.method.c_str());
                    ++refused[e.method];
                }
                if (!shown)
                    qInfo("%s: %s", e.method.c_str(), e.valid ? "valid" : e.error.c_str());
                amp2[e.method] += e.amplitude_dps * e.amplitude_dps;
                ampSigma[e.method] += e.amplitude_sigma_dps;
            }
            shown = true;
        }
        for (const char* m : {"fit", "two-position", "four-position", "kalman"}) {
            qInfo("%s: claimed a heading on %d of %d no-signal logs, refused %d", m, claimed[m], logs,
                  refused[m]);
            QVERIFY2(claimed[m] <= logs / 20, m);
        }
        // With no signal E|(c, s)|^2 = trace(Sigma): the rms amplitude is sqrt(2) x an honest amplitude sigma
        // (isotropic Sigma); the issue allows 1.6x. Two-position assumes its amplitude, it measures none.
        for (const char* m : {"fit", "four-position", "kalman"}) {
            const double ratio = std::sqrt(amp2[m] / logs) / (ampSigma[m] / logs);
            qInfo("%s: rms amplitude / mean amplitude sigma %.2f", m, ratio);
            QVERIFY2(ratio < 1.6, m);
        }
    }

    // ... while a real run of the same gyro (36 positions x 100 s, 1 h) keeps every method valid.
    void aRealRunOfTheSameGyroStaysValid() {
        const auto spec = sensorPreset("scc1300");
        for (int k = 0; k < 2; ++k) {
            const double heading = 40.0 + 100.0 * k;
            noise::GyroModel g(*spec, heading, 29.5, 77 + static_cast<std::uint64_t>(k));
            const std::vector<Sample> samples =
                nstest::stepPlanSamples(nstest::sweepAngles(36, 1), 5.0, 100.0, 100.0,
                                        [&](double t, double th) { return g.rateAt(t, th, 0.0); });
            analysis::AnalysisOptions o;
            o.method = Method::All;
            o.latitude_deg = 29.5;
            const auto r = analysis::analyze(samples, o);
            for (const auto& e : r.estimates) {
                QVERIFY2(e.valid, (e.method + ": " + e.error).c_str());
                // Two-position cannot tell east from west: either of its solutions.
                double err = std::fabs(std::remainder(e.heading_deg - heading, 360.0));
                for (double alt : e.alternative_headings_deg)
                    err = std::min(err, std::fabs(std::remainder(alt - heading, 360.0)));
                QVERIFY2(err < 5.0 * e.sigma_deg, e.method.c_str());
            }
        }
    }

    void methodNamesRoundTrip() {
        for (Method m : {Method::Default, Method::Fit, Method::TwoPosition, Method::FourPosition,
                         Method::Kalman, Method::Continuous, Method::All})
            QCOMPARE(analysis::parseMethod(analysis::methodName(m)), std::optional<Method>(m));
        QVERIFY(!analysis::parseMethod("Fit"));
        QVERIFY(!analysis::parseMethod(""));
    }

    void fitRecoversTheHeadingOfANoiseFreeStream() {
        for (double heading : {0.0, 30.0, 179.0, 271.5}) {
            analysis::AnalysisOptions o;
            o.latitude_deg = 29.5;
            o.drift = northfinding::DriftModel::None;
            const auto r = analysis::analyze(positionsStream(heading, 29.5, {0, 90, 180, 270, 45, 135}), o);
            QVERIFY2(r.error.empty(), r.error.c_str());
            QCOMPARE(r.estimates.size(), std::size_t(1));
            const HeadingEstimate& e = r.estimates.front();
            QVERIFY2(e.valid, e.error.c_str());
            QCOMPARE(e.method, std::string("fit"));
            QVERIFY2(std::abs(std::remainder(e.heading_deg - heading, 360.0)) < 1e-3,
                     qPrintable(QString::number(e.heading_deg)));
        }
    }

    void allListsEveryMethodInOrder() {
        analysis::AnalysisOptions o;
        o.method = Method::All;
        o.latitude_deg = 29.5;
        const auto r = analysis::analyze(positionsStream(40.0, 29.5, {0, 90, 180, 270}), o);
        QVERIFY(r.error.empty());
        QVERIFY(!r.rotating);
        QStringList names;
        for (const HeadingEstimate& e : r.estimates)
            names << QString::fromStdString(e.method);
        QCOMPARE(names, QStringList({"fit", "two-position", "four-position", "kalman"}));
        QVERIFY(r.best() != nullptr);
        QCOMPARE(r.best()->method, std::string("fit"));
        // Four positions 90 deg apart: the atan2 method is exact on noise-free data.
        QVERIFY(std::abs(std::remainder(r.estimates[2].heading_deg - 40.0, 360.0)) < 1e-3);
    }

    void aContinuousShapeIsAnalysedAsARotation() {
        analysis::AnalysisOptions o;
        o.method = Method::All;
        o.latitude_deg = 29.5;
        o.shape = analysis::RunShape::Continuous;
        const auto r = analysis::analyze(positionsStream(40.0, 29.5, {0, 90, 180, 270}), o);
        QVERIFY(r.rotating);
        QCOMPARE(r.estimates.size(), std::size_t(2));
        QCOMPARE(r.estimates[0].method, std::string("continuous"));
        QCOMPARE(r.estimates[1].method, std::string("kalman"));
    }

    void badInputIsAnErrorNotAHeading() {
        analysis::AnalysisOptions o;
        o.latitude_deg = 95.0;
        auto samples = positionsStream(40.0, 29.5, {0, 90, 180, 270});
        auto r = analysis::analyze(samples, o);
        QVERIFY(!r.error.empty());
        QVERIFY(r.estimates.empty());
        QVERIFY(!r.first().valid);
        o.latitude_deg = 29.5;
        samples[500].rate_dps = std::nan("");
        r = analysis::analyze(samples, o);
        QVERIFY2(r.error.find("sample 500 ") != std::string::npos, r.error.c_str());
        QVERIFY(r.estimates.empty());
        // Issue #14: finite but beyond any gyro (1e308 would overflow every sum on the way to the SVD): an
        // error naming the first such sample, before any estimator runs, for every method.
        samples[500].rate_dps = 0.01;
        samples[700].rate_dps = 1e308;
        samples[900].rate_dps = -2e7;
        o.method = Method::All;
        r = analysis::analyze(samples, o);
        QVERIFY2(r.error.find("sample 700 ") != std::string::npos, r.error.c_str());
        QVERIFY2(r.error.find("not in deg/s?") != std::string::npos, r.error.c_str());
        QVERIFY(r.estimates.empty());
        samples[700].rate_dps = 0.01;
        r = analysis::analyze(samples, o);
        QVERIFY2(r.error.find("sample 900 ") != std::string::npos, r.error.c_str());
        samples[900].rate_dps = 999999.0; // within the bound: analysed (whatever the heading)
        r = analysis::analyze(samples, o);
        QVERIFY2(r.error.empty(), r.error.c_str());
        samples[900].temp_c = 1e300;
        r = analysis::analyze(samples, o);
        QVERIFY2(r.error.find("sample 900 ") != std::string::npos &&
                     r.error.find("temperature") != std::string::npos,
                 r.error.c_str());
    }

    void planDefaultIsTheFitForPositionsPlans() {
        experiment::Plan plan;
        plan.scheme = experiment::Scheme::Positions;
        plan.positions_deg = {0, 90, 180, 270};
        const auto samples = positionsStream(123.0, 45.0, plan.positions_deg);
        const HeadingEstimate viaPlan = experiment::estimateForPlan(plan, samples, 45.0);
        analysis::AnalysisOptions o;
        o.method = Method::Fit;
        o.latitude_deg = 45.0;
        const HeadingEstimate viaFit = analysis::analyze(samples, o).first();
        QVERIFY(viaPlan.valid && viaFit.valid);
        QCOMPARE(viaPlan.method, std::string("fit"));
        QCOMPARE(viaPlan.heading_deg, viaFit.heading_deg);
        QCOMPARE(viaPlan.sigma_deg, viaFit.sigma_deg);
    }

    // One recorded session, three readers: they must agree on every method to 1e-6 deg.
    void analyzeSessionAndReportAgree_data() {
        QTest::addColumn<QString>("plan");
        QTest::addColumn<QString>("sensor");
        // A quiet part, so that every method has a significant Earth-rate amplitude in seconds of simulation
        // (the paper's scc1300 sits near the no-signal threshold on a four-position run).
        QTest::newRow("four-position, recorded sensor") << "four-position"
                                                        << "adis16495";
        QTest::newRow("continuous") << "continuous"
                                    << "adis16495";
    }
    void analyzeSessionAndReportAgree() {
        QFETCH(QString, plan);
        QFETCH(QString, sensor);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QString planArg = plan;
        if (plan == QLatin1String("continuous")) { // six revolutions: seconds, not an hour
            planArg = dir.filePath(QStringLiteral("carousel.json"));
            QFile f(planArg);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"name": "carousel-6", "scheme": "continuous", "rate_dps": 6, "revolutions": 6,
                        "settle_s": 2})");
        }
        const QString session = dir.filePath(QStringLiteral("s"));
        const CliResult run =
            cli({"run", "--plan", planArg, "--sim", "--sim-heading", "30", "--accel", "200", "--latitude",
                 "29.5", "--sim-sensor", sensor, "--session-dir", session, "--json", "--quiet"});
        QVERIFY2(run.code == 0, run.err.constData());
        const CliResult analyzed = cli({"analyze", session, "--method", "all", "--json"});
        QVERIFY2(analyzed.code == 0, analyzed.err.constData());
        const QString reportJson = dir.filePath(QStringLiteral("r.json"));
        const CliResult reported = cli({"report", session, "--json", reportJson, "--quiet"});
        QVERIFY2(reported.code == 0, reported.err.constData());

        QFile rf(reportJson), sf(QDir(session).filePath(QStringLiteral("session.json")));
        QVERIFY(rf.open(QIODevice::ReadOnly) && sf.open(QIODevice::ReadOnly));
        const auto fromAnalyze =
            byMethod(QJsonDocument::fromJson(analyzed.out).object().value("methods").toArray());
        const auto fromReport =
            byMethod(QJsonDocument::fromJson(rf.readAll()).object().value("methods").toArray());
        const auto fromSession =
            byMethod(QJsonDocument::fromJson(sf.readAll()).object().value("results").toArray());
        QVERIFY(fromAnalyze.size() >= 2);
        int compared = 0;
        for (const auto& [name, a] : fromAnalyze) {
            QVERIFY2(fromReport.count(name), qPrintable(name));
            const QJsonObject& r = fromReport.at(name);
            QCOMPARE(r.value("valid").toBool(), a.value("valid").toBool());
            if (!a.value("valid").toBool())
                continue;
            const double d =
                std::remainder(r.value("heading_deg").toDouble() - a.value("heading_deg").toDouble(), 360.0);
            QVERIFY2(std::abs(d) < 1e-6,
                     qPrintable(QStringLiteral("%1: report - analyze = %2 deg").arg(name).arg(d)));
            QVERIFY(std::abs(r.value("sigma_deg").toDouble() - a.value("sigma_deg").toDouble()) < 1e-6);
            if (fromSession.count(name)) {
                const double ds = std::remainder(fromSession.at(name).value("heading_deg").toDouble() -
                                                     a.value("heading_deg").toDouble(),
                                                 360.0);
                QVERIFY2(std::abs(ds) < 1e-6,
                         qPrintable(QStringLiteral("%1: session.json - analyze = %2").arg(name).arg(ds)));
            }
            ++compared;
        }
        QVERIFY(compared >= 2); // the default method and the Kalman filter at least
        // The run printed the default method's heading; so does everything else.
        const QJsonObject runJson = QJsonDocument::fromJson(run.out).object();
        const QString primary = runJson.value("method").toString();
        QVERIFY2(fromAnalyze.count(primary), qPrintable(primary));
        QVERIFY(std::abs(std::remainder(runJson.value("heading_deg").toDouble() -
                                            fromAnalyze.at(primary).value("heading_deg").toDouble(),
                                        360.0)) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestAnalysis)
#include "tst_analysis.moc"
