#include "core/io/codecs/vectornav.h"

#include "core/io/codecs/checksums.h"

#include <cmath>

namespace northseek::codecs {

std::string encodeVn(std::string_view body, VnChecksum kind) {
    std::string out = "$" + std::string(body) + "*";
    switch (kind) {
    case VnChecksum::Xor8:
        out += hex(xor8(body), 2);
        break;
    case VnChecksum::Crc16:
        out += hex(crc16Ccitt(body), 4);
        break;
    case VnChecksum::Unchecked:
        out += "XX";
        break;
    }
    out += "\r\n";
    return out;
}

Decoded<VnSentence> decodeVn(std::string_view line) {
    using D = Decoded<VnSentence>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    if (line.size() < 3 || line.substr(0, 3) != "$VN")
        return D::failure(DecodeError::BadStart, "expected $VN");
    const auto star = line.rfind('*');
    if (star == std::string_view::npos)
        return D::failure(DecodeError::MissingChecksum);
    const auto body = line.substr(1, star - 1);
    const auto cs = line.substr(star + 1);
    VnSentence out;
    if (cs == "XX") {
        out.checksum = VnChecksum::Unchecked;
    } else if (cs.size() == 2 || cs.size() == 4) {
        const auto stated = parseHex(cs);
        if (!stated)
            return D::failure(DecodeError::BadChecksumField, "checksum '" + std::string(cs) + "'");
        const unsigned computed = cs.size() == 2 ? unsigned(xor8(body)) : unsigned(crc16Ccitt(body));
        if (computed != *stated)
            return D::failure(DecodeError::ChecksumMismatch,
                              "stated " + std::string(cs) + ", computed " + hex(computed, int(cs.size())));
        out.checksum = cs.size() == 2 ? VnChecksum::Xor8 : VnChecksum::Crc16;
    } else {
        return D::failure(cs.empty() ? DecodeError::Truncated : DecodeError::BadChecksumField,
                          "checksum '" + std::string(cs.substr(0, 8)) + "'");
    }
    std::size_t start = 0;
    bool first = true;
    while (true) {
        const auto comma = body.find(',', start);
        const auto piece =
            body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (first) {
            if (piece.size() != 5)
                return D::failure(DecodeError::UnknownMessage,
                                  "type '" + std::string(piece.substr(0, 8)) + "'");
            out.type = std::string(piece);
            first = false;
        } else {
            if (out.fields.size() >= 64)
                return D::failure(DecodeError::FieldCount, "more than 64 fields");
            out.fields.emplace_back(piece);
        }
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return D::success(std::move(out));
}

namespace {
bool numbers(const VnSentence& s, double* out, std::size_t n, std::string& why, DecodeError& err) {
    if (s.fields.size() != n) {
        err = DecodeError::FieldCount;
        why = std::to_string(s.fields.size()) + " fields, expected " + std::to_string(n);
        return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto v = parseDouble(s.fields[i]);
        if (!v) {
            err = DecodeError::BadNumber;
            why = "field " + std::to_string(i + 1) + " '" + s.fields[i].substr(0, 16) + "'";
            return false;
        }
        if (!std::isfinite(*v)) {
            err = DecodeError::NotFinite;
            why = "field " + std::to_string(i + 1);
            return false;
        }
        out[i] = *v;
    }
    return true;
}
} // namespace

Decoded<VnYmr> parseVnYmr(const VnSentence& s) {
    using D = Decoded<VnYmr>;
    if (s.type != "VNYMR")
        return D::failure(DecodeError::BadStart, "not VNYMR");
    double v[12];
    std::string why;
    DecodeError err = DecodeError::None;
    if (!numbers(s, v, 12, why, err))
        return D::failure(err, why);
    VnYmr out;
    for (int i = 0; i < 3; ++i) {
        out.ypr_deg[i] = v[i];
        out.mag_gauss[i] = v[3 + i];
        out.accel_mps2[i] = v[6 + i];
        out.gyro_rps[i] = v[9 + i];
    }
    return D::success(out);
}

Decoded<VnImu> parseVnImu(const VnSentence& s) {
    using D = Decoded<VnImu>;
    if (s.type != "VNIMU")
        return D::failure(DecodeError::BadStart, "not VNIMU");
    double v[11];
    std::string why;
    DecodeError err = DecodeError::None;
    if (!numbers(s, v, 11, why, err))
        return D::failure(err, why);
    VnImu out;
    for (int i = 0; i < 3; ++i) {
        out.mag_gauss[i] = v[i];
        out.accel_mps2[i] = v[3 + i];
        out.gyro_rps[i] = v[6 + i];
    }
    out.temp_c = v[9];
    out.pressure_kpa = v[10];
    return D::success(out);
}

std::string vnErrorText(int code) {
    // VN-100 user manual, "Error codes".
    const char* text = nullptr;
    switch (code) {
    case 1:
        text = "hard fault";
        break;
    case 2:
        text = "serial buffer overflow";
        break;
    case 3:
        text = "invalid checksum";
        break;
    case 4:
        text = "invalid command";
        break;
    case 5:
        text = "not enough parameters";
        break;
    case 6:
        text = "too many parameters";
        break;
    case 7:
        text = "invalid parameter";
        break;
    case 8:
        text = "invalid register";
        break;
    case 9:
        text = "unauthorized access";
        break;
    case 10:
        text = "watchdog reset";
        break;
    case 11:
        text = "output buffer overflow";
        break;
    case 12:
        text = "insufficient baud rate";
        break;
    case 255:
        text = "error buffer overflow";
        break;
    default:
        text = "unknown error";
    }
    const std::string num = code < 10 ? "0" + std::to_string(code) : std::to_string(code);
    return std::string(text) + " (VectorNav error " + num + ")";
}

} // namespace northseek::codecs
