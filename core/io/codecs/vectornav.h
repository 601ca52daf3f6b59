#pragma once
// VectorNav ASCII (VN-100/200/300): command encoding with either checksum, sentence decoding and the two
// async outputs NorthSeek uses ($VNYMR, $VNIMU). Pure C++. Source: VectorNav user manuals; PROTOCOLS.md
// vectors.
#include "core/io/codecs/decode.h"

#include <string>
#include <string_view>
#include <vector>

namespace northseek::codecs {

enum class VnChecksum { Xor8, Crc16, Unchecked };

// encodeVn("VNWRG,06,14", Xor8) == "$VNWRG,06,14*59\r\n"; Unchecked writes "*XX".
std::string encodeVn(std::string_view body, VnChecksum kind = VnChecksum::Xor8);

struct VnSentence {
    std::string type;                // "VNYMR", "VNRRG", "VNERR" ...
    std::vector<std::string> fields; // after the type, split on ','
    VnChecksum checksum = VnChecksum::Xor8;
};

// Verifies the checksum (2 hex digits: XOR8, 4: CRC16, "XX": unchecked) and splits the fields.
Decoded<VnSentence> decodeVn(std::string_view line);

struct VnYmr {
    double ypr_deg[3] = {0, 0, 0};
    double mag_gauss[3] = {0, 0, 0};
    double accel_mps2[3] = {0, 0, 0};
    double gyro_rps[3] = {0, 0, 0};
};
struct VnImu {
    double mag_gauss[3] = {0, 0, 0};
    double accel_mps2[3] = {0, 0, 0};
    double gyro_rps[3] = {0, 0, 0};
    double temp_c = 0.0;
    double pressure_kpa = 0.0;
};
Decoded<VnYmr> parseVnYmr(const VnSentence& s); // 12 fields
Decoded<VnImu> parseVnImu(const VnSentence& s); // 11 fields

// Register 6 (async data output type) codes: 0 off, 14 YMR, 19 IMU.
inline constexpr int vnAsyncOff = 0;
inline constexpr int vnAsyncYmr = 14;
inline constexpr int vnAsyncImu = 19;

// "$VNERR,03" -> "invalid checksum (VectorNav error 03)".
std::string vnErrorText(int code);

} // namespace northseek::codecs
