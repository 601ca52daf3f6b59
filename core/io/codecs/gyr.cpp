#include "core/io/codecs/gyr.h"

#include "core/io/codecs/checksums.h"

#include <cmath>

namespace northseek::codecs {

namespace {

// Splits on ',' into at most N views; returns the count found (N + 1 means "more than N").
template <std::size_t N> std::size_t splitCommas(std::string_view s, std::string_view (&out)[N]) {
    std::size_t n = 0;
    std::size_t start = 0;
    while (true) {
        const auto comma = s.find(',', start);
        if (n == N)
            return N + 1;
        out[n++] = s.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (comma == std::string_view::npos)
            return n;
        start = comma + 1;
    }
}

// No gyro measures 1e5 deg/s; a "valid" line claiming more is corrupt in a way the checksum missed.
constexpr double maxRateDps = 1.0e5;

std::optional<std::uint32_t> parseStatus(std::string_view s) {
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        return parseHex(s.substr(2));
    }
    const auto v = parseUInt(s);
    if (!v || *v > 0xFFFFFFFFull)
        return std::nullopt;
    return static_cast<std::uint32_t>(*v);
}

} // namespace

Decoded<GyrFrame> decodeGyr(std::string_view line) {
    using D = Decoded<GyrFrame>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    if (line.front() == '#')
        return D::failure(DecodeError::Ignored, "comment");
    if (line.substr(0, 5) != "$GYR,")
        return D::failure(DecodeError::BadStart, "expected $GYR,");
    const auto star = line.rfind('*');
    if (star == std::string_view::npos)
        return D::failure(DecodeError::MissingChecksum);
    const auto csText = line.substr(star + 1);
    if (csText.size() != 2)
        return D::failure(csText.empty() ? DecodeError::Truncated : DecodeError::BadChecksumField,
                          "checksum '" + std::string(csText) + "'");
    const auto stated = parseHex(csText);
    if (!stated)
        return D::failure(DecodeError::BadChecksumField, "checksum '" + std::string(csText) + "'");
    const auto body = line.substr(1, star - 1);
    const unsigned computed = xor8(body);
    if (computed != *stated)
        return D::failure(DecodeError::ChecksumMismatch,
                          "stated " + hex(*stated, 2) + ", computed " + hex(computed, 2));
    std::string_view f[8];
    const std::size_t n = splitCommas(body.substr(4), f);
    // 4 fields: one axis (PROTOCOLS.md form 1); 6: three axes (form 2); 5: two axes, as in the PROTOCOLS.md
    // vectors `$GYR,123456,0.00362,-0.00012,25.31,0*55`. The first rate is always the sensitive axis.
    if (n < 4 || n > 6)
        return D::failure(DecodeError::FieldCount, std::to_string(n) + " fields, expected 4 to 6");
    GyrFrame out;
    const auto t = parseUInt(f[0]);
    if (!t)
        return D::failure(DecodeError::BadNumber, "t_us '" + std::string(f[0]) + "'");
    if (*t > 0xFFFFFFFFull)
        return D::failure(DecodeError::OutOfRange, "t_us above 2^32");
    out.t_us = static_cast<std::uint32_t>(*t);
    out.axes = static_cast<int>(n) - 3;
    for (int i = 0; i < out.axes; ++i) {
        const auto r = parseDouble(f[1 + i]);
        if (!r)
            return D::failure(DecodeError::BadNumber, "rate '" + std::string(f[1 + i]) + "'");
        if (!std::isfinite(*r))
            return D::failure(DecodeError::NotFinite, "rate");
        if (std::fabs(*r) > maxRateDps)
            return D::failure(DecodeError::OutOfRange, "rate beyond 1e5 deg/s");
        out.rate_dps[i] = *r;
    }
    const auto temp = parseDouble(f[n - 2]);
    if (!temp)
        return D::failure(DecodeError::BadNumber, "temperature '" + std::string(f[n - 2]) + "'");
    if (!std::isfinite(*temp))
        return D::failure(DecodeError::NotFinite, "temperature");
    if (*temp < -273.15 || *temp > 1000.0)
        return D::failure(DecodeError::OutOfRange, "temperature");
    out.temp_c = *temp;
    const auto st = parseStatus(f[n - 1]);
    if (!st)
        return D::failure(DecodeError::BadNumber, "status '" + std::string(f[n - 1]) + "'");
    out.status = *st;
    return D::success(out);
}

std::string encodeGyr(const GyrFrame& frame, int decimals) {
    std::string body = "GYR," + std::to_string(frame.t_us);
    const int axes = frame.axes < 1 ? 1 : frame.axes > 3 ? 3 : frame.axes;
    for (int i = 0; i < axes; ++i)
        body += ',' + formatFixed(frame.rate_dps[i], decimals);
    body += ',' + formatFixed(frame.temp_c, 2) + ',' + std::to_string(frame.status);
    return "$" + body + "*" + hex(xor8(body), 2) + "\r\n";
}

Decoded<CsvGyroRow> decodeCsvGyro(std::string_view line) {
    using D = Decoded<CsvGyroRow>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    if (line.front() == '#')
        return D::failure(DecodeError::Ignored, "comment");
    std::string_view f[4];
    const std::size_t n = splitCommas(line, f);
    const auto first = parseDouble(trim(f[0]));
    if (!first) {
        const char c = trim(f[0]).empty() ? '\0' : trim(f[0]).front();
        const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == '"';
        if (letter && trim(f[0]) != "nan" && trim(f[0]) != "inf")
            return D::failure(DecodeError::Ignored, "header");
        return D::failure(DecodeError::BadNumber, "t_s '" + std::string(f[0]) + "'");
    }
    if (n != 2 && n != 3)
        return D::failure(DecodeError::FieldCount, std::to_string(n) + " fields, expected 2 or 3");
    CsvGyroRow out;
    double v[3] = {*first, 0.0, std::numeric_limits<double>::quiet_NaN()};
    for (std::size_t i = 1; i < n; ++i) {
        const auto x = parseDouble(trim(f[i]));
        if (!x)
            return D::failure(DecodeError::BadNumber, "field " + std::to_string(i + 1));
        v[i] = *x;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
            return D::failure(DecodeError::NotFinite, "field " + std::to_string(i + 1));
    out.t_s = v[0];
    out.rate_dps = v[1];
    out.temp_c = v[2];
    return D::success(out);
}

Decoded<MurataFrame> decodeMurata(std::string_view line) {
    using D = Decoded<MurataFrame>;
    line = trim(line);
    if (line.empty())
        return D::failure(DecodeError::Empty);
    if (line.substr(0, 2) != "G:")
        return D::failure(DecodeError::BadStart, "expected G:");
    MurataFrame out;
    bool seen[6] = {false, false, false, false, false, false};
    static const char* const keys[6] = {"G", "GS", "AX", "AY", "AZ", "AS"};
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ')
            ++i;
        if (i >= line.size())
            break;
        const auto colon = line.find(':', i);
        if (colon == std::string_view::npos)
            return D::failure(DecodeError::Truncated, "key without ':'");
        const auto key = line.substr(i, colon - i);
        std::size_t j = colon + 1;
        while (j < line.size() && line[j] == ' ')
            ++j;
        std::size_t k = j;
        while (k < line.size() && line[k] != ' ')
            ++k;
        const auto val = line.substr(j, k - j);
        if (val.empty())
            return D::failure(DecodeError::Truncated, "no value for " + std::string(key));
        int idx = -1;
        for (int q = 0; q < 6; ++q)
            if (key == keys[q])
                idx = q;
        if (idx < 0)
            return D::failure(DecodeError::UnknownMessage, "key " + std::string(key.substr(0, 8)));
        if (seen[idx])
            return D::failure(DecodeError::FieldCount, "repeated " + std::string(key));
        seen[idx] = true;
        if (idx == 1 || idx == 5) {
            const auto h = parseHex(val);
            if (!h)
                return D::failure(DecodeError::BadNumber, std::string(key));
            (idx == 1 ? out.gyroStatus : out.accelStatus) = *h;
        } else {
            const auto v = parseInt(val);
            if (!v)
                return D::failure(DecodeError::BadNumber, std::string(key) + " '" + std::string(val) + "'");
            if (*v < -(1 << 23) || *v > (1 << 23))
                return D::failure(DecodeError::OutOfRange, std::string(key));
            if (idx == 0)
                out.rate_lsb = static_cast<std::int32_t>(*v);
            else
                out.accel_lsb[idx - 2] = static_cast<std::int32_t>(*v);
        }
        i = k;
    }
    if (!seen[1])
        return D::failure(DecodeError::FieldCount, "no GS");
    const int accel = seen[2] + seen[3] + seen[4] + seen[5];
    if (accel != 0 && accel != 4)
        return D::failure(DecodeError::FieldCount, "partial accelerometer fields");
    out.hasAccel = accel == 4;
    return D::success(out);
}

} // namespace northseek::codecs
