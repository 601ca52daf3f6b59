// northseek-cli analyze: the heading from a gyro log or session (METHOD.md section 3). Exit 0 ok, 2 usage
// error, 3 bad input (one clear line: no dwell data, one position only, latitude beyond +-89.9, NaN rates,
// ...).
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/table_gyro_options.h"
#include "core/analysis/recorded_run.h"
#include "core/math/noise/sensor_spec.h"
#include "core/math/northfinding/estimators.h"
#include "core/recording/estimate_json.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace northseek::cli {

// A preset name or a JSON file whose "noise" object (the `allan --json` output) or top level holds the model.
// Shared with cmd_plan.cpp (declared there; app/cli has one file per command).
bool readNoiseModel(const QString& spec, NoiseModel* out, QString* error);
bool readNoiseModel(const QString& spec, NoiseModel* out, QString* error) {
    if (auto preset = sensorPreset(spec.toStdString())) {
        *out = preset->noise;
        return true;
    }
    QFile f(spec);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("--sensor %1: not a preset (scc1300, adis16495, fog, adis16465, adxrs453) "
                                "and not a readable file")
                     .arg(spec);
        return false;
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (!doc.isObject()) {
        *error = QStringLiteral("%1: not a JSON object (%2)").arg(spec, pe.errorString());
        return false;
    }
    QJsonObject o = doc.object();
    if (o.value(QStringLiteral("noise")).isObject())
        o = o.value(QStringLiteral("noise")).toObject();
    QString problem;
    if (!recording::noiseModelFromJson(o, out, &problem)) {
        *error = QStringLiteral("%1: %2").arg(spec, problem);
        return false;
    }
    return true;
}

namespace {

const QString command = QStringLiteral("analyze");
using namespace northfinding;

// Issue 17: the axes fused and each one alone, the table tilt and the vertical gyro's latitude.
QString describeImu(const HeadingEstimate& e) {
    QString t;
    if (e.axis_estimates.size() > 1) {
        QStringList parts;
        for (const AxisEstimate& a : e.axis_estimates)
            parts << (a.valid ? QStringLiteral("%1 alone %2 +- %3")
                                    .arg(QString::fromStdString(a.axis))
                                    .arg(a.heading_deg, 0, 'f', 2)
                                    .arg(a.sigma_deg, 0, 'f', 2)
                              : QStringLiteral("%1 alone: %2")
                                    .arg(QString::fromStdString(a.axis), QString::fromStdString(a.error)));
        QStringList names;
        for (const std::string& a : e.axes)
            names << QString::fromStdString(a);
        t += QStringLiteral("  axes %1 fused (%2)\n")
                 .arg(names.join(QLatin1Char('+')), parts.join(QStringLiteral(", ")));
    }
    if (e.tilt.valid) {
        t +=
            QStringLiteral("  tilt %1 +- %2 deg").arg(e.tilt.deg, 0, 'f', 4).arg(e.tilt.sigma_deg, 0, 'f', 4);
        if (std::isfinite(e.tilt.azimuth_deg))
            t += QStringLiteral(" toward azimuth %1 +- %2 deg")
                     .arg(e.tilt.azimuth_deg, 0, 'f', 1)
                     .arg(e.tilt.azimuth_sigma_deg, 0, 'f', 1);
        else
            t += QStringLiteral(" (within its noise: no direction)");
        t += e.tilt.applied ? QStringLiteral(", levelled: heading corrected by %1 deg\n")
                                  .arg(e.tilt.heading_correction_deg, 0, 'f', 3)
                            : QStringLiteral(", not levelled (--level off; levelling would add %1 deg)\n")
                                  .arg(e.tilt.heading_correction_deg, 0, 'f', 3);
    } else if (!e.tilt.error.empty()) {
        t += QStringLiteral("  tilt: %1\n").arg(QString::fromStdString(e.tilt.error));
    }
    if (std::isfinite(e.latitude_from_vertical_deg))
        t += QStringLiteral("  vertical gyro implies latitude %1 +- %2 deg\n")
                 .arg(e.latitude_from_vertical_deg, 0, 'f', 2)
                 .arg(e.latitude_from_vertical_sigma_deg, 0, 'f', 2);
    return t;
}

QString describe(const HeadingEstimate& e) {
    if (!e.valid)
        return QStringLiteral("%1: %2\n")
            .arg(QString::fromStdString(e.method), QString::fromStdString(e.error));
    QString t = QStringLiteral("%1: heading %2 deg +- %3 (1 sigma, %4), 95 % interval [%5, %6] deg\n")
                    .arg(QString::fromStdString(e.method))
                    .arg(e.heading_deg, 0, 'f', 2)
                    .arg(e.sigma_deg, 0, 'f', 2)
                    .arg(QString::fromStdString(e.sigma_basis))
                    .arg(e.ci95_low_deg, 0, 'f', 2)
                    .arg(e.ci95_high_deg, 0, 'f', 2);
    t += QStringLiteral("  amplitude %1 deg/h").arg(e.amplitude_dps * 3600.0, 0, 'f', 3);
    if (std::isfinite(e.latitude_from_amplitude_deg))
        t += QStringLiteral(" (implies latitude %1 deg)").arg(e.latitude_from_amplitude_deg, 0, 'f', 2);
    t += QStringLiteral(", %1 dwell(s), %2 s\n").arg(e.positions.size()).arg(e.total_time_s, 0, 'f', 0);
    t += describeImu(e);
    for (const auto& d : e.diagnostics)
        t += QStringLiteral("  note: %1\n").arg(QString::fromStdString(d));
    return t;
}

} // namespace

int runAnalyze(const QStringList& args) {
    QCommandLineParser parser;
    parser.addPositionalArgument(
        QStringLiteral("FILE|SESSION"),
        QStringLiteral("Gyro log CSV (.csv.gz, - for stdin, a pipe) or session folder."));
    const QCommandLineOption latitude(
        QStringLiteral("latitude"),
        QStringLiteral("Latitude in degrees, north positive (default: the file's "
                       "'# latitude_deg:' line or session.json)."),
        QStringLiteral("DEG"));
    const QCommandLineOption method(
        QStringLiteral("method"),
        QStringLiteral("fit (default), two-position, four-position, kalman, continuous "
                       "or all."),
        QStringLiteral("M"), QStringLiteral("fit"));
    const QCommandLineOption drift(
        QStringLiteral("drift"),
        QStringLiteral("Bias drift terms of the fit: auto (default: linear with 5+ "
                       "dwells), none, linear, quadratic."),
        QStringLiteral("D"), QStringLiteral("auto"));
    const QCommandLineOption temperature(QStringLiteral("temperature"),
                                         QStringLiteral("Add a temperature regressor to the fit."));
    const QCommandLineOption sensor(
        QStringLiteral("sensor"),
        QStringLiteral("Noise model (preset or allan --json output) for GLS / Kalman "
                       "sigma; default: from the data's residuals."),
        QStringLiteral("PRESET|FILE"));
    const QCommandLineOption settle(
        QStringLiteral("settle-s"),
        QStringLiteral("Seconds skipped at each position when the log has no phase "
                       "column (default 0)."),
        QStringLiteral("S"), QStringLiteral("0"));
    const QCommandLineOption axesOpt(
        QStringLiteral("axes"),
        QStringLiteral("Horizontal gyro axes of the fit: x, y, or xy (default: every one the log has)."),
        QStringLiteral("A"), QStringLiteral("auto"));
    const QCommandLineOption levelOpt(
        QStringLiteral("level"),
        QStringLiteral(
            "Correct the heading for the table tilt the accelerometers measure: auto (default, when "
            "the log has accelerometer columns) or off (tilt reported, not applied)."),
        QStringLiteral("L"), QStringLiteral("auto"));
    const QCommandLineOption gyroOpt(
        QStringLiteral("gyro"),
        QStringLiteral(
            "One more single-axis gyro on the table, fused by the fit: its column rate_NAME_dps, "
            "its sensitive axis at AZIMUTH_DEG clockwise from the rate column's gyro, and its noise "
            "model (preset or JSON, as --sensor; default: its dwells' scatter). Repeatable; the "
            "log's own rate_NAME_dps columns with '# gyro_NAME_azimuth_deg:' lines are fused "
            "without it."),
        QStringLiteral("NAME=AZIMUTH_DEG[,SENSOR]"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    parser.addOptions(
        {latitude, method, drift, temperature, sensor, settle, axesOpt, levelOpt, gyroOpt, json});
    if (const int rc =
            parseOrExit(parser, command, QStringLiteral("Heading from a gyro log or session."), args);
        rc >= 0)
        return rc;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1)
        return fail(command, QStringLiteral("give exactly one FILE or SESSION (see --help)"), UsageError);
    const std::optional<analysis::Method> m = analysis::parseMethod(parser.value(method).toStdString());
    if (!m || *m == analysis::Method::Default)
        return fail(command,
                    QStringLiteral("unknown --method '%1' (fit, two-position, four-position, kalman, "
                                   "continuous, all)")
                        .arg(parser.value(method)),
                    UsageError);
    DriftModel driftModel = DriftModel::Auto;
    const QString d = parser.value(drift);
    if (d == QLatin1String("auto"))
        driftModel = DriftModel::Auto;
    else if (d == QLatin1String("none"))
        driftModel = DriftModel::None;
    else if (d == QLatin1String("linear"))
        driftModel = DriftModel::Linear;
    else if (d == QLatin1String("quadratic"))
        driftModel = DriftModel::Quadratic;
    else
        return fail(command, QStringLiteral("unknown --drift '%1' (auto, none, linear, quadratic)").arg(d),
                    UsageError);
    const std::optional<analysis::Axes> axes = analysis::parseAxes(parser.value(axesOpt).toStdString());
    if (!axes)
        return fail(command, QStringLiteral("unknown --axes '%1' (x, y, xy)").arg(parser.value(axesOpt)),
                    UsageError);
    const std::optional<analysis::Level> level = analysis::parseLevel(parser.value(levelOpt).toStdString());
    if (!level)
        return fail(command, QStringLiteral("unknown --level '%1' (auto, off)").arg(parser.value(levelOpt)),
                    UsageError);
    bool ok = true;
    DwellOptions dwell;
    dwell.settle_s = parser.value(settle).toDouble(&ok);
    if (!ok || !(dwell.settle_s >= 0.0) || !std::isfinite(dwell.settle_s))
        return fail(command, QStringLiteral("--settle-s must be a number >= 0"), UsageError);
    for (const QString& spec : parser.values(gyroOpt)) {
        GyroSpec g;
        if (QString why; !parseGyroSpec(spec, &g, &why))
            return fail(command, why, UsageError);
    }
    std::optional<NoiseModel> noise;
    if (parser.isSet(sensor)) {
        NoiseModel nm;
        QString err;
        if (!readNoiseModel(parser.value(sensor), &nm, &err))
            return fail(command, err, BadInput);
        noise = nm;
    }

    // The estimators use every sample's own t_s, so a hole in the stream (a recorded device fault, after
    // which the experiment engine repeats the position) is not an error for them (issue #7).
    recording::ReadOptions readOptions;
    readOptions.allowNonUniform = true;
    auto opened = analysis::openRecordedRun(pos.first(), readOptions);
    if (auto* err = std::get_if<recording::LogError>(&opened)) // a full $TMPDIR while spooling: storage
        return fail(command, QString::fromStdString(err->message), err->storage ? StorageError : BadInput);
    const analysis::RecordedRun& run = std::get<analysis::RecordedRun>(opened);
    const recording::GyroLog& log = run.log;
    // A session's damaged rows were left out: said on stderr (at most 5 lines), the exit code unchanged.
    for (const std::string& line : recording::skippedRowLines(log))
        fail(command, QString::fromStdString(line), Ok);
    const QString file = QString::fromStdString(log.path);

    analysis::AnalysisOptions options = analysis::recordedAnalysisOptions(run, *m);
    if (parser.isSet(latitude)) {
        options.latitude_deg = parser.value(latitude).toDouble(&ok);
        if (!ok)
            return fail(command, QStringLiteral("--latitude must be a number of degrees"), UsageError);
    }
    if (const std::string msg = validateLatitude(options.latitude_deg); !msg.empty())
        return fail(command, QString::fromStdString(msg), BadInput);
    std::string where;
    if (!allFinite(log.samples, &where))
        return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(where)), BadInput);
    if (!log.hasTable)
        return fail(command,
                    QStringLiteral("%1: no table_deg column: a static recording has no heading (use allan)")
                        .arg(file),
                    BadInput);
    // --sensor wins over the session's recorded sensor (which run and replay used, so analyze prints what
    // the run printed).
    QString noiseFrom;
    if (noise)
        options.noise = noise;
    else if (run.sensor)
        noiseFrom = run.sensor->name;
    options.drift = driftModel;
    options.temperature_term = parser.isSet(temperature);
    options.dwell = dwell;
    options.axes = *axes;
    options.level = *level;
    std::vector<analysis::TableGyro> tableGyros;
    QJsonArray gyrosJson;
    if (QString why;
        !loadTableGyros(pos.first(), log, readOptions, parser.values(gyroOpt), &tableGyros, &gyrosJson, &why))
        return fail(command, why, BadInput);
    const analysis::AnalysisResult result = analysis::analyze(log.samples, options, tableGyros);
    if (!result.error.empty())
        return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(result.error)),
                    BadInput);

    // Said in the readable output; the JSON says sigma_basis "noise model", as the run's own result does.
    const QString noiseLine =
        noiseFrom.isEmpty()
            ? QString()
            : QStringLiteral("noise model: the recorded sensor %1 (session.json; --sensor overrides)\n")
                  .arg(noiseFrom);
    if (*m != analysis::Method::All) {
        const HeadingEstimate e = result.first();
        if (!e.valid)
            return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(e.error)),
                        BadInput);
        if (parser.isSet(json)) {
            QJsonObject o = recording::headingEstimateToJson(e);
            o.insert(QStringLiteral("file"), file);
            if (!gyrosJson.isEmpty())
                o.insert(QStringLiteral("gyros"), gyrosJson);
            printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
        } else {
            printOut(noiseLine + describe(e));
        }
        return Ok;
    }
    QJsonArray arr;
    QString text;
    for (const HeadingEstimate& e : result.estimates) {
        arr.append(recording::headingEstimateToJson(e));
        text += describe(e);
    }
    if (parser.isSet(json)) {
        QJsonObject o;
        o.insert(QStringLiteral("file"), file);
        o.insert(QStringLiteral("latitude_deg"), options.latitude_deg);
        o.insert(QStringLiteral("methods"), arr);
        if (!gyrosJson.isEmpty())
            o.insert(QStringLiteral("gyros"), gyrosJson);
        printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
    } else {
        printOut(noiseLine + text);
    }
    // Every method is listed with its reason either way; without any heading the exit code says so too.
    if (!result.best())
        return fail(command,
                    QStringLiteral("%1: no method gives a heading (first: %2)")
                        .arg(file, QString::fromStdString(result.first().error)),
                    BadInput);
    return Ok;
}

} // namespace northseek::cli
