// northseek-cli simulate: what a run of PLAN would record, computed from the models alone (no serial, no real
// time), through the same sequencer as `run`, so the file has the same phases, positions and format.
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/simulate_table_gyros.h"
#include "core/experiment/experiment.h"
#include "core/experiment/model_bench.h"
#include "core/experiment/plan.h"
#include "core/experiment/plan_analysis.h"
#include "core/experiment/sequencer.h"
#include "core/io/emulators/simulated_bench.h"
#include "core/math/northfinding/estimators.h"
#include "core/recording/estimate_json.h"
#include "core/recording/session_reader.h"
#include "core/recording/session_writer.h"
#include "core/version.h"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

namespace northseek::cli {

namespace {
const QString kCmd = QStringLiteral("simulate");

bool number(const QCommandLineParser& p, const QString& name, double* out, QString* error) {
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        *error = QStringLiteral("--%1 must be a number (got '%2')").arg(name, p.value(name));
        return false;
    }
    *out = v;
    return true;
}
} // namespace

int runSimulate(const QStringList& args) {
    QCommandLineParser parser;
    parser.addOptions({
        {"plan", "Plan JSON file, or a preset id (four-position, thirty-six-position, ...).", "PLAN"},
        {"heading", "Simulated heading of the sensitive axis at table 0, deg clockwise from north.", "DEG"},
        {"latitude", "Latitude, deg (north positive).", "DEG"},
        {"sensor",
         "Sensor preset (scc1300, adis16495, fog, adis16465, adxrs453) or sensor JSON file. Default scc1300.",
         "PRESET|FILE", "scc1300"},
        {"seed", "Random seed (same seed, same data). Default 1.", "N", "1"},
        {"rate-hz", "Gyro output rate, Hz (default: the sensor's).", "F"},
        {"out", "Output: FILE.csv (gyro log) or DIR (a session folder, as `run` writes).", "FILE.csv|DIR"},
        {"imu",
         "Simulate a three-axis IMU (three gyros and three accelerometers; the sensor JSON's tilt_deg, "
         "tilt_azimuth_deg and imu keys) and write every axis: rate_x_dps,rate_y_dps,rate_z_dps,acc_x_g,"
         "acc_y_g,acc_z_g."},
        {"gyro",
         "One more single-axis gyro on the table (repeatable; FILE.csv only): its sensitive axis AZIMUTH_DEG "
         "clockwise from the x gyro's, its sensor a preset or JSON (default --sensor), written as "
         "rate_NAME_dps with '# gyro_NAME_azimuth_deg:' (analyze fuses it).",
         "NAME=AZIMUTH_DEG[,SENSOR]"},
        {"json", "Print the summary as JSON (it is JSON anyway; kept for symmetry with the other commands)."},
    });
    if (const int rc = parseOrExit(parser, kCmd,
                                   QStringLiteral("Write what a run of PLAN would record, from the gyro and "
                                                  "turntable models, as fast as the machine computes it."),
                                   args);
        rc >= 0)
        return rc;
    for (const char* required : {"plan", "heading", "latitude", "out"})
        if (!parser.isSet(QLatin1String(required)))
            return fail(kCmd, QStringLiteral("--%1 is required (see --help)").arg(QLatin1String(required)),
                        UsageError);
    if (!parser.positionalArguments().isEmpty())
        return fail(kCmd,
                    QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()),
                    UsageError);

    QString error;
    double heading = 0, latitude = 0;
    if (!number(parser, "heading", &heading, &error) || !number(parser, "latitude", &latitude, &error))
        return fail(kCmd, error, UsageError);
    if (const std::string bad = northfinding::validateLatitude(latitude); !bad.empty())
        return fail(kCmd, QString::fromStdString(bad), BadInput);
    bool ok = false;
    const quint64 seed = parser.value("seed").toULongLong(&ok);
    if (!ok)
        return fail(kCmd, QStringLiteral("--seed must be a whole number >= 0"), UsageError);
    const experiment::PlanResult plan = experiment::loadPlanFileOrPreset(parser.value("plan"));
    if (!plan)
        return fail(kCmd, plan.error, BadInput);
    std::optional<SensorSpec> sensor = emulators::resolveSensor(parser.value("sensor"), &error);
    if (!sensor)
        return fail(kCmd, error, BadInput);
    if (parser.isSet("rate-hz")) {
        double hz = 0;
        if (!number(parser, "rate-hz", &hz, &error) || !(hz > 0.0) || hz > 100000.0)
            return fail(kCmd, QStringLiteral("--rate-hz must be a number in (0, 100000]"), UsageError);
        sensor->rate_hz = hz;
    }

    const bool imu = parser.isSet("imu");
    const recording::SampleAxes axes = imu ? recording::SampleAxes::Imu : recording::SampleAxes::Single;
    const QString out = parser.value("out");
    const bool toCsv = out.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive);
    SimulatedTableGyros tableGyros;
    if (parser.isSet("gyro")) {
        if (!toCsv)
            return fail(kCmd,
                        QStringLiteral("--gyro writes its columns to --out FILE.csv only (a session's "
                                       "recorder holds one gyro)"),
                        UsageError);
        if (!tableGyros.setUp(parser.values("gyro"), *sensor, heading, latitude, seed, &error))
            return fail(kCmd, error, BadInput);
    }
    const QString started = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    QJsonObject simJson{{"heading_deg", heading},
                        {"sensor", QString::fromStdString(sensor->name)},
                        {"seed", QString::number(seed)},
                        {"rate_hz", sensor->rate_hz},
                        {"model_only", true},
                        {"imu", imu}};
    QJsonObject session{{"format", "northseek-session-1"},
                        {"state", "running"},
                        {"software", QString::fromStdString(versionLine("northseek-cli"))},
                        {"software_version", QString::fromLatin1(versionString())},
                        {"git_revision", QString::fromLatin1(gitRevision())},
                        {"start_time", started},
                        {"latitude_deg", latitude},
                        {"notes", QStringLiteral("northseek-cli simulate (models only)")},
                        {"plan", experiment::planToJson(*plan.plan)},
                        {"devices", QJsonObject{{"simulated_bench", simJson}}}};
    // A session records its sensor as `run` does, and its estimate weighs the dwells by the sensor's model
    // (so `analyze` on it prints the same); a bare CSV has nowhere to say it, so neither uses it.
    std::optional<NoiseModel> noise;
    if (!toCsv) {
        session.insert(QStringLiteral("sensor"),
                       recording::sensorJson(QString::fromStdString(sensor->name), parser.value("sensor"),
                                             sensor->noise));
        if (const auto recorded = recording::recordedSensor(session)) // the model as analyze will read it
            noise = recorded->noise;
    }
    std::vector<std::pair<QString, QString>> meta{
        {QStringLiteral("latitude_deg"), QString::number(latitude, 'g', QLocale::FloatingPointShortest)},
        {QStringLiteral("plan"), plan.plan->name},
        {QStringLiteral("simulated_heading_deg"),
         QString::number(heading, 'g', QLocale::FloatingPointShortest)},
        {QStringLiteral("sensor"), QString::fromStdString(sensor->name)},
        {QStringLiteral("seed"), QString::number(seed)},
        {QStringLiteral("software"), QString::fromStdString(versionLine("northseek-cli"))}};
    tableGyros.addMetadata(meta);

    // Sinks: a session folder through the recorder, or one CSV file written here in the same format.
    recording::SessionWriter writer;
    QFile csv;
    QByteArray buffer;
    if (toCsv) {
        if (QFileInfo::exists(out) && QFileInfo(out).isDir())
            return fail(kCmd, QStringLiteral("%1 is a folder; give FILE.csv or a new DIR").arg(out),
                        BadInput);
        csv.setFileName(out);
        if (!csv.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return fail(kCmd, QStringLiteral("%1: %2").arg(out, csv.errorString()), BadInput);
        for (const auto& [k, v] : meta)
            buffer.append("# ").append(k.toUtf8()).append(": ").append(v.toUtf8()).append('\n');
        buffer.append(recording::samplesHeader(axes)).append(tableGyros.headerSuffix()).append('\n');
    } else if (!writer.open(out, session, meta, &error, axes)) {
        return fail(kCmd, error, BadInput);
    }

    experiment::Sequencer::Options so;
    so.keepStream = false; // a static plan's hours of samples go to the file only (positions keep theirs)
    const experiment::Plan p = *plan.plan;
    so.estimator = [p, latitude, noise](const std::vector<Sample>& data, bool final) {
        // Only the final estimate: nobody watches a simulation live, and the fit per position costs O(n).
        return final ? experiment::estimateForPlan(p, data, latitude, noise) : HeadingEstimate{};
    };
    experiment::Sequencer seq(p, so);
    qint64 rows = 0, queuedCheck = 0;
    constexpr qint64 kMaxQueuedRows = 1 << 18;
    QString writeError;
    QObject::connect(&seq, &experiment::Sequencer::samplesReady, [&](const QVector<Sample>& batch) {
        rows += batch.size();
        if (!toCsv) {
            writer.append(batch);
            // The models outrun the writer thread's formatting: past kMaxQueuedRows queued (~19 MB) wait
            // for it, so memory stays bounded whatever the run's length.
            if (rows - queuedCheck >= 65536) {
                queuedCheck = rows;
                while (rows - writer.stats().samples > kMaxQueuedRows && writer.error().isEmpty())
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
            return;
        }
        for (const Sample& s : batch) {
            recording::appendSampleRow(buffer, s, axes);
            if (!tableGyros.empty())
                tableGyros.appendRates(buffer, s);
            buffer.append('\n');
        }
        if (buffer.size() > (1 << 20)) {
            if (csv.write(buffer) != buffer.size() && writeError.isEmpty())
                writeError = QStringLiteral("%1: %2").arg(out, csv.errorString());
            buffer.clear();
        }
    });
    QObject::connect(&seq, &experiment::Sequencer::eventRaised, [&](const stream::Event& e) {
        if (!toCsv)
            writer.append(e);
    });

    experiment::ModelBenchOptions bo;
    bo.sensor = *sensor;
    bo.heading_deg = heading;
    bo.latitude_deg = latitude;
    bo.seed = seed;
    bo.batchSamples = 100;
    bo.parallelNoise = true;
    bo.imu = imu;
    experiment::ModelBench bench(bo);
    const experiment::Sequencer::State end = bench.run(seq);

    const HeadingEstimate estimate = seq.lastEstimate();
    QJsonObject summary;
    if (p.scheme != experiment::Scheme::Static)
        summary = recording::headingEstimateToJson(estimate);
    summary.insert(QStringLiteral("out"), QFileInfo(out).absoluteFilePath());
    summary.insert(QStringLiteral("samples"), static_cast<double>(rows));
    summary.insert(QStringLiteral("duration_s"), bench.timeS());
    summary.insert(QStringLiteral("simulated_heading_deg"), heading);
    summary.insert(QStringLiteral("state"), experiment::Sequencer::stateName(end));

    if (toCsv) {
        if (csv.write(buffer) != buffer.size() && writeError.isEmpty())
            writeError = QStringLiteral("%1: %2").arg(out, csv.errorString());
        csv.close();
    } else {
        session.insert(QStringLiteral("state"), experiment::Sequencer::stateName(end));
        session.insert(QStringLiteral("end_time"),
                       QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
        session.insert(QStringLiteral("samples"), static_cast<double>(rows));
        if (p.scheme != experiment::Scheme::Static)
            session.insert(QStringLiteral("results"), QJsonArray{recording::headingEstimateToJson(estimate)});
        writer.updateSession(session);
        if (!writer.close(&writeError) && writeError.isEmpty())
            writeError = QStringLiteral("recording failed");
    }
    if (!writeError.isEmpty())
        return fail(kCmd, writeError, BadInput);
    if (end != experiment::Sequencer::State::Done)
        return fail(kCmd, seq.finishMessage(), BadInput);
    printOut(QString::fromUtf8(QJsonDocument(summary).toJson(QJsonDocument::Indented)));
    return Ok;
}

} // namespace northseek::cli
