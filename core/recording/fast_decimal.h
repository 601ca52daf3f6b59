#pragma once
// Private to the gyro log reader: a decimal number of a row, read exactly and fast. Most fields a recorder
// writes are short decimals ("-0.44", "0.009000000000000001"); those take Clinger's fast path, and the rest
// (exponents, longer mantissas) std::from_chars, so every value is the correctly rounded double, the one
// std::from_chars gives for the same text.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__) && defined(__GNUC__)
#include <emmintrin.h>
#endif
#include <initializer_list>
#include <system_error>

namespace northseek::recording::detail {

// Powers of ten exact in a double (up to 1e22) and in 64 bits (up to 1e19), shared by the readers below.
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr std::uint64_t kTens[] = {1ULL,
                                          10ULL,
                                          100ULL,
                                          1000ULL,
                                          10000ULL,
                                          100000ULL,
                                          1000000ULL,
                                          10000000ULL,
                                          100000000ULL,
                                          1000000000ULL,
                                          10000000000ULL,
                                          100000000000ULL,
                                          1000000000000ULL,
                                          10000000000000ULL,
                                          100000000000000ULL,
                                          1000000000000000ULL,
                                          10000000000000000ULL,
                                          100000000000000000ULL,
                                          1000000000000000000ULL,
                                          10000000000000000000ULL};

// mant / 10^k, correctly rounded, for a mantissa beyond Clinger's 2^53 (17 to 19 digits, as
// "25199.992000000002" of a recorder's t_s) and k <= 22; false when it cannot tell (the caller asks
// std::from_chars). The quotient in double arithmetic (two roundings) is within about one ulp of the exact
// value; of it and its two neighbours, the correctly rounded value is the c = M 2^E whose rounding interval,
// ((2M - 1) 2^(E-1), (2M + 1) 2^(E-1)), holds mant / 10^k: tested exactly in 128-bit integers as (2M - 1)
// 10^k < mant 2^(1-E) < (2M + 1) 10^k (all below 2^54 10^22 < 2^128). A tie, a power of two (whose lower
// interval is narrower) or an out-of-range shift is left to std::from_chars.
inline bool roundedQuotient(std::uint64_t mant, int k, double& out) {
#if defined(__SIZEOF_INT128__)
    __extension__ typedef unsigned __int128 Wide;
    const Wide scale = k <= 19 ? Wide(kTens[k]) : Wide(kTens[19]) * kTens[k - 19]; // 10^k exactly
    const double guess = static_cast<double>(mant) / kPow10[k];
    std::uint64_t guessBits = 0;
    std::memcpy(&guessBits, &guess, sizeof guess);
    for (std::uint64_t b : {guessBits, guessBits - 1, guessBits + 1}) {
        const int biased = static_cast<int>((b >> 52) & 0x7FF);
        const std::uint64_t m = (b & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
        const int shift = 1 - (biased - 1075); // c = m 2^(biased - 1075)
        if (biased == 0 || biased == 0x7FF || m == (std::uint64_t(1) << 52) || shift < 0 ||
            shift >= 64 + __builtin_clzll(mant))
            return false;
        const Wide v = static_cast<Wide>(mant) << shift;
        const Wide lo = static_cast<Wide>(2 * m - 1) * scale, hi = static_cast<Wide>(2 * m + 1) * scale;
        if (v == lo || v == hi)
            return false;
        if (lo < v && v < hi) {
            std::memcpy(&out, &b, sizeof out);
            return true;
        }
    }
    return false;
#else
    (void)mant;
    (void)k;
    (void)out;
    return false;
#endif
}

#if defined(__SSE2__) && defined(__GNUC__)
// The value of 8 ASCII digits, the first the most significant (the SWAR conversion of D. Lemire, "Faster
// parsing of floating-point numbers", Software: Practice and Experience 51(8), 2021): pairs, then quads, then
// all eight, with three multiplications.
inline std::uint64_t eightDigits(std::uint64_t v) {
    v = (v & 0x0F0F0F0F0F0F0F0FULL) * 2561 >> 8;
    v = (v & 0x00FF00FF00FF00FFULL) * 6553601 >> 16;
    return (v & 0x0000FFFF0000FFFFULL) * 42949672960001ULL >> 32;
}

// The value of the n <= 16 digits at s; the 8 bytes at s and at s + n - 8 must be readable.
inline std::uint64_t digitsValue(const char* s, unsigned n) {
    if (n == 0)
        return 0;
    std::uint64_t a = 0;
    std::memcpy(&a, s, 8);
    if (n <= 8) // the digits moved to the top bytes; the zero bytes below them read as leading zeros
        return eightDigits(a << (8 * (8 - n)));
    std::uint64_t b = 0;
    std::memcpy(&b, s + n - 8, 8);
    return eightDigits(a << (8 * (16 - n))) * 100000000ULL + eightDigits(b);
}

// fastDecimal's numbers of at most 15 digits and 15 characters ([-]digits[.digits], the usual rate and
// t_s), with no loop over the characters: one 16-byte compare finds the digits and the dot, and the mantissa
// is built from whole words. A loop whose end depends on each number's length mispredicts on almost every
// row; this does not. The same mantissa and power of ten as fastDecimal, so the same double. nullptr for
// anything else (fastDecimal then reads it). The 24 bytes at p must be readable.
inline const char* shortDecimal(const char* p, double& out) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i d = _mm_sub_epi8(v, _mm_set1_epi8('0'));
    const __m128i isDigit = _mm_cmpeq_epi8(_mm_min_epu8(d, _mm_set1_epi8(9)), d); // '0'..'9' as unsigned
    const unsigned digits = static_cast<unsigned>(_mm_movemask_epi8(isDigit));
    const unsigned dots = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8('.'))));
    const unsigned neg = p[0] == '-';
    const unsigned len = static_cast<unsigned>(__builtin_ctz(~((digits | dots) >> neg))); // < 17
    const unsigned dotIn = (dots >> neg) & ((1u << len) - 1);
    const unsigned count = len - (dotIn != 0);
    if (count == 0 || neg + len >= 16 || (dotIn & (dotIn - 1)) != 0 || (p[neg + len] | 0x20) == 'e')
        return nullptr;
    const char* s = p + neg;
    const unsigned whole = dotIn ? static_cast<unsigned>(__builtin_ctz(dotIn)) : len;
    const unsigned frac = dotIn ? len - whole - 1 : 0;
    const std::uint64_t mant = digitsValue(s, whole) * kTens[frac] + digitsValue(s + whole + 1, frac);
    const double x = static_cast<double>(mant) / kPow10[frac]; // mant < 10^15 < 2^53: Clinger's exact case
    out = neg ? -x : x;
    return s + len;
}
#endif

// Clinger's fast path (W. D. Clinger, "How to read floating point numbers accurately", PLDI 1990):
// [+-]digits[.digits] is mantissa / 10^k; when the mantissa is at most 2^53 and k at most 22 both are exact
// doubles, so one IEEE division rounds the exact quotient once: the correctly rounded value. Returns the end
// of the number, or nullptr when the fast path does not apply (more significant digits, an exponent, no
// digits, nan, inf): the caller then asks std::from_chars.
inline const char* fastDecimal(const char* p, const char* e, double& out) {
    constexpr std::uint64_t exactMantissa = std::uint64_t(1) << 53;
#if defined(__SSE2__) && defined(__GNUC__)
    if (e - p >= 24)
        if (const char* q = shortDecimal(p, out))
            return q;
#endif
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
    if (digits > 19 || frac > 22 || (p < e && (*p == 'e' || *p == 'E')))
        return nullptr;
    double v = 0.0;
    if (mant <= exactMantissa)
        v = static_cast<double>(mant) / kPow10[frac];
    else if (!roundedQuotient(mant, frac, v))
        return nullptr;
    out = neg ? -v : v;
    return p;
}

// A plain number at p, followed by whatever ends the field: fastDecimal, else std::from_chars (as RowParser's
// slow path reads the same bytes). nullptr when neither gives a finite value, or when the text starts with
// what RowParser treats specially (a '+' before a long number): the row is then RowParser's to judge.
inline const char* plainNumber(const char* p, const char* e, double& d) {
    if (p == e)
        return nullptr;
    if (const char* q = fastDecimal(p, e, d))
        return q;
    if (*p == '+')
        return nullptr;
    const auto res = std::from_chars(p, e, d);
    if (res.ec != std::errc() || !std::isfinite(d))
        return nullptr;
    return res.ptr;
}

} // namespace northseek::recording::detail
