#include "core/io/emulators/turntable_emulators.h"

#include <cctype>
#include <cmath>

namespace northseek::emulators {

// Behaviour from the Newport SMC100CC/PP user manual: command syntax, the TS states and the TE error letters
// (core/io/codecs/smc100.h lists them).

Smc100Emulator::Smc100Emulator(noise::TurntableModel* table, const Smc100Config& config)
    : TurntableEmulator(table), config_(config) {
    velocity_ = table_->params().max_velocity_dps;
    accel_ = table_->params().max_accel_dps2;
}

QByteArray Smc100Emulator::receive(const QByteArray& bytes) {
    QByteArray out;
    pending_ += bytes;
    for (;;) {
        int end = -1;
        for (int i = 0; i < pending_.size() && end < 0; ++i)
            if (pending_[i] == '\n' || pending_[i] == '\r')
                end = i;
        if (end < 0)
            break;
        const QByteArray line = pending_.left(end).trimmed();
        pending_.remove(0, end + 1);
        if (!line.isEmpty())
            out += handleLine(line);
    }
    if (pending_.size() > 4096)
        pending_.clear();
    return out;
}

QByteArray Smc100Emulator::move(double target, char* err) {
    const int kind = state_;
    if (kind >= 0x0A && kind <= 0x10)
        *err = 'H';
    else if (kind == 0x14)
        *err = 'I';
    else if (kind >= 0x3C && kind <= 0x3E)
        *err = 'J';
    else if (kind == 0x1E || kind == 0x1F)
        *err = 'L';
    else if (!std::isfinite(target) || target < config_.minDeg || target > config_.maxDeg)
        *err = 'G';
    else if (rejectThisMove())
        *err = 'D';
    else if (!table_->moveAbsolute(target, velocity_))
        *err = 'V';
    else {
        target_ = target;
        state_ = 0x28;
    }
    return {};
}

QByteArray Smc100Emulator::handleLine(const QByteArray& line) {
    if (log)
        log(QString::fromLatin1(line));
    int i = 0, address = 0;
    while (i < line.size() && i < 2 && std::isdigit(static_cast<unsigned char>(line[i])))
        address = address * 10 + (line[i++] - '0');
    if (address != config_.address) {
        if (i == 0)
            lastError_ = 'A'; // no address: "floating point controller address"
        return {};            // another controller's command
    }
    if (line.size() < i + 2) {
        lastError_ = 'A';
        return {};
    }
    const QByteArray cmd = line.mid(i, 2).toUpper();
    QByteArray param = line.mid(i + 2).trimmed();
    const bool query = param == "?";
    const QByteArray head = QByteArray::number(address) + cmd;
    auto fixed = [](double v) { return QByteArray::number(v, 'f', 5); }; // locale-independent
    auto number = [&](double* v) {
        bool ok = false;
        *v = param.toDouble(&ok);
        return ok && std::isfinite(*v);
    };
    char err = '@';
    QByteArray out;
    double v = 0.0;
    const bool ready = state_ >= 0x32 && state_ <= 0x35;
    if (cmd == "TP") {
        out = head + fixed(table_->position_deg());
    } else if (cmd == "TS") {
        out = head + QByteArray::number(errors_, 16).toUpper().rightJustified(4, '0') +
              QByteArray::number(state_, 16).toUpper().rightJustified(2, '0');
    } else if (cmd == "TE") {
        out = head + QByteArray(1, lastError_);
        lastError_ = '@';
        return out + "\r\n";
    } else if (cmd == "TH") {
        out = head + fixed(target_);
    } else if (cmd == "VE") {
        out = head + " " + config_.version.toLatin1();
    } else if (cmd == "ID" && query) {
        out = head + config_.stage.toLatin1();
    } else if (cmd == "OR" && param.isEmpty()) {
        if (state_ >= 0x0A && state_ <= 0x10) {
            state_ = 0x1E;
            table_->home();
        } else {
            err = state_ == 0x1E ? 'E' : ready ? 'K' : state_ == 0x28 ? 'M' : state_ == 0x14 ? 'I' : 'J';
        }
    } else if ((cmd == "PA" || cmd == "PR") && query) {
        out = head + fixed(target_);
    } else if (cmd == "PA" || cmd == "PR") {
        if (!number(&v))
            err = 'C';
        else
            move(cmd == "PA" ? v : table_->position_deg() + v, &err);
    } else if (cmd == "ST" && param.isEmpty()) {
        if (state_ == 0x28) {
            table_->stop();
        } else if (state_ == 0x1E) {
            table_->stop();
            state_ = 0x0B; // NOT REFERENCED from HOMING
        }
    } else if (cmd == "RS" && param.isEmpty()) {
        table_->emergencyStop();
        state_ = 0x0A;
        errors_ = 0;
    } else if ((cmd == "SL" || cmd == "SR" || cmd == "VA" || cmd == "AC") && query) {
        const double x = cmd == "SL"   ? config_.minDeg
                         : cmd == "SR" ? config_.maxDeg
                         : cmd == "VA" ? velocity_
                                       : accel_;
        out = head + QByteArray::number(x, 'g', 10);
    } else if (cmd == "SL" || cmd == "SR" || cmd == "VA" || cmd == "AC") {
        if (!number(&v))
            err = 'C';
        else if (cmd == "SL")
            v <= 0.0 ? void(config_.minDeg = v) : void(err = 'C');
        else if (cmd == "SR")
            v >= 0.0 ? void(config_.maxDeg = v) : void(err = 'C');
        else if (!(v > 0.0))
            err = 'C';
        else if (cmd == "VA") {
            velocity_ = v;
            table_->setLimits(v, 0.0);
        } else {
            accel_ = v;
            table_->setLimits(0.0, v);
        }
    } else if (cmd == "PW" && (param == "0" || param == "1")) {
        if (param == "1")
            state_ >= 0x0A && state_ <= 0x10 ? void(state_ = 0x14) : void(err = ready ? 'K' : 'D');
        else if (state_ == 0x14)
            state_ = 0x0A;
    } else if (cmd == "PW" && query) {
        out = head + (state_ == 0x14 ? "1" : "0");
    } else if (cmd == "MM" && (param == "0" || param == "1")) {
        if (param == "0" && ready)
            state_ = 0x3C;
        else if (param == "1" && state_ >= 0x3C && state_ <= 0x3E)
            state_ = 0x34;
        else if (param == "0" ? !(state_ >= 0x3C && state_ <= 0x3E) : !ready)
            err = state_ >= 0x0A && state_ <= 0x10 ? 'H' : 'D';
    } else {
        err = 'A';
    }
    if (err != '@')
        lastError_ = err;
    return out.isEmpty() ? QByteArray() : out + "\r\n";
}

QByteArray Smc100Emulator::poll() {
    const auto mode = table_->mode();
    if (table_->stalled() && (state_ == 0x28 || state_ == 0x1E)) {
        // A stalled motor is a following error: the controller disables (DISABLE from MOVING).
        errors_ |= 0x0020;
        table_->stop();
        state_ = 0x3D;
    } else if (state_ == 0x1E && mode == noise::TurntableModel::Mode::Idle) {
        state_ = table_->homed() ? 0x32 : 0x0B;
        target_ = 0.0;
    } else if (state_ == 0x28 && mode == noise::TurntableModel::Mode::Idle) {
        state_ = 0x33; // READY from MOVING
    }
    return {};
}

} // namespace northseek::emulators
