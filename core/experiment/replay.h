#pragma once
// A recorded session (or a gyro log CSV) as a StreamSource (core/stream), after QGroundControl's
// LogReplayLink: the same signals as a live run, in the order the live run emitted them (each event after
// the samples before it), at any speed. Estimates are recomputed through the one analysis path as the live
// run computed them: after every completed dwell from the second on (DwellTracker), and at the end.
#include "core/experiment/plan.h"
#include "core/math/noise_model.h"
#include "core/stream/event.h"
#include "core/stream/sample.h"
#include "core/stream/stream_source.h"

#include <QJsonObject>
#include <QString>
#include <QVector>

#include <memory>
#include <optional>
#include <vector>

namespace northseek::experiment {

class Replay : public stream::StreamSource {
    Q_OBJECT
public:
    explicit Replay(QObject* parent = nullptr);
    ~Replay() override;

    // A session folder or a CSV; the latitude from the session / `# latitude_deg:` unless given (finite).
    bool open(const QString& path, double latitudeDeg, QString* error);
    // speed: simulated seconds per wall-clock second; 0 = as fast as possible. Emits finished(Done) at the
    // end.
    void play(double speed = 0.0);
    void stop();

    const std::vector<Sample>& samples() const;
    const QVector<stream::Event>& events() const;
    const Plan& plan() const; // from session.json; for a CSV, inferred (positions or static)
    double latitudeDeg() const;
    QJsonObject sessionJson() const; // empty for a CSV
    // The recorded sensor's noise model (session.json "sensor"), which the replayed estimates use.
    std::optional<NoiseModel> sensorNoise() const;

private:
    void tick();
    void emitUpTo(std::size_t end); // samples [next, end) in batches cut at the events between them

    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace northseek::experiment
