#include "core/io/codecs/grbl.h"

#include <cmath>

namespace northseek::codecs {

namespace {

bool parseTriple(std::string_view s, double out[3], int& n) {
    n = 0;
    while (!s.empty() && n < 3) {
        const auto comma = s.find(',');
        const auto v = parseDouble(s.substr(0, comma));
        if (!v)
            return false;
        out[n++] = *v;
        if (comma == std::string_view::npos)
            return true;
        s = s.substr(comma + 1);
    }
    return s.empty();
}

Decoded<GrblLine> decodeStatus(std::string_view line) {
    using D = Decoded<GrblLine>;
    if (line.back() != '>')
        return D::failure(DecodeError::Truncated, "status without '>'");
    std::string_view body = line.substr(1, line.size() - 2);
    GrblLine out;
    out.kind = GrblKind::Status;
    bool first = true;
    while (true) {
        const auto bar = body.find('|');
        const std::string_view field = body.substr(0, bar);
        if (first) {
            const auto colon = field.find(':');
            out.status.state = std::string(field.substr(0, colon));
            if (out.status.state.empty())
                return D::failure(DecodeError::Truncated, "no state");
            static const char* const states[] = {"Idle", "Run",   "Hold", "Jog",  "Alarm",
                                                 "Door", "Check", "Home", "Sleep"};
            bool known = false;
            for (const char* st : states)
                known = known || out.status.state == st;
            if (!known)
                return D::failure(DecodeError::UnknownMessage, "state " + out.status.state);
            if (colon != std::string_view::npos) {
                const auto sub = parseInt(field.substr(colon + 1));
                if (!sub || *sub < 0 || *sub > 9)
                    return D::failure(DecodeError::BadNumber, "substate");
                out.status.substate = static_cast<int>(*sub);
            }
            first = false;
        } else {
            const auto colon = field.find(':');
            if (colon == std::string_view::npos)
                return D::failure(DecodeError::BadNumber, "field without ':'");
            const std::string_view key = field.substr(0, colon);
            const std::string_view val = field.substr(colon + 1);
            int n = 0;
            double tmp[3] = {0, 0, 0};
            if (key == "MPos" || key == "WPos" || key == "WCO") {
                if (!parseTriple(val, tmp, n) || n < 1)
                    return D::failure(DecodeError::BadNumber, std::string(key));
                for (double v : tmp)
                    if (!std::isfinite(v))
                        return D::failure(DecodeError::NotFinite, std::string(key));
                double* dst = key == "MPos"   ? out.status.mpos
                              : key == "WPos" ? out.status.wpos
                                              : out.status.wco;
                for (int i = 0; i < 3; ++i)
                    dst[i] = tmp[i];
                (key == "MPos"   ? out.status.hasMPos
                 : key == "WPos" ? out.status.hasWPos
                                 : out.status.hasWco) = true;
            } else if (key == "FS" || key == "F") {
                if (!parseTriple(val, tmp, n) || n < 1 || !std::isfinite(tmp[0]))
                    return D::failure(DecodeError::BadNumber, std::string(key));
                out.status.feed = tmp[0];
            }
            // Bf, Ln, Pn, Ov, A: not needed for a turntable; accepted as they are.
        }
        if (bar == std::string_view::npos)
            break;
        body = body.substr(bar + 1);
    }
    if (!out.status.hasMPos && !out.status.hasWPos)
        return D::failure(DecodeError::FieldCount, "no MPos or WPos");
    if (out.status.hasWco) {
        for (int i = 0; i < 3; ++i) {
            if (out.status.hasMPos && !out.status.hasWPos)
                out.status.wpos[i] = out.status.mpos[i] - out.status.wco[i];
            else if (!out.status.hasMPos)
                out.status.mpos[i] = out.status.wpos[i] + out.status.wco[i];
        }
        out.status.hasMPos = out.status.hasWPos = true;
    }
    return D::success(std::move(out));
}

} // namespace

Decoded<GrblLine> decodeGrbl(std::string_view line) {
    using D = Decoded<GrblLine>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    GrblLine out;
    if (line == "ok") {
        out.kind = GrblKind::Ok;
        return D::success(out);
    }
    const auto codeAfter = [&](std::string_view prefix, GrblKind kind, int maxCode) -> D {
        const auto v = parseInt(line.substr(prefix.size()));
        if (!v)
            return D::failure(DecodeError::BadNumber, std::string(prefix) + " without a number");
        if (*v < 0 || *v > maxCode)
            return D::failure(DecodeError::OutOfRange, std::string(prefix) + std::to_string(*v));
        out.kind = kind;
        out.code = static_cast<int>(*v);
        return D::success(out);
    };
    if (line.substr(0, 6) == "error:")
        return codeAfter("error:", GrblKind::Error, 255);
    if (line.substr(0, 6) == "ALARM:")
        return codeAfter("ALARM:", GrblKind::Alarm, 255);
    if (line.front() == '<')
        return decodeStatus(line);
    if (line.front() == '[') {
        if (line.back() != ']')
            return D::failure(DecodeError::Truncated, "feedback without ']'");
        out.kind = GrblKind::Feedback;
        out.text = std::string(line.substr(1, line.size() - 2));
        return D::success(out);
    }
    if (line.substr(0, 5) == "Grbl ") {
        out.kind = GrblKind::Banner;
        const auto rest = line.substr(5);
        out.text = std::string(rest.substr(0, rest.find(' ')));
        return D::success(out);
    }
    if (line.front() == '$' && line.size() > 1 && line[1] >= '0' && line[1] <= '9') {
        const auto eq = line.find('=');
        if (eq == std::string_view::npos)
            return D::failure(DecodeError::Truncated, "setting without '='");
        const auto id = parseInt(line.substr(1, eq - 1));
        const auto v = parseDouble(line.substr(eq + 1));
        if (!id || *id < 0 || *id > 255)
            return D::failure(DecodeError::BadNumber, "setting number");
        if (!v)
            return D::failure(DecodeError::BadNumber, "setting value");
        if (!std::isfinite(*v))
            return D::failure(DecodeError::NotFinite, "setting value");
        out.kind = GrblKind::Setting;
        out.code = static_cast<int>(*id);
        out.value = *v;
        return D::success(out);
    }
    return D::failure(DecodeError::UnknownMessage, std::string(line.substr(0, 40)));
}

std::string encodeGrblMoveAbsolute(double deg) {
    return "G90 G0 X" + formatFixed(deg, 3) + "\n";
}
std::string encodeGrblMoveRelative(double deg) {
    return "G91 G0 X" + formatFixed(deg, 3) + "\n";
}
std::string encodeGrblJog(double dps, double spanDeg) {
    const double span = dps < 0 ? -std::fabs(spanDeg) : std::fabs(spanDeg);
    return "$J=G91 X" + formatFixed(span, 3) + " F" + formatFixed(std::fabs(dps) * 60.0, 3) + "\n";
}

std::string grblErrorText(int code) {
    // grbl/grbl doc/csv/error_codes_en_US.csv (1.1h).
    static const char* const table[] = {
        nullptr,
        "Expected command letter: G-code words consist of a letter and a value. Letter was not found.",
        "Bad number format: missing the expected G-code word value or numeric value format is not valid.",
        "Invalid statement: Grbl '$' system command was not recognized or supported.",
        "Value < 0: negative value received for an expected positive value.",
        "Setting disabled: homing cycle is not enabled via settings.",
        "Value < 3 usec: minimum step pulse time must be greater than 3 usec.",
        "EEPROM read fail: using defaults.",
        "Not idle: Grbl '$' command cannot be used unless Grbl is IDLE.",
        "G-code lock: G-code commands are locked out during alarm or jog state.",
        "Homing not enabled: soft limits cannot be enabled without homing also enabled.",
        "Line overflow: max characters per line exceeded; the line was not executed.",
        "Step rate > 30 kHz: a '$' setting value causes the step rate to exceed the maximum supported.",
        "Check door: safety door detected as opened and door state initiated.",
        "Line length exceeded: build info or startup line exceeded the EEPROM line length limit.",
        "Travel exceeded: jog target exceeds machine travel; jog command has been ignored.",
        "Invalid jog command: jog command has no '=' or contains prohibited g-code.",
        "Setting disabled: laser mode requires PWM output.",
        nullptr,
        nullptr,
        "Unsupported command: unsupported or invalid g-code command found in block.",
        "Modal group violation: more than one g-code command from the same modal group found in block.",
        "Undefined feed rate: feed rate has not yet been set or is undefined.",
        "G-code command in block requires an integer value.",
        "More than one g-code command that requires axis words found in block.",
        "Repeated g-code word found in block.",
        "No axis words found in block for g-code command or current modal state which requires them.",
        "Line number value is invalid.",
        "G-code command is missing a required value word.",
        "G59.x work coordinate systems are not supported.",
        "G53 only allowed with G0 and G1 motion modes.",
        "Axis words found in block when no command or current modal state uses them.",
        "G2 and G3 arcs require at least one in-plane axis word.",
        "Motion command target is invalid.",
        "Arc radius value is invalid.",
        "G2 and G3 arcs require at least one in-plane offset word.",
        "Unused value words found in block.",
        "G43.1 dynamic tool length offset is not assigned to configured tool length axis.",
        "Tool number greater than max supported value.",
    };
    const std::string head = "error:" + std::to_string(code) + " ";
    if (code > 0 && code < static_cast<int>(sizeof table / sizeof table[0]) && table[code])
        return head + table[code];
    return head + "unknown GRBL error";
}

std::string grblAlarmText(int code) {
    // grbl/grbl doc/csv/alarm_codes_en_US.csv (1.1h).
    static const char* const table[] = {
        nullptr,
        "Hard limit triggered: machine position is likely lost; re-homing is highly recommended.",
        "Soft limit: G-code motion target exceeds machine travel; position retained, alarm may be unlocked.",
        "Reset while in motion: position may be lost; re-homing is highly recommended.",
        "Probe fail: the probe is not in the expected initial state before starting the probe cycle.",
        "Probe fail: the probe did not contact the workpiece within the programmed travel.",
        "Homing fail: reset during active homing cycle.",
        "Homing fail: safety door was opened during active homing cycle.",
        "Homing fail: cycle failed to clear the limit switch when pulling off.",
        "Homing fail: could not find the limit switch within the search distance.",
    };
    const std::string head = "ALARM:" + std::to_string(code) + " ";
    if (code > 0 && code < static_cast<int>(sizeof table / sizeof table[0]))
        return head + table[code];
    return head + "unknown GRBL alarm";
}

} // namespace northseek::codecs
