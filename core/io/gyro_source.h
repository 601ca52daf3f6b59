#pragma once
// The gyro interface the sequencer, recorder and GUI use. Implementations ($GYR / CSV / Murata lines,
// VectorNav ASCII) run their serial port on a worker thread; calls return at once, readings arrive in BATCHES
// (one signal per batchMs, never per sample) in the thread that owns this object.
#include "core/io/device_state.h"
#include "core/io/gyro_reading.h"

#include <QObject>
#include <QString>
#include <QVector>
#include <cstdint>

namespace northseek::io {

struct GyroCounters {
    std::uint64_t good = 0;         // readings delivered
    std::uint64_t bad = 0;          // lines/frames rejected (checksum, truncated, field count, NaN, unknown)
    std::uint64_t droppedBytes = 0; // bytes thrown away while resynchronizing (garbage, overlong lines)
    std::uint64_t gaps = 0;         // sequence/time gaps detected
    std::uint64_t missed = 0;       // samples estimated lost in those gaps
    std::uint64_t reconnects = 0;   // link recovered after a loss
};

struct GyroSettings {
    int baud = 115200;
    double rateHz = 0.0;     // 0: measured from device time ($GYR, CSV); VectorNav: output rate to configure
                             // (default 200 when 0); Murata lines (no time field): required, else 1000
    int batchMs = 33;        // readingsReady at most this often (30 Hz)
    double watchdog_s = 0.5; // streaming and silent this long = link lost
    double reconnectMin_s = 0.1;
    double reconnectMax_s = 2.0;
    double giveUpAfter_s = 60.0;   // 0: retry forever
    double murataLsbPerDps = 50.0; // Murata `G:` raw counts per deg/s (SCC1300-D02: 50)
    // VectorNav
    bool vnConfigure = true;                  // write registers 6/7 (output type, rate) on open
    QString vnOutput = QStringLiteral("ymr"); // "ymr" ($VNYMR) or "imu" ($VNIMU)
    bool vnCrc16 = false;                     // send commands with the 16-bit CRC instead of XOR8
    double vnTimeBaseWarnFraction = 0.05;     // warn when sample-count time and host time differ by more
};

class GyroSource : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~GyroSource() override = default;

    virtual void open() = 0; // open + identify (+ configure); Connected when done
    virtual void close() = 0;
    virtual void start() = 0; // start delivering readings (opens first if needed)
    virtual void stop() = 0;  // stop delivering; the port stays open

    virtual DeviceIdentity identity() const = 0;
    virtual double sampleRateHz() const = 0; // configured or measured; 0 until known
    virtual GyroCounters counters() const = 0;
    virtual DeviceState state() const = 0;

signals:
    void readingsReady(const QVector<northseek::io::GyroReading>& readings);
    void gapDetected(double t_s, quint64 missedSamples); // a hole in the stream starting at device time t_s
    void countersChanged(const northseek::io::GyroCounters& counters);
    void stateChanged(northseek::io::DeviceState state, const QString& detail);
    void identified(const northseek::io::DeviceIdentity& identity);
    void error(const QString& message);
    void warning(const QString& message); // non-fatal: time base mismatch, sporadic bad lines
};

} // namespace northseek::io

Q_DECLARE_METATYPE(northseek::io::GyroReading)
Q_DECLARE_METATYPE(northseek::io::GyroCounters)
