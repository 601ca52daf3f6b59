// Gyro log CSV reader (ARCHITECTURE.md "Gyro log CSV"). Fast path: the rows are split into one chunk per core
// at line boundaries, each read through a small reused buffer (positional reads) and parsed with a decimal
// fast path / std::from_chars straight into the output array; no iostreams, no per-row allocation, no copy of
// the whole file. Every problem is reported as "FILE:LINE: problem" on one line.
#include "core/recording/gyro_log.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__unix__)
#include <unistd.h>
#endif

namespace northseek::recording {

namespace {

LogError makeError(const std::string& file, long line, const std::string& problem) {
    LogError e;
    e.file = file;
    e.line = line;
    e.problem = problem;
    e.message = line > 0 ? file + ":" + std::to_string(line) + ": " + problem : file + ": " + problem;
    return e;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::string shown(std::string_view s) {
    std::string out(s.substr(0, 40));
    if (s.size() > 40)
        out += "...";
    return out;
}

enum class Col { Time, Rate, Table, Temp, Phase, Position, Ignored };

struct Layout {
    std::vector<Col> cols;
    std::vector<std::string> names;
    bool hasHeader = true;
};

// Decimal fast path (Clinger): [+-]digits[.digits] with at most 15 significant digits is mantissa / 10^k with
// both exactly representable, so one IEEE division gives the correctly rounded value, the same double that
// std::from_chars returns. Anything else (exponents, long mantissas, nan, inf) goes to std::from_chars.
// Returns the end of the number, or nullptr when the fast path does not apply.
inline const char* fastDecimal(const char* p, const char* e, double& out) {
    static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    bool neg = false;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        ++p;
    }
    std::uint64_t mant = 0;
    int digits = 0, frac = 0;
    const char* start = p;
    while (p < e && static_cast<unsigned char>(*p - '0') < 10) {
        mant = mant * 10 + static_cast<unsigned>(*p - '0');
        digits += (mant != 0);
        ++p;
    }
    const bool intDigits = p > start;
    if (p < e && *p == '.') {
        ++p;
        const char* fs = p;
        while (p < e && static_cast<unsigned char>(*p - '0') < 10) {
            mant = mant * 10 + static_cast<unsigned>(*p - '0');
            digits += (mant != 0);
            ++p;
        }
        frac = static_cast<int>(p - fs);
        if (!intDigits && frac == 0)
            return nullptr;
    } else if (!intDigits) {
        return nullptr;
    }
    if (digits > 15 || frac > 22 || (p < e && (*p == 'e' || *p == 'E')))
        return nullptr;
    const double v = static_cast<double>(mant) / pow10[frac];
    out = neg ? -v : v;
    return p;
}

// A row's fields, parsed in one pass. Returns an empty string on success, else the problem.
struct RowParser {
    const Layout& layout;

    static bool isEnd(const char* p, const char* e) { return p == e || *p == ',' || *p == '\r'; }

    std::string parse(std::string_view line, Sample& s) const {
        const char* p = line.data();
        const char* const e = line.data() + line.size();
        const std::size_t ncols = layout.cols.size();
        for (std::size_t field = 0;; ++field) {
            if (field >= ncols)
                return std::to_string(countFields(line)) + " fields, but the header has " +
                       std::to_string(ncols);
            const Col c = layout.cols[field];
            while (p < e && (*p == ' ' || *p == '\t'))
                ++p;
            if (c == Col::Time || c == Col::Rate || c == Col::Table || c == Col::Temp) {
                double d = 0.0;
                const char* q = isEnd(p, e) ? p : fastDecimal(p, e, d);
                if (q) {
                    while (q < e && (*q == ' ' || *q == '\t'))
                        ++q;
                }
                if (!q || !isEnd(q, e)) {
                    // Slow path: the whole field, checked by std::from_chars, with a precise message.
                    const char* fe = p;
                    while (fe < e && *fe != ',')
                        ++fe;
                    const std::string_view v = trim(std::string_view(p, static_cast<std::size_t>(fe - p)));
                    if (std::string problem = slowNumber(v, layout.names[field], d); !problem.empty())
                        return problem;
                    q = fe;
                } else if (q == p) { // empty field
                    if (c == Col::Time || c == Col::Rate)
                        return "empty " + layout.names[field] + " (a number is required)";
                    d = std::numeric_limits<double>::quiet_NaN();
                }
                switch (c) {
                case Col::Time:
                    s.t_s = d;
                    break;
                case Col::Rate:
                    s.rate_dps = d;
                    break;
                case Col::Table:
                    s.table_deg = d;
                    break;
                default:
                    s.temp_c = d;
                    break;
                }
                p = q;
            } else {
                const char* fe = p;
                while (fe < e && *fe != ',')
                    ++fe;
                const std::string_view v = trim(std::string_view(p, static_cast<std::size_t>(fe - p)));
                if (c == Col::Phase && !v.empty()) {
                    s.phase = parsePhase(v);
                    if (s.phase == Phase::Unknown)
                        return "phase '" + shown(v) + "' is not move, settle or dwell";
                } else if (c == Col::Position && !v.empty()) {
                    int pos = 0;
                    const auto res = std::from_chars(v.data(), v.data() + v.size(), pos);
                    if (res.ec != std::errc() || res.ptr != v.data() + v.size() || pos < -1)
                        return "position '" + shown(v) + "' is not a whole number >= -1";
                    s.position = pos;
                }
                p = fe;
            }
            if (p < e && *p == '\r')
                ++p;
            if (p >= e) {
                if (field + 1 != ncols)
                    return std::to_string(field + 1) + " fields, but the header has " + std::to_string(ncols);
                return {};
            }
            ++p; // the comma
        }
    }

    static std::string slowNumber(std::string_view v, const std::string& name, double& d) {
        if (v.empty())
            return "empty " + name;
        const char* b = v.data();
        const char* e = v.data() + v.size();
        if (*b == '+')
            ++b;
        const auto res = std::from_chars(b, e, d);
        if (res.ec == std::errc::result_out_of_range)
            return name + " '" + shown(v) + "' is out of range";
        if (res.ec != std::errc() || res.ptr != e)
            return name + " '" + shown(v) + "' is not a number";
        if (!std::isfinite(d))
            return name + " is " + shown(v) + " (not a finite number)";
        return {};
    }

    static std::size_t countFields(std::string_view line) {
        return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    }
};

// One byte range of the open file, read through a small reused buffer. Why not the whole file in one
// buffer: on these VMs the kernel's first touch of a fresh 4 kB page costs ~11 us, more than parsing the
// 4 kB in it, so a 72 MB copy of a 7-hour log cost more than its parse. A 512 kB buffer is touched once and
// stays in cache. Positional reads (pread) let several threads share one descriptor.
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
            const bool last = base + len >= to_;
            const char* const b = buf_.data();
            const char* p = b;
            const char* const e = b + len;
            while (const char* nl =
                       static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p)))) {
                if (!f(std::string_view(p, static_cast<std::size_t>(nl - p)),
                       base + static_cast<std::uint64_t>(p - b)))
                    return true;
                p = nl + 1;
            }
            if (last) {
                if (p < e)
                    f(std::string_view(p, static_cast<std::size_t>(e - p)),
                      base + static_cast<std::uint64_t>(p - b));
                return true;
            }
            const std::size_t used = static_cast<std::size_t>(p - b);
            std::memmove(buf_.data(), p, len - used);
            len -= used;
            base += used;
        }
    }

private:
    long long readAt(char* into, std::size_t n, std::uint64_t offset) {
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

    QFile& file_;
    std::uint64_t from_, to_;
    LargeVector<char>& buf_;
    std::unique_ptr<QFile> own_;
};

struct Chunk {
    std::uint64_t begin = 0, end = 0; // byte range [begin, end), whole lines
    long firstLine = 0;               // 1-based line number of the chunk's first line
    std::size_t lines = 0;            // lines in it (a last line without '\n' counts)
    std::size_t firstRow = 0;         // where its rows go in the output
    std::size_t rows = 0;             // rows actually parsed
    long errorLine = 0;               // 0: none
    std::string error;
    bool readFailed = false;
};

// ratesOnly with t_s: what the time checks need from a chunk, so that the time column itself is not kept
// (another 20 MB of fresh pages for 7 hours). The intervals sampled for the median are the ones the full
// check takes (i = 1, 1 + stride, ...), so both give the same verdict.
struct TimeStats {
    double first = 0.0, last = 0.0;
    double minDt = std::numeric_limits<double>::infinity();
    double maxDt = -std::numeric_limits<double>::infinity();
    std::vector<double> sampled;
    bool firstSampled = false; // the chunk's first row is a sampled i: its interval spans two chunks
};

// The kernel zeroes fresh pages on first touch; do that for the big Sample array on all threads at once
// rather than inside resize() on one.
void prefault(void* p, std::size_t bytes, unsigned threads) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    if (threads < 2 || bytes < (std::size_t(64) << 20))
        return;
    constexpr std::uintptr_t page = 4096;
    const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
    const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
    if (e <= b)
        return;
    std::vector<std::thread> pool;
    const std::uintptr_t step = ((e - b) / threads + page - 1) & ~(page - 1);
    for (unsigned i = 0; i < threads; ++i) {
        const std::uintptr_t lo = b + i * step;
        const std::uintptr_t hi = std::min(e, lo + step);
        if (lo < hi)
            pool.emplace_back(
                [lo, hi] { madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE); });
    }
    for (auto& t : pool)
        t.join();
#else
    (void)p;
    (void)bytes;
    (void)threads;
#endif
}

// Newlines of the chunk, plus a last line without one. A plain byte count vectorizes; memchr per line pays
// a call per row.
bool countLines(Chunk& ch, QFile& file, LargeVector<char>& buffer) {
    std::size_t n = 0;
    char lastByte = '\n';
    const bool ok = RangeReader(file, ch.begin, ch.end, buffer).blocks([&](const char* b, std::size_t len) {
        std::size_t k = 0;
        for (std::size_t i = 0; i < len; ++i)
            k += b[i] == '\n';
        n += k;
        lastByte = b[len - 1];
        return true;
    });
    ch.lines = n + (lastByte != '\n' ? 1 : 0);
    return ok;
}

// Where parsed rows go: the Sample array, or (ratesOnly) just the rate column.
struct Sink {
    Sample* samples = nullptr;
    double* rate = nullptr;
    void put(std::size_t i, const Sample& s) const {
        if (samples)
            samples[i] = s;
        else
            rate[i] = s.rate_dps;
    }
    void move(std::size_t to, std::size_t from, std::size_t count) const {
        if (samples)
            std::memmove(static_cast<void*>(samples + to), static_cast<const void*>(samples + from),
                         count * sizeof(Sample));
        if (rate)
            std::memmove(rate + to, rate + from, count * sizeof(double));
    }
};

bool isDataLine(std::string_view text) {
    const std::string_view t = trim(text);
    return !t.empty() && t.front() != '#';
}

void parseChunk(Chunk& ch, QFile& file, LargeVector<char>& buffer, const RowParser& parser, const Sink& out,
                TimeStats* times, std::size_t stride, const std::function<void(double)>* progress) {
    long line = ch.firstLine;
    std::size_t row = 0;
    std::size_t sinceProgress = 0;
    double previous = 0.0;
    const double span = static_cast<double>(std::max<std::uint64_t>(1, ch.end - ch.begin));
    const bool ok =
        RangeReader(file, ch.begin, ch.end, buffer).lines([&](std::string_view text, std::uint64_t at) {
            if (!text.empty() && text.back() == '\r')
                text.remove_suffix(1);
            if (isDataLine(text)) {
                Sample s;
                std::string problem = parser.parse(text, s);
                if (!problem.empty()) {
                    ch.errorLine = line;
                    ch.error = std::move(problem);
                    return false;
                }
                const std::size_t g = ch.firstRow + row;
                s.seq = static_cast<std::uint64_t>(g); // provisional; renumbered after compaction
                out.put(g, s);
                if (times) {
                    const bool sampled = g >= 1 && (g - 1) % stride == 0;
                    if (row == 0) {
                        times->first = s.t_s;
                        times->firstSampled = sampled;
                    } else {
                        const double dt = s.t_s - previous;
                        times->minDt = std::min(times->minDt, dt);
                        times->maxDt = std::max(times->maxDt, dt);
                        if (sampled)
                            times->sampled.push_back(dt);
                    }
                    previous = times->last = s.t_s;
                }
                ++row;
            }
            ++line;
            if (progress && ++sinceProgress == 65536) {
                sinceProgress = 0;
                // Chunk 0 reports for all: the chunks are equal in size and parsed at the same pace.
                (*progress)(static_cast<double>(at - ch.begin) / span);
            }
            return true;
        });
    ch.rows = row;
    ch.readFailed = !ok;
}

// Byte offset just past the first '\n' at or after `from` (or `end`).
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

// Byte offset just past the last '\n' of [0, size) (0 when there is none), reading back from the end.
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
// session.json scalars (and those one object deep, as "object.key" and, when free, plain "key") into
// metadata.
void addSessionMetadata(const QString& jsonPath, std::map<std::string, std::string>& meta) {
    QFile f(jsonPath);
    if (!f.open(QIODevice::ReadOnly))
        return;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    if (!doc.isObject())
        return;
    auto scalar = [](const QJsonValue& v) -> std::optional<std::string> {
        if (v.isDouble())
            return QString::number(v.toDouble(), 'g', 17).toStdString();
        if (v.isString())
            return v.toString().toStdString();
        if (v.isBool())
            return std::string(v.toBool() ? "true" : "false");
        return std::nullopt;
    };
    const QJsonObject root = doc.object();
    for (auto it = root.begin(); it != root.end(); ++it) {
        if (auto s = scalar(it.value())) {
            meta[it.key().toStdString()] = *s;
        } else if (it.value().isObject()) {
            const QJsonObject inner = it.value().toObject();
            for (auto jt = inner.begin(); jt != inner.end(); ++jt)
                if (auto si = scalar(jt.value())) {
                    meta[it.key().toStdString() + "." + jt.key().toStdString()] = *si;
                    meta.emplace(jt.key().toStdString(), *si);
                }
        }
    }
}

} // namespace

std::variant<GyroLog, LogError> readGyroLog(const std::string& pathIn, const ReadOptions& options) {
    std::string path = pathIn;
    GyroLog log;
    const QString qpath = QString::fromStdString(pathIn);
    const QFileInfo info(qpath);
    if (!info.exists())
        return makeError(pathIn, 0, "no such file or session folder");
    if (info.isDir()) {
        const QDir dir(qpath);
        path = dir.filePath(QStringLiteral("samples.csv")).toStdString();
        if (!QFileInfo::exists(QString::fromStdString(path)))
            return makeError(pathIn, 0, "is a folder without samples.csv (not a session folder)");
        addSessionMetadata(dir.filePath(QStringLiteral("session.json")), log.metadata);
    }
    log.path = path;

    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return makeError(path, 0, "cannot open: " + file.errorString().toStdString());
    auto cannotRead = [&] {
        return makeError(path, 0,
                         "cannot read: " + (file.error() != QFileDevice::NoError
                                                ? file.errorString().toStdString()
                                                : std::string("the file shrank or "
                                                              "failed while read")));
    };
    const std::uint64_t size = static_cast<std::uint64_t>(std::max<qint64>(0, file.size()));
    LargeVector<char> buffer; // the calling thread's read buffer, reused by every pass below
    std::uint64_t end = size;
    // The recorder ends every row with a newline, so in a session an unterminated last line is a row torn by
    // a crash (kill -9 mid-write): drop it rather than read its cut digits as a sample. A hand-made CSV may
    // lack the final newline, so plain files keep their last line.
    if (info.isDir()) {
        const auto e = endOfLastLine(file, size, buffer);
        if (!e)
            return cannotRead();
        end = *e;
    }

    // --- metadata and header ---
    long line = 1;
    Layout layout;
    std::string headerText;
    long headerLine = 0;
    std::uint64_t headerStart = 0, dataStart = end;
    if (!RangeReader(file, 0, end, buffer).lines([&](std::string_view text, std::uint64_t at) {
            const std::string_view t = trim(text);
            if (!t.empty() && t.front() == '#') {
                std::string_view body = trim(t.substr(1));
                const std::size_t colon = body.find(':');
                if (colon != std::string_view::npos) {
                    const std::string_view key = trim(body.substr(0, colon));
                    if (!key.empty() && key.find(' ') == std::string_view::npos)
                        log.metadata[std::string(key)] = std::string(trim(body.substr(colon + 1)));
                }
            } else if (!t.empty()) {
                headerText = std::string(t);
                headerLine = line;
                headerStart = at;
                dataStart = std::min(end, at + text.size() + 1);
                return false;
            }
            ++line;
            return true;
        }))
        return cannotRead();
    if (headerLine == 0)
        return makeError(path, std::max(1L, line - 1),
                         size == 0 ? "empty file (no header, no samples)" : "no header row and no samples");

    // Header or a lone unnamed column of numbers?
    const std::size_t headerFields = RowParser::countFields(headerText);
    double probe = 0.0;
    const auto probeRes = std::from_chars(headerText.data(), headerText.data() + headerText.size(), probe);
    const bool numericFirst =
        probeRes.ec == std::errc() && probeRes.ptr == headerText.data() + headerText.size();
    const bool loneColumn = headerFields == 1;
    if (loneColumn &&
        (numericFirst || headerText.front() == '-' || headerText.front() == '+' ||
         headerText.front() == '.' || std::isdigit(static_cast<unsigned char>(headerText.front())))) {
        // No header at all: the first line is already a sample.
        layout.cols = {Col::Rate};
        layout.names = {"rate"};
        layout.hasHeader = false;
        dataStart = headerStart;
        line = headerLine;
    } else if (loneColumn) {
        // One named column: it is the rate, whatever its name (a static recording).
        layout.cols = {Col::Rate};
        layout.names = {headerText};
        line = headerLine + 1;
    } else {
        if (numericFirst || std::isdigit(static_cast<unsigned char>(headerText.front())))
            return makeError(
                path, headerLine,
                "expected a header row (t_s,rate_dps[,table_deg,temp_c,phase,position]) before the "
                "numbers");
        std::size_t pos = 0;
        bool haveRateColumn = false;
        const std::string_view header(headerText);
        while (true) {
            const std::size_t comma = header.find(',', pos);
            const std::string_view name =
                trim(header.substr(pos, comma == std::string_view::npos ? header.size() - pos : comma - pos));
            const std::string sname(name);
            if (std::find(layout.names.begin(), layout.names.end(), sname) != layout.names.end())
                return makeError(path, headerLine, "column '" + sname + "' appears twice");
            Col c = Col::Ignored;
            if (sname == options.rateColumn) {
                c = Col::Rate;
                haveRateColumn = true;
            } else if (sname == "t_s") {
                c = Col::Time;
                log.hasTime = true;
            } else if (sname == "table_deg") {
                c = Col::Table;
                log.hasTable = true;
            } else if (sname == "temp_c") {
                c = Col::Temp;
                log.hasTemp = true;
            } else if (sname == "phase") {
                c = Col::Phase;
                log.hasPhase = true;
            } else if (sname == "position") {
                c = Col::Position;
                log.hasPosition = true;
            }
            layout.cols.push_back(c);
            layout.names.push_back(sname);
            if (comma == std::string_view::npos)
                break;
            pos = comma + 1;
        }
        if (!haveRateColumn) {
            std::string list;
            for (const auto& nm : layout.names)
                list += (list.empty() ? "" : ", ") + nm;
            return makeError(path, headerLine,
                             "unknown column '" + options.rateColumn + "' (columns: " + list + ")");
        }
        line = headerLine + 1;
    }

    // --- rows, in parallel chunks: count lines (where each chunk's rows go), then parse ---
    const std::uint64_t dataBytes = end - dataStart;
    unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    if (dataBytes < (1u << 20))
        threads = 1;
    std::vector<Chunk> chunks(threads);
    {
        std::uint64_t b = dataStart;
        for (unsigned i = 0; i < threads; ++i) {
            std::uint64_t e = i + 1 == threads ? end : dataStart + dataBytes * (i + 1) / threads;
            e = std::max(e, b);
            if (i + 1 < threads && e < end) {
                const auto next = nextLineStart(file, e, end, buffer);
                if (!next)
                    return cannotRead();
                e = *next;
            }
            chunks[i].begin = b;
            chunks[i].end = e;
            b = e;
        }
    }
    // Each thread keeps its read buffer for both passes (the count's pages are the parse's, already warm).
    std::vector<LargeVector<char>> buffers(threads);
    buffers[0] = std::move(buffer);
    auto onAllChunks = [&](auto&& work) {
        std::vector<std::thread> pool;
        for (unsigned i = 1; i < threads; ++i)
            pool.emplace_back([&, i] { work(i); });
        work(0u);
        for (auto& t : pool)
            t.join();
    };
    std::vector<char> failed(threads, 0);
    onAllChunks([&](unsigned i) { failed[i] = !countLines(chunks[i], file, buffers[i]); });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end())
        return cannotRead();
    std::size_t totalLines = 0;
    for (unsigned i = 0; i < threads; ++i) {
        chunks[i].firstLine = line + static_cast<long>(totalLines);
        chunks[i].firstRow = totalLines;
        totalLines += chunks[i].lines;
    }
    Sink sink;
    const bool timesAside = options.ratesOnly && log.hasTime;
    std::vector<TimeStats> timeStats(timesAside ? threads : 0);
    const std::size_t stride = std::max<std::size_t>(1, (std::max<std::size_t>(totalLines, 1) - 1) / 4097);
    if (options.ratesOnly) {
        log.rates_dps.resize(totalLines); // huge pages, not zeroed: the parse writes every row
        sink.rate = log.rates_dps.data();
    } else {
        log.samples.reserve(totalLines);
        // 140 MB for 7 hours: on huge pages its first touch costs ~70 faults instead of ~35,000.
        adviseHugePages(log.samples.data(), totalLines * sizeof(Sample));
        prefault(log.samples.data(), totalLines * sizeof(Sample), threads);
        log.samples.resize(totalLines);
        sink.samples = log.samples.data();
    }
    const RowParser parser{layout};
    const std::function<void(double)>* prog = options.progress ? &options.progress : nullptr;
    onAllChunks([&](unsigned i) {
        parseChunk(chunks[i], file, buffers[i], parser, sink, timesAside ? &timeStats[i] : nullptr, stride,
                   i == 0 ? prog : nullptr);
    });
    for (const auto& ch : chunks) {
        if (ch.errorLine > 0)
            return makeError(path, ch.errorLine, ch.error);
        if (ch.readFailed)
            return cannotRead();
    }
    // Compact away comment and blank lines inside the data (rare: usually nothing moves).
    std::size_t rows = 0;
    for (const auto& ch : chunks) {
        if (ch.firstRow != rows)
            sink.move(rows, ch.firstRow, ch.rows);
        rows += ch.rows;
    }
    if (options.ratesOnly)
        log.rates_dps.resize(rows);
    else
        log.samples.resize(rows);
    if (options.progress)
        options.progress(1.0);

    long lastLine = line + static_cast<long>(totalLines) - 1;
    if (rows < 3)
        return makeError(path, std::max(lastLine, headerLine),
                         rows == 0 ? "no samples (need at least 3)"
                                   : "only " + std::to_string(rows) + " sample" + (rows == 1 ? "" : "s") +
                                         " (need at least 3)");

    // --- time base ---
    // Map row index -> file line for messages about rows found after parsing (time checks).
    auto lineOfRow = [&](std::size_t r) -> long {
        // Without comment lines inside the data, row r is on line `line + r`; otherwise scan the chunk.
        std::size_t before = 0;
        for (std::size_t i = 0; i < chunks.size(); ++i) {
            if (r < before + chunks[i].rows) {
                const std::size_t k = r - before;
                if (chunks[i].rows == chunks[i].lines)
                    return chunks[i].firstLine + static_cast<long>(k);
                // Slow path: count data rows line by line.
                long ln = chunks[i].firstLine, found = lastLine;
                std::size_t seen = 0;
                RangeReader(file, chunks[i].begin, chunks[i].end, buffers[0])
                    .lines([&](std::string_view text, std::uint64_t) {
                        if (isDataLine(text) && seen++ == k) {
                            found = ln;
                            return false;
                        }
                        ++ln;
                        return true;
                    });
                return found;
            }
            before += chunks[i].rows;
        }
        return lastLine;
    };

    if (rows != totalLines && !options.ratesOnly) // rows moved by the compaction: renumber
        for (std::size_t i = 0; i < rows; ++i)
            log.samples[i].seq = i;
    if (timesAside) {
        // The same verdict as the full check below, from per-chunk extremes: |fl(dt - ref)| is monotone in dt
        // on either side of ref, so it holds for every interval when it holds for the smallest and the
        // largest. The sampled intervals match the full check's only when no line was dropped; otherwise, and
        // to name the offending row when there is one, the full read decides.
        bool verdictOk = rows == totalLines;
        double first = 0.0, last = 0.0, minDt = std::numeric_limits<double>::infinity(),
               maxDt = -std::numeric_limits<double>::infinity();
        std::vector<double> dts;
        bool any = false;
        for (std::size_t i = 0; i < chunks.size() && verdictOk; ++i) {
            const TimeStats& s = timeStats[i];
            if (chunks[i].rows == 0)
                continue;
            if (any) {
                const double dt = s.first - last;
                minDt = std::min(minDt, dt);
                maxDt = std::max(maxDt, dt);
                if (s.firstSampled)
                    dts.push_back(dt);
            } else {
                first = s.first;
                any = true;
            }
            minDt = std::min(minDt, s.minDt);
            maxDt = std::max(maxDt, s.maxDt);
            dts.insert(dts.end(), s.sampled.begin(), s.sampled.end());
            last = s.last;
        }
        if (verdictOk && !dts.empty()) {
            std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2),
                             dts.end());
            const double ref = dts[dts.size() / 2];
            const double tolerance =
                options.allowNonUniform ? std::numeric_limits<double>::infinity() : 0.25 * ref;
            const double tau0 = (last - first) / static_cast<double>(rows - 1);
            verdictOk = minDt > 0.0 && std::fabs(minDt - ref) <= tolerance &&
                        std::fabs(maxDt - ref) <= tolerance &&
                        !(options.rateHz > 0.0 && std::fabs(tau0 * options.rateHz - 1.0) > 0.01);
            if (verdictOk) {
                log.tau0_s = tau0;
                return log;
            }
        }
        ReadOptions full = options;
        full.ratesOnly = false;
        full.progress = nullptr;
        auto again = readGyroLog(pathIn, full);
        if (auto* e = std::get_if<LogError>(&again))
            return *e;
        GyroLog& g = std::get<GyroLog>(again);
        const std::vector<double> r = rates(g);
        g.rates_dps.assign(r.begin(), r.end());
        g.samples = {};
        return std::move(g);
    }
    if (log.hasTime) {
        auto t = [&](std::size_t i) { return log.samples[i].t_s; };
        const double tau0 = (t(rows - 1) - t(0)) / static_cast<double>(rows - 1);
        // A dropped sample (2 tau0) or a stall must not pass; timestamp jitter of a few per cent may. The
        // reference is the median of (up to) 4097 intervals spread over the record: one gap cannot move it.
        // One pass checks both rules and reports the first offending row.
        std::vector<double> dts;
        const std::size_t everyOther = std::max<std::size_t>(1, (rows - 1) / 4097);
        for (std::size_t i = 1; i < rows; i += everyOther)
            dts.push_back(t(i) - t(i - 1));
        std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
        const double ref = dts[dts.size() / 2];
        const double tolerance =
            options.allowNonUniform ? std::numeric_limits<double>::infinity() : 0.25 * ref;
        for (std::size_t i = 1; i < rows; ++i) {
            const double dt = t(i) - t(i - 1);
            if (dt > 0.0 && std::fabs(dt - ref) <= tolerance)
                continue;
            char buf[200];
            if (!(dt > 0.0))
                std::snprintf(buf, sizeof buf, "time does not increase (t_s %.9g after %.9g)", t(i),
                              t(i - 1));
            else
                std::snprintf(
                    buf, sizeof buf,
                    "sampling is not uniform: interval %.6g s where the others are %.6g s (a gap or a "
                    "stall; --allow-non-uniform uses the mean interval)",
                    dt, ref);
            return makeError(path, lineOfRow(i), buf);
        }
        if (options.rateHz > 0.0 && std::fabs(tau0 * options.rateHz - 1.0) > 0.01) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "--rate-hz %.6g disagrees with the t_s column (%.6g Hz)",
                          options.rateHz, 1.0 / tau0);
            return makeError(path, headerLine, buf);
        }
        log.tau0_s = tau0;
    } else {
        if (!(options.rateHz > 0.0) || !std::isfinite(options.rateHz))
            return makeError(path, headerLine, "no t_s column, so the sample rate must be given (--rate-hz)");
        log.tau0_s = 1.0 / options.rateHz;
        if (!options.ratesOnly)
            for (std::size_t i = 0; i < rows; ++i)
                log.samples[i].t_s = static_cast<double>(i) * log.tau0_s;
    }
    return log;
}
double metadataNumber(const GyroLog& log, const std::string& key) {
    const auto it = log.metadata.find(key);
    if (it == log.metadata.end())
        return std::numeric_limits<double>::quiet_NaN();
    const std::string_view v = trim(it->second);
    double d = 0.0;
    const auto res = std::from_chars(v.data(), v.data() + v.size(), d);
    if (res.ec != std::errc() || res.ptr != v.data() + v.size())
        return std::numeric_limits<double>::quiet_NaN();
    return d;
}

std::vector<double> rates(const GyroLog& log) {
    if (log.samples.empty())
        return std::vector<double>(log.rates_dps.begin(), log.rates_dps.end());
    std::vector<double> r;
    r.reserve(log.samples.size());
    adviseHugePages(r.data(), log.samples.size() * sizeof(double));
    r.resize(log.samples.size());
    for (std::size_t i = 0; i < r.size(); ++i)
        r[i] = log.samples[i].rate_dps;
    return r;
}

} // namespace northseek::recording
