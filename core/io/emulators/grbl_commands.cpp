#include "core/io/emulators/grbl_emulator_internal.h"
#include "core/io/emulators/turntable_emulators.h"

#include <algorithm>
#include <cmath>

namespace northseek::emulators {

using namespace grbl_detail;

namespace {

// $$ in Grbl 1.1h's order with its defaults (defaults.h DEFAULTS_GENERIC); X is the turntable.
// Kind: 0 integer (uint8 / bool), 3 three decimals, -1 rpm (no decimals).
struct SettingDef {
    int n;
    double value;
    int kind;
};
const SettingDef settingDefs[] = {
    {0, 10, 0},      {1, 25, 0},      {2, 0, 0},       {3, 0, 0},       {4, 0, 0},       {5, 0, 0},
    {6, 0, 0},       {10, 1, 0},      {11, 0.010, 3},  {12, 0.002, 3},  {13, 0, 0},      {20, 0, 0},
    {21, 0, 0},      {22, 0, 0},      {23, 0, 0},      {24, 25.0, 3},   {25, 500.0, 3},  {26, 250, 0},
    {27, 1.0, 3},    {30, 1000, -1},  {31, 0, -1},     {32, 0, 0},      {100, 100.0, 3}, {101, 250.0, 3},
    {102, 250.0, 3}, {110, 1800, 3},  {111, 500.0, 3}, {112, 500.0, 3}, {120, 60.0, 3},  {121, 10.0, 3},
    {122, 10.0, 3},  {130, 360.0, 3}, {131, 200.0, 3}, {132, 200.0, 3},
};
bool isBoolSetting(int n) {
    return n == 4 || n == 5 || n == 6 || n == 13 || n == 20 || n == 21 || n == 22 || n == 32;
}

} // namespace

void GrblEmulator::restoreDefaultSettings() {
    settings_.clear();
    for (const SettingDef& d : settingDefs)
        settings_.emplace_back(d.n, d.value);
}

QByteArray GrblEmulator::settingsReport() const {
    QByteArray out;
    for (const SettingDef& d : settingDefs) {
        const double v = setting(d.n);
        out += "$" + QByteArray::number(d.n) + "=";
        if (d.kind == 0)
            out += QByteArray::number(static_cast<int>(v));
        else
            out += QByteArray::number(v, 'f', d.kind == 3 ? 3 : 0);
        out += "\r\n";
    }
    return out;
}

// settings_store_global_setting() of 1.1h.
QByteArray GrblEmulator::storeSetting(int n, double v) {
    if (v < 0.0)
        return err(4);
    auto it = std::find_if(settings_.begin(), settings_.end(), [n](const auto& s) { return s.first == n; });
    if (it == settings_.end())
        return err(3);
    if ((n >= 100 && n <= 102) || (n >= 110 && n <= 112)) {
        // MAX_STEP_RATE_HZ 30000: steps/mm x mm/min may not exceed 30 kHz.
        const double steps = n < 110 ? v : setting(n - 10);
        const double rate = n < 110 ? setting(n + 10) : v;
        if (steps * rate > 30000.0 * 60.0)
            return err(12);
    }
    if (n == 0 && v < 3.0)
        return err(6);
    if (n == 20 && v != 0.0 && setting(22) == 0.0)
        return err(10);
    if (isBoolSetting(n))
        v = v != 0.0 ? 1.0 : 0.0;
    else if (n < 100 && (n <= 10 || n == 23 || n == 26))
        v = std::trunc(v);
    it->second = v;
    if (n == 22)
        config_.homingEnabled = v != 0.0;
    if (n == 100 && v > 0.0)
        config_.stepsPerDeg = v;
    if (n == 110 && v > 0.0) {
        config_.maxRateDegPerMin = v;
        table_->setLimits(v / 60.0, 0.0);
    }
    if (n == 120 && v > 0.0) {
        config_.accelDegPerS2 = v;
        table_->setLimits(0.0, v);
    }
    return okLine;
}

// system_execute_line() of 1.1h.
QByteArray GrblEmulator::executeSystem(const QByteArray& line) {
    const char c1 = line.size() > 1 ? line[1] : '\0';
    const bool idleOrAlarm = state_ == State::Idle || state_ == State::Alarm;
    if (c1 == '\0')
        return "[HLP:$$ $# $G $I $N $x=val $Nx=line $J=line $SLP $C $X $H ~ ! ? ctrl-x]\r\nok\r\n";
    if (c1 == 'J') {
        if (state_ != State::Idle && state_ != State::Jog)
            return err(8);
        if (line.size() < 3 || line[2] != '=')
            return err(3);
        return executeGcode(line.mid(3), true);
    }
    if (c1 == '$' || c1 == 'G' || c1 == 'C' || c1 == 'X') {
        if (line.size() != 2)
            return err(3);
        if (c1 == '$') {
            if (state_ == State::Run || state_ == State::Hold)
                return err(8);
            return settingsReport() + okLine;
        }
        if (c1 == 'G') {
            auto g = [](int v) { return QByteArray::number(v); };
            QByteArray s = "[GC:G" + g(modal_.motion) + " G" + g(54 + modal_.wcs) + " G17 " +
                           (modal_.inches ? "G20" : "G21") + " " + (modal_.absolute ? "G90" : "G91") +
                           " G94 M" + g(modal_.spindle) + " M" + g(modal_.coolant) + " T0 F" +
                           QByteArray::number(std::lround(modal_.feed)) + " S" +
                           QByteArray::number(std::lround(modal_.speed)) + "]\r\n";
            return s + okLine;
        }
        if (c1 == 'C') {
            if (state_ == State::Check) {
                // Leaving check mode resets Grbl (the banner follows the ok).
                const QByteArray r = "[MSG:Disabled]\r\nok\r\n";
                state_ = State::Idle;
                return r + softReset();
            }
            if (state_ != State::Idle)
                return err(8);
            state_ = State::Check;
            return "[MSG:Enabled]\r\nok\r\n";
        }
        // $X: only an alarm is unlocked; otherwise no effect and no message.
        if (state_ == State::Alarm) {
            state_ = State::Idle;
            parserPos_ = table_->position_deg();
            return "[MSG:Caution: Unlocked]\r\nok\r\n";
        }
        return okLine;
    }
    if (!idleOrAlarm)
        return err(8);
    if (c1 == '#') {
        if (line.size() != 2)
            return err(3);
        QByteArray s;
        auto xyz = [](double x) { return QByteArray::number(x, 'f', 3) + ",0.000,0.000]\r\n"; };
        for (int k = 0; k < 6; ++k)
            s += "[G" + QByteArray::number(54 + k) + ":" + xyz(wcsOffset_[k]);
        s += "[G28:" + xyz(0.0) + "[G30:" + xyz(0.0) + "[G92:" + xyz(g92Offset_);
        return s + "[TLO:0.000]\r\n[PRB:0.000,0.000,0.000:0]\r\nok\r\n";
    }
    if (c1 == 'H') {
        if (setting(22) == 0.0)
            return err(5);
        if (line.size() != 2)
            return err(3); // single-axis homing is not compiled in by default
        state_ = State::Home;
        table_->home();
        wait_ = Wait::Homing; // $H is answered when the cycle ends
        return {};
    }
    if (c1 == 'S') {
        if (line != "$SLP")
            return err(3);
        state_ = State::Sleep;
        table_->emergencyStop();
        return "ok\r\n[MSG:Sleeping]\r\n";
    }
    if (c1 == 'I') {
        if (line.size() == 2)
            return "[VER:1.1h.20190825:]\r\n[OPT:V,15,128]\r\nok\r\n";
        return line[2] == '=' ? okLine : err(3);
    }
    if (c1 == 'R') {
        if (line.size() != 6 || !line.startsWith("$RST=") || !QByteArray("$#*").contains(line[5]))
            return err(3);
        if (line[5] != '#') {
            restoreDefaultSettings();
            table_->setLimits(setting(110) / 60.0, setting(120));
            config_.homingEnabled = false;
        }
        return "[MSG:Restoring defaults]\r\nok\r\n" + softReset();
    }
    bool startupLine = false;
    int i = 1;
    if (c1 == 'N') {
        if (line.size() == 2)
            return "$N0=" + startup_[0] + "\r\n$N1=" + startup_[1] + "\r\nok\r\n";
        if (state_ != State::Idle)
            return err(8);
        startupLine = true;
        i = 2;
    }
    double parameter = 0.0, value = 0.0;
    if (!readFloat(line, &i, &parameter))
        return err(2);
    if (i >= line.size() || line[i++] != '=')
        return err(3);
    if (startupLine) {
        const int k = static_cast<int>(parameter);
        if (k < 0 || k > 1)
            return err(3);
        startup_[k] = line.mid(i);
        return okLine;
    }
    if (!readFloat(line, &i, &value))
        return err(2);
    if (i != line.size() || parameter > 255.0)
        return err(3);
    return storeSetting(static_cast<int>(parameter), value);
}

// gc_execute_line() of 1.1h for the words a one-axis turntable needs. Every error is found before anything
// is executed, as in Grbl.
QByteArray GrblEmulator::executeGcode(const QByteArray& line, bool jog) {
    enum Group {
        NonModal,
        Motion,
        Plane,
        Distance,
        FeedMode,
        Units,
        Wcs,
        Path,
        Stop,
        Spindle,
        Coolant,
        Count
    };
    bool group[Count] = {};
    unsigned words = 0; // letters seen
    Modal m = modal_;
    bool dwell = false, g53 = false, haveX = false, programEnd = false, pause = false;
    int g10 = 0;     // 1: G10 (coordinate data), with L and P
    int g92 = 0;     // 1: G92 set, 2: G92.1 clear
    double l = -1.0; // L word
    double x = 0.0, p = 0.0, f = -1.0, s = -1.0;
    int motion = -1;
    auto setGroup = [&](Group g) {
        if (group[g])
            return false;
        group[g] = true;
        return true;
    };
    int i = 0;
    while (i < line.size()) {
        const char letter = line[i++];
        if (letter < 'A' || letter > 'Z')
            return err(1);
        double v = 0.0;
        if (!readFloat(line, &i, &v))
            return err(2);
        const int iv = static_cast<int>(std::trunc(v));
        const int mantissa = static_cast<int>(std::lround(100.0 * (v - iv)));
        if (letter == 'G' || letter == 'M') {
            if (letter == 'G' && jog && !(iv == 20 || iv == 21 || iv == 90 || iv == 91 || iv == 53))
                return err(16);
            if (letter == 'M' && jog)
                return err(16);
            Group g = Count;
            if (letter == 'G') {
                switch (iv) {
                case 0:
                case 1:
                case 80:
                    g = Motion;
                    motion = iv;
                    break;
                case 4:
                    g = NonModal;
                    dwell = true;
                    break;
                case 53:
                    g = NonModal;
                    g53 = true;
                    break;
                case 10:
                    g = NonModal;
                    g10 = 1;
                    break;
                case 92:
                    g = NonModal;
                    g92 = mantissa == 10 ? 2 : 1;
                    break;
                case 17:
                case 18:
                case 19:
                    g = Plane;
                    break;
                case 90:
                case 91:
                    g = Distance;
                    if (mantissa == 0)
                        m.absolute = iv == 90;
                    break;
                case 94:
                    g = FeedMode;
                    break;
                case 20:
                case 21:
                    g = Units;
                    m.inches = iv == 20;
                    break;
                case 54:
                case 55:
                case 56:
                case 57:
                case 58:
                case 59:
                    g = Wcs;
                    m.wcs = iv - 54;
                    break;
                case 61:
                    g = Path;
                    break;
                default:
                    return err(20);
                }
                if (mantissa != 0 && !((iv == 91 || iv == 92) && mantissa == 10))
                    return err(23);
            } else {
                if (mantissa != 0)
                    return err(23);
                switch (iv) {
                case 0:
                case 1:
                    g = Stop;
                    pause = true;
                    break;
                case 2:
                case 30:
                    g = Stop;
                    programEnd = true;
                    break;
                case 3:
                case 4:
                case 5:
                    g = Spindle;
                    m.spindle = iv;
                    break;
                case 7:
                case 8:
                case 9:
                    g = Coolant;
                    m.coolant = iv;
                    break;
                default:
                    return err(20);
                }
            }
            if (!setGroup(g))
                return err(21);
            continue;
        }
        const unsigned bit = 1u << (letter - 'A');
        if (words & bit)
            return err(25);
        words |= bit;
        switch (letter) {
        case 'F':
            if (v < 0.0)
                return err(4);
            f = v;
            break;
        case 'N':
            if (v < 0.0)
                return err(4);
            if (v > 9999999.0)
                return err(27);
            break;
        case 'P':
            if (v < 0.0)
                return err(4);
            p = v;
            break;
        case 'S':
            if (v < 0.0)
                return err(4);
            s = v;
            break;
        case 'T':
            if (v < 0.0)
                return err(4);
            if (v > 255.0)
                return err(38);
            break;
        case 'X':
            x = v;
            haveX = true;
            break;
        case 'Y':
        case 'Z':
            break; // axes a turntable does not have: accepted, they move nothing
        case 'L':
            l = v;
            break;
        case 'I':
        case 'J':
        case 'K':
        case 'R':
            break; // only used by commands not supported here (arcs)
        default:
            return err(20);
        }
    }
    const unsigned axisWords = (1u << ('X' - 'A')) | (1u << ('Y' - 'A')) | (1u << ('Z' - 'A'));
    const double unit = m.inches ? 25.4 : 1.0;
    if (jog) {
        if (words & ~(axisWords | (1u << ('F' - 'A')) | (1u << ('N' - 'A'))))
            return err(16);
        if (f < 0.0)
            return err(22);
        if (!(words & axisWords))
            return err(26);
    }
    const bool haveP = (words & (1u << ('P' - 'A'))) != 0;
    if (dwell && !haveP)
        return err(28);
    if (g10) {
        // [G10 errors]: L missing (28) or not 2/20 (20), P missing (28) or not a system 0-6 (29), no axis
        // (26).
        if (l < 0.0 || !haveP)
            return err(28);
        if (l != 2.0 && l != 20.0)
            return err(20);
        if (p != std::trunc(p) || p > 6.0)
            return err(29);
        if (!(words & axisWords))
            return err(26);
    }
    if (g92 == 1 && !(words & axisWords))
        return err(26);
    if (!dwell && !g10 && haveP)
        return err(36);
    if (!g10 && l >= 0.0)
        return err(36);
    if (words & ((1u << ('I' - 'A')) | (1u << ('J' - 'A')) | (1u << ('K' - 'A')) | (1u << ('R' - 'A'))))
        return err(36);
    if (motion >= 0)
        m.motion = motion;
    if (f >= 0.0 && !jog)
        m.feed = f * unit;
    if (s >= 0.0)
        m.speed = s;
    const bool axes = (words & axisWords) != 0;
    if (!jog && axes && m.motion == 80)
        return err(31);
    if (!jog && axes && m.motion == 1 && !(m.feed > 0.0))
        return err(22);
    if (g53 && !(m.motion == 0 || m.motion == 1))
        return err(30);
    // Spindle and coolant changes, dwells and program stops wait for the planner to empty (spindle_sync,
    // mc_dwell, protocol_buffer_synchronize); in check mode nothing waits.
    const bool spindleChange = m.spindle != modal_.spindle || (m.spindle != 5 && m.speed != modal_.speed);
    // G10 and G92 too (FORCE_BUFFER_SYNC_DURING_EEPROM_WRITE / _DURING_WCO_CHANGE, on by default).
    const bool needsSync = !jog && (dwell || spindleChange || m.coolant != modal_.coolant || programEnd ||
                                    pause || g10 || g92 || m.wcs != modal_.wcs);
    if (needsSync && state_ != State::Check && (!planner_.empty() || state_ == State::Run)) {
        wait_ = Wait::Sync;
        syncLine_ = line;
        return {};
    }
    // Execute, in Grbl's order: modes, then the motion, then program flow.
    // Work coordinates: machine = work + the selected system's offset + G92's (G53: machine coordinates).
    if (g10) {
        const int sys = p == 0.0 ? m.wcs : static_cast<int>(p) - 1;
        if (haveX)
            wcsOffset_[sys] = l == 2.0 ? x * unit : parserPos_ - g92Offset_ - x * unit;
        wcoCounter_ = 0;
    } else if (g92 == 1) {
        if (haveX)
            g92Offset_ = parserPos_ - wcsOffset_[m.wcs] - x * unit;
        wcoCounter_ = 0;
    } else if (g92 == 2) {
        g92Offset_ = 0.0;
        wcoCounter_ = 0;
    }
    if (m.wcs != modal_.wcs)
        wcoCounter_ = 0;
    const double offset = g53 ? 0.0 : wcsOffset_[m.wcs] + g92Offset_;
    const double target = !haveX ? parserPos_ : m.absolute || g53 ? x * unit + offset : parserPos_ + x * unit;
    const bool motionBlock = haveX && !g10 && !g92 && (jog || m.motion == 0 || m.motion == 1);
    if (!jog) {
        modal_ = m;
        if (programEnd) {
            // M2/M30: G1, G54, G17, G90, G94, M5, M9 (gc_execute_line step 20)
            modal_.motion = 1;
            modal_.absolute = true;
            modal_.spindle = 5;
            modal_.coolant = 9;
        }
    }
    QByteArray feedback;
    if (programEnd)
        feedback = "[MSG:Pgm End]\r\n";
    if (state_ == State::Check) {
        // Parsed and tracked by the parser, never executed (mc_line and mc_dwell return at once).
        if (motionBlock)
            parserPos_ = target;
        return feedback + okLine;
    }
    if (dwell && p > 0.0) {
        wait_ = Wait::Dwell;
        dwellUntil_ = table_->time_s() + p;
        return feedback;
    }
    if (pause && !programEnd) {
        state_ = State::Hold; // M0: a feed hold once the buffer is empty; resume with '~'
        return okLine;
    }
    const double steps = std::max(setting(100), 1e-9);
    if (!motionBlock || std::llround(target * steps) == std::llround(parserPos_ * steps))
        return feedback + okLine; // a zero-length move plans no block
    if (rejectThisMove())
        return err(9);
    Block b;
    b.target = target;
    b.jog = jog;
    const double maxRate = setting(110) / 60.0;
    b.velocity = (jog || m.motion == 1) ? std::min((jog ? f * unit : m.feed) / 60.0, maxRate) : maxRate;
    parserPos_ = target;
    return feedback + queueBlock(b);
}

} // namespace northseek::emulators
