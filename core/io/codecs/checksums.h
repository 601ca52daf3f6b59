#pragma once
// Checksums of the serial protocols NorthSeek speaks (PROTOCOLS.md). Pure functions over bytes.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace northseek::codecs {

// Zaber ASCII LRC: sum of the bytes (after the leading '/', '@', '#' or '!'), & 0xFF, two's complement.
std::uint8_t zaberLrc(std::string_view body);

// NMEA-style XOR of the bytes (those between '$' and '*'): `$GYR` lines and VectorNav's 8-bit form.
std::uint8_t xor8(std::string_view body);

// CRC16-CCITT, poly 0x1021, init 0 (the "XMODEM" variant): VectorNav's 16-bit form.
std::uint16_t crc16Ccitt(std::string_view body);

// CRC-32/MPEG-2: poly 0x04C11DB7, init 0xFFFFFFFF, not reflected, no final XOR (KVH 1750 frames).
std::uint32_t crc32Mpeg2(std::string_view bytes);

// Upper-case hex, fixed width: hex(0x5D, 2) == "5D".
std::string hex(std::uint32_t value, int digits);

// Parses exactly `digits` hex digits (either case); nullopt on anything else.
std::optional<std::uint32_t> parseHex(std::string_view text);

} // namespace northseek::codecs
