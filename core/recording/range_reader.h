#pragma once
// Private to the gyro log reader: one byte range of the open file, read through a small reused buffer. Why
// not the whole file in one buffer: on these VMs the kernel's first touch of a fresh 4 kB page costs ~11 us,
// more than parsing the 4 kB in it, so a 72 MB copy of a 7-hour log cost more than its parse. A 512 kB buffer
// is touched once and stays in cache. Positional reads (pread) let several threads share one descriptor.
#include "core/math/huge_page_allocator.h"
#include "core/recording/gyro_log.h"

#include <QFile>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace northseek::recording::detail {

class RangeReader {
public:
    static constexpr std::size_t bufferBytes = std::size_t(1) << 19;

    RangeReader(QFile& file, std::uint64_t from, std::uint64_t to, LargeVector<char>& buffer)
        : file_(file), from_(from), to_(to), buf_(buffer) {
        if (buf_.size() < bufferBytes)
            buf_.resize(bufferBytes);
    }

    // g(const char* data, std::size_t n) -> bool (false: stop) on consecutive pieces of the range. False on
    // a read error.
    template <class G> bool blocks(G&& g) {
        for (std::uint64_t off = from_; off < to_;) {
            const long long got = readAt(buf_.data(), std::min<std::uint64_t>(buf_.size(), to_ - off), off);
            if (got <= 0)
                return false;
            if (!g(static_cast<const char*>(buf_.data()), static_cast<std::size_t>(got)))
                return true;
            off += static_cast<std::uint64_t>(got);
        }
        return true;
    }

    // f(std::string_view line, std::uint64_t lineStart) -> bool (false: stop) for each line of the range,
    // without its '\n' (a '\r' stays); the range's last line may lack the '\n'. False on a read error.
    template <class F> bool lines(F&& f) {
        return wholeLines([&](const char* b, std::size_t n, std::uint64_t at) {
            const char* p = b;
            const char* const e = b + n;
            while (const char* nl =
                       static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p)))) {
                if (!f(std::string_view(p, static_cast<std::size_t>(nl - p)),
                       at + static_cast<std::uint64_t>(p - b)))
                    return false;
                p = nl + 1;
            }
            if (p < e) // only the range's last piece can end without its '\n'
                f(std::string_view(p, static_cast<std::size_t>(e - p)),
                  at + static_cast<std::uint64_t>(p - b));
            return true;
        });
    }

    // g(const char* data, std::size_t n, std::uint64_t offset) -> bool (false: stop) on consecutive pieces of
    // the range that hold whole lines only: each piece ends just past a '\n', but the range's last one, which
    // may lack it. For a caller that walks the bytes itself (a line at a time would pay a memchr call per
    // row). False on a read error.
    template <class G> bool wholeLines(G&& g) {
        std::size_t len = 0;        // bytes held in buf_
        std::uint64_t base = from_; // file offset of buf_[0]
        while (true) {
            const std::uint64_t next = base + len;
            if (next < to_) {
                if (len == buf_.size()) // one line longer than the buffer: hold all of it
                    buf_.resize(buf_.size() * 2);
                const long long got =
                    readAt(buf_.data() + len, std::min<std::uint64_t>(buf_.size() - len, to_ - next), next);
                if (got <= 0)
                    return false;
                len += static_cast<std::size_t>(got);
            }
            const char* const b = buf_.data();
            if (base + len >= to_) { // the rest of the range, with or without its final '\n'
                if (len > 0)
                    g(b, len, base);
                return true;
            }
            std::size_t whole = len;
            while (whole > 0 && b[whole - 1] != '\n')
                --whole;
            if (whole > 0) {
                if (!g(b, whole, base))
                    return true;
                std::memmove(buf_.data(), b + whole, len - whole);
                len -= whole;
                base += whole;
            }
        }
    }

private:
    long long readAt(char* into, std::size_t n, std::uint64_t offset);

    QFile& file_;
    std::uint64_t from_, to_;
    LargeVector<char>& buf_;
    std::unique_ptr<QFile> own_;
};

// Byte offset just past the first '\n' at or after `from` (or `end`); nullopt on a read error.
std::optional<std::uint64_t> nextLineStart(QFile& file, std::uint64_t from, std::uint64_t end,
                                           LargeVector<char>& buffer);

// Byte offset just past the last '\n' of [0, size) (0 when there is none), reading back from the end;
// nullopt on a read error.
std::optional<std::uint64_t> endOfLastLine(QFile& file, std::uint64_t size, LargeVector<char>& buffer);

// What any failed read of `file` (opened from `path`) is reported as. The positional reads bypass QFile, so
// a failure there leaves no QFile error to show: then the file shrank or failed under the reader.
LogError cannotRead(const QFile& file, const std::string& path);

} // namespace northseek::recording::detail
