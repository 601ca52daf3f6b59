#pragma once
// Gyro protocol emulators: they turn simulated samples into the device's output lines and answer its
// commands. No I/O and no clock of their own: the bench asks for a line at each sample time.
#include <QByteArray>
#include <QString>

#include <functional>

namespace northseek::emulators {

// What one output sample knows about the world (the X axis rate comes from the GyroModel).
struct GyroSampleContext {
    double t_s = 0.0;
    double rate_x_dps = 0.0; // sensitive axis
    double temperature_c = 25.0;
    double azimuth_deg = 0.0; // of the X axis: heading + table angle
    double table_rate_dps = 0.0;
    double latitude_deg = 0.0;
    double noise_y_dps = 0.0, noise_z_dps = 0.0; // white noise for the other axes (VectorNav prints three)
};

class GyroEmulator {
public:
    virtual ~GyroEmulator() = default;
    virtual QByteArray receive(const QByteArray& bytes) = 0; // host commands -> replies
    virtual double outputRateHz() const = 0;                 // 0: not streaming
    virtual void setOutputRateHz(double hz) = 0;             // fault gyro-rate-hz-at, or a register write
    virtual QByteArray sampleLine(const GyroSampleContext& s) = 0;
    std::function<void(const QString&)> log;
};

// `$GYR,<t_us>,<rate_dps>,<temp_C>,<status>*CS\r\n` at a fixed rate; the bridge has no commands (input
// ignored).
class GyrEmulator final : public GyroEmulator {
public:
    explicit GyrEmulator(double rateHz) : rate_(rateHz) {}
    QByteArray receive(const QByteArray& bytes) override;
    double outputRateHz() const override { return rate_; }
    void setOutputRateHz(double hz) override { rate_ = hz; }
    QByteArray sampleLine(const GyroSampleContext& s) override;
    static QByteArray formatLine(double t_s, double rate_dps, double temp_c, int status = 0);

private:
    double rate_;
    QByteArray pending_;
};

// VectorNav ASCII (VN-100): `$VNYMR` at 40 Hz from power-up; RRG/WRG (1 model, 3 serial, 5 baud, 6 async
// type, 7 async rate), ASY pause/resume; XOR8 or CRC16 checksums (`*XX` unchecked); `$VNERR,NN` on errors.
class VectorNavEmulator final : public GyroEmulator {
public:
    VectorNavEmulator();
    QByteArray receive(const QByteArray& bytes) override;
    double outputRateHz() const override;
    void setOutputRateHz(double hz) override { asyncRate_ = hz; }
    QByteArray sampleLine(const GyroSampleContext& s) override;

    static QByteArray frame(const QByteArray& body, bool crc16 = false); // "$" body "*" checksum "\r\n"
    // yaw pitch roll (deg), mag x y z (gauss), accel x y z (m/s^2), gyro x y z (rad/s), in the device's
    // widths.
    static QByteArray ymrLine(const double (&v)[12]);

private:
    QByteArray handleLine(const QByteArray& line);
    QByteArray error(int code) const;

    QByteArray pending_;
    double asyncRate_ = 40.0;
    int asyncType_ = 14; // YMR
    bool paused_ = false;
    int baud_ = 115200;
};

} // namespace northseek::emulators
