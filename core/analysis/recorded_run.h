#pragma once
// A recorded run as the analysis needs it: the samples of a gyro log CSV or a session folder, with what the
// session says about them (latitude, the sensor's noise model, the plan's shape). The CLI's analyze, the
// report and replay open recordings through here, so they weigh and split the same samples the same way.
#include "core/analysis/analysis.h"
#include "core/recording/gyro_log.h"
#include "core/recording/session_reader.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <variant>

namespace northseek::analysis {

struct RecordedRun {
    recording::GyroLog log;
    bool isSession = false;
    QJsonObject session;                      // session.json (empty for a bare log)
    double latitude_deg = northfinding::kNaN; // session.json / `# latitude_deg:`; NaN when neither says
    std::optional<recording::RecordedSensor> sensor; // session.json "sensor", when usable
    RunShape shape = RunShape::Unknown;              // from session.json "plan"
};

// The plan's scheme in session.json ("positions" | "continuous" | "static"); Unknown when absent.
RunShape runShapeOf(const QJsonObject& sessionJson);

// Reads `path` (a session folder or a gyro log CSV) with `options`; the session's files when it is one.
std::variant<RecordedRun, recording::LogError> openRecordedRun(const QString& path,
                                                               const recording::ReadOptions& options = {});

// The analysis options a recording implies: its latitude, its recorded sensor's noise model, its shape.
AnalysisOptions recordedAnalysisOptions(const RecordedRun& run, Method method = Method::Default);

} // namespace northseek::analysis
