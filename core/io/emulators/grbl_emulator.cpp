#include "core/io/emulators/turntable_emulators.h"

#include "core/io/emulators/grbl_emulator_internal.h"

#include <algorithm>
#include <cmath>

namespace northseek::emulators {

using namespace grbl_detail;

// Behaviour from the Grbl 1.1h sources (gnea/grbl grbl/protocol.c, system.c, gcode.c, report.c, settings.c)
// and doc/markdown/interface.md, commands.md, settings.md, jogging.md. Error numbers are Grbl's
// (doc/csv/error_codes_en_US.csv): 1 expected command letter, 2 bad number format, 3 invalid '$' statement,
// 4 negative value, 5 setting disabled (homing), 6 step pulse < 3 us, 8 not idle, 9 G-code lock (alarm, jog),
// 10 soft limits without homing, 11 line overflow, 12 step rate > 30 kHz, 16 invalid jog command,
// 20 unsupported command, 21 modal group violation, 22 undefined feed rate, 23 value not an integer,
// 25 word repeated, 27 invalid line number, 28 value word missing, 36 unused words.

GrblEmulator::GrblEmulator(noise::TurntableModel* table, const GrblConfig& config)
    : TurntableEmulator(table), config_(config) {
    restoreDefaultSettings();
    storeSetting(22, config_.homingEnabled ? 1 : 0);
    storeSetting(100, config_.stepsPerDeg);
    storeSetting(110, config_.maxRateDegPerMin);
    storeSetting(120, config_.accelDegPerS2);
    table_->setLimits(config_.maxRateDegPerMin / 60.0, config_.accelDegPerS2);
    // HOMING_INIT_LOCK: with homing enabled Grbl powers up in Alarm.
    if (config_.homingEnabled)
        state_ = State::Alarm;
}

double GrblEmulator::setting(int n) const {
    for (const auto& s : settings_)
        if (s.first == n)
            return s.second;
    return 0.0;
}

QByteArray GrblEmulator::powerUp() {
    return banner + (state_ == State::Alarm ? unlockMsg : QByteArray());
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
        // Hold:0 ready to resume, Hold:1 still decelerating (report.c).
        return table_->mode() == noise::TurntableModel::Mode::Idle ? QStringLiteral("Hold:0")
                                                                   : QStringLiteral("Hold:1");
    case State::Home:
        return QStringLiteral("Home");
    case State::Alarm:
        return QStringLiteral("Alarm");
    case State::Check:
        return QStringLiteral("Check");
    case State::Sleep:
        return QStringLiteral("Sleep");
    }
    return QStringLiteral("Idle");
}

// report_realtime_status() of 1.1h: MPos (or WPos, $10 bit 0), Bf ($10 bit 1), FS, and WCO / Ov on their
// refresh counters (WCO on the first report, then every 10 idle or 30 busy reports; Ov on the next one, then
// every 10 / 20).
QByteArray GrblEmulator::status() {
    const int mask = static_cast<int>(setting(10));
    const bool inches = setting(13) != 0.0;
    const int decimals = inches ? 4 : 3;
    auto coord = [&](double mm) { return QByteArray::number(inches ? mm / 25.4 : mm, 'f', decimals); };
    const QByteArray zero = coord(0.0);
    QByteArray s = "<" + stateName().toLatin1();
    s += (mask & 1) ? "|MPos:" : "|WPos:";
    const double wco = wcsOffset_[modal_.wcs] + g92Offset_;
    s += coord(table_->position_deg() - ((mask & 1) ? 0.0 : wco)) + "," + zero + "," + zero;
    if (mask & 2)
        s += "|Bf:" + QByteArray::number(plannerBlocks - static_cast<int>(planner_.size())) + "," +
             QByteArray::number(rxBufferSize - rx_.size());
    // FS is the real-time feed: 0 once the planner is done, even while the mechanics still ring.
    const bool moving = state_ == State::Run || state_ == State::Jog || state_ == State::Home ||
                        (state_ == State::Hold && table_->mode() != noise::TurntableModel::Mode::Idle);
    const double feed = moving ? std::fabs(table_->velocity_dps()) * 60.0 / (inches ? 25.4 : 1.0) : 0.0;
    const double speed = modal_.spindle == 5 ? 0.0 : modal_.speed;
    s += "|FS:" + QByteArray::number(std::lround(feed)) + "," + QByteArray::number(std::lround(speed));
    const bool busy =
        state_ == State::Home || state_ == State::Run || state_ == State::Hold || state_ == State::Jog;
    if (wcoCounter_ > 0) {
        --wcoCounter_;
    } else {
        wcoCounter_ = busy ? 29 : 9;
        if (ovrCounter_ == 0)
            ovrCounter_ = 1;
        s += "|WCO:" + coord(wco) + "," + zero + "," + zero;
    }
    if (ovrCounter_ > 0) {
        --ovrCounter_;
    } else {
        ovrCounter_ = busy ? 19 : 9;
        s += "|Ov:100,100,100";
        if (modal_.spindle != 5 || modal_.coolant != 9) {
            s += "|A:";
            if (modal_.spindle == 3)
                s += "S";
            else if (modal_.spindle == 4)
                s += "C";
            if (modal_.coolant == 8)
                s += "F";
            else if (modal_.coolant == 7)
                s += "M";
        }
    }
    return s + ">\r\n";
}

QByteArray GrblEmulator::softReset() {
    // mc_reset(): a reset while the axes move loses position (ALARM:3); a completed feed hold does not.
    const bool moving = state_ == State::Run || state_ == State::Jog || state_ == State::Home ||
                        table_->mode() != noise::TurntableModel::Mode::Idle;
    table_->emergencyStop();
    rx_.clear();
    line_.clear();
    overflow_ = paren_ = semicolon_ = false;
    planner_.clear();
    blockStarted_ = jogCancelling_ = false;
    wait_ = Wait::None;
    syncLine_.clear();
    modal_ = Modal();
    g92Offset_ = 0.0; // G54-G59 offsets live in EEPROM and survive; G92's does not
    parserPos_ = table_->position_deg();
    wcoCounter_ = ovrCounter_ = 0;
    QByteArray out;
    if (moving) {
        out += "ALARM:3\r\n";
        state_ = State::Alarm;
    } else if (state_ == State::Sleep) {
        state_ = State::Alarm;
    } else if (state_ != State::Alarm) {
        state_ = State::Idle;
    }
    return out + powerUp();
}

QByteArray GrblEmulator::receive(const QByteArray& bytes) {
    QByteArray out;
    for (char ch : bytes) {
        const auto c = static_cast<unsigned char>(ch);
        // Real-time commands are picked off by the serial interrupt and never enter the RX buffer
        // (serial.c); extended bytes >= 0x80 that mean nothing are thrown away there too.
        if (c == '?') {
            out += status();
        } else if (c == '!') {
            if (state_ == State::Run) {
                state_ = State::Hold;
                table_->stop();
            } else if (state_ == State::Jog) {
                // A feed hold during a jog cancels it (jogging.md).
                jogCancelling_ = true;
                planner_.clear();
                blockStarted_ = false;
                table_->stop();
            }
        } else if (c == '~') {
            if (state_ == State::Hold) {
                state_ = State::Run;
                if (!planner_.empty()) {
                    table_->moveAbsolute(planner_.front().target, planner_.front().velocity);
                    blockStarted_ = true;
                }
            }
        } else if (c == 0x18) {
            out += softReset();
        } else if (c == 0x85) {
            if (state_ == State::Jog) {
                jogCancelling_ = true;
                planner_.clear();
                blockStarted_ = false;
                table_->stop(); // decelerates; the state is Idle once stopped
            }
        } else if (c < 0x80) {
            if (rx_.size() < rxBufferSize)
                rx_ += ch;
            // else: the RX buffer is full and the byte is lost, as on the device
        }
    }
    return out + service();
}

QByteArray GrblEmulator::poll() {
    return service();
}

void GrblEmulator::advancePlanner() {
    if (state_ == State::Hold)
        return;
    const bool tableIdle = table_->mode() == noise::TurntableModel::Mode::Idle;
    if (blockStarted_ && tableIdle && !planner_.empty()) {
        planner_.erase(planner_.begin());
        blockStarted_ = false;
    }
    if (!blockStarted_ && !planner_.empty()) {
        const Block& b = planner_.front();
        if (table_->moveAbsolute(b.target, b.velocity)) {
            blockStarted_ = true;
            state_ = b.jog ? State::Jog : State::Run;
        } else {
            planner_.erase(planner_.begin());
        }
    }
    if (planner_.empty() && (state_ == State::Run || state_ == State::Jog) && !table_->busy()) {
        if (state_ == State::Jog)
            parserPos_ = table_->position_deg(); // gc_sync_position() after a jog (cancelled or not)
        jogCancelling_ = false;
        state_ = State::Idle;
    }
}

QByteArray GrblEmulator::service() {
    QByteArray out;
    for (int guard = 0; guard < 4 * rxBufferSize; ++guard) {
        advancePlanner();
        if (wait_ == Wait::PlannerSpace) {
            if (static_cast<int>(planner_.size()) >= plannerBlocks)
                break;
            planner_.push_back(waiting_);
            wait_ = Wait::None;
            out += okLine;
            advancePlanner();
        }
        if (wait_ == Wait::Sync) {
            // protocol_buffer_synchronize(): every queued block done (and no hold pending).
            if (!planner_.empty() || state_ == State::Hold || state_ == State::Run || state_ == State::Jog)
                break;
            wait_ = Wait::None;
            const QByteArray l = syncLine_;
            syncLine_.clear();
            out += executeGcode(l, false);
            if (wait_ != Wait::None)
                continue;
        }
        if (wait_ == Wait::Dwell) {
            if (table_->time_s() + 1e-9 < dwellUntil_)
                break;
            wait_ = Wait::None;
            out += okLine;
        }
        if (wait_ == Wait::Homing) {
            if (table_->mode() != noise::TurntableModel::Mode::Idle)
                break;
            wait_ = Wait::None;
            state_ = State::Idle;
            parserPos_ = table_->position_deg();
            out += okLine;
        }
        if (rx_.isEmpty() || state_ == State::Sleep)
            break;
        // protocol_main_loop(): assemble one line from the RX buffer.
        bool complete = false;
        while (!rx_.isEmpty() && !complete) {
            const char c = rx_[0];
            rx_.remove(0, 1);
            if (c == '\n' || c == '\r') {
                complete = true;
            } else if (paren_ || semicolon_ || overflow_) {
                if (c == ')' && paren_)
                    paren_ = false;
            } else if (static_cast<unsigned char>(c) <= ' ' || c == '/') {
                // whitespace and control characters are thrown away; block delete is not supported
            } else if (c == '(') {
                paren_ = true;
            } else if (c == ';') {
                semicolon_ = true;
            } else if (line_.size() >= lineBufferSize - 1) {
                overflow_ = true;
            } else {
                line_ += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            }
        }
        if (!complete)
            break;
        const QByteArray l = line_;
        const bool overflow = overflow_;
        line_.clear();
        overflow_ = paren_ = semicolon_ = false;
        if (log)
            log(QString::fromLatin1(l));
        if (overflow)
            out += err(11);
        else
            out += executeLine(l);
    }
    return out;
}

QByteArray GrblEmulator::executeLine(const QByteArray& line) {
    if (line.isEmpty())
        return okLine; // an empty or comment-only line, for syncing
    if (line[0] == '$')
        return executeSystem(line);
    if (state_ == State::Alarm || state_ == State::Jog)
        return err(9);
    return executeGcode(line, false);
}

QByteArray GrblEmulator::queueBlock(const Block& b) {
    if (static_cast<int>(planner_.size()) >= plannerBlocks) {
        // The planner is full: the line waits for a block to finish and Grbl stops reading serial input.
        waiting_ = b;
        wait_ = Wait::PlannerSpace;
        return {};
    }
    planner_.push_back(b);
    advancePlanner();
    return okLine;
}

} // namespace northseek::emulators
