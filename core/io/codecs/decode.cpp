#include "core/io/codecs/decode.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace northseek::codecs {

const char* decodeErrorName(DecodeError e) {
    switch (e) {
    case DecodeError::None:
        return "ok";
    case DecodeError::Ignored:
        return "ignored";
    case DecodeError::Empty:
        return "empty line";
    case DecodeError::BadStart:
        return "not this protocol";
    case DecodeError::MissingChecksum:
        return "missing checksum";
    case DecodeError::BadChecksumField:
        return "malformed checksum";
    case DecodeError::ChecksumMismatch:
        return "checksum mismatch";
    case DecodeError::Truncated:
        return "truncated";
    case DecodeError::FieldCount:
        return "wrong field count";
    case DecodeError::BadNumber:
        return "bad number";
    case DecodeError::NotFinite:
        return "not a finite number";
    case DecodeError::OutOfRange:
        return "out of range";
    case DecodeError::UnknownMessage:
        return "unknown message";
    case DecodeError::Overlong:
        return "overlong line";
    case DecodeError::Count_:
        break;
    }
    return "?";
}

std::string_view trim(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && blank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::optional<double> parseDouble(std::string_view text) {
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+')
        return std::nullopt;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    return v;
}

std::optional<std::int64_t> parseInt(std::string_view text) {
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '+')
        return std::nullopt;
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    return v;
}

std::optional<std::uint64_t> parseUInt(std::string_view text) {
    if (text.empty() || text.front() == '-' || text.front() == '+')
        return std::nullopt;
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    return v;
}

std::string formatFixed(double value, int decimals) {
    if (!std::isfinite(value))
        return "nan";
    char buf[400]; // DBL_MAX in fixed notation is 309 digits: every finite value fits (found by fuzz_gyr)
    const auto [ptr, ec] =
        std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, std::clamp(decimals, 0, 60));
    if (ec != std::errc())
        return "nan";
    std::string out(buf, ptr);
    if (out.size() > 1 && out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos)
        out.erase(0, 1); // "-0.000" -> "0.000": devices and logs should not see negative zero
    return out;
}

} // namespace northseek::codecs
