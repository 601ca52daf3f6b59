#include "core/io/codecs/zaber.h"

#include "core/io/codecs/checksums.h"

#include <vector>

namespace northseek::codecs {

std::string encodeZaber(const ZaberCommand& cmd) {
    std::string body = std::to_string(cmd.device);
    if (cmd.axis > 0)
        body += ' ' + std::to_string(cmd.axis);
    if (cmd.messageId >= 0)
        body += ' ' + std::to_string(cmd.messageId);
    if (!cmd.command.empty())
        body += ' ' + cmd.command;
    std::string out = "/" + body;
    if (cmd.checksum)
        out += ':' + hex(zaberLrc(body), 2);
    out += '\n';
    return out;
}

namespace {

std::vector<std::string_view> splitSpaces(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && s[i] == ' ')
            ++i;
        if (i >= s.size())
            break;
        std::size_t j = i;
        while (j < s.size() && s[j] != ' ')
            ++j;
        out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

std::optional<int> smallInt(std::string_view s, int maxValue) {
    if (s.empty() || s.size() > 3)
        return std::nullopt;
    for (char c : s)
        if (c < '0' || c > '9')
            return std::nullopt;
    const auto v = parseInt(s);
    if (!v || *v > maxValue)
        return std::nullopt;
    return static_cast<int>(*v);
}

bool isFlag(std::string_view s) {
    if (s == "--")
        return true;
    return s.size() == 2 && s[0] >= 'A' && s[0] <= 'Z' && s[1] >= 'A' && s[1] <= 'Z';
}

// Everything after the n-th space-separated token, kept verbatim (data may contain spaces).
std::string_view restAfter(std::string_view s, std::size_t tokens) {
    std::size_t i = 0;
    for (std::size_t t = 0; t < tokens; ++t) {
        while (i < s.size() && s[i] == ' ')
            ++i;
        while (i < s.size() && s[i] != ' ')
            ++i;
    }
    return trim(s.substr(std::min(i, s.size())));
}

} // namespace

Decoded<ZaberReply> decodeZaber(std::string_view line) {
    using D = Decoded<ZaberReply>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    const char lead = line.front();
    if (lead != '@' && lead != '#' && lead != '!')
        return D::failure(DecodeError::BadStart, "expected '@', '#' or '!'");
    std::string_view body = line.substr(1);
    ZaberReply r;
    // A checksum is ":XX" at the very end; a ':' elsewhere (info text) is data.
    if (body.size() >= 3 && body[body.size() - 3] == ':') {
        const auto stated = parseHex(body.substr(body.size() - 2));
        if (!stated)
            return D::failure(DecodeError::BadChecksumField, std::string(body.substr(body.size() - 2)));
        body = body.substr(0, body.size() - 3);
        const unsigned computed = zaberLrc(body);
        if (computed != *stated)
            return D::failure(DecodeError::ChecksumMismatch,
                              "stated " + hex(*stated, 2) + ", computed " + hex(computed, 2));
        r.checksummed = true;
    } else if (!body.empty() && body.find(':') != std::string_view::npos && lead != '#') {
        return D::failure(DecodeError::BadChecksumField, "':' not followed by two hex digits");
    }
    if (!body.empty() && body.back() == '\\') {
        r.more = true;
        body.remove_suffix(1);
    }
    const auto tok = splitSpaces(body);
    if (tok.size() < 2)
        return D::failure(DecodeError::Truncated, "no device and axis");
    const auto dev = smallInt(tok[0], 99);
    const auto axis = smallInt(tok[1], 9);
    if (!dev || !axis)
        return D::failure(DecodeError::BadNumber, "device/axis");
    r.device = *dev;
    r.axis = *axis;
    std::size_t k = 2;
    if (lead == '#') {
        r.kind = ZaberKind::Info;
        // Info messages may carry a message id; it is indistinguishable from text, so keep it in data.
        r.data = std::string(restAfter(body, 2));
        return D::success(std::move(r));
    }
    if (lead == '@') {
        r.kind = ZaberKind::Reply;
        if (k < tok.size() && tok[k] != "OK" && tok[k] != "RJ") {
            const auto id = smallInt(tok[k], 255);
            if (!id)
                return D::failure(DecodeError::UnknownMessage, "expected OK or RJ");
            r.messageId = *id;
            ++k;
        }
        if (k >= tok.size())
            return D::failure(DecodeError::Truncated, "no reply flag");
        if (tok[k] == "OK")
            r.ok = true;
        else if (tok[k] == "RJ")
            r.ok = false;
        else
            return D::failure(DecodeError::UnknownMessage, "expected OK or RJ");
        ++k;
    } else {
        r.kind = ZaberKind::Alert;
    }
    if (k >= tok.size())
        return D::failure(DecodeError::Truncated, "no status");
    if (tok[k] == "BUSY")
        r.busy = true;
    else if (tok[k] == "IDLE")
        r.busy = false;
    else
        return D::failure(DecodeError::UnknownMessage, "expected BUSY or IDLE");
    ++k;
    if (k >= tok.size())
        return D::failure(DecodeError::Truncated, "no warning flag");
    if (!isFlag(tok[k]))
        return D::failure(DecodeError::UnknownMessage, "bad warning flag");
    r.flag = std::string(tok[k]);
    ++k;
    if (r.kind == ZaberKind::Reply && k >= tok.size())
        return D::failure(DecodeError::Truncated, "no data");
    r.data = std::string(restAfter(body, k));
    return D::success(std::move(r));
}

std::string zaberFlagText(std::string_view flag) {
    struct Entry {
        const char* code;
        const char* text;
    };
    // Zaber ASCII protocol manual, "Warning Flags" (firmware 7); codes not listed get a generic sentence.
    static const Entry table[] = {
        {"FD", "driver disabled"},
        {"FQ", "encoder error"},
        {"FS", "stalled and stopped"},
        {"FT", "excessive twist"},
        {"FB", "stream bounds error"},
        {"FP", "interpolated path deviation"},
        {"FE", "limit error"},
        {"FM", "motor temperature error"},
        {"FO", "overdrive limit exceeded"},
        {"WH", "device not homed"},
        {"WL", "unexpected limit trigger"},
        {"WP", "invalid calibration"},
        {"WV", "voltage out of range"},
        {"WT", "system temperature high"},
        {"WM", "displaced when stationary"},
        {"WR", "no reference position (home the device first)"},
        {"NC", "manual control"},
        {"NI", "command interrupted"},
        {"ND", "stream discontinuity"},
        {"NU", "setting update pending"},
        {"NJ", "joystick calibrating"},
    };
    if (flag == "--" || flag.empty())
        return "no warning";
    for (const auto& e : table)
        if (flag == e.code)
            return std::string(e.text) + " (" + std::string(flag) + ")";
    const char* kind = flag[0] == 'F' ? "fault" : flag[0] == 'W' ? "warning" : "notice";
    return std::string(kind) + " flag " + std::string(flag);
}

std::string zaberRejectText(std::string_view reason) {
    struct Entry {
        const char* code;
        const char* text;
    };
    static const Entry table[] = {
        {"BADCOMMAND", "command not recognised"},
        {"BADDATA", "data out of range or malformed"},
        {"BADAXIS", "no such axis"},
        {"BADMESSAGEID", "bad message id"},
        {"DEVICEONLY", "command applies to the whole device, not an axis"},
        {"AGAIN", "device busy, try again"},
        {"LOCKSTEP", "axis is in lockstep"},
        {"PARKED", "axis is parked"},
        {"STATUSBUSY", "device is busy"},
        {"FULL", "command buffer full"},
        {"DRIVERDISABLED", "driver disabled"},
        {"NOTSUPPORTED", "not supported by this device"},
        {"SYSTEMERROR", "system error (check warnings)"},
        {"LIMITERROR", "limit error"},
        {"INACTIVE", "axis inactive"},
        {"REMOTE", "under remote control"},
        {"BADSPLIT", "bad packet split"},
    };
    const auto first = reason.substr(0, reason.find(' '));
    for (const auto& e : table)
        if (first == e.code)
            return std::string(e.text) + " (" + std::string(first) + ")";
    return "rejected (" + std::string(reason) + ")";
}

} // namespace northseek::codecs
