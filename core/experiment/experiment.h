#pragma once
// The experiment facade the GUI and `northseek-cli run` both use. Given a Plan, the latitude, an output
// folder and either device settings or "simulated bench" options, it starts the SimulatedBench (in-process,
// over real pseudo-terminals, so the serial path is the real one) or opens the real ports, makes the drivers,
// and wires
//     drivers -> Sequencer -> { SessionWriter (own thread), live estimator, your slots }
// It re-emits the sequencer's signals, so a view binds to one object whether the run is live or replayed
// (Replay below feeds a recorded session through the same signals).
#include "core/experiment/event.h"
#include "core/experiment/plan.h"
#include "core/experiment/sequencer.h"
#include "core/io/device_state.h"
#include "core/io/gyro_source.h"
#include "core/io/turntable.h"
#include "core/math/noise_model.h"
#include "core/math/northfinding/heading_estimate.h"
#include "core/math/sample.h"

#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <memory>
#include <optional>
#include <vector>

namespace northseek::experiment {

struct DeviceSettings {
    QString turntablePort;                               // "/dev/ttyUSB0" (or a pty path)
    QString turntableProtocol = QStringLiteral("zaber"); // "zaber" | "grbl"
    QString gyroPort;
    QString gyroProtocol = QStringLiteral("gyr"); // "gyr" | "vectornav" | "csv" | "murata"
    io::TurntableSettings turntable;
    io::GyroSettings gyro;
};

struct SimulatedBenchSettings {
    QString turntableProtocol = QStringLiteral("zaber");
    QString gyroProtocol = QStringLiteral("gyr");
    double heading_deg = 0.0;                   // the simulated truth
    QString sensor = QStringLiteral("scc1300"); // preset name or sensor JSON file
    quint64 seed = 1;
    double accel = 1.0;  // simulated seconds per wall-clock second
    double rateHz = 0.0; // gyro output rate; 0: the sensor's
    QStringList faults;  // fault specs of the emulator ("gyro-hangup-at=120,for=5")
};

struct ExperimentConfig {
    Plan plan;
    double latitude_deg = 0.0;
    QString outDir;     // the session folder is created inside it ("YYYYMMDD-HHMMSS")
    QString sessionDir; // or exactly this folder (must not hold a session yet); wins over outDir
    QString notes;      // operator notes, into session.json
    // The gyro's sensor preset or sensor JSON file, recorded in session.json "sensor" with its noise model,
    // which then weighs the dwells in every estimate (live, final, analyze, replay, report). Empty: the
    // simulated bench's sensor when simulated, else none (the fit then infers the noise from the dwells'
    // scatter).
    QString sensor;
    bool simulated = true; // true: SimulatedBench with `sim`; false: real ports with `devices`
    SimulatedBenchSettings sim;
    DeviceSettings devices;
    double reconnectTimeoutS = 30.0; // a lost device may take this long (host time) to come back
    double connectTimeoutS = 30.0;
    bool homeFirst = true; // home a turntable that reports no reference before the first move
};

// The `analyze` default on a session, used for the live estimate and the final result, so the result `run`
// prints is what `northseek-cli analyze SESSION_DIR` prints: the N-position fit for positions plans, the
// continuous-rotation regression for continuous plans. `samples` is the stream as recorded (all phases): the
// estimators find the dwells themselves, exactly as they do in samples.csv.
// With a noise model (the session's recorded sensor), positions plans use GLS with the model's dwell-mean
// covariance, as `analyze --sensor` does.
HeadingEstimate estimateForPlan(const Plan& plan, const std::vector<Sample>& samples, double latitudeDeg,
                                const std::optional<NoiseModel>& noise = std::nullopt);

class Experiment : public QObject {
    Q_OBJECT
public:
    explicit Experiment(const ExperimentConfig& config, QObject* parent = nullptr);
    ~Experiment() override; // aborts a run still going and closes the session

    // Creates the session folder, starts the bench (simulated) or opens the ports, then the sequencer.
    // false and *error (one line) when nothing could start; the run's later outcome comes with finished().
    bool start(QString* error);
    void pause();
    void resume();
    void abort(const QString& reason = QString());

    const ExperimentConfig& config() const { return m_config; }
    QString sessionDir() const;
    Sequencer* sequencer() const { return m_seq.get(); }
    Sequencer::State state() const;
    HeadingEstimate result() const;  // the final estimate (valid after finished(Done))
    QJsonObject resultJson() const;  // the `analyze` JSON of result() plus "session_dir" and "state"
    QJsonObject sessionJson() const; // what session.json holds now
    bool isFinished() const;

signals:
    void stateChanged(northseek::experiment::Sequencer::State state,
                      northseek::experiment::Sequencer::State previous);
    void progress(int position, int count, double elapsedS, double remainingS);
    void samplesReady(const QVector<northseek::Sample>& samples);
    void eventRaised(const northseek::experiment::Event& event);
    void estimateUpdated(const northseek::HeadingEstimate& estimate);
    void deviceStateChanged(const QString& device, northseek::io::DeviceState state, const QString& detail);
    // After the session files are closed: everything is on disk when this arrives.
    void finished(northseek::experiment::Sequencer::State state, const QString& message);

private:
    struct Impl;
    ExperimentConfig m_config;
    std::unique_ptr<Sequencer> m_seq;
    std::unique_ptr<Impl> d;
};

// Feeds a recorded session (or a gyro log CSV) through the same signals as a live run: samples in batches,
// the recorded events, the estimate after every completed position and at the end. Re-analysis with other
// settings works on the same samples (estimateForPlan, or the northfinding functions directly).
class Replay : public QObject {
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
    const QVector<Event>& events() const;
    const Plan& plan() const; // from session.json; for a CSV, inferred (positions or static)
    double latitudeDeg() const;
    QJsonObject sessionJson() const; // empty for a CSV
    // The recorded sensor's noise model (session.json "sensor"), which the replayed estimates use.
    std::optional<NoiseModel> sensorNoise() const;

signals:
    void progress(int position, int count, double elapsedS, double remainingS);
    void samplesReady(const QVector<northseek::Sample>& samples);
    void eventRaised(const northseek::experiment::Event& event);
    void estimateUpdated(const northseek::HeadingEstimate& estimate);
    void finished(northseek::experiment::Sequencer::State state, const QString& message);

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace northseek::experiment
