#include "core/io/emulators/gyro_emulators.h"
#include "core/io/codecs/checksums.h"
#include "core/io/codecs/decode.h"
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

QByteArray GyrEmulator::formatLine(double t_s, double rate_dps, double temp_c, int status) {
    // t_us is an unsigned 32-bit microsecond counter that wraps (PROTOCOLS.md).
    const auto us =
        static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t_s * 1e6)) & 0xFFFFFFFFull);
    const QByteArray body =
        "GYR," + QByteArray::number(us) + "," + QByteArray::fromStdString(codecs::formatFixed(rate_dps, 6)) +
        "," + QByteArray::fromStdString(codecs::formatFixed(temp_c, 2)) + "," + QByteArray::number(status);
    return "$" + body + "*" + QByteArray::fromStdString(codecs::hex(codecs::xor8(body.toStdString()), 2)) +
           "\r\n";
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
    return formatLine(s.t_s, s.rate_x_dps, s.temperature_c);
}

// ---- VectorNav ----

VectorNavEmulator::VectorNavEmulator() = default;

double VectorNavEmulator::outputRateHz() const {
    return (paused_ || asyncType_ == 0) ? 0.0 : asyncRate_;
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
    if (cmd == "VNRRG") {
        if (f.size() < 2)
            return error(5);
        if (f.size() > 2)
            return error(6);
        bool ok = false;
        const int reg = f[1].toInt(&ok);
        if (!ok)
            return error(7);
        const QByteArray id = QByteArray::number(reg).rightJustified(2, '0');
        switch (reg) {
        case 1:
            return reply("VNRRG," + id + ",VN-100T-CR");
        case 3:
            return reply("VNRRG," + id + ",0100012345");
        case 5:
            return reply("VNRRG," + id + "," + QByteArray::number(baud_));
        case 6:
            return reply("VNRRG," + id + "," + QByteArray::number(asyncType_));
        case 7:
            return reply("VNRRG," + id + "," + QByteArray::number(static_cast<int>(asyncRate_)));
        default:
            return error(8);
        }
    }
    if (cmd == "VNWRG") {
        if (f.size() < 3)
            return error(5);
        bool ok = false, ok2 = false;
        const int reg = f[1].toInt(&ok);
        const int value = f[2].toInt(&ok2);
        if (!ok)
            return error(7);
        if (reg == 1 || reg == 3)
            return error(9); // read-only
        if (reg != 5 && reg != 6 && reg != 7)
            return error(8);
        if (f.size() > 3)
            return error(6);
        if (!ok2)
            return error(7);
        static const QList<int> bauds{9600, 19200, 38400, 57600, 115200, 128000, 230400, 460800, 921600};
        static const QList<int> rates{1, 2, 4, 5, 10, 20, 25, 40, 50, 100, 200};
        if (reg == 5 && !bauds.contains(value))
            return error(7);
        if (reg == 6 && value != 0 && value != 14 && value != 19)
            return error(7);
        if (reg == 7 && !rates.contains(value))
            return error(7);
        if (reg == 5)
            baud_ = value;
        else if (reg == 6)
            asyncType_ = value;
        else
            asyncRate_ = value;
        return reply("VNWRG," + f[1] + "," + f[2]);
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
    if (cmd == "VNWNV" && f.size() == 1)
        return reply("VNWNV");
    if ((cmd == "VNRFS" || cmd == "VNRST") && f.size() == 1) {
        asyncRate_ = 40.0;
        asyncType_ = 14;
        paused_ = false;
        baud_ = 115200;
        return reply(cmd);
    }
    return error(4);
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

// VectorNav body frame: x forward (the sensitive axis), y right, z down. The Earth rate in (north, east,
// down) is omega_e (cos phi, 0, -sin phi); the table turns clockwise from above, i.e. positive about z
// (down).
QByteArray VectorNavEmulator::sampleLine(const GyroSampleContext& s) {
    const double az = units::degToRad(s.azimuth_deg);
    const double phi = units::degToRad(s.latitude_deg);
    const double we = units::earthRateRadPerS;
    const double gx = units::degToRad(s.rate_x_dps);
    const double gy = -we * std::cos(phi) * std::sin(az) + units::degToRad(s.noise_y_dps);
    const double gz = -we * std::sin(phi) + units::degToRad(s.table_rate_dps + s.noise_z_dps);
    const double bh = 0.30,
                 bz = 0.40 * (s.latitude_deg >= 0.0 ? 1.0 : -1.0); // gauss, magnetic north = true north
    const double mx = bh * std::cos(az), my = -bh * std::sin(az);
    QByteArray b;
    if (asyncType_ == 19) {
        b = "VNIMU," + signedFixed(mx, 7, 4) + "," + signedFixed(my, 7, 4) + "," + signedFixed(bz, 7, 4) +
            "," + signedFixed(0.0, 7, 3) + "," + signedFixed(0.0, 7, 3) + "," + signedFixed(-9.80665, 7, 3) +
            "," + signedFixed(gx, 9, 6) + "," + signedFixed(gy, 9, 6) + "," + signedFixed(gz, 9, 6) + "," +
            signedFixed(s.temperature_c, 5, 1) + "," + signedFixed(101.325, 7, 3);
    } else {
        const double v[12] = {
            angles::wrap180(s.azimuth_deg), 0.0, 0.0, mx, my, bz, 0.0, 0.0, -9.80665, gx, gy, gz};
        return ymrLine(v);
    }
    return frame(b);
}

} // namespace northseek::emulators
