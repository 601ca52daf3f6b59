#include "core/analysis/recorded_run.h"

namespace northseek::analysis {

RunShape runShapeOf(const QJsonObject& sessionJson) {
    const QString scheme =
        sessionJson.value(QLatin1String("plan")).toObject().value(QLatin1String("scheme")).toString();
    if (scheme == QLatin1String("positions"))
        return RunShape::Positions;
    if (scheme == QLatin1String("continuous"))
        return RunShape::Continuous;
    if (scheme == QLatin1String("static"))
        return RunShape::Static;
    return RunShape::Unknown;
}

std::variant<RecordedRun, recording::LogError> openRecordedRun(const QString& path,
                                                               const recording::ReadOptions& options) {
    auto read = recording::readGyroLog(path.toStdString(), options);
    if (auto* err = std::get_if<recording::LogError>(&read))
        return std::move(*err);
    RecordedRun run;
    run.log = std::move(std::get<recording::GyroLog>(read));
    run.latitude_deg = recording::metadataNumber(run.log, "latitude_deg");
    if (recording::isSessionDir(path)) {
        recording::SessionInfo info;
        QString ignored; // readGyroLog has read session.json already: what it could not read stays unknown
        if (recording::readSessionInfo(path, &info, &ignored)) {
            run.isSession = true;
            run.session = info.json;
            run.sensor = recording::recordedSensor(info.json);
            run.shape = runShapeOf(info.json);
        }
    }
    return run;
}

AnalysisOptions recordedAnalysisOptions(const RecordedRun& run, Method method) {
    AnalysisOptions o;
    o.method = method;
    o.latitude_deg = run.latitude_deg;
    if (run.sensor)
        o.noise = run.sensor->noise;
    o.shape = run.shape;
    return o;
}

} // namespace northseek::analysis
