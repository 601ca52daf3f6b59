#pragma once
// The simulated bench: a turntable and a gyro on two pseudo-terminals, speaking the real protocols
// (PROTOCOLS.md), driven by one simulation clock on a thread of its own. `accel` runs that clock faster than
// real time; gyro timestamps follow the simulated clock, so an accelerated run is the same run, sooner. Used
// by northseek-sim, by `northseek-cli run --sim`, by the GUI's "Simulated bench" and by integration tests
// (open the paths with QSerialPort like real devices).
#include "core/io/emulators/fault_spec.h"
#include "core/io/emulators/turntable_emulators.h"
#include "core/math/noise/sensor_spec.h"
#include "core/math/noise/turntable_model.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

namespace northseek::emulators {

// One gyro sample as simulated, with its truth (called on the simulation thread; keep it quick).
struct BenchSample {
    double t_s = 0.0;
    double rate_dps = 0.0; // what the sensor output (before protocol formatting)
    double temperature_c = 0.0;
    double table_true_deg = 0.0; // physical table angle
    double table_rate_dps = 0.0;
    double table_encoder_deg = 0.0;
    double earth_dps = 0.0; // noise-free Earth-rate part of rate_dps
    double bias_dps = 0.0;  // total bias at this sample
    bool sent = false;      // false: dropped by a fault or the port was hung up
};

class SimulatedBench : public QObject {
    Q_OBJECT
public:
    struct Options {
        QString turntableProtocol = QStringLiteral("zaber"); // "zaber" | "grbl" | "smc100" | "apt"
        QString gyroProtocol = QStringLiteral("gyr");        // "gyr" | "vectornav" | "xsens"
        double heading_deg = 0.0;
        double latitude_deg = 29.5;
        SensorSpec sensor = *sensorPreset("scc1300");
        quint64 seed = 1;
        double accel = 1.0;     // simulated seconds per wall-clock second (> 0)
        double rateHz = 0.0;    // $GYR output rate; 0: the sensor's rate_hz (VectorNav: 40 Hz, register 7)
        int gyrAxes = 1;        // $GYR form: 1 axis, or 3 (x, y, z of the bench's three-axis model)
        QString linkDir;        // non-empty: keep symlinks linkDir/turntable and linkDir/gyro
        QStringList faults;     // fault specs (fault_spec.h)
        bool verbose = false;   // log received lines and port events to stderr
        double durationS = 0.0; // > 0: stop at this simulated time and emit finished()
        // The table's drive: 0.1 % fast against the gyro's clock with a 0.2 % once-per-revolution speed
        // ripple in constant-rate rotation (issue #16: a real speed is never exactly the commanded one).
        noise::TurntableParams table = [] {
            noise::TurntableParams p;
            p.speed_scale_error = 1e-3;
            p.speed_ripple_fraction = 2e-3;
            return p;
        }();
        // The turntable's latency, simulated seconds, each uniform in [min, max]: the device takes its
        // reading this long after the command's bytes arrived (parsing, the next control-loop tick)...
        double tableReadDelayMinS = 0.0005;
        double tableReadDelayMaxS = 0.0015;
        // ...and its reply reaches the port this long after that (the reply's bytes at 115200 baud, a USB
        // adapter's latency timer: FTDI's holds received bytes up to 16 ms by default). 2..15 ms in all; all
        // four 0: replies at once.
        double tableReplyDelayMinS = 0.0015;
        double tableReplyDelayMaxS = 0.0135;
        ZaberConfig zaber;
        GrblConfig grbl;
        Smc100Config smc100;
        AptConfig apt;
        std::function<void(const BenchSample&)> onSample; // optional, called on the simulation thread
    };

    explicit SimulatedBench(Options options, QObject* parent = nullptr);
    ~SimulatedBench() override;

    // Opens the ptys and starts the clock. false and *error (one line) on bad options or a pty failure.
    bool start(QString* error);
    void stop(); // stops the clock, closes the ptys, removes the links. Idempotent.
    bool isRunning() const;

    QString turntablePath() const; // /dev/pts/N (changes when a hang-up fault re-creates the port)
    QString gyroPath() const;
    double simulatedTimeS() const;
    const Options& options() const { return options_; }

signals:
    void portRecreated(const QString& role, const QString& path); // role "turntable" | "gyro"
    void portClosed(const QString& role);
    void finished(); // durationS reached

private:
    struct Impl;
    Options options_;
    std::unique_ptr<Impl> d_;
};

// Sensor JSON file (resources/sensors/*.json format; also accepts the `northseek-cli allan --json` output,
// whose "noise" object has the same keys). nullopt and *error (one line) on a missing file, bad JSON, unknown
// keys or values that cannot be simulated.
std::optional<SensorSpec> sensorSpecFromJsonFile(const QString& path, QString* error);
std::optional<SensorSpec> sensorSpecFromJson(const QByteArray& json, QString* error);
// A preset name (scc1300, adis16495, fog, adis16465, adxrs453), a JSON file path, or a name under :/sensors/.
std::optional<SensorSpec> resolveSensor(const QString& presetOrFile, QString* error);

} // namespace northseek::emulators
