#include "core/experiment/session_manifest.h"

#include "core/experiment/experiment.h"
#include "core/recording/estimate_json.h"
#include "core/version.h"

#include <QDateTime>
#include <QLocale>

namespace northseek::experiment {

namespace {
QString isoNow() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}
} // namespace

QJsonObject initialManifest(const ExperimentConfig& c, const QJsonObject& devices,
                            const QJsonObject& sensor) {
    QJsonObject m{{"format", "northseek-session-1"},
                  {"state", "running"},
                  {"software", QString::fromStdString(versionLine("northseek"))},
                  {"software_version", QString::fromLatin1(versionString())},
                  {"git_revision", QString::fromLatin1(gitRevision())},
                  {"start_time", isoNow()},
                  {"latitude_deg", c.latitude_deg},
                  {"notes", c.notes},
                  {"plan", planToJson(c.plan)},
                  {"devices", devices}};
    if (!sensor.isEmpty())
        m.insert(QStringLiteral("sensor"), sensor);
    return m;
}

std::vector<std::pair<QString, QString>> samplesMetadata(const ExperimentConfig& c,
                                                         const QJsonObject& manifest) {
    return {{QStringLiteral("latitude_deg"),
             QString::number(c.latitude_deg, 'g', QLocale::FloatingPointShortest)},
            {QStringLiteral("plan"), c.plan.name},
            {QStringLiteral("software"), QString::fromStdString(versionLine("northseek"))},
            {QStringLiteral("start_time"), manifest.value(QLatin1String("start_time")).toString()}};
}

void recordIdentity(QJsonObject* manifest, const QString& device, const io::DeviceIdentity& id) {
    QJsonObject devices = manifest->value(QLatin1String("devices")).toObject();
    QJsonObject one = devices.value(device).toObject();
    one.insert(QStringLiteral("identity"), QJsonObject{{"protocol", id.protocol},
                                                       {"model", id.model},
                                                       {"serial", id.serial},
                                                       {"firmware", id.firmware},
                                                       {"port", id.port},
                                                       {"text", id.text()}});
    devices.insert(device, one);
    manifest->insert(QStringLiteral("devices"), devices);
}

QJsonArray resultsPerMethod(const std::vector<Sample>& samples, const analysis::AnalysisOptions& options) {
    analysis::AnalysisOptions all = options;
    all.method = analysis::Method::All;
    const analysis::AnalysisResult r = analysis::analyze(samples, all);
    QJsonArray out;
    if (r.estimates.empty()) {
        HeadingEstimate e = r.first();
        e.method = "fit";
        out.append(recording::headingEstimateToJson(e));
        return out;
    }
    for (std::size_t i = 0; i < r.estimates.size(); ++i)
        if (i == 0 || r.estimates[i].valid)
            out.append(recording::headingEstimateToJson(r.estimates[i]));
    return out;
}

void recordGaps(QJsonObject* manifest, qint64 gaps, qint64 missedSamples, double missingS, double longestS,
                int repeats, double repeatLostS) {
    manifest->insert(QStringLiteral("gaps"),
                     QJsonObject{{"count", static_cast<double>(gaps)},
                                 {"missed_samples", static_cast<double>(missedSamples)},
                                 {"missing_s", missingS},
                                 {"longest_s", longestS},
                                 {"repeats", repeats},
                                 {"repeat_lost_s", repeatLostS}});
}

void recordEnd(QJsonObject* manifest, stream::RunState state, const QString& message, qint64 samplesWritten) {
    manifest->insert(QStringLiteral("state"), stream::runStateName(state));
    manifest->insert(QStringLiteral("end_time"), isoNow());
    if (!message.isEmpty())
        manifest->insert(QStringLiteral("message"), message);
    manifest->insert(QStringLiteral("samples"), static_cast<double>(samplesWritten));
}

} // namespace northseek::experiment
