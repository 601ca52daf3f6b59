#pragma once
// samples.csv rows written straight into a char buffer, the writer's hot loop (issue 20: 25 M rows of a
// 7-hour 1 kHz run). The bytes are exactly those of appendSampleRow (session_writer.h): every number in the
// shortest form that reads back to the same value, as std::to_chars writes it. formatShortest takes a faster
// road for the numbers a recording is made of (times on a k / rate grid, rates on a k * LSB grid: short
// decimals) and std::to_chars for the rest; tst_sample_row checks both against std::to_chars.
#include "core/recording/session_writer.h"
#include "core/stream/sample.h"

#include <cstddef>

namespace northseek::recording {

// The longest row formatSampleRow writes (the IMU's eleven columns, each at its longest), plus margin.
inline constexpr std::size_t kMaxSampleRowChars = 320;

// The shortest round-trip form of v (std::to_chars(first, last, v) without a format), nothing for NaN or
// infinity (an empty CSV field). `p` needs room for 32 chars (24 for a float). Returns the end.
char* formatShortest(char* p, double v);
char* formatShortest(char* p, float v);

// One samples.csv row without the newline into `p` (room for kMaxSampleRowChars); returns the end.
char* formatSampleRow(char* p, const Sample& s, SampleAxes columns);

} // namespace northseek::recording
