#pragma once
// What every decoder returns: a value or a typed error (never an exception, never a crash), plus the counters
// a stream keeps. Pure C++.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace northseek::codecs {

enum class DecodeError : std::uint8_t {
    None = 0,
    Ignored,          // comment, header, echo: not data and not an error
    Empty,            // nothing but whitespace
    BadStart,         // wrong leading character / sentence type for this decoder
    MissingChecksum,  // the protocol requires one and there is none
    BadChecksumField, // checksum present but not hex / wrong width
    ChecksumMismatch, // stated != computed
    Truncated,        // ended before the frame was complete
    FieldCount,       // wrong number of fields
    BadNumber,        // a field is not a number
    NotFinite,        // NaN or infinity
    OutOfRange,       // a number outside what the protocol allows
    UnknownMessage,   // well-formed but not something we understand
    Overlong,         // line longer than the framer accepts (dropped)
    Count_
};

inline constexpr std::size_t decodeErrorCount = static_cast<std::size_t>(DecodeError::Count_);

// "checksum mismatch", "wrong field count", ... (stable English words for logs and tests).
const char* decodeErrorName(DecodeError e);

template <class T> struct Decoded {
    std::optional<T> value;
    DecodeError error = DecodeError::None;
    std::string detail; // "stated 5D, computed 55"

    bool ok() const { return value.has_value(); }
    static Decoded success(T v) {
        Decoded d;
        d.value = std::move(v);
        return d;
    }
    static Decoded failure(DecodeError e, std::string why = {}) {
        Decoded d;
        d.error = e;
        d.detail = std::move(why);
        return d;
    }
    template <class U> static Decoded from(const Decoded<U>& other) {
        return failure(other.error, other.detail);
    }
    // "checksum mismatch (stated 5D, computed 55)"
    std::string message() const {
        std::string m = decodeErrorName(error);
        if (!detail.empty())
            m += " (" + detail + ")";
        return m;
    }
};

// Good / bad / dropped counters of one stream, with a histogram of the reasons.
struct FrameCounters {
    std::uint64_t good = 0;
    std::uint64_t bad = 0;
    std::uint64_t ignored = 0;
    std::uint64_t droppedBytes = 0;
    std::array<std::uint64_t, decodeErrorCount> byError{};

    template <class T> void count(const Decoded<T>& d) { count(d.ok() ? DecodeError::None : d.error); }
    void count(DecodeError e) {
        if (e == DecodeError::None)
            ++good;
        else if (e == DecodeError::Ignored)
            ++ignored;
        else
            ++bad;
        byError[static_cast<std::size_t>(e)]++;
    }
    std::uint64_t errors(DecodeError e) const { return byError[static_cast<std::size_t>(e)]; }
};

// Locale-independent number parsing and formatting (std::from_chars / to_chars: a German locale must not turn
// "90.000" into 90). A leading '+' is accepted (VectorNav writes "+006.380"); surrounding spaces are not.
std::optional<double> parseDouble(std::string_view text);
std::optional<std::int64_t> parseInt(std::string_view text);
std::optional<std::uint64_t> parseUInt(std::string_view text);
// Fixed notation with `decimals` digits: formatFixed(90, 3) == "90.000". Non-finite values give "nan".
std::string formatFixed(double value, int decimals);

// Strips spaces, tabs, CR and LF at both ends.
std::string_view trim(std::string_view s);

} // namespace northseek::codecs
