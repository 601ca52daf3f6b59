#pragma once
// A recorded session (or a gyro log CSV) as a StreamSource (core/stream), after QGroundControl's
// LogReplayLink: the same signals as a live run, in the order the live run emitted them (each event after
// the samples before it), at any speed. Estimates are recomputed through the one analysis path as the live
// run computed them: after every completed dwell from the second on (DwellTracker), and at the end.
// The record is held as compact columns (recording::SampleColumns, ~12 bytes a sample instead of 72: a 7-hour
// 1 kHz session in 0.3 GB, issue 20) and emitted in batches of at most kMaxBatch samples, one batch group per
// event-loop turn, so the window keeps drawing (and shows the progress) while a long session streams in.
#include "core/experiment/plan.h"
#include "core/math/noise_model.h"
#include "core/recording/sample_columns.h"
#include "core/stream/event.h"
#include "core/stream/sample.h"
#include "core/stream/stream_source.h"

#include <QJsonObject>
#include <QString>
#include <QVector>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace northseek::experiment {

class Replay : public stream::StreamSource {
    Q_OBJECT
public:
    // At most this many samples per samplesReady batch (a consumer's per-batch arrays stay small), and at
    // most kSamplesPerTick per timer tick when replaying as fast as possible (the event loop runs in
    // between: about 4 turns a second on the 2-core machine, each redrawing the plots once; 2^19 spent 12 %
    // of a 7-hour session's open redrawing).
    static constexpr std::size_t kMaxBatch = std::size_t(1) << 15;
    static constexpr std::size_t kSamplesPerTick = std::size_t(1) << 20;

    explicit Replay(QObject* parent = nullptr);
    ~Replay() override;

    // A session folder or a CSV; the latitude from the session / `# latitude_deg:` unless given (finite).
    // `progress` (0..1), when given, is called now and then while the file is read (the parallel reader's).
    bool open(const QString& path, double latitudeDeg, QString* error,
              const std::function<void(double)>& progress = {});
    // speed: simulated seconds per wall-clock second; 0 = as fast as possible. Emits finished(Done) at the
    // end.
    void play(double speed = 0.0);
    void stop();

    // The whole record, as recorded (columns: size(), at(i), toVector(), forEachBlock()).
    const recording::SampleColumns& samples() const;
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
