#include "core/recording/sample_row_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace northseek::recording {

namespace {

constexpr double kMicro = 1e6;

// "00".."99": two digits a division (the writer formats ~75 M numbers for a 7-hour 1 kHz run).
constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The decimal digits of k, least significant first, into `rev`; returns their count.
int reversedDigits(std::uint64_t k, char* rev) {
    int n = 0;
    while (k >= 100) {
        const auto pair = static_cast<unsigned>(k % 100) * 2;
        k /= 100;
        rev[n++] = kDigitPairs[pair + 1];
        rev[n++] = kDigitPairs[pair];
    }
    if (k >= 10) {
        const auto pair = static_cast<unsigned>(k) * 2;
        rev[n++] = kDigitPairs[pair + 1];
        rev[n++] = kDigitPairs[pair];
    } else {
        rev[n++] = static_cast<char>('0' + k);
    }
    return n;
}

// v written as to_chars would, when v is the double nearest to a short decimal k / 10^6 (at most 14
// significant digits) and to_chars would choose fixed notation for it; nullptr otherwise (the caller falls
// back to to_chars). Why it is the same string: k / 10^6 in double arithmetic is the correctly rounded
// quotient, the very double strtod gives for the decimal, so the decimal reads back to v. No other decimal of
// as few significant digits does: those on the 10^-6 grid are >= 10^-6 away and those with a lower leading
// digit >= 10^(e - 14) away (e: v's leading decimal exponent), while every decimal that reads back to v lies
// within half an ulp, < 1.2 * 10^(e - 15) (and < 1.2e-7 below 1e9). So this is the shortest form, the one
// to_chars picks; between fixed and scientific it picks the shorter, fixed on a tie, as below.
char* formatShortDecimal(char* p, double v) {
    const double a = std::fabs(v);
    if (!(a < 1e9)) // also NaN: k stays below 1e15 < 2^53, exact in a double
        return nullptr;
    if (a == 0.0) {
        if (std::signbit(v))
            *p++ = '-';
        *p++ = '0';
        return p;
    }
    // A candidate, a cheap screen (when k / 10^6 == v, v * 10^6 is within a few ulps of k), then the exact
    // test, one division: most gyro times and every rate on an LSB grid pass, the rest leave here.
    const double scaled = a * kMicro;
    const auto k = static_cast<std::int64_t>(scaled + 0.5);
    const auto kd = static_cast<double>(k);
    if (std::fabs(scaled - kd) > scaled * 1e-15 || kd / kMicro != a)
        return nullptr;
    auto digits = static_cast<std::uint64_t>(k);
    int decimals = 6;
    // The same number with fewer decimals: the trailing zeros off, three, two and one at a time.
    while (decimals >= 3 && digits % 1000 == 0) {
        digits /= 1000;
        decimals -= 3;
    }
    if (decimals >= 2 && digits % 100 == 0) {
        digits /= 100;
        decimals -= 2;
    }
    if (decimals >= 1 && digits % 10 == 0) {
        digits /= 10;
        decimals -= 1;
    }
    char rev[24];
    int count = reversedDigits(digits, rev);
    int trailingZeros = 0; // of an integer (25000): they are not significant
    while (trailingZeros < count - 1 && rev[trailingZeros] == '0')
        ++trailingZeros;
    const int significant = count - trailingZeros;
    if (significant > 14)
        return nullptr;
    const int exponent = count - 1 - decimals; // of the leading digit
    const int fixedLen = (exponent >= 0 ? exponent + 1 : 1) + (decimals > 0 ? 1 + decimals : 0);
    const int absExponent = exponent < 0 ? -exponent : exponent;
    const int scientificLen = significant + (significant > 1 ? 1 : 0) + 2 + (absExponent >= 100 ? 3 : 2);
    if (scientificLen < fixedLen) // 1e-05, 1e+08: to_chars writes these in scientific notation
        return nullptr;
    if (std::signbit(v))
        *p++ = '-';
    while (count < decimals + 1) // a leading "0." below 1
        rev[count++] = '0';
    for (int i = count - 1; i >= decimals; --i)
        *p++ = rev[i];
    if (decimals > 0) {
        *p++ = '.';
        for (int i = decimals - 1; i >= 0; --i)
            *p++ = rev[i];
    }
    return p;
}

} // namespace

char* formatShortest(char* p, double v) {
    if (!std::isfinite(v))
        return p; // empty field
    if (char* end = formatShortDecimal(p, v))
        return end;
    return std::to_chars(p, p + 32, v).ptr;
}

char* formatShortest(char* p, float v) {
    if (!std::isfinite(v))
        return p;
    return std::to_chars(p, p + 24, v).ptr;
}

char* formatSampleRow(char* p, const Sample& s, SampleAxes columns) {
    p = formatShortest(p, s.t_s);
    *p++ = ',';
    p = formatShortest(p, s.rate_dps);
    *p++ = ',';
    if (columns == SampleAxes::Imu)
        for (const float v : {s.rate_y_dps, s.rate_z_dps, s.acc_x_g, s.acc_y_g, s.acc_z_g}) {
            p = formatShortest(p, v);
            *p++ = ',';
        }
    p = formatShortest(p, s.table_deg);
    *p++ = ',';
    p = formatShortest(p, s.temp_c);
    *p++ = ',';
    const std::string_view phase = phaseName(s.phase);
    std::memcpy(p, phase.data(), phase.size());
    p += phase.size();
    *p++ = ',';
    if (s.position >= 0)
        p = std::to_chars(p, p + 12, s.position).ptr;
    return p;
}

} // namespace northseek::recording
