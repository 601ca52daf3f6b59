// northseek-cli analyze: the heading from a gyro log or session (METHOD.md section 3). Exit 0 ok, 2 usage
// error, 3 bad input (one clear line: no dwell data, one position only, latitude beyond +-89.9, NaN rates,
// ...).
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/math/filter/heading_kalman.h"
#include "core/math/noise/sensor_spec.h"
#include "core/math/northfinding/estimators.h"
#include "core/recording/estimate_json.h"
#include "core/recording/gyro_log.h"
#include "core/recording/session_reader.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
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
        *error = QStringLiteral("--sensor %1: not a preset (scc1300, adis16495, fog) and not a readable file")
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

// White-noise ARW from the dwells themselves (median of sem^2 * duration = N^2): the KF's R when no model is
// given.
double arwFromDwells(const std::vector<PositionMean>& means) {
    std::vector<double> v;
    for (const auto& m : means)
        if (m.sem_dps > 0.0 && m.duration_s > 0.0)
            v.push_back(m.sem_dps * m.sem_dps * m.duration_s);
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return std::sqrt(v[v.size() / 2]) * 60.0;
}

bool isRotating(const std::vector<Sample>& samples) {
    double turned = 0.0;
    for (size_t i = 1; i < samples.size(); ++i)
        if (std::isfinite(samples[i].table_deg) && std::isfinite(samples[i - 1].table_deg))
            turned += std::fabs(std::remainder(samples[i].table_deg - samples[i - 1].table_deg, 360.0));
    return turned >= 360.0;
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
    for (const auto& d : e.diagnostics)
        t += QStringLiteral("  note: %1\n").arg(QString::fromStdString(d));
    return t;
}

} // namespace

int runAnalyze(const QStringList& args) {
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("FILE|SESSION"),
                                 QStringLiteral("Gyro log CSV or session folder."));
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
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    parser.addOptions({latitude, method, drift, temperature, sensor, settle, json});
    if (const int rc =
            parseOrExit(parser, command, QStringLiteral("Heading from a gyro log or session."), args);
        rc >= 0)
        return rc;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1)
        return fail(command, QStringLiteral("give exactly one FILE or SESSION (see --help)"), UsageError);
    const QString m = parser.value(method);
    const QStringList methods{QStringLiteral("fit"),           QStringLiteral("two-position"),
                              QStringLiteral("four-position"), QStringLiteral("kalman"),
                              QStringLiteral("continuous"),    QStringLiteral("all")};
    if (!methods.contains(m))
        return fail(command, QStringLiteral("unknown --method '%1' (%2)").arg(m, methods.join(", ")),
                    UsageError);
    FitOptions fo;
    const QString d = parser.value(drift);
    if (d == QLatin1String("auto"))
        fo.drift = DriftModel::Auto;
    else if (d == QLatin1String("none"))
        fo.drift = DriftModel::None;
    else if (d == QLatin1String("linear"))
        fo.drift = DriftModel::Linear;
    else if (d == QLatin1String("quadratic"))
        fo.drift = DriftModel::Quadratic;
    else
        return fail(command, QStringLiteral("unknown --drift '%1' (auto, none, linear, quadratic)").arg(d),
                    UsageError);
    fo.temperature_term = parser.isSet(temperature);
    bool ok = true;
    DwellOptions dwell;
    dwell.settle_s = parser.value(settle).toDouble(&ok);
    if (!ok || !(dwell.settle_s >= 0.0) || !std::isfinite(dwell.settle_s))
        return fail(command, QStringLiteral("--settle-s must be a number >= 0"), UsageError);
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
    auto result = recording::readGyroLog(pos.first().toStdString(), readOptions);
    if (auto* err = std::get_if<recording::LogError>(&result))
        return fail(command, QString::fromStdString(err->message), BadInput);
    const recording::GyroLog& log = std::get<recording::GyroLog>(result);
    const QString file = QString::fromStdString(log.path);

    double lat = std::numeric_limits<double>::quiet_NaN();
    if (parser.isSet(latitude)) {
        lat = parser.value(latitude).toDouble(&ok);
        if (!ok)
            return fail(command, QStringLiteral("--latitude must be a number of degrees"), UsageError);
    } else {
        lat = recording::metadataNumber(log, "latitude_deg");
    }
    if (const std::string msg = validateLatitude(lat); !msg.empty())
        return fail(command, QString::fromStdString(msg), BadInput);
    std::string where;
    if (!allFinite(log.samples, &where))
        return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(where)), BadInput);
    if (!log.hasTable)
        return fail(command,
                    QStringLiteral("%1: no table_deg column: a static recording has no heading (use allan)")
                        .arg(file),
                    BadInput);

    // A session that recorded its sensor brings the noise model `--sensor` would give (run and replay use it
    // too, so analyze prints what the run printed).
    QString noiseFrom;
    if (!noise && QFileInfo(pos.first()).isDir()) {
        recording::SessionInfo info;
        QString ignored;
        if (recording::readSessionInfo(pos.first(), &info, &ignored))
            if (const auto recorded = recording::recordedSensor(info.json)) {
                noise = recorded->noise;
                noiseFrom = recorded->name;
            }
    }
    fo.latitude_deg = lat;
    fo.noise = noise;
    const auto means = positionMeans(log.samples, dwell);
    const bool rotating = isRotating(log.samples);

    auto kalman = [&]() {
        filter::HeadingKalman::Options ko;
        ko.latitude_deg = lat;
        if (noise) {
            ko.noise = *noise;
        } else {
            ko.noise.arw_deg_per_sqrt_h = arwFromDwells(means);
        }
        ko.sample_interval_s = log.tau0_s > 0.0 ? log.tau0_s : 0.01;
        if (!(ko.noise.arw_deg_per_sqrt_h > 0.0)) {
            HeadingEstimate e;
            e.method = "kalman";
            e.error = means.empty()
                          ? "no dwell data (no samples with phase dwell or a constant table angle)"
                          : "cannot tune the Kalman filter: the dwells show no noise (give --sensor)";
            return e;
        }
        filter::HeadingKalman kf(ko);
        const auto mask = means.empty() && rotating ? std::vector<char>(log.samples.size(), 1)
                                                    : dwellMask(log.samples, dwell);
        for (size_t i = 0; i < log.samples.size(); ++i)
            if (mask[i] && log.samples[i].phase != Phase::Move && log.samples[i].phase != Phase::Settle)
                kf.update(log.samples[i]);
        HeadingEstimate e = kf.current();
        if (!e.valid && means.empty() && !rotating)
            e.error = "no dwell data (no samples with phase dwell or a constant table angle)";
        e.positions = means;
        if (!noise)
            e.diagnostics.push_back(
                "tuned from the dwells' white noise only (give --sensor for bias instability)");
        return e;
    };
    auto continuous = [&]() {
        ContinuousOptions co;
        co.latitude_deg = lat;
        co.drift = fo.drift;
        return estimateContinuous(log.samples, co);
    };
    auto run = [&](const QString& name) -> HeadingEstimate {
        if (name == QLatin1String("fit"))
            return means.empty() && rotating ? continuous() : estimateFit(means, fo);
        if (name == QLatin1String("two-position"))
            return estimateTwoPosition(means, lat);
        if (name == QLatin1String("four-position"))
            return estimateFourPosition(means, lat);
        if (name == QLatin1String("continuous"))
            return continuous();
        return kalman();
    };

    // Said in the readable output; the JSON says sigma_basis "noise model", as the run's own result does.
    const QString noiseLine =
        noiseFrom.isEmpty()
            ? QString()
            : QStringLiteral("noise model: the recorded sensor %1 (session.json; --sensor overrides)\n")
                  .arg(noiseFrom);
    if (m != QLatin1String("all")) {
        const HeadingEstimate e = run(m);
        if (!e.valid)
            return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(e.error)),
                        BadInput);
        if (parser.isSet(json)) {
            QJsonObject o = recording::headingEstimateToJson(e);
            o.insert(QStringLiteral("file"), file);
            printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
        } else {
            printOut(noiseLine + describe(e));
        }
        return Ok;
    }
    QStringList names{QStringLiteral("fit"), QStringLiteral("two-position"), QStringLiteral("four-position"),
                      QStringLiteral("kalman")};
    if (rotating && means.empty())
        names = {QStringLiteral("continuous"), QStringLiteral("kalman")};
    QJsonArray arr;
    QString text;
    bool anyValid = false;
    std::string firstError;
    for (const auto& n : names) {
        const HeadingEstimate e = run(n);
        anyValid = anyValid || e.valid;
        if (!e.valid && firstError.empty())
            firstError = e.error;
        arr.append(recording::headingEstimateToJson(e));
        text += describe(e);
    }
    if (!anyValid)
        return fail(command, QStringLiteral("%1: %2").arg(file, QString::fromStdString(firstError)),
                    BadInput);
    if (parser.isSet(json)) {
        QJsonObject o;
        o.insert(QStringLiteral("file"), file);
        o.insert(QStringLiteral("latitude_deg"), lat);
        o.insert(QStringLiteral("methods"), arr);
        printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
    } else {
        printOut(noiseLine + text);
    }
    return Ok;
}

} // namespace northseek::cli
