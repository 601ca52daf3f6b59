#include "core/io/emulators/gyro_emulators.h"
#include "core/io/codecs/checksums.h"
#include "core/io/codecs/decode.h"
#include "core/io/standard_gravity.h"
#include "core/math/angles.h"
#include "core/math/units.h"

#include <QList>

#include <cmath>
#include <string>

namespace northseek::emulators {

namespace {

// printf's "%+0W.Df" (sign always, zero padding to width W) without printf: the C library formats with the
// process locale, and a Qt application runs under the user's, so a German desktop would put decimal commas
// into the frames.
QByteArray signedFixed(double v, int width, int decimals) {
    const std::string s = codecs::formatFixed(v, decimals);
    if (s == "nan")
        return "nan";
    const bool negative = s.front() == '-';
    QByteArray digits = QByteArray::fromStdString(negative ? s.substr(1) : s);
    if (digits.size() < width - 1)
        digits.prepend(QByteArray(width - 1 - digits.size(), '0'));
    return (negative ? '-' : '+') + digits;
}

} // namespace

// ---- $GYR ----

namespace {

// "$GYR,<t_us>,<rates...>,<temp_C>,<status>*CS\r\n": rates with 6 decimals, temperature with 2.
QByteArray gyrLine(double t_s, const double* rates, int n, double temp_c, int status) {
    // t_us is an unsigned 32-bit microsecond counter that wraps (PROTOCOLS.md).
    const auto us =
        static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t_s * 1e6)) & 0xFFFFFFFFull);
    QByteArray body = "GYR," + QByteArray::number(us);
    for (int i = 0; i < n; ++i)
        body += "," + QByteArray::fromStdString(codecs::formatFixed(rates[i], 6));
    body +=
        "," + QByteArray::fromStdString(codecs::formatFixed(temp_c, 2)) + "," + QByteArray::number(status);
    return "$" + body + "*" + QByteArray::fromStdString(codecs::hex(codecs::xor8(body.toStdString()), 2)) +
           "\r\n";
}

} // namespace

QByteArray GyrEmulator::formatLine(double t_s, double rate_dps, double temp_c, int status) {
    return gyrLine(t_s, &rate_dps, 1, temp_c, status);
}

QByteArray GyrEmulator::formatLine3(double t_s, const double (&rate_dps)[3], double temp_c, int status) {
    return gyrLine(t_s, rate_dps, 3, temp_c, status);
}

QByteArray GyrEmulator::receive(const QByteArray& bytes) {
    // The bridge has no command set; log complete lines so -v shows what a host sent.
    pending_ += bytes;
    int nl;
    while ((nl = pending_.indexOf('\n')) >= 0) {
        if (log)
            log(QString::fromLatin1(pending_.left(nl).trimmed()));
        pending_.remove(0, nl + 1);
    }
    if (pending_.size() > 4096)
        pending_.clear();
    return {};
}

QByteArray GyrEmulator::sampleLine(const GyroSampleContext& s) {
    if (axes_ == 3)
        return formatLine3(s.t_s, {s.rate_x_dps, s.rate_y_dps, s.rate_z_dps}, s.temperature_c);
    return formatLine(s.t_s, s.rate_x_dps, s.temperature_c);
}

// ---- VectorNav ----

VectorNavEmulator::VectorNavEmulator() = default;

double VectorNavEmulator::outputRateHz() const {
    return (paused_ || ports_[0].asyncType == 0) ? 0.0 : ports_[0].asyncRate;
}

QByteArray VectorNavEmulator::frame(const QByteArray& body, bool crc16) {
    const std::string b = body.toStdString();
    const std::string cs = crc16 ? codecs::hex(codecs::crc16Ccitt(b), 4) : codecs::hex(codecs::xor8(b), 2);
    return "$" + body + "*" + QByteArray::fromStdString(cs) + "\r\n";
}

QByteArray VectorNavEmulator::error(int code) const {
    return frame("VNERR," + QByteArray::number(code).rightJustified(2, '0'));
}

QByteArray VectorNavEmulator::receive(const QByteArray& bytes) {
    QByteArray out;
    pending_ += bytes;
    for (;;) {
        // Commands end in CR LF; a lone CR (a terminal program's Enter) or LF ends one too.
        int nl = -1;
        for (int i = 0; i < pending_.size() && nl < 0; ++i)
            if (pending_[i] == '\n' || pending_[i] == '\r')
                nl = i;
        if (nl < 0)
            break;
        const QByteArray line = pending_.left(nl).trimmed();
        pending_.remove(0, nl + 1);
        if (!line.isEmpty())
            out += handleLine(line);
    }
    if (pending_.size() > 4096)
        pending_.clear();
    return out;
}

// VN-100 user manual: `$VNRRG,<reg>[,<port>]` and `$VNWRG,<reg>,<values>[,<port>]`; the serial-port registers
// (5 baud, 6 async type, 7 async rate) take an optional trailing port (1 or 2) and otherwise act on the port
// the command came in on (this one: port 1). A reply echoes the register, its values and the port when one
// was given.
QByteArray VectorNavEmulator::handleLine(const QByteArray& raw) {
    if (log)
        log(QString::fromLatin1(raw));
    const int dollar = raw.indexOf('$');
    if (dollar < 0)
        return {};
    const QByteArray line = raw.mid(dollar + 1);
    const int star = line.lastIndexOf('*');
    const QByteArray body = star < 0 ? line : line.left(star);
    bool crc = false;
    if (star >= 0) {
        const QByteArray cs = line.mid(star + 1);
        if (cs != "XX") {
            const auto v = codecs::parseHex(cs.toStdString());
            if (!v || (cs.size() != 2 && cs.size() != 4))
                return error(3);
            crc = cs.size() == 4;
            const std::uint32_t want =
                crc ? codecs::crc16Ccitt(body.toStdString()) : codecs::xor8(body.toStdString());
            if (*v != want)
                return error(3);
        }
    }
    const QList<QByteArray> f = body.split(',');
    const QByteArray cmd = f[0];
    auto reply = [&](const QByteArray& b) { return frame(b, crc); };
    auto isPortRegister = [](int reg) { return reg == 5 || reg == 6 || reg == 7; };
    // The port field, when given: 1 or 2 (the VN-100 has two serial ports).
    auto parsePort = [](const QByteArray& field, int* port) {
        bool ok = false;
        *port = field.toInt(&ok);
        return ok && (*port == 1 || *port == 2);
    };
    if (cmd == "VNRRG") {
        if (f.size() < 2)
            return error(5);
        bool ok = false;
        const int reg = f[1].toInt(&ok);
        if (!ok)
            return error(7);
        if (reg == 0 && f.size() == 2)
            return reply("VNRRG,00," + tag_); // the user tag, empty or not
        int port = 0;
        if (f.size() == 3 && isPortRegister(reg)) {
            if (!parsePort(f[2], &port))
                return error(7);
        } else if (f.size() > 2) {
            return error(6);
        }
        const QByteArray value = registerValue(reg, port == 0 ? 1 : port);
        if (value.isEmpty())
            return error(8);
        const QByteArray id = QByteArray::number(reg).rightJustified(2, '0');
        return reply("VNRRG," + id + "," + value + (port ? "," + QByteArray::number(port) : QByteArray()));
    }
    if (cmd == "VNWRG") {
        if (f.size() < 3)
            return error(5);
        bool ok = false;
        const int reg = f[1].toInt(&ok);
        if (!ok)
            return error(7);
        const QByteArray id = QByteArray::number(reg).rightJustified(2, '0');
        if (reg == 0) { // user tag: up to 20 printable characters
            const QByteArray tag = body.mid(body.indexOf(',', 6) + 1);
            if (tag.size() > 20)
                return error(7);
            tag_ = tag;
            return reply("VNWRG,00," + tag_);
        }
        if (!registerValue(reg, 1).isEmpty() && !isPortRegister(reg) && reg != 75 && reg != 76 && reg != 77)
            return error(9); // read-only
        if (reg >= 75 && reg <= 77) {
            // Binary output registers: AsyncMode (0 none, 1 port 1, 2 port 2, 3 both), RateDivisor,
            // OutputGroup, then one field per group set. Stored and echoed; binary packets are not emulated.
            if (f.size() < 5)
                return error(5);
            QList<int> v;
            for (int i = 2; i < 5; ++i) {
                const int x = f[i].toInt(&ok, i == 4 ? 16 : 10);
                if (!ok || x < 0)
                    return error(7);
                v << x;
            }
            if (v[0] > 3 || v[2] > 0xFF)
                return error(7);
            int groups = 0;
            for (int b = 0; b < 8; ++b)
                groups += (v[2] >> b) & 1;
            if (f.size() < 5 + groups)
                return error(5);
            if (f.size() > 5 + groups)
                return error(6);
            for (int i = 5; i < f.size(); ++i) {
                f[i].toInt(&ok, 16);
                if (!ok)
                    return error(7);
            }
            binaryOutput_[reg - 75] = f.mid(2).join(',');
            return reply("VNWRG," + id + "," + binaryOutput_[reg - 75]);
        }
        if (!isPortRegister(reg))
            return error(8);
        int port = 0;
        if (f.size() == 4) {
            if (!parsePort(f[3], &port))
                return error(7);
        } else if (f.size() > 4) {
            return error(6);
        }
        bool ok2 = false;
        const int value = f[2].toInt(&ok2);
        if (!ok2)
            return error(7);
        static const QList<int> bauds{9600, 19200, 38400, 57600, 115200, 128000, 230400, 460800, 921600};
        static const QList<int> rates{1, 2, 4, 5, 10, 20, 25, 40, 50, 100, 200};
        // VN-100 async types (manual, register 6): the VN-200/300 GPS and INS outputs (20-29) are invalid
        // here.
        static const QList<int> types{0, 1, 2, 8, 10, 11, 12, 13, 14, 16, 17, 19, 30};
        if (reg == 5 && !bauds.contains(value))
            return error(7);
        if (reg == 6 && !types.contains(value))
            return error(7);
        if (reg == 7 && !rates.contains(value))
            return error(7);
        const int p = port == 0 ? 1 : port;
        Port& dst = ports_[p - 1];
        if (reg == 5)
            dst.baud = value;
        else if (reg == 6)
            dst.asyncType = value;
        else
            dst.asyncRate = value;
        return reply("VNWRG," + id + "," + f[2] + (port ? "," + f[3] : QByteArray()));
    }
    if (cmd == "VNASY") {
        if (f.size() < 2)
            return error(5);
        if (f.size() > 2)
            return error(6);
        if (f[1] != "0" && f[1] != "1")
            return error(7);
        paused_ = f[1] == "0";
        return reply("VNASY," + f[1]);
    }
    if ((cmd == "VNWNV" || cmd == "VNTAR" || cmd == "VNKMD" || cmd == "VNKAD" || cmd == "VNSGB") &&
        f.size() == 1)
        return reply(cmd);
    if ((cmd == "VNRFS" || cmd == "VNRST") && f.size() == 1) {
        ports_[0] = ports_[1] = Port();
        paused_ = false;
        for (QByteArray& b : binaryOutput_)
            b = "0,0,00";
        if (cmd == "VNRFS")
            tag_.clear();
        return reply(cmd);
    }
    return error(4);
}

// Register contents as the device prints them; empty: no such register.
QByteArray VectorNavEmulator::registerValue(int reg, int port) const {
    auto join = [](std::initializer_list<QByteArray> v) {
        QByteArray out;
        for (const QByteArray& x : v)
            out += (out.isEmpty() ? "" : ",") + x;
        return out;
    };
    const Port& p = ports_[port - 1];
    const Attitude& a = last_;
    switch (reg) {
    case 1:
        return "VN-100T-CR";
    case 2:
        return "2"; // hardware revision
    case 3:
        return "0100012345";
    case 4:
        return "2.1.0.0"; // firmware: major.minor.feature.hotfix
    case 5:
        return QByteArray::number(p.baud);
    case 6:
        return QByteArray::number(p.asyncType);
    case 7:
        return QByteArray::number(p.asyncRate);
    case 8:
        return join({signedFixed(a.ypr[0], 8, 3), signedFixed(a.ypr[1], 8, 3), signedFixed(a.ypr[2], 8, 3)});
    case 9:
        return join({signedFixed(a.q[0], 9, 6), signedFixed(a.q[1], 9, 6), signedFixed(a.q[2], 9, 6),
                     signedFixed(a.q[3], 9, 6)});
    case 27: {
        QByteArray out;
        for (int i = 0; i < 3; ++i)
            out += (i ? "," : "") + signedFixed(a.ypr[i], 8, 3);
        for (int i = 0; i < 3; ++i)
            out += "," + signedFixed(a.mag[i], 7, 4);
        for (int i = 0; i < 3; ++i)
            out += "," + signedFixed(a.acc[i], 7, 3);
        for (int i = 0; i < 3; ++i)
            out += "," + signedFixed(a.gyro[i], 9, 6);
        return out;
    }
    case 75:
    case 76:
    case 77:
        return binaryOutput_[reg - 75];
    default:
        return {};
    }
}

QByteArray VectorNavEmulator::ymrLine(const double (&v)[12]) {
    QByteArray b = "VNYMR";
    for (int i = 0; i < 12; ++i)
        b += "," + (i < 3   ? signedFixed(v[i], 8, 3)
                    : i < 6 ? signedFixed(v[i], 7, 4)
                    : i < 9 ? signedFixed(v[i], 7, 3)
                            : signedFixed(v[i], 9, 6));
    return frame(b);
}

// VectorNav body frame is NorthSeek's: x forward (the sensitive axis), y right, z down, so the IMU model's
// readings go out as they are, in rad/s and m/s^2 (a level VN-100 at rest reads -9.8 on z: specific force).
// The attitude is the table's (level): quaternion (x, y, z, w), scalar last, body to NED.
QByteArray VectorNavEmulator::sampleLine(const GyroSampleContext& s) {
    const double az = units::degToRad(s.azimuth_deg);
    Attitude& a = last_;
    a.gyro[0] = units::degToRad(s.rate_x_dps);
    a.gyro[1] = units::degToRad(s.rate_y_dps);
    a.gyro[2] = units::degToRad(s.rate_z_dps);
    const double bh = 0.30,
                 bz = 0.40 * (s.latitude_deg >= 0.0 ? 1.0 : -1.0); // gauss, magnetic north = true north
    a.mag[0] = bh * std::cos(az);
    a.mag[1] = -bh * std::sin(az);
    a.mag[2] = bz;
    for (int i = 0; i < 3; ++i)
        a.acc[i] = io::kStandardGravityMps2 * s.acc_g[i];
    a.ypr[0] = angles::wrap180(s.azimuth_deg);
    a.ypr[1] = a.ypr[2] = 0.0;
    const double half = units::degToRad(a.ypr[0]) / 2.0;
    a.q[0] = a.q[1] = 0.0;
    a.q[2] = std::sin(half);
    a.q[3] = std::cos(half);
    auto three = [](const double* v, int w, int d) {
        return "," + signedFixed(v[0], w, d) + "," + signedFixed(v[1], w, d) + "," + signedFixed(v[2], w, d);
    };
    const double zero[3] = {0.0, 0.0, 0.0};
    const QByteArray ypr = three(a.ypr, 8, 3), mag = three(a.mag, 7, 4), acc = three(a.acc, 7, 3),
                     gyr = three(a.gyro, 9, 6);
    const QByteArray quat = "," + signedFixed(a.q[0], 9, 6) + "," + signedFixed(a.q[1], 9, 6) + "," +
                            signedFixed(a.q[2], 9, 6) + "," + signedFixed(a.q[3], 9, 6);
    const double dt = ports_[0].asyncRate > 0.0 ? 1.0 / ports_[0].asyncRate : 0.0;
    switch (ports_[0].asyncType) {
    case 1:
        return frame("VNYPR" + ypr);
    case 2:
        return frame("VNQTN" + quat);
    case 8:
        return frame("VNQMR" + quat + mag + acc + gyr);
    case 10:
        return frame("VNMAG" + mag);
    case 11:
        return frame("VNACC" + acc);
    case 12:
        return frame("VNGYR" + gyr);
    case 13:
        return frame("VNMAR" + mag + acc + gyr);
    case 16: // yaw, pitch, roll; body acceleration without gravity; angular rates
    case 17: // yaw, pitch, roll; inertial acceleration without gravity; angular rates
        return frame((ports_[0].asyncType == 16 ? "VNYBA" : "VNYIA") + ypr + three(zero, 7, 3) + gyr);
    case 19:
        return frame("VNIMU" + mag + acc + gyr + "," + signedFixed(s.temperature_c, 5, 1) + "," +
                     signedFixed(101.325, 7, 3));
    case 30: { // delta time, delta angles (deg), delta velocity (m/s) over one output interval
        const double dth[3] = {units::radToDeg(a.gyro[0]) * dt, units::radToDeg(a.gyro[1]) * dt,
                               units::radToDeg(a.gyro[2]) * dt};
        const double dv[3] = {a.acc[0] * dt, a.acc[1] * dt, a.acc[2] * dt};
        return frame("VNDTV," + signedFixed(dt, 9, 6) + three(dth, 9, 6) + three(dv, 9, 6));
    }
    default: {
        const double v[12] = {a.ypr[0], a.ypr[1], a.ypr[2], a.mag[0],  a.mag[1],  a.mag[2],
                              a.acc[0], a.acc[1], a.acc[2], a.gyro[0], a.gyro[1], a.gyro[2]};
        return ymrLine(v);
    }
    }
}

} // namespace northseek::emulators
