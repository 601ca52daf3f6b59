// The gyro log's rows, counted and parsed in parallel chunks (see chunked_reader.h).
#include "core/recording/chunked_reader.h"
#include "core/math/parallel_for.h"
#include "core/recording/log_text.h"
#include "core/recording/range_reader.h"
#include "core/recording/rate_scan.h"

#include <algorithm>
#include <cstring>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace northseek::recording::detail {

namespace {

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
    const std::uintptr_t step = ((e - b) / threads + page - 1) & ~(page - 1);
    parallelFor(threads, threads, [&](std::size_t i) {
        const std::uintptr_t lo = b + i * step;
        const std::uintptr_t hi = std::min(e, lo + step);
        if (lo < hi)
            madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE);
    });
#else
    (void)p;
    (void)bytes;
    (void)threads;
#endif
}

// The '\n' bytes of [b, b + len). The compares are summed in byte lanes, 255 rounds at most before they are
// added up, so that the loop compiles to full-width vector compares and subtracts (a sum into one size_t
// vectorizes with widening steps that cost several times as much).
std::size_t countNewlines(const char* b, std::size_t len) {
    constexpr std::size_t lanes = 32, run = 255 * lanes;
    std::size_t total = 0, i = 0;
    for (; i + run <= len; i += run) {
        unsigned char lane[lanes] = {};
        for (std::size_t k = 0; k < run; k += lanes)
            for (std::size_t j = 0; j < lanes; ++j)
                lane[j] = static_cast<unsigned char>(lane[j] + (b[i + k + j] == '\n'));
        for (unsigned char v : lane)
            total += v;
    }
    for (; i < len; ++i)
        total += b[i] == '\n';
    return total;
}

} // namespace

void RowSink::allocate(std::size_t rows, unsigned threads) {
    if (times_) {
        times_->resize(rows); // huge pages, not zeroed: the parse writes every row
        time_ = times_->data();
        return;
    }
    if (!log_) // a block's buffer: the caller's
        return;
    if (ratesOnly_) {
        // One more than the rows: allan::allanDeviationInPlace turns them into the phase in this storage.
        log_->rates_dps.reserve(rows + 1);
        log_->rates_dps.resize(rows);
        rate_ = log_->rates_dps.data();
        return;
    }
    log_->samples.reserve(rows);
    // 140 MB for 7 hours: on huge pages its first touch costs ~70 faults instead of ~35,000.
    adviseHugePages(log_->samples.data(), rows * sizeof(Sample));
    prefault(log_->samples.data(), rows * sizeof(Sample), threads);
    log_->samples.resize(rows);
    samples_ = log_->samples.data();
}

void RowSink::move(std::size_t to, std::size_t from, std::size_t count) const {
    if (samples_)
        std::memmove(static_cast<void*>(samples_ + to - base_),
                     static_cast<const void*>(samples_ + from - base_), count * sizeof(Sample));
    if (rate_)
        std::memmove(rate_ + to, rate_ + from, count * sizeof(double));
    if (time_)
        std::memmove(time_ + to, time_ + from, count * sizeof(double));
}

void RowSink::shrink(std::size_t rows, bool linesDropped) {
    if (times_) {
        times_->resize(rows);
        return;
    }
    if (!log_)
        return;
    if (ratesOnly_) {
        // One more than the rows: allan::allanDeviationInPlace turns them into the phase in this storage.
        log_->rates_dps.reserve(rows + 1);
        log_->rates_dps.resize(rows);
        return;
    }
    log_->samples.resize(rows);
    if (linesDropped) // seq was the row's line index in the data
        for (std::size_t i = 0; i < rows; ++i)
            log_->samples[i].seq = i;
}

ChunkedReader::ChunkedReader(QFile& file, std::uint64_t begin, std::uint64_t end, long firstLine,
                             LargeVector<char> buffer)
    : file_(file), begin_(begin), end_(end), firstLine_(firstLine) {
    // Below 1 MB the threads cost more than they save.
    const unsigned threads = end - begin < (1u << 20) ? 1u : std::min(8u, hardwareThreads());
    chunks_.resize(threads);
    buffers_.resize(threads);
    buffers_[0] = std::move(buffer);
}

bool ChunkedReader::placeBoundaries() {
    const std::uint64_t bytes = end_ - begin_;
    const std::size_t n = chunks_.size();
    std::uint64_t b = begin_;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t e = i + 1 == n ? end_ : begin_ + bytes * (i + 1) / n;
        e = std::max(e, b);
        if (i + 1 < n && e < end_) {
            const auto next = nextLineStart(file_, e, end_, buffers_[0]);
            if (!next)
                return false;
            e = *next;
        }
        chunks_[i].begin = b;
        chunks_[i].end = e;
        b = e;
    }
    return true;
}

bool ChunkedReader::countLines() {
    if (!placeBoundaries())
        return false;
    // Newlines, plus a last line without one (countNewlines: memchr per line would pay a call per row).
    std::vector<char> failed(chunks_.size(), 0);
    parallelFor(chunks_.size(), threads(), [&](std::size_t i) {
        Chunk& ch = chunks_[i];
        std::size_t n = 0;
        char lastByte = '\n';
        std::uint64_t at = ch.begin;
        ch.blockStarts.clear();
        failed[i] =
            !RangeReader(file_, ch.begin, ch.end, buffers_[i]).blocks([&](const char* b, std::size_t len) {
                const std::size_t k = countNewlines(b, len);
                // Where line k kBlockRows starts, for parseBlocks: found by a byte loop only in the piece
                // that holds it (one piece in ~70).
                std::size_t mark = (ch.blockStarts.size() + 1) * kBlockRows;
                if (n + k >= mark) {
                    std::size_t seen = n;
                    for (std::size_t j = 0; j < len; ++j)
                        if (b[j] == '\n' && ++seen == mark) {
                            ch.blockStarts.push_back(at + j + 1);
                            mark += kBlockRows;
                        }
                }
                n += k;
                at += len;
                lastByte = b[len - 1];
                return true;
            });
        ch.lines = n + (lastByte != '\n' ? 1 : 0);
        // A mark at the very end (the chunk's line count a multiple of kBlockRows) starts no block.
        while (!ch.blockStarts.empty() && ch.blockStarts.back() >= ch.end)
            ch.blockStarts.pop_back();
    });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end())
        return false;
    totalLines_ = 0;
    for (Chunk& ch : chunks_) {
        ch.firstLine = firstLine_ + static_cast<long>(totalLines_);
        ch.firstRow = totalLines_;
        totalLines_ += ch.lines;
    }
    return true;
}

std::optional<RowFailure> ChunkedReader::parse(const RowParser& parser, const RowSink& sink,
                                               std::vector<ChunkIntervals>* intervals,
                                               const std::function<void(double)>* progress,
                                               std::vector<SkippedRow>* skipped) {
    if (intervals)
        intervals->assign(chunks_.size(), ChunkIntervals(sampledStride(totalLines_)));
    // Progress comes from the calling thread only (a GUI caller updates its widgets from it), over the first
    // chunk that thread parses: the chunks are equal in size and parsed at the same pace, so its fraction is
    // the whole read's. `callerReports` is only touched by the calling thread.
    const std::thread::id caller = std::this_thread::get_id();
    bool callerReports = progress != nullptr;
    parallelFor(chunks_.size(), threads(), [&](std::size_t i) {
        const bool reports = std::this_thread::get_id() == caller && callerReports;
        if (reports)
            callerReports = false;
        parseChunk(i, parser, sink, intervals ? &(*intervals)[i] : nullptr, reports ? progress : nullptr,
                   skipped != nullptr);
    });
    skippedCount_ = 0;
    for (Chunk& ch : chunks_) {
        skippedCount_ += ch.skippedCount;
        if (skipped)
            for (const SkippedRow& r : ch.skipped) // kept: lineOfRow needs them
                if (skipped->size() < kMaxSkippedRows)
                    skipped->push_back(r);
    }
    for (const Chunk& ch : chunks_) {
        if (ch.errorLine > 0)
            return RowFailure{ch.errorLine, ch.error};
        if (ch.readFailed)
            return RowFailure{};
    }
    return std::nullopt;
}

std::vector<ChunkedReader::Chunk> ChunkedReader::blocks() const {
    std::vector<Chunk> out;
    for (const Chunk& ch : chunks_) {
        for (std::size_t k = 0; k <= ch.blockStarts.size(); ++k) {
            Chunk b;
            b.begin = k == 0 ? ch.begin : ch.blockStarts[k - 1];
            b.end = k < ch.blockStarts.size() ? ch.blockStarts[k] : ch.end;
            b.firstLine = ch.firstLine + static_cast<long>(k * kBlockRows);
            b.firstRow = ch.firstRow + k * kBlockRows;
            b.lines = std::min(kBlockRows, ch.lines - k * kBlockRows);
            if (b.begin < b.end)
                out.push_back(std::move(b));
        }
    }
    return out;
}

std::optional<RowFailure> ChunkedReader::parseBlocks(const RowParser& parser, const BlockConsumer& consumer,
                                                     std::vector<ChunkIntervals>* intervals,
                                                     const std::function<void(double)>* progress,
                                                     std::vector<SkippedRow>* skipped, double stampTau0) {
    std::vector<Chunk> blocks = this->blocks();
    if (intervals)
        intervals->assign(blocks.size(), ChunkIntervals(sampledStride(totalLines_)));
    // Two blocks per thread in flight: the threads stay busy while the caller hands rows on, and the
    // buffers (4.7 MB each) stay a few.
    const std::size_t inFlight = std::max<std::size_t>(1, 2 * chunks_.size());
    std::vector<std::vector<Sample>> bufs(std::min(inFlight, blocks.size()));
    std::vector<LargeVector<char>> readBufs(bufs.size());
    readBufs[0] = std::move(buffers_[0]);
    deliveredRows_ = 0;
    skippedCount_ = 0;
    const double span = static_cast<double>(std::max<std::uint64_t>(1, end_ - begin_));
    std::optional<RowFailure> failure;
    for (std::size_t first = 0; first < blocks.size() && !failure; first += bufs.size()) {
        const std::size_t count = std::min(bufs.size(), blocks.size() - first);
        parallelFor(count, threads(), [&](std::size_t j) {
            Chunk& b = blocks[first + j];
            bufs[j].resize(b.lines);
            parseRange(b, readBufs[j], parser, RowSink(bufs[j].data(), b.firstRow),
                       intervals ? &(*intervals)[first + j] : nullptr, nullptr, skipped != nullptr);
        });
        for (std::size_t j = 0; j < count && !failure; ++j) {
            Chunk& b = blocks[first + j];
            skippedCount_ += b.skippedCount;
            if (skipped)
                for (const SkippedRow& r : b.skipped)
                    if (skipped->size() < kMaxSkippedRows)
                        skipped->push_back(r);
            if (b.errorLine > 0) {
                failure = RowFailure{b.errorLine, b.error};
                break;
            }
            if (b.readFailed) {
                failure = RowFailure{};
                break;
            }
            Sample* rows = bufs[j].data();
            for (std::size_t r = 0; r < b.rows; ++r) {
                rows[r].seq = deliveredRows_ + r;
                if (stampTau0 > 0.0) // no t_s column: row i was taken at i tau0
                    rows[r].t_s = static_cast<double>(deliveredRows_ + r) * stampTau0;
            }
            if (b.rows > 0)
                consumer(deliveredRows_, rows, b.rows);
            deliveredRows_ += b.rows;
            if (progress)
                (*progress)(static_cast<double>(b.end - begin_) / span);
        }
    }
    buffers_[0] = std::move(readBufs[0]);
    // lineOfRow needs every chunk's rows and skipped lines: the blocks' sums.
    for (Chunk& ch : chunks_) {
        ch.rows = 0;
        ch.skipped.clear();
        ch.skippedCount = 0;
    }
    for (const Chunk& b : blocks) {
        for (Chunk& ch : chunks_)
            if (b.begin >= ch.begin && b.begin < ch.end) {
                ch.rows += b.rows;
                ch.skippedCount += b.skippedCount;
                for (const SkippedRow& r : b.skipped)
                    if (ch.skipped.size() < kMaxSkippedRows)
                        ch.skipped.push_back(r);
            }
    }
    return failure;
}

void ChunkedReader::parseChunk(std::size_t i, const RowParser& parser, const RowSink& sink,
                               ChunkIntervals* intervals, const std::function<void(double)>* progress,
                               bool skipBad) {
    if (sink.keepsTimeOrRateOnly() && RateLineScanner(parser.layout()).usable())
        scanRange(chunks_[i], buffers_[i], parser, sink, intervals, progress, skipBad);
    else
        parseRange(chunks_[i], buffers_[i], parser, sink, intervals, progress, skipBad);
}

bool ChunkedReader::takeLine(Chunk& ch, std::string_view text, long& line, std::size_t& row,
                             const RowParser& parser, const RowSink& sink, ChunkIntervals* intervals,
                             bool skipBad) {
    if (!text.empty() && text.back() == '\r')
        text.remove_suffix(1);
    if (isDataLine(text)) {
        Sample s;
        std::string problem = parser.parse(text, s);
        if (!problem.empty() && skipBad) {
            // Damage in a recorder's file: left out (a hole, closed by compact) and named.
            if (ch.skipped.size() < kMaxSkippedRows)
                ch.skipped.push_back({line, std::move(problem)});
            ++ch.skippedCount;
            ++line;
            return true;
        }
        if (!problem.empty()) {
            ch.errorLine = line;
            ch.error = std::move(problem);
            return false;
        }
        const std::size_t g = ch.firstRow + row;
        s.seq = static_cast<std::uint64_t>(g); // until RowSink::shrink renumbers
        sink.put(g, s);
        if (intervals)
            intervals->add(g, s.t_s);
        ++row;
    }
    ++line;
    return true;
}

void ChunkedReader::parseRange(Chunk& ch, LargeVector<char>& buffer, const RowParser& parser,
                               const RowSink& sink, ChunkIntervals* intervals,
                               const std::function<void(double)>* progress, bool skipBad) {
    long line = ch.firstLine;
    std::size_t row = 0;
    std::size_t sinceProgress = 0;
    const double span = static_cast<double>(std::max<std::uint64_t>(1, ch.end - ch.begin));
    const bool ok =
        RangeReader(file_, ch.begin, ch.end, buffer).lines([&](std::string_view text, std::uint64_t at) {
            if (!takeLine(ch, text, line, row, parser, sink, intervals, skipBad))
                return false;
            if (progress && ++sinceProgress == 65536) {
                sinceProgress = 0;
                (*progress)(static_cast<double>(at - ch.begin) / span);
            }
            return true;
        });
    ch.rows = row;
    ch.readFailed = !ok;
}

void ChunkedReader::scanRange(Chunk& ch, LargeVector<char>& buffer, const RowParser& parser,
                              const RowSink& sink, ChunkIntervals* intervals,
                              const std::function<void(double)>* progress, bool skipBad) {
    const RateLineScanner scanner(parser.layout());
    long line = ch.firstLine;
    std::size_t row = 0;
    const double span = static_cast<double>(std::max<std::uint64_t>(1, ch.end - ch.begin));
    std::uint64_t reported = ch.begin;
    const bool ok = RangeReader(file_, ch.begin, ch.end, buffer)
                        .wholeLines([&](const char* b, std::size_t n, std::uint64_t at) {
                            const char* p = b;
                            const char* const e = b + n;
                            while (p < e) {
                                double t = 0.0, rate = 0.0;
                                if (const char* next = scanner.scan(p, e, t, rate)) {
                                    const std::size_t g = ch.firstRow + row;
                                    sink.put(g, t, rate);
                                    if (intervals)
                                        intervals->add(g, t);
                                    ++row;
                                    ++line;
                                    p = next;
                                    continue;
                                }
                                const char* nl = static_cast<const char*>(
                                    std::memchr(p, '\n', static_cast<std::size_t>(e - p)));
                                const char* end = nl ? nl : e;
                                if (!takeLine(ch, std::string_view(p, static_cast<std::size_t>(end - p)),
                                              line, row, parser, sink, intervals, skipBad))
                                    return false; // the error is in ch

                                p = nl ? nl + 1 : e;
                            }
                            // About as often as parseRange's every 65536 lines.
                            if (progress && at + n - reported >= (std::uint64_t(2) << 20)) {
                                reported = at + n;
                                (*progress)(static_cast<double>(reported - ch.begin) / span);
                            }
                            return true;
                        });
    ch.rows = row;
    ch.readFailed = !ok;
}

std::size_t ChunkedReader::compact(const RowSink& sink) const {
    // Rare: comment or blank lines among the rows. Usually nothing moves.
    std::size_t rows = 0;
    for (const Chunk& ch : chunks_) {
        if (ch.firstRow != rows)
            sink.move(rows, ch.firstRow, ch.rows);
        rows += ch.rows;
    }
    return rows;
}

long ChunkedReader::lineOfRow(std::size_t r) {
    std::size_t before = 0;
    for (const Chunk& ch : chunks_) {
        if (r < before + ch.rows) {
            const std::size_t k = r - before;
            if (ch.rows == ch.lines) // no line of the chunk was dropped: row k is its line k
                return ch.firstLine + static_cast<long>(k);
            long ln = ch.firstLine, found = lastLine();
            std::size_t seen = 0;
            auto skippedLine = [&](long l) {
                return std::any_of(ch.skipped.begin(), ch.skipped.end(),
                                   [l](const SkippedRow& s) { return s.line == l; });
            };
            RangeReader(file_, ch.begin, ch.end, buffers_[0])
                .lines([&](std::string_view text, std::uint64_t) {
                    if (isDataLine(text) && !skippedLine(ln) && seen++ == k) {
                        found = ln;
                        return false;
                    }
                    ++ln;
                    return true;
                });
            return found;
        }
        before += ch.rows;
    }
    return lastLine();
}

} // namespace northseek::recording::detail
