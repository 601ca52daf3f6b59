#include "core/io/codecs/checksums.h"
#include "core/io/emulators/turntable_emulators.h"

#include <cmath>

namespace northseek::emulators {

namespace {

bool isInteger(const QString& s, qint64* out) {
    bool ok = false;
    const qint64 v = s.toLongLong(&ok);
    if (ok && out)
        *out = v;
    return ok;
}

qint64 posMod(qint64 a, qint64 m) {
    const qint64 r = a % m;
    return r < 0 ? r + m : r;
}

} // namespace

ZaberEmulator::ZaberEmulator(noise::TurntableModel* table, const ZaberConfig& config)
    : TurntableEmulator(table), config_(config) {
    if (config_.cycleMicrosteps <= 0)
        config_.cycleMicrosteps = 1536000;
}

qint64 ZaberEmulator::positionMicrosteps() const {
    return posMod(std::llround(table_->position_deg() / degPerMicrostep()), config_.cycleMicrosteps);
}

// Warning flags, highest priority first (faults F*, warnings W*, notices N*).
QStringList ZaberEmulator::flags() const {
    QStringList f;
    if (warnLimit_ || table_->limitHit())
        f << QStringLiteral("WL");
    if (!table_->homed() || homing_)
        f << QStringLiteral("WR");
    if (noticeInterrupted_)
        f << QStringLiteral("NI");
    return f;
}

QString ZaberEmulator::flag() const {
    const QStringList f = flags();
    return f.isEmpty() ? QStringLiteral("--") : f.first();
}

QByteArray ZaberEmulator::reply(int axis, const QString& id, bool ok, const QString& data,
                                bool checksum) const {
    QString body = QStringLiteral("%1 %2").arg(config_.device, 2, 10, QLatin1Char('0')).arg(axis);
    if (!id.isEmpty())
        body += QLatin1Char(' ') + id;
    body += ok ? QStringLiteral(" OK ") : QStringLiteral(" RJ ");
    body += table_->busy() ? QStringLiteral("BUSY ") : QStringLiteral("IDLE ");
    body += flag();
    if (!data.isEmpty())
        body += QLatin1Char(' ') + data;
    QByteArray out = "@" + body.toLatin1();
    if (checksum || checksumsAlways_)
        out += ":" + QByteArray::fromStdString(codecs::hex(codecs::zaberLrc(body.toStdString()), 2));
    return out + "\r\n";
}

// The settings a host may read (Zaber ASCII manual, settings list); empty: no such setting.
QString ZaberEmulator::settingValue(const QString& s) const {
    const double dpm = degPerMicrostep();
    auto n = [](qint64 v) { return QString::number(v); };
    if (s == QLatin1String("pos") || s == QLatin1String("encoder.pos"))
        return n(positionMicrosteps());
    if (s == QLatin1String("limit.cycle.dist") || s == QLatin1String("limit.max"))
        return n(config_.cycleMicrosteps);
    if (s == QLatin1String("limit.min") || s == QLatin1String("limit.home.pos"))
        return n(0);
    if (s == QLatin1String("system.serial"))
        return n(config_.serial);
    if (s == QLatin1String("deviceid"))
        return n(config_.deviceId);
    if (s == QLatin1String("peripheralid"))
        return n(0); // an integrated device: no peripheral
    if (s == QLatin1String("version"))
        return config_.version;
    if (s == QLatin1String("version.build"))
        return n(config_.build);
    if (s == QLatin1String("system.axiscount"))
        return n(1);
    if (s == QLatin1String("comm.address"))
        return n(config_.device);
    if (s == QLatin1String("comm.rs232.baud"))
        return n(115200);
    if (s == QLatin1String("comm.protocol"))
        return n(1); // ASCII
    if (s == QLatin1String("system.access"))
        return n(1);
    if (s == QLatin1String("resolution"))
        return n(64);
    if (s == QLatin1String("maxspeed"))
        return n(std::llround(table_->params().max_velocity_dps / dpm * config_.velocityScale));
    if (s == QLatin1String("accel")) // data = microsteps/s^2 * 1.6384 / 10000 (Zaber units)
        return n(std::llround(table_->params().max_accel_dps2 / dpm * config_.velocityScale / 10000.0));
    if (s == QLatin1String("comm.alert"))
        return n(alerts_ ? 1 : 0);
    if (s == QLatin1String("comm.checksum"))
        return n(checksumsAlways_ ? 1 : 0);
    return {};
}

QByteArray ZaberEmulator::receive(const QByteArray& bytes) {
    QByteArray out;
    pending_ += bytes;
    for (;;) {
        int end = -1;
        for (int i = 0; i < pending_.size(); ++i)
            if (pending_[i] == '\n' || pending_[i] == '\r') {
                end = i;
                break;
            }
        if (end < 0)
            break;
        const QByteArray line = pending_.left(end);
        pending_.remove(0, end + 1);
        if (!line.trimmed().isEmpty())
            out += handleLine(line.trimmed());
    }
    if (pending_.size() >
        4096) // a host that never ends its lines: keep memory bounded, like the device's buffer
        pending_.clear();
    return out;
}

QByteArray ZaberEmulator::handleLine(const QByteArray& raw) {
    if (log)
        log(QString::fromLatin1(raw));
    const int slash = raw.indexOf('/');
    if (slash < 0)
        return {}; // the device ignores anything that does not start a command
    QByteArray content = raw.mid(slash + 1);
    bool checksum = false;
    const int colon = content.lastIndexOf(':');
    if (colon >= 0) {
        const auto expected = codecs::parseHex(content.mid(colon + 1).toStdString());
        const QByteArray body = content.left(colon);
        if (!expected || *expected != codecs::zaberLrc(body.toStdString())) {
            if (!config_.replyToBadChecksum)
                return {};
            const QStringList t = QString::fromLatin1(body).split(QLatin1Char(' '), Qt::SkipEmptyParts);
            qint64 dev = 0;
            if (!t.isEmpty() && isInteger(t[0], &dev) && dev != 0 && dev != config_.device)
                return {};
            return reply(0, {}, false, QStringLiteral("BADDATA"), true);
        }
        content = body;
        checksum = true;
    }
    QStringList tokens = QString::fromLatin1(content).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    qint64 device = 0, axis = 0, value = 0;
    QString id;
    if (!tokens.isEmpty() && isInteger(tokens[0], &device))
        tokens.removeFirst();
    if (device != 0 && device != config_.device)
        return {};
    if (!tokens.isEmpty() && isInteger(tokens[0], &axis))
        tokens.removeFirst();
    if (!tokens.isEmpty() && isInteger(tokens[0], &value)) {
        id = tokens[0];
        tokens.removeFirst();
    }
    const int ax = static_cast<int>(axis);
    auto ok = [&](const QString& data = QStringLiteral("0")) { return reply(ax, id, true, data, checksum); };
    auto rj = [&](const char* why) { return reply(ax, id, false, QString::fromLatin1(why), checksum); };
    alertChecksum_ = checksum;
    if (axis < 0 || axis > 1)
        return rj("BADAXIS");

    const QString cmd = tokens.isEmpty() ? QString() : tokens[0];
    const QStringList args = tokens.mid(1);
    auto intArg = [&](int i, qint64* v) { return args.size() > i && isInteger(args[i], v); };

    if (cmd.isEmpty())
        return ok();
    if (cmd == QLatin1String("get") && !args.isEmpty()) {
        // `get a b ...` answers the values in order, separated by spaces (firmware 7); one unknown setting
        // rejects the whole command.
        QStringList values;
        for (const QString& name : args) {
            const QString v = settingValue(name);
            if (v.isEmpty())
                return rj("BADCOMMAND");
            values << v;
        }
        return ok(values.join(QLatin1Char(' ')));
    }
    if (cmd == QLatin1String("renumber") && args.size() <= 1) {
        // With one device on the chain, a bare renumber gives it address 1; `renumber N` sets N (1..99). The
        // reply comes from the new address.
        qint64 n = 1;
        if (!args.isEmpty() && (!isInteger(args[0], &n) || n < 1 || n > 99))
            return rj("BADDATA");
        config_.device = static_cast<int>(n);
        return ok();
    }
    if (cmd == QLatin1String("set") && args.size() == 2) {
        const QString& s = args[0];
        qint64 v = 0;
        if (!isInteger(args[1], &v))
            return rj("BADDATA");
        const double dpm = degPerMicrostep();
        if (s == QLatin1String("comm.alert") || s == QLatin1String("comm.checksum")) {
            if (v != 0 && v != 1)
                return rj("BADDATA");
            (s == QLatin1String("comm.alert") ? alerts_ : checksumsAlways_) = v == 1;
            return ok();
        }
        if (s == QLatin1String("comm.address")) {
            if (v < 1 || v > 99)
                return rj("BADDATA");
            config_.device = static_cast<int>(v);
            return ok();
        }
        if (s == QLatin1String("maxspeed")) {
            if (v <= 0)
                return rj("BADDATA");
            table_->setLimits(static_cast<double>(v) / config_.velocityScale * dpm, 0.0);
            return ok();
        }
        if (s == QLatin1String("accel")) {
            if (v <= 0)
                return rj("BADDATA");
            table_->setLimits(0.0, static_cast<double>(v) * 10000.0 / config_.velocityScale * dpm);
            return ok();
        }
        return rj("BADCOMMAND");
    }
    if (cmd == QLatin1String("home") && args.isEmpty()) {
        noticeInterrupted_ = false;
        homing_ = true; // the reference is lost until the homing finishes
        table_->home();
        wasBusy_ = true;
        return ok();
    }
    if (cmd == QLatin1String("move")) {
        if (args.size() != 2)
            return args.isEmpty() ? rj("BADCOMMAND") : rj("BADDATA");
        qint64 v = 0;
        const QString& kind = args[0];
        if (kind != QLatin1String("abs") && kind != QLatin1String("rel") && kind != QLatin1String("vel"))
            return rj("BADCOMMAND");
        if (!intArg(1, &v))
            return rj("BADDATA");
        if (kind == QLatin1String("abs") && (v < 0 || v > config_.cycleMicrosteps))
            return rj("BADDATA");
        if (rejectThisMove())
            return rj("AGAIN");
        const double dpm = degPerMicrostep();
        noticeInterrupted_ = false;
        table_->clearFlags();
        bool accepted = false;
        if (kind == QLatin1String("abs")) {
            // Absolute targets are within one cycle: go the direct way from where the wrapped position is.
            const double m = table_->position_deg();
            const double wrapped = static_cast<double>(positionMicrosteps()) * dpm;
            accepted = table_->moveAbsolute(m - wrapped + static_cast<double>(v) * dpm);
        } else if (kind == QLatin1String("rel")) {
            accepted = table_->moveRelative(static_cast<double>(v) * dpm);
        } else {
            accepted = table_->moveVelocity(static_cast<double>(v) / config_.velocityScale * dpm);
        }
        if (!accepted)
            return rj("BADDATA");
        wasBusy_ = true;
        return ok();
    }
    if ((cmd == QLatin1String("stop") || cmd == QLatin1String("estop")) && args.isEmpty()) {
        const bool moving = table_->mode() != noise::TurntableModel::Mode::Idle;
        if (cmd == QLatin1String("stop"))
            table_->stop();
        else
            table_->emergencyStop();
        if (moving)
            noticeInterrupted_ = true;
        return ok();
    }
    if (cmd == QLatin1String("warnings") &&
        (args.isEmpty() || (args.size() == 1 && args[0] == QLatin1String("clear")))) {
        const QStringList f = flags();
        QString data = QStringLiteral("%1").arg(f.size(), 2, 10, QLatin1Char('0'));
        for (const QString& x : f)
            data += QLatin1Char(' ') + x;
        const QByteArray r = ok(data);
        if (!args.isEmpty()) {
            noticeInterrupted_ = false;
            warnLimit_ = false;
            table_->clearFlags();
        }
        return r;
    }
    if (cmd == QLatin1String("tools") && !args.isEmpty() && args[0] == QLatin1String("echo"))
        return ok(args.mid(1).join(QLatin1Char(' ')));
    return rj("BADCOMMAND");
}

QByteArray ZaberEmulator::poll() {
    if (homing_ && table_->mode() != noise::TurntableModel::Mode::Homing)
        homing_ = false; // finished (homed) or stopped (still no reference: the model says so)
    const bool busy = table_->busy();
    QByteArray out;
    if (wasBusy_ && !busy && alerts_) {
        const QString body =
            QStringLiteral("%1 1 IDLE %2").arg(config_.device, 2, 10, QLatin1Char('0')).arg(flag());
        out = "!" + body.toLatin1();
        if (alertChecksum_ || checksumsAlways_)
            out += ":" + QByteArray::fromStdString(codecs::hex(codecs::zaberLrc(body.toStdString()), 2));
        out += "\r\n";
    }
    wasBusy_ = busy;
    return out;
}

} // namespace northseek::emulators
