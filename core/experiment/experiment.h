#pragma once
// The experiment facade the GUI and `northseek-cli run` both use. Given a Plan, the latitude, an output
// folder and either device settings or "simulated bench" options, it starts the SimulatedBench (in-process,
// over real pseudo-terminals, so the serial path is the real one) or opens the real ports, makes the drivers,
// and wires
//     drivers -> Sequencer -> { SessionWriter (own thread), live estimate (core/analysis), your slots }
// It is a StreamSource (core/stream) re-emitting the sequencer's stream, so a view binds to it exactly as to
// a Replay (replay.h).
#include "core/experiment/plan.h"
#include "core/experiment/sequencer.h"
#include "core/io/device_state.h"
#include "core/io/gyro_source.h"
#include "core/io/turntable.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/stream_source.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cmath>
#include <memory>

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

class Experiment : public stream::StreamSource {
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

    const ExperimentConfig& config() const { return config_; }
    QString sessionDir() const;
    Sequencer* sequencer() const { return seq_.get(); }
    Sequencer::State state() const;
    HeadingEstimate result() const;  // the final estimate (valid after finished(Done))
    QJsonObject resultJson() const;  // the `analyze` JSON of result() plus "session_dir" and "state"
    QJsonObject sessionJson() const; // what session.json holds now
    bool isFinished() const;
    // Where a rotation's table angles come from so far (issue #16): for the GUI's readout.
    struct TableAngleStatus {
        bool rotation = false;      // a continuous plan (nothing to show otherwise)
        QString source;             // "measured" | "commanded" (Sequencer::tableAngleSource)
        double measuredShare = 0.0; // of the rotating samples: angle from readings (fitted or interpolated)
        double fittedShare = 0.0;   // of them: fitted through the readings around them
        qint64 readings = 0;        // table readings placed on the gyro clock
        double latencyS = std::nan(""); // the clock model's median latency, host s (NaN until it is ready)
    };
    TableAngleStatus tableAngleStatus() const;
    // Why the session could not be created or written ("…/samples.csv: No space left on device"); empty
    // while all is well. A write error stops the run (failed): what was written stays readable.
    QString storageError() const;
    // What kind of thing made start() return false (the CLI's exit code follows it).
    enum class StartFailure { None, Input, Device, Storage, Internal };
    StartFailure startFailure() const;

signals:
    void deviceStateChanged(const QString& device, northseek::io::DeviceState state, const QString& detail);
    // finished() (StreamSource) comes after the session files are closed: everything is on disk then.

private:
    struct Impl;
    void wireBench(); // bench_wiring.cpp: drivers <-> sequencer, homing, device states, identities
    void finish(Sequencer::State state, const QString& message);

    ExperimentConfig config_;
    std::unique_ptr<Sequencer> seq_;
    std::unique_ptr<Impl> d;
};

} // namespace northseek::experiment
