#pragma once
// Private to the gyro log reader: a decimal number of a row, read exactly and fast. Most fields a recorder
// writes are short decimals ("-0.44", "0.009000000000000001"); those take Clinger's fast path, and the rest
// (exponents, longer mantissas) std::from_chars, so every value is the correctly rounded double, the one
// std::from_chars gives for the same text.
#include <cstdint>

namespace northseek::recording::detail {

// Clinger's fast path (W. D. Clinger, "How to read floating point numbers accurately", PLDI 1990):
// [+-]digits[.digits] is mantissa / 10^k; when the mantissa is at most 2^53 and k at most 22 both are exact
// doubles, so one IEEE division rounds the exact quotient once: the correctly rounded value. Returns the end
// of the number, or nullptr when the fast path does not apply (more significant digits, an exponent, no
// digits, nan, inf): the caller then asks std::from_chars.
inline const char* fastDecimal(const char* p, const char* e, double& out) {
    static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    constexpr std::uint64_t exactMantissa = std::uint64_t(1) << 53;
    bool neg = false;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        ++p;
    }
    // Significant digits are counted from the first non-zero one; at most 19 of them keep the accumulation
    // below 10^19 < 2^64, so the bound on the mantissa below is tested on its true value (beyond that the
    // unsigned sum wraps, harmlessly: the digit count refuses it).
    std::uint64_t mant = 0;
    int digits = 0, frac = 0;
    const char* start = p;
    while (p < e && static_cast<unsigned char>(*p - '0') < 10) {
        mant = mant * 10 + static_cast<unsigned>(*p - '0');
        digits += (digits > 0 || *p != '0');
        ++p;
    }
    const bool intDigits = p > start;
    if (p < e && *p == '.') {
        ++p;
        const char* fs = p;
        while (p < e && static_cast<unsigned char>(*p - '0') < 10) {
            mant = mant * 10 + static_cast<unsigned>(*p - '0');
            digits += (digits > 0 || *p != '0');
            ++p;
        }
        frac = static_cast<int>(p - fs);
        if (!intDigits && frac == 0)
            return nullptr;
    } else if (!intDigits) {
        return nullptr;
    }
    if (digits > 19 || mant > exactMantissa || frac > 22 || (p < e && (*p == 'e' || *p == 'E')))
        return nullptr;
    const double v = static_cast<double>(mant) / pow10[frac];
    out = neg ? -v : v;
    return p;
}

} // namespace northseek::recording::detail
