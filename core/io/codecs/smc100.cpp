#include "core/io/codecs/smc100.h"

#include <cctype>

namespace northseek::codecs {

Decoded<SmcReply> decodeSmc(std::string_view line) {
    using D = Decoded<SmcReply>;
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' '))
        line.remove_suffix(1);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    std::size_t i = 0;
    int address = 0;
    while (i < line.size() && i < 2 && std::isdigit(static_cast<unsigned char>(line[i])))
        address = address * 10 + (line[i++] - '0');
    if (i == 0)
        return D::failure(DecodeError::BadStart, "no controller address");
    if (address < 1 || address > 31)
        return D::failure(DecodeError::OutOfRange, "address " + std::to_string(address));
    if (line.size() < i + 2)
        return D::failure(DecodeError::Truncated, "no command");
    for (std::size_t k = i; k < i + 2; ++k)
        if (line[k] < 'A' || line[k] > 'Z')
            return D::failure(DecodeError::UnknownMessage, "command is not two upper-case letters");
    SmcReply r;
    r.address = address;
    r.command = std::string(line.substr(i, 2));
    std::string_view v = line.substr(i + 2);
    while (!v.empty() && v.front() == ' ')
        v.remove_prefix(1);
    r.value = std::string(v);
    return D::success(r);
}

std::string encodeSmc(int address, std::string_view command, std::string_view parameter) {
    return std::to_string(address) + std::string(command) + std::string(parameter) + "\r\n";
}

Decoded<SmcStatus> parseSmcStatus(std::string_view value) {
    using D = Decoded<SmcStatus>;
    if (value.size() != 6)
        return D::failure(DecodeError::FieldCount, std::to_string(value.size()) + " characters, expected 6");
    unsigned v[6];
    for (int k = 0; k < 6; ++k) {
        const char c = value[static_cast<std::size_t>(k)];
        if (c >= '0' && c <= '9')
            v[k] = static_cast<unsigned>(c - '0');
        else if (c >= 'A' && c <= 'F')
            v[k] = static_cast<unsigned>(c - 'A' + 10);
        else if (c >= 'a' && c <= 'f')
            v[k] = static_cast<unsigned>(c - 'a' + 10);
        else
            return D::failure(DecodeError::BadNumber, "not hex");
    }
    SmcStatus s;
    s.errors = (v[0] << 12) | (v[1] << 8) | (v[2] << 4) | v[3];
    s.state = static_cast<int>((v[4] << 4) | v[5]);
    if (smcStateKind(s.state) == SmcState::Unknown)
        return D::failure(DecodeError::OutOfRange, "controller state " + std::string(value.substr(4)));
    return D::success(s);
}

SmcState smcStateKind(int s) {
    if (s >= 0x0A && s <= 0x10)
        return SmcState::NotReferenced;
    if (s == 0x14)
        return SmcState::Configuration;
    if (s == 0x1E || s == 0x1F)
        return SmcState::Homing;
    if (s == 0x28)
        return SmcState::Moving;
    if (s >= 0x32 && s <= 0x35)
        return SmcState::Ready;
    if (s >= 0x3C && s <= 0x3E)
        return SmcState::Disable;
    if (s == 0x46 || s == 0x47)
        return SmcState::Jogging;
    return SmcState::Unknown;
}

std::string smcStateText(int s) {
    switch (s) {
    case 0x0A:
        return "NOT REFERENCED from reset";
    case 0x0B:
        return "NOT REFERENCED from HOMING";
    case 0x0C:
        return "NOT REFERENCED from CONFIGURATION";
    case 0x0D:
        return "NOT REFERENCED from DISABLE";
    case 0x0E:
        return "NOT REFERENCED from READY";
    case 0x0F:
        return "NOT REFERENCED from MOVING";
    case 0x10:
        return "NOT REFERENCED, ESP stage error";
    case 0x14:
        return "CONFIGURATION";
    case 0x1E:
        return "HOMING commanded from RS-232-C";
    case 0x1F:
        return "HOMING commanded by SMC-RC";
    case 0x28:
        return "MOVING";
    case 0x32:
        return "READY from HOMING";
    case 0x33:
        return "READY from MOVING";
    case 0x34:
        return "READY from DISABLE";
    case 0x35:
        return "READY from JOGGING";
    case 0x3C:
        return "DISABLE from READY";
    case 0x3D:
        return "DISABLE from MOVING";
    case 0x3E:
        return "DISABLE from JOGGING";
    case 0x46:
        return "JOGGING from READY";
    case 0x47:
        return "JOGGING from DISABLE";
    default:
        return "unknown state";
    }
}

std::string smcErrorBitsText(unsigned e) {
    static const char* names[] = {"negative end of run",       "positive end of run", "peak current limit",
                                  "RMS current limit",         "short circuit",       "following error",
                                  "homing time-out",           "wrong ESP stage",     "DC voltage too low",
                                  "80 W output power exceeded"};
    std::string out;
    for (int b = 9; b >= 0; --b)
        if (e & (1u << b))
            out += (out.empty() ? "" : ", ") + std::string(names[b]);
    return out;
}

std::string smcCommandErrorText(char code) {
    switch (code) {
    case '@':
        return "no error";
    case 'A':
        return "unknown message code or floating point controller address";
    case 'B':
        return "controller address not correct";
    case 'C':
        return "parameter missing or out of range";
    case 'D':
        return "command not allowed";
    case 'E':
        return "home sequence already started";
    case 'F':
        return "ESP stage name unknown";
    case 'G':
        return "displacement out of limits";
    case 'H':
        return "command not allowed in NOT REFERENCED state";
    case 'I':
        return "command not allowed in CONFIGURATION state";
    case 'J':
        return "command not allowed in DISABLE state";
    case 'K':
        return "command not allowed in READY state";
    case 'L':
        return "command not allowed in HOMING state";
    case 'M':
        return "command not allowed in MOVING state";
    case 'N':
        return "current position out of software limit";
    case 'S':
        return "communication time-out";
    case 'U':
        return "error during EEPROM access";
    case 'V':
        return "error during command execution";
    case 'W':
        return "command not allowed for PP version";
    case 'X':
        return "command not allowed for CC version";
    default:
        return "unknown error code";
    }
}

} // namespace northseek::codecs
