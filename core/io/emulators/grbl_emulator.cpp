#include "core/io/emulators/turntable_emulators.h"

#include <QRegularExpression>

#include <cmath>

namespace northseek::emulators {

// GRBL 1.1 error codes used here (grbl doc/csv/error_codes_en_US.csv):
// 1 expected command letter, 2 bad number format, 3 invalid '$' statement, 9 G-code locked out during alarm
// or jog, 15 jog target exceeds travel (unused: the table is limit-free), 20 unsupported command.

GrblEmulator::GrblEmulator(noise::TurntableModel* table, const GrblConfig& config)
    : TurntableEmulator(table), config_(config) {
    table_->setLimits(config_.maxRateDegPerMin / 60.0, config_.accelDegPerS2);
    if (config_.homingEnabled)
        state_ = State::Alarm;
}

QByteArray GrblEmulator::powerUp() {
    QByteArray out = "\r\nGrbl 1.1h ['$' for help]\r\n";
    if (state_ == State::Alarm)
        out += "[MSG:'$H'|'$X' to unlock]\r\n";
    return out;
}

QString GrblEmulator::stateName() const {
    switch (state_) {
    case State::Idle:
        return QStringLiteral("Idle");
    case State::Run:
        return QStringLiteral("Run");
    case State::Jog:
        return QStringLiteral("Jog");
    case State::Hold:
        return table_->mode() == noise::TurntableModel::Mode::Idle ? QStringLiteral("Hold:0")
                                                                   : QStringLiteral("Hold:1");
    case State::Home:
        return QStringLiteral("Home");
    case State::Alarm:
        return QStringLiteral("Alarm");
    }
    return QStringLiteral("Idle");
}

QByteArray GrblEmulator::status() const {
    // FS is GRBL's commanded feed: once the planner is done (Idle, Alarm) it reads 0, even while the table's
    // mechanics still ring around the target.
    const bool planning = state_ != State::Idle && state_ != State::Alarm;
    const double feed = planning ? std::fabs(table_->velocity_dps()) * 60.0 : 0.0;
    return QStringLiteral("<%1|MPos:%2,0.000,0.000|FS:%3,0>\r\n")
        .arg(stateName(), QString::number(table_->position_deg(), 'f', 3), QString::number(std::lround(feed)))
        .toLatin1();
}

QByteArray GrblEmulator::receive(const QByteArray& bytes) {
    QByteArray out;
    for (char ch : bytes) {
        const auto c = static_cast<unsigned char>(ch);
        // Real-time commands act at once and are never part of a line (grbl interface.md).
        if (c == '?') {
            out += status();
        } else if (c == '!') {
            if (state_ == State::Run || state_ == State::Jog) {
                heldState_ = state_;
                state_ = State::Hold;
                table_->stop();
            }
        } else if (c == '~') {
            if (state_ == State::Hold) {
                state_ = heldState_;
                table_->moveAbsolute(holdTarget_, holdVelocity_);
            }
        } else if (c == 0x18) {
            const bool moving = state_ == State::Run || state_ == State::Jog || state_ == State::Home ||
                                table_->mode() != noise::TurntableModel::Mode::Idle;
            table_->emergencyStop();
            pending_.clear();
            homingOkPending_ = false;
            if (moving) {
                state_ = State::Alarm;
                out += "ALARM:3\r\n";
            } else if (state_ != State::Alarm) {
                state_ = config_.homingEnabled && !table_->homed() ? State::Alarm : State::Idle;
            }
            out += powerUp();
        } else if (c == 0x85) {
            if (state_ == State::Jog)
                table_->stop(); // decelerates; poll() reports Idle once stopped
        } else if (c == '\n' || c == '\r') {
            if (!pending_.isEmpty()) {
                const QByteArray line = pending_;
                pending_.clear();
                out += handleLine(line);
            } else if (c == '\n') {
                // An empty line is still a line: GRBL answers ok.
                out += "ok\r\n";
            }
        } else if (c >= 0x80) {
            // other extended real-time commands (overrides): accepted, no effect on a turntable
        } else {
            if (pending_.size() < 256)
                pending_ += ch;
            else
                pending_.clear();
        }
    }
    return out;
}

QByteArray GrblEmulator::handleLine(const QByteArray& rawLine) {
    if (log)
        log(QString::fromLatin1(rawLine));
    // GRBL strips spaces and upper-cases before parsing; comments in () and after ; are dropped.
    QByteArray line;
    bool paren = false;
    for (char ch : rawLine) {
        if (ch == '(')
            paren = true;
        else if (ch == ')')
            paren = false;
        else if (ch == ';' && !paren)
            break;
        else if (!paren && ch != ' ' && ch != '\t')
            line += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    if (line.isEmpty())
        return "ok\r\n";
    if (line.startsWith('$')) {
        if (line.startsWith("$J=")) {
            if (state_ == State::Alarm || state_ == State::Home || state_ == State::Run ||
                state_ == State::Hold)
                return "error:9\r\n";
            return handleGcode(line.mid(3), true);
        }
        return handleSystem(line);
    }
    if (state_ == State::Alarm || state_ == State::Home || state_ == State::Jog)
        return "error:9\r\n";
    return handleGcode(line, false);
}

QByteArray GrblEmulator::handleSystem(const QByteArray& line) {
    if (line == "$")
        return "[HLP:$$ $# $G $I $N $x=val $Nx=line $J=line $SLP $C $X $H ~ ! ? ctrl-x]\r\nok\r\n";
    if (line == "$$") {
        QByteArray out;
        out += "$22=" + QByteArray::number(config_.homingEnabled ? 1 : 0) + "\r\n";
        out += "$100=" + QByteArray::number(config_.stepsPerDeg, 'f', 3) + "\r\n";
        out += "$110=" + QByteArray::number(config_.maxRateDegPerMin, 'f', 3) + "\r\n";
        out += "$120=" + QByteArray::number(config_.accelDegPerS2, 'f', 3) + "\r\n";
        return out + "ok\r\n";
    }
    if (line == "$I")
        return "[VER:1.1h.20190825:]\r\n[OPT:V,15,128]\r\nok\r\n";
    if (line == "$G")
        return QStringLiteral("[GC:G%1 G54 G17 G21 %2 G94 M5 M9 T0 F%3 S0]\r\nok\r\n")
            .arg(motionMode_)
            .arg(absolute_ ? QStringLiteral("G90") : QStringLiteral("G91"))
            .arg(feedDegPerMin_)
            .toLatin1();
    if (line == "$#")
        return "[G54:0.000,0.000,0.000]\r\n[G28:0.000,0.000,0.000]\r\n[G30:0.000,0.000,0.000]\r\n[G92:0.000,"
               "0.000,0.000]"
               "\r\n[TLO:0.000]\r\n[PRB:0.000,0.000,0.000:0]\r\nok\r\n";
    if (line == "$X") {
        if (state_ == State::Alarm)
            state_ = State::Idle;
        return "[MSG:Caution: Unlocked]\r\nok\r\n";
    }
    if (line == "$H") {
        if (state_ == State::Run || state_ == State::Jog || state_ == State::Hold || state_ == State::Home)
            return "error:9\r\n";
        state_ = State::Home;
        table_->home();
        homingOkPending_ = true; // GRBL answers $H only when the homing cycle has finished
        return {};
    }
    static const QRegularExpression setting(QStringLiteral("^\\$(\\d+)=(.*)$"));
    const auto m = setting.match(QString::fromLatin1(line));
    if (m.hasMatch()) {
        bool ok = false;
        const double v = m.captured(2).toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return "error:2\r\n";
        const int n = m.captured(1).toInt();
        if (state_ == State::Run || state_ == State::Jog || state_ == State::Home)
            return "error:8\r\n"; // '$' command only valid when Idle
        switch (n) {
        case 22:
            config_.homingEnabled = v != 0.0;
            return "ok\r\n";
        case 100:
            if (v <= 0.0)
                return "error:4\r\n";
            config_.stepsPerDeg = v;
            return "ok\r\n";
        case 110:
            if (v <= 0.0)
                return "error:4\r\n";
            config_.maxRateDegPerMin = v;
            table_->setLimits(v / 60.0, 0.0);
            return "ok\r\n";
        case 120:
            if (v <= 0.0)
                return "error:4\r\n";
            config_.accelDegPerS2 = v;
            table_->setLimits(0.0, v);
            return "ok\r\n";
        default:
            return "ok\r\n"; // other settings are stored by the real firmware and mean nothing to a turntable
        }
    }
    return "error:3\r\n";
}

QByteArray GrblEmulator::handleGcode(const QByteArray& line, bool jog) {
    // Words are a letter followed by a number: G90G0X90 or G91 G0 X10 (spaces already removed).
    bool absolute = absolute_;
    int motion = motionMode_;
    bool haveX = false, haveMotion = false;
    double x = 0.0, feed = feedDegPerMin_;
    int i = 0;
    while (i < line.size()) {
        const char letter = line[i++];
        if (letter < 'A' || letter > 'Z')
            return "error:1\r\n";
        const int start = i;
        while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.' ||
                                   line[i] == '-' || line[i] == '+'))
            ++i;
        bool ok = false;
        const double v = line.mid(start, i - start).toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return "error:2\r\n";
        switch (letter) {
        case 'G':
            if (v == 90.0)
                absolute = true;
            else if (v == 91.0)
                absolute = false;
            else if (v == 0.0 || v == 1.0) {
                motion = static_cast<int>(v);
                haveMotion = true;
            } else if (v == 21.0 || v == 94.0 || v == 17.0 || v == 54.0)
                ; // mm, units/min, XY plane, work coordinates: the defaults
            else
                return "error:20\r\n";
            break;
        case 'X':
            x = v;
            haveX = true;
            break;
        case 'Y':
        case 'Z':
            break; // axes that do not exist on a turntable are accepted and do nothing
        case 'F':
            if (v <= 0.0)
                return "error:22\r\n";
            feed = v;
            break;
        case 'M':
            if (v != 0.0 && v != 2.0 && v != 30.0 && v != 5.0)
                return "error:20\r\n";
            break;
        default:
            return "error:20\r\n";
        }
    }
    if (jog) {
        // $J= needs X and F (grbl: "error:16 jog command has no '=' or contains prohibited g-code" for bad
        // forms)
        if (!haveX || feed <= 0.0 || haveMotion)
            return "error:16\r\n";
    } else {
        absolute_ = absolute;
        motionMode_ = motion;
        feedDegPerMin_ = feed;
    }
    if (!haveX)
        return "ok\r\n";
    if (!jog && motion == 1 && feed <= 0.0)
        return "error:22\r\n"; // feed rate has not yet been set
    if (rejectThisMove())
        return "error:9\r\n";
    const double target = absolute ? x : table_->position_deg() + x;
    const double velocity = (jog || motion == 1) ? feed / 60.0 : config_.maxRateDegPerMin / 60.0;
    if (!table_->moveAbsolute(target, velocity))
        return "error:15\r\n";
    holdTarget_ = target;
    holdVelocity_ = velocity;
    state_ = jog ? State::Jog : State::Run;
    return "ok\r\n";
}

QByteArray GrblEmulator::poll() {
    QByteArray out;
    const bool moving = table_->mode() != noise::TurntableModel::Mode::Idle;
    if (state_ == State::Home && !moving) {
        state_ = State::Idle;
        if (homingOkPending_) {
            homingOkPending_ = false;
            out += "ok\r\n";
        }
    } else if ((state_ == State::Run || state_ == State::Jog) && !table_->busy()) {
        state_ = State::Idle;
    }
    return out;
}

} // namespace northseek::emulators
