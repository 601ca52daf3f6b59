#pragma once
// GRBL 1.1 line protocol for a one-axis (X, degrees) turntable: command encoding and decoding of every line a
// controller sends. Pure C++. Source: grbl/grbl doc/markdown/interface.md and doc/csv/*_codes_en_US.csv.
#include "core/io/codecs/decode.h"

#include <string>
#include <string_view>

namespace northseek::codecs {

namespace grbl {
inline constexpr char statusQuery = '?';
inline constexpr char feedHold = '!';
inline constexpr char cycleStart = '~';
inline constexpr char softReset = '\x18';
inline constexpr char jogCancel = static_cast<char>(0x85);
} // namespace grbl

enum class GrblKind {
    Ok,       // "ok"
    Error,    // "error:N"
    Alarm,    // "ALARM:N"
    Status,   // "<Idle|MPos:...|FS:0,0>"
    Banner,   // "Grbl 1.1h ['$' for help]"
    Feedback, // "[MSG:...]", "[VER:...]", "[OPT:...]", "[GC:...]" ...
    Setting   // "$100=800.000"
};

struct GrblStatus {
    std::string state; // Idle, Run, Hold, Jog, Alarm, Door, Check, Home, Sleep
    int substate = -1; // Hold:0 / Door:1 ...; -1 when absent
    bool hasMPos = false, hasWPos = false, hasWco = false;
    double mpos[3] = {0, 0, 0};
    double wpos[3] = {0, 0, 0};
    double wco[3] = {0, 0, 0};
    double feed = 0.0;
};

struct GrblLine {
    GrblKind kind = GrblKind::Ok;
    int code = 0;       // error / alarm number; setting number for Setting
    double value = 0.0; // setting value
    GrblStatus status;  // Status only
    std::string text;   // Banner version ("1.1h"), Feedback body ("VER:1.1h.20190830:")
};

// Decodes one line (without its newline). Unknown lines are UnknownMessage.
Decoded<GrblLine> decodeGrbl(std::string_view line);

// The X position in degrees a status reports: MPos, or WPos, or MPos - WCO when only one is present.
inline double grblPositionDeg(const GrblStatus& s) {
    return s.hasMPos ? s.mpos[0] : s.wpos[0];
}

std::string encodeGrblMoveAbsolute(double deg); // "G90 G0 X90.000\n"
std::string encodeGrblMoveRelative(double deg); // "G91 G0 X10.000\n"
// Continuous rotation as a long jog: "$J=G91 X100000.000 F600.000\n" (F in deg/min); cancel with
// grbl::jogCancel.
std::string encodeGrblJog(double dps, double spanDeg = 1.0e5);

// Sentences from error_codes_en_US.csv / alarm_codes_en_US.csv ("error:9 G-code lock: G-code commands are
// locked out during alarm or jog state").
std::string grblErrorText(int code);
std::string grblAlarmText(int code);

} // namespace northseek::codecs
