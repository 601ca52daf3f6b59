#pragma once
// Gyro bridge lines: `$GYR` (1- or 3-axis, NMEA-style XOR checksum), plain CSV (`t_s,rate_dps[,temp_c]`) and
// Murata's raw `G:... GS:...` lines. Pure C++. Formats: PROTOCOLS.md.
#include "core/io/codecs/decode.h"

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace northseek::codecs {

struct GyrFrame {
    std::uint32_t t_us = 0; // device microseconds, wraps at 2^32
    int axes = 1;           // 1, 2 or 3 rates on the line
    double rate_dps[3] = {0.0, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN()};
    double temp_c = 0.0;
    std::uint32_t status = 0;
};

// "$GYR,123456,0.00362,-0.00012,25.31,0*55" (checksum required). Lines starting with '#' are Ignored.
Decoded<GyrFrame> decodeGyr(std::string_view line);
// The line a bridge would send, checksum and CRLF included; `decimals` digits for rates.
std::string encodeGyr(const GyrFrame& frame, int decimals = 6);

struct CsvGyroRow {
    double t_s = 0.0;
    double rate_dps = 0.0;
    double temp_c = std::numeric_limits<double>::quiet_NaN();
};
// "12.001,0.00362,25.3": 2 or 3 numeric fields. '#' lines and a header row (first field not a number) are
// Ignored; anything else malformed is an error.
Decoded<CsvGyroRow> decodeCsvGyro(std::string_view line);

struct MurataFrame {
    std::int32_t rate_lsb = 0;
    std::uint32_t gyroStatus = 0;
    bool hasAccel = false;
    std::int32_t accel_lsb[3] = {0, 0, 0};
    std::uint32_t accelStatus = 0;
};
// "G:  -123 GS:0 AX:   12 AY:   -3 AZ: 1000 AS:0" (TN92 printf "G:%6d GS:%X AX:%5d AY:%5d AZ:%5d AS:%X");
// the A* part is optional.
Decoded<MurataFrame> decodeMurata(std::string_view line);

// 32-bit microsecond counter -> seconds that keep increasing across wraps. Feed timestamps in arrival order.
class MicrosUnwrapper {
public:
    double seconds(std::uint32_t t_us) {
        if (started_ && t_us < last_ && last_ - t_us > 0x80000000u)
            wraps_ += 1;
        last_ = t_us;
        started_ = true;
        return (static_cast<double>(wraps_) * 4294967296.0 + static_cast<double>(t_us)) * 1e-6;
    }
    void reset() { *this = MicrosUnwrapper(); }

private:
    bool started_ = false;
    std::uint32_t last_ = 0;
    std::uint64_t wraps_ = 0;
};

} // namespace northseek::codecs
