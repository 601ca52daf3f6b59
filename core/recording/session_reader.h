#pragma once
// Reading a session folder back: session.json and events.csv here; samples.csv through readGyroLog
// (core/recording/gyro_log.h), which understands session folders. Tolerates what a crash leaves behind: a
// last line without its newline is ignored, a session.json still saying "running" is reported as such.
#include "core/math/noise_model.h"
#include "core/stream/event.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <optional>

namespace northseek::recording {

struct SessionInfo {
    QJsonObject json; // session.json as written
    QString state;    // "running" (still running, or the process died), "done", "failed", "aborted"
    double latitudeDeg = 0.0;
    bool complete = false; // the writer closed it (state is not "running")
};

// session.json "sensor": {"name", "spec", "noise": {...}}, written when the run knew its gyro (a sensor
// preset chosen, or the simulated bench's sensor). Its noise model lets analyze, replay and the report weigh
// the dwells by it (GLS), as `--sensor` would. nullopt when absent or unusable.
struct RecordedSensor {
    QString name; // "scc1300"
    NoiseModel noise;
};
std::optional<RecordedSensor> recordedSensor(const QJsonObject& sessionJson);

bool isSessionDir(const QString& path); // a folder with session.json and samples.csv
bool readSessionInfo(const QString& dir, SessionInfo* out, QString* error);
// events.csv; complete rows only. A malformed complete row is skipped rather than fatal, so that one damaged
// line does not cost the other events (nor a replay or report of the session); each skipped row is described
// in *skipped ("events.csv:12: bad time field"), when given. False only when the file cannot be read.
bool readSessionEvents(const QString& dir, QVector<stream::Event>* out, QString* error,
                       QStringList* skipped = nullptr);

} // namespace northseek::recording
