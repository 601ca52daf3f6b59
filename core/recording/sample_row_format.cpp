#include "core/recording/sample_row_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace northseek::recording {

namespace {

constexpr int kMaxDecimals = 6;
constexpr double kPow10[kMaxDecimals + 1] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};

int digitCount(std::uint64_t k) {
    int n = 1;
    while (k >= 10) {
        k /= 10;
        ++n;
    }
    return n;
}

// k / 10^decimals in fixed notation: "12.345" for (12345, 3), "0.005" for (5, 3), "250" for (250, 0).
char* writeScaled(char* p, std::uint64_t k, int decimals) {
    char digits[24];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + k % 10);
        k /= 10;
    } while (k != 0);
    while (n < decimals + 1) // a leading "0." below 1
        digits[n++] = '0';
    for (int i = n - 1; i >= decimals; --i)
        *p++ = digits[i];
    if (decimals > 0) {
        *p++ = '.';
        for (int i = decimals - 1; i >= 0; --i)
            *p++ = digits[i];
    }
    return p;
}

// v written as to_chars would, when v is the double nearest to a short decimal k / 10^d (d <= 6, at most 14
// significant digits) and to_chars would choose fixed notation for it; nullptr otherwise (the caller falls
// back to to_chars). Why it is the same string: k / 10^d in double arithmetic is the correctly rounded
// quotient, the very double strtod gives for the decimal, so the decimal reads back to v. No other decimal of
// as few significant digits does: those on the 10^-d grid are >= 10^-d away and those with a lower leading
// digit >= 10^(e - 14) away (e: v's leading decimal exponent), while every decimal that reads back to v lies
// within half an ulp, < 1.2 * 10^(e - 15). So this is the shortest form, the one to_chars picks; between
// fixed and scientific it picks the shorter, fixed on a tie, as below.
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
    for (int d = 0; d <= kMaxDecimals; ++d) {
        // A candidate, then a cheap screen: when k / 10^d == a, a * 10^d is within a few ulps of k (the
        // exact test, a division, only runs for a grid that fits).
        const double scaled = a * kPow10[d];
        const auto k = static_cast<double>(static_cast<std::int64_t>(scaled + 0.5));
        if (std::fabs(scaled - k) > scaled * 1e-15 || k / kPow10[d] != a)
            continue;
        auto digits = static_cast<std::uint64_t>(k);
        int decimals = d;
        while (decimals > 0 && digits % 10 == 0) { // the same number with fewer decimals
            digits /= 10;
            --decimals;
        }
        const int count = digitCount(digits);
        int trailingZeros = 0; // of an integer (25000): they are not significant
        for (std::uint64_t m = digits; m % 10 == 0; m /= 10)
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
        return writeScaled(p, digits, decimals);
    }
    return nullptr;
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
