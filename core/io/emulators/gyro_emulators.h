#pragma once
// Gyro protocol emulators: they turn simulated samples into the device's output lines and answer its
// commands. No I/O and no clock of their own: the bench asks for a line at each sample time.
#include <QByteArray>
#include <QString>

#include <functional>

namespace northseek::emulators {

// What one output sample knows about the world. The rates and specific force are the IMU model's readings
// (noise::ImuModel) in the body frame of METHOD.md section 2 (x forward = the sensitive axis, y right, z
// down), the table's rotation included; each emulator turns them into its device's frame and units.
struct GyroSampleContext {
    double t_s = 0.0;
    double rate_x_dps = 0.0; // sensitive axis
    double rate_y_dps = 0.0, rate_z_dps = 0.0;
    double acc_g[3] = {0.0, 0.0, -1.0}; // specific force, g: at rest and level (0, 0, -1)
    double temperature_c = 25.0;
    double azimuth_deg = 0.0; // of the X axis: heading + table angle (attitude and magnetometer outputs)
    double table_rate_dps = 0.0;
    double latitude_deg = 0.0;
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

// `$GYR,<t_us>,<rate_dps>,<temp_C>,<status>*CS\r\n` at a fixed rate, or with axes 3 the three-axis form
// `$GYR,<t_us>,<rx_dps>,<ry_dps>,<rz_dps>,<temp_C>,<status>*CS\r\n` (PROTOCOLS.md: a bridge reading a
// three-axis part); the bridge has no commands (input ignored).
class GyrEmulator final : public GyroEmulator {
public:
    explicit GyrEmulator(double rateHz, int axes = 1) : rate_(rateHz), axes_(axes == 3 ? 3 : 1) {}
    int axes() const { return axes_; }
    QByteArray receive(const QByteArray& bytes) override;
    double outputRateHz() const override { return rate_; }
    void setOutputRateHz(double hz) override { rate_ = hz; }
    QByteArray sampleLine(const GyroSampleContext& s) override;
    static QByteArray formatLine(double t_s, double rate_dps, double temp_c, int status = 0);
    static QByteArray formatLine3(double t_s, const double (&rate_dps)[3], double temp_c, int status = 0);

private:
    double rate_;
    int axes_;
    QByteArray pending_;
};

// VectorNav ASCII (VN-100): `$VNYMR` at 40 Hz from power-up; RRG/WRG (0 tag, 1 model, 2 hardware revision,
// 3 serial, 4 firmware, 5 baud, 6 async type, 7 async rate — 5-7 with an optional port —, 8 yaw/pitch/roll,
// 9 quaternion, 27 YMR, 75-77 binary output: stored), the VN-100 async types, ASY pause/resume; XOR8 or CRC16
// checksums (`*XX` unchecked); `$VNERR,NN` on errors.
class VectorNavEmulator final : public GyroEmulator {
public:
    VectorNavEmulator();
    QByteArray receive(const QByteArray& bytes) override;
    double outputRateHz() const override;
    void setOutputRateHz(double hz) override { ports_[0].asyncRate = hz; }
    QByteArray sampleLine(const GyroSampleContext& s) override;

    static QByteArray frame(const QByteArray& body, bool crc16 = false); // "$" body "*" checksum "\r\n"
    // yaw pitch roll (deg), mag x y z (gauss), accel x y z (m/s^2), gyro x y z (rad/s), in the device's
    // widths.
    static QByteArray ymrLine(const double (&v)[12]);

private:
    QByteArray handleLine(const QByteArray& line);
    QByteArray error(int code) const;

    QByteArray registerValue(int reg, int port) const;

    struct Port { // registers 5, 6, 7 exist once per serial port; the bench's pty is port 1
        int baud = 115200;
        int asyncType = 14; // YMR
        double asyncRate = 40.0;
    };
    struct Attitude { // the last sample's values, for register reads
        double ypr[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, mag[3] = {0, 0, 0}, acc[3] = {0, 0, 0},
               gyro[3] = {0, 0, 0};
    };
    QByteArray pending_;
    Port ports_[2];
    Attitude last_;
    bool paused_ = false;
    QByteArray tag_;                                              // register 0
    QByteArray binaryOutput_[3] = {"0,0,00", "0,0,00", "0,0,00"}; // registers 75-77
};

} // namespace northseek::emulators
