#include "core/io/codecs/checksums.h"

namespace northseek::codecs {

std::uint8_t zaberLrc(std::string_view body) {
    unsigned sum = 0;
    for (unsigned char c : body)
        sum += c;
    return static_cast<std::uint8_t>((~sum + 1u) & 0xFFu);
}

std::uint8_t xor8(std::string_view body) {
    std::uint8_t x = 0;
    for (unsigned char c : body)
        x ^= c;
    return x;
}

std::uint16_t crc16Ccitt(std::string_view body) {
    std::uint16_t crc = 0;
    for (unsigned char c : body) {
        crc ^= static_cast<std::uint16_t>(c << 8);
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 0x8000u) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021u)
                                  : static_cast<std::uint16_t>(crc << 1);
    }
    return crc;
}

std::uint32_t crc32Mpeg2(std::string_view bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : bytes) {
        crc ^= static_cast<std::uint32_t>(c) << 24;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : (crc << 1);
    }
    return crc;
}

std::string hex(std::uint32_t value, int digits) {
    static const char* const alphabet = "0123456789ABCDEF";
    std::string out(static_cast<std::size_t>(digits), '0');
    for (int i = digits - 1; i >= 0; --i) {
        out[static_cast<std::size_t>(i)] = alphabet[value & 0xFu];
        value >>= 4;
    }
    return out;
}

std::optional<std::uint32_t> parseHex(std::string_view text) {
    if (text.empty() || text.size() > 8)
        return std::nullopt;
    std::uint32_t v = 0;
    for (char c : text) {
        int d;
        if (c >= '0' && c <= '9')
            d = c - '0';
        else if (c >= 'A' && c <= 'F')
            d = c - 'A' + 10;
        else if (c >= 'a' && c <= 'f')
            d = c - 'a' + 10;
        else
            return std::nullopt;
        v = (v << 4) | static_cast<std::uint32_t>(d);
    }
    return v;
}

} // namespace northseek::codecs
