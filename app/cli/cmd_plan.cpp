// northseek-cli plan: predicted heading sigma versus time for each scheme, and the fastest one to a target
// (METHOD.md section 4). Exit 0 ok, 2 usage error, 3 bad input.
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/math/noise/sensor_spec.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/planner.h"
#include "core/recording/estimate_json.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace northseek::cli {

bool readNoiseModel(const QString& spec, NoiseModel* out, QString* error); // cmd_analyze.cpp

namespace {

const QString command = QStringLiteral("plan");
using namespace northfinding;

// A sensor JSON with an "imu" object describes a three-axis IMU (FILES.md "Sensor JSON"): its x and y gyros
// both see the Earth rate, so the plan's default is two axes. Presets and Allan results are single axes.
bool sensorIsImu(const QString& spec) {
    if (sensorPreset(spec.toStdString()))
        return false;
    QFile f(spec);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    return QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("imu")).isObject();
}

QJsonObject parametersJson(const PlanPrediction& p) {
    QJsonObject o;
    o.insert(QStringLiteral("description"), QString::fromStdString(p.description));
    o.insert(QStringLiteral("overhead_s"), p.parameters.overhead_s);
    switch (p.scheme) {
    case Scheme::TwoPosition:
        o.insert(QStringLiteral("positions_deg"), QJsonArray{0.0, 180.0});
        o.insert(QStringLiteral("heading"),
                 QStringLiteral("best case: sensitive axis east or west at the first "
                                "position; near north/south sigma grows as 1/|sin psi|"));
        break;
    case Scheme::FourPosition:
        o.insert(QStringLiteral("positions_deg"), QJsonArray{0.0, 90.0, 180.0, 270.0});
        break;
    case Scheme::NPosition:
        o.insert(QStringLiteral("positions"), p.parameters.positions);
        o.insert(QStringLiteral("sweeps"), p.parameters.sweeps);
        o.insert(QStringLiteral("order"),
                 p.parameters.sweeps >= 2 ? QStringLiteral("forward-then-back") : QStringLiteral("forward"));
        o.insert(QStringLiteral("analysis"),
                 QStringLiteral("GLS fit with this noise model (analyze --sensor)"));
        break;
    case Scheme::Continuous: {
        const SchemeParameters& c = p.parameters;
        o.insert(QStringLiteral("rotation_rate_dps"), c.rotation_rate_dps);
        o.insert(QStringLiteral("reverse_every_revolutions"), c.reverse_every_revolutions);
        o.insert(QStringLiteral("table_accel_dps2"), c.table_accel_dps2);
        o.insert(QStringLiteral("reversal_loss_s"),
                 c.reverse_every_revolutions > 0.0 ? reversalLossS(c) : 0.0);
        break;
    }
    case Scheme::Maytag:
        o.insert(QStringLiteral("positions_deg"), QJsonArray{0.0, 180.0, 90.0, 270.0});
        o.insert(QStringLiteral("sweeps"), p.parameters.sweeps);
        break;
    }
    return o;
}

// The recommended carousel as a plan file `run` / `simulate` take (FILES.md "Plan JSON"): the rotation fills
// the time budget after the spin-up (the overhead).
QJsonObject carouselPlanJson(const SchemeParameters& c, double timeS) {
    const double rev = std::max(1.0, std::floor((timeS - c.overhead_s) * c.rotation_rate_dps / 360.0));
    QJsonObject o{{QStringLiteral("name"), QStringLiteral("Carousel (plan)")},
                  {QStringLiteral("scheme"), QStringLiteral("continuous")},
                  {QStringLiteral("positions_deg"), QJsonArray{0.0}},
                  {QStringLiteral("rate_dps"), c.rotation_rate_dps},
                  {QStringLiteral("revolutions"), rev},
                  {QStringLiteral("settle_s"), c.overhead_s}};
    if (c.reverse_every_revolutions > 0.0 && c.reverse_every_revolutions < rev)
        o.insert(QStringLiteral("reverse_every_revolutions"), c.reverse_every_revolutions);
    return o;
}

QString duration(double s) {
    if (!std::isfinite(s))
        return QStringLiteral("unreachable");
    if (s < 120.0)
        return QStringLiteral("%1 s").arg(s, 0, 'f', 0);
    if (s < 7200.0)
        return QStringLiteral("%1 min").arg(s / 60.0, 0, 'f', 1);
    return QStringLiteral("%1 h").arg(s / 3600.0, 0, 'f', 2);
}

} // namespace

int runPlan(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption sensor(
        QStringLiteral("sensor"),
        QStringLiteral("Sensor preset (scc1300, adis16495, fog, adis16465, adxrs453) or the JSON of "
                       "`northseek-cli allan --json` (its noise object)."),
        QStringLiteral("PRESET|ALLAN.json"));
    const QCommandLineOption latitude(QStringLiteral("latitude"),
                                      QStringLiteral("Latitude, degrees north positive."),
                                      QStringLiteral("DEG"));
    const QCommandLineOption target(
        QStringLiteral("target-deg"),
        QStringLiteral("Target 1-sigma heading error; the recommendation is the fastest "
                       "scheme to it."),
        QStringLiteral("X"));
    const QCommandLineOption time(QStringLiteral("time-s"),
                                  QStringLiteral("Time budget sigma is reported at (default 7200)."),
                                  QStringLiteral("T"), QStringLiteral("7200"));
    const QCommandLineOption overhead(QStringLiteral("overhead-s"),
                                      QStringLiteral("Move + settle time per position (default 5)."),
                                      QStringLiteral("S"), QStringLiteral("5"));
    const QCommandLineOption positions(QStringLiteral("positions"),
                                       QStringLiteral("n-position: number of positions (default 36)."),
                                       QStringLiteral("N"), QStringLiteral("36"));
    const QCommandLineOption sweeps(
        QStringLiteral("sweeps"),
        QStringLiteral("n-position: sweeps, alternating forward and back (default 2)."), QStringLiteral("K"),
        QStringLiteral("2"));
    const QCommandLineOption rotation(
        QStringLiteral("rotation-rate-dps"),
        QStringLiteral(
            "continuous: table rate in deg/s (default: the planner's choice up to --max-rate-dps)."),
        QStringLiteral("R"));
    const QCommandLineOption maxRate(QStringLiteral("max-rate-dps"),
                                     QStringLiteral("continuous: the table's top rate, deg/s (default 30)."),
                                     QStringLiteral("R"), QStringLiteral("30"));
    const QCommandLineOption accel(
        QStringLiteral("accel-dps2"),
        QStringLiteral("continuous: the table's acceleration, deg/s^2 (default 60)."), QStringLiteral("A"),
        QStringLiteral("60"));
    const QCommandLineOption reverse(
        QStringLiteral("reverse-every"),
        QStringLiteral("continuous: reverse the direction every N revolutions, 0 for one direction (default: "
                       "the planner's choice)."),
        QStringLiteral("N"));
    const QCommandLineOption axes(
        QStringLiteral("axes"),
        QStringLiteral("Horizontal gyro axes the estimate fuses, each with the --sensor model: 1, or 2 for a "
                       "three-axis IMU's x and y (default: 2 when the sensor JSON has an \"imu\" object, "
                       "else 1)."),
        QStringLiteral("N"));
    const QCommandLineOption axisSensor(
        QStringLiteral("axis-sensor"),
        QStringLiteral("One more gyro axis with its own model (preset or JSON, as --sensor); repeatable. The "
                       "axes are then --sensor's and these."),
        QStringLiteral("PRESET|FILE"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    parser.addOptions({sensor, latitude, target, time, overhead, positions, sweeps, rotation, maxRate, accel,
                       reverse, axes, axisSensor, json});
    if (const int rc = parseOrExit(
            parser, command, QStringLiteral("Predicted heading sigma versus time for each scheme."), args);
        rc >= 0)
        return rc;
    if (!parser.positionalArguments().isEmpty())
        return fail(
            command,
            QStringLiteral("unexpected argument '%1' (see --help)").arg(parser.positionalArguments().first()),
            UsageError);
    if (!parser.isSet(sensor) || !parser.isSet(latitude))
        return fail(command, QStringLiteral("--sensor and --latitude are required (see --help)"), UsageError);

    auto number = [&](const QCommandLineOption& o, double* v) {
        bool ok = true;
        *v = parser.value(o).toDouble(&ok);
        return ok && std::isfinite(*v);
    };
    PlanRequest req;
    if (!number(latitude, &req.latitude_deg))
        return fail(command, QStringLiteral("--latitude must be a number of degrees"), UsageError);
    if (const std::string msg = validateLatitude(req.latitude_deg); !msg.empty())
        return fail(command, QString::fromStdString(msg), BadInput);
    if (parser.isSet(target) && (!number(target, &req.target_deg) || !(req.target_deg > 0.0)))
        return fail(command, QStringLiteral("--target-deg must be a positive number of degrees"), UsageError);
    if (!number(time, &req.time_s) || !(req.time_s > 0.0))
        return fail(command, QStringLiteral("--time-s must be a positive number of seconds"), UsageError);
    double ov = 5.0, npos = 36, nsw = 2, rate = 0.0, top = 30.0, acc = 60.0, rev = 0.0;
    if (!number(overhead, &ov) || ov < 0.0)
        return fail(command, QStringLiteral("--overhead-s must be a number >= 0"), UsageError);
    if (!number(positions, &npos) || npos < 3 || npos > 720 || npos != std::floor(npos))
        return fail(command, QStringLiteral("--positions must be a whole number from 3 to 720"), UsageError);
    if (!number(sweeps, &nsw) || nsw < 1 || nsw > 100 || nsw != std::floor(nsw))
        return fail(command, QStringLiteral("--sweeps must be a whole number from 1 to 100"), UsageError);
    if (parser.isSet(rotation) && (!number(rotation, &rate) || !(rate > 0.0) || rate > 360.0))
        return fail(command, QStringLiteral("--rotation-rate-dps must be a number in (0, 360]"), UsageError);
    if (!number(maxRate, &top) || !(top > 0.0) || top > 360.0)
        return fail(command, QStringLiteral("--max-rate-dps must be a number in (0, 360]"), UsageError);
    if (!number(accel, &acc) || !(acc > 0.0))
        return fail(command, QStringLiteral("--accel-dps2 must be a positive number"), UsageError);
    if (parser.isSet(reverse) && (!number(reverse, &rev) || (rev != 0.0 && rev < 0.5)))
        return fail(command, QStringLiteral("--reverse-every must be 0 or a number of revolutions >= 0.5"),
                    UsageError);
    QString err;
    if (!readNoiseModel(parser.value(sensor), &req.noise, &err))
        return fail(command, err, BadInput);
    if (const QStringList others = parser.values(axisSensor); !others.isEmpty()) {
        req.axis_noise = {req.noise};
        for (const QString& o : others) {
            NoiseModel m;
            if (!readNoiseModel(o, &m, &err))
                return fail(command, QStringLiteral("--axis-sensor: %1").arg(err), BadInput);
            req.axis_noise.push_back(m);
        }
    }
    double nAxes = sensorIsImu(parser.value(sensor)) ? 2.0 : 1.0;
    if (parser.isSet(axes)) {
        if (!number(axes, &nAxes) || nAxes < 1 || nAxes > 8 || nAxes != std::floor(nAxes))
            return fail(command, QStringLiteral("--axes must be a whole number from 1 to 8"), UsageError);
        if (!req.axis_noise.empty() && static_cast<int>(nAxes) != static_cast<int>(req.axis_noise.size()))
            return fail(command,
                        QStringLiteral("--axes %1 but --sensor and --axis-sensor give %2 axes")
                            .arg(nAxes)
                            .arg(req.axis_noise.size()),
                        UsageError);
    }
    req.axes = static_cast<int>(nAxes);

    // The carousel: the planner's rate and reversals unless given; a given rate keeps the planner's rule for
    // the reversals (at most 5 % of the time on ramps).
    SchemeParameters cont = recommendCarousel(req, parser.isSet(rotation) ? rate : top, acc);
    cont.overhead_s = ov;
    if (parser.isSet(rotation) && cont.rotation_rate_dps != rate) {
        cont.rotation_rate_dps = rate;
        cont.reverse_every_revolutions =
            std::max(1.0, std::ceil(reversalLossS(cont) / (0.05 * 360.0 / rate)));
    }
    if (parser.isSet(reverse))
        cont.reverse_every_revolutions = rev;
    SchemeParameters may{Scheme::Maytag, 4, 1, ov, 6.0};
    may.sweeps = std::max(1, static_cast<int>(req.time_s / (4.0 * (15.0 + ov))));
    Recommendation r;
    for (const auto& p :
         {SchemeParameters{Scheme::TwoPosition, 2, 1, ov, 6.0},
          SchemeParameters{Scheme::FourPosition, 4, 1, ov, 6.0},
          SchemeParameters{Scheme::NPosition, static_cast<int>(npos), static_cast<int>(nsw), ov, 6.0}, may,
          cont})
        r.schemes.push_back(predictScheme(p, req));
    {
        // Same rule as northfinding::recommend(), over the schemes as configured here.
        const bool haveTarget = req.target_deg > 0.0;
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < static_cast<int>(r.schemes.size()); ++i) {
            const double v = haveTarget ? r.schemes[i].time_to_target_s : r.schemes[i].sigma_deg_at_time;
            if (v < best) {
                best = v;
                r.recommended = i;
            }
        }
        if (r.recommended >= 0)
            r.reason = haveTarget ? QStringLiteral("%1 reaches %2 deg fastest (%3)")
                                        .arg(QString::fromStdString(r.schemes[r.recommended].name))
                                        .arg(req.target_deg)
                                        .arg(duration(best))
                                        .toStdString()
                                  : QStringLiteral("%1 gives the smallest sigma (%2 deg) in %3")
                                        .arg(QString::fromStdString(r.schemes[r.recommended].name))
                                        .arg(best, 0, 'f', 3)
                                        .arg(duration(req.time_s))
                                        .toStdString();
        else
            r.reason = "no scheme reaches the target within 7 days with this sensor";
    }

    if (parser.isSet(json)) {
        QJsonObject o;
        o.insert(QStringLiteral("latitude_deg"), req.latitude_deg);
        o.insert(QStringLiteral("time_s"), req.time_s);
        o.insert(QStringLiteral("target_deg"), recording::jsonNumber(req.target_deg));
        o.insert(QStringLiteral("noise"), recording::noiseModelToJson(req.noise));
        o.insert(QStringLiteral("axes"), axisCount(req));
        if (!req.axis_noise.empty()) {
            QJsonArray models;
            for (const NoiseModel& m : req.axis_noise)
                models.append(recording::noiseModelToJson(m));
            o.insert(QStringLiteral("axis_noise"), models);
        }
        QJsonArray schemes;
        for (const auto& p : r.schemes) {
            QJsonObject s;
            s.insert(QStringLiteral("scheme"), QString::fromStdString(p.name));
            s.insert(QStringLiteral("parameters"), parametersJson(p));
            if (p.scheme == Scheme::Continuous)
                s.insert(QStringLiteral("plan"), carouselPlanJson(p.parameters, req.time_s));
            s.insert(QStringLiteral("method"), QString::fromStdString(p.method));
            s.insert(QStringLiteral("axes"), p.axes);
            s.insert(QStringLiteral("sigma_deg_at_time"), recording::jsonNumber(p.sigma_deg_at_time));
            s.insert(QStringLiteral("time_to_target_s"), recording::jsonNumber(p.time_to_target_s));
            QJsonArray t, sg;
            for (size_t i = 0; i < p.time_s.size(); ++i) {
                t.append(p.time_s[i]);
                sg.append(p.sigma_deg[i]);
            }
            s.insert(QStringLiteral("curve"),
                     QJsonObject{{QStringLiteral("time_s"), t}, {QStringLiteral("sigma_deg"), sg}});
            schemes.append(s);
        }
        o.insert(QStringLiteral("schemes"), schemes);
        o.insert(QStringLiteral("recommended"),
                 r.recommended >= 0 ? QJsonValue(QString::fromStdString(r.schemes[r.recommended].name))
                                    : QJsonValue(QJsonValue::Null));
        o.insert(QStringLiteral("reason"), QString::fromStdString(r.reason));
        printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
        return Ok;
    }
    QString text = QStringLiteral("Latitude %1 deg, ARW %2 deg/sqrt(h), bias instability %3 deg/h, %4 "
                                  "gyro axes (continuous uses the x axis alone)\n")
                       .arg(req.latitude_deg)
                       .arg(req.noise.arw_deg_per_sqrt_h)
                       .arg(req.noise.bias_instability_deg_per_h)
                       .arg(axisCount(req));
    text += QStringLiteral("%1 %2 %3  %4\n")
                .arg(QStringLiteral("scheme"), -14)
                .arg(QStringLiteral("sigma at %1").arg(duration(req.time_s)), -18)
                .arg(QStringLiteral("to target"), -14)
                .arg(QStringLiteral("parameters"));
    for (const auto& p : r.schemes)
        text += QStringLiteral("%1 %2 %3  %4\n")
                    .arg(QString::fromStdString(p.name), -14)
                    .arg(QStringLiteral("%1 deg").arg(p.sigma_deg_at_time, 0, 'f', 3), -18)
                    .arg(req.target_deg > 0.0 ? duration(p.time_to_target_s) : QStringLiteral("-"), -14)
                    .arg(QString::fromStdString(p.description));
    text += QStringLiteral("recommended: %1\n").arg(QString::fromStdString(r.reason));
    text += QStringLiteral("carousel as a plan file: %1\n")
                .arg(QString::fromUtf8(
                    QJsonDocument(carouselPlanJson(cont, req.time_s)).toJson(QJsonDocument::Compact)));
    printOut(text);
    return Ok;
}

} // namespace northseek::cli
