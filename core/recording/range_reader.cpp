// Positional reads of the gyro log, and the two line boundaries the reader looks for before it parses: where
// a chunk may start, and where a session's last complete row ends.
#include "core/recording/range_reader.h"
#include "core/recording/log_text.h"

#include <cerrno>

#if defined(__unix__)
#include <unistd.h>
#endif

namespace northseek::recording::detail {

long long RangeReader::readAt(char* into, std::size_t n, std::uint64_t offset) {
#if defined(__unix__)
    const int fd = file_.handle();
    if (fd >= 0) {
        ssize_t got;
        do
            got = ::pread(fd, into, n, static_cast<off_t>(offset));
        while (got < 0 && errno == EINTR);
        return got;
    }
#endif
    // No shareable descriptor: one QFile per reader (each thread has its own reader).
    if (!own_) {
        own_ = std::make_unique<QFile>(file_.fileName());
        if (!own_->open(QIODevice::ReadOnly))
            return -1;
    }
    if (!own_->seek(static_cast<qint64>(offset)))
        return -1;
    return own_->read(into, static_cast<qint64>(n));
}

std::optional<std::uint64_t> nextLineStart(QFile& file, std::uint64_t from, std::uint64_t end,
                                           LargeVector<char>& buffer) {
    std::uint64_t at = end, off = from;
    const bool ok = RangeReader(file, from, end, buffer).blocks([&](const char* b, std::size_t n) {
        if (const void* nl = std::memchr(b, '\n', n)) {
            at = off + static_cast<std::uint64_t>(static_cast<const char*>(nl) - b) + 1;
            return false;
        }
        off += n;
        return true;
    });
    if (!ok)
        return std::nullopt;
    return at;
}

std::optional<std::uint64_t> endOfLastLine(QFile& file, std::uint64_t size, LargeVector<char>& buffer) {
    constexpr std::uint64_t step = 1 << 16;
    for (std::uint64_t hi = size; hi > 0;) {
        const std::uint64_t lo = hi > step ? hi - step : 0;
        std::optional<std::uint64_t> found;
        std::uint64_t off = lo;
        const bool ok = RangeReader(file, lo, hi, buffer).blocks([&](const char* b, std::size_t n) {
            for (std::size_t i = n; i-- > 0;)
                if (b[i] == '\n') {
                    found = off + i + 1;
                    break;
                }
            off += n;
            return true;
        });
        if (!ok)
            return std::nullopt;
        if (found)
            return found;
        hi = lo;
    }
    return std::uint64_t(0);
}

LogError cannotRead(const QFile& file, const std::string& path) {
    return makeError(path, 0,
                     "cannot read: " + (file.error() != QFileDevice::NoError
                                            ? file.errorString().toStdString()
                                            : std::string("the file shrank or "
                                                          "failed while read")));
}

} // namespace northseek::recording::detail
