#pragma once
// Private to the gyro log reader: the rows, read in parallel. The data's byte range is split at line
// boundaries into one chunk per thread; a first pass counts each chunk's lines, so that each knows where its
// rows go, and a second parses them straight into the output array, with no per-row allocation and no copy
// of the whole file.
#include "core/math/huge_page_allocator.h"
#include "core/recording/gyro_log.h"
#include "core/recording/row_parser.h"
#include "core/recording/time_base.h"

#include <QFile>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace northseek::recording::detail {

// Where parsed rows go: the log's Sample array, or (ratesOnly) just its rate column, or (timesOnly) just the
// t_s column into `times`, or one block's buffer (rows firstRow.. of the record at buffer[0..]).
class RowSink {
public:
    RowSink(GyroLog& log, bool ratesOnly) : log_(&log), ratesOnly_(ratesOnly) {}
    RowSink(Sample* block, std::size_t firstRow) : samples_(block), base_(firstRow) {}
    explicit RowSink(LargeVector<double>& times) : times_(&times) {}

    // Room for `rows` rows, its pages faulted in on up to `threads` threads when that pays.
    void allocate(std::size_t rows, unsigned threads);
    void put(std::size_t i, const Sample& s) const {
        if (samples_)
            samples_[i - base_] = s;
        else if (rate_)
            rate_[i] = s.rate_dps;
        else
            time_[i] = s.t_s;
    }
    // No Sample array, only the rate (ratesOnly) or only t_s: what RateLineScanner's rows can fill.
    bool keepsTimeOrRateOnly() const { return times_ != nullptr || (log_ && ratesOnly_); }
    void put(std::size_t i, double t_s, double rate_dps) const {
        if (rate_)
            rate_[i] = rate_dps;
        else
            time_[i] = t_s;
    }
    void move(std::size_t to, std::size_t from, std::size_t count) const;
    // Keeps the first `rows`; their seq is renumbered when lines among them were dropped.
    void shrink(std::size_t rows, bool linesDropped);

private:
    GyroLog* log_ = nullptr;
    bool ratesOnly_ = false;
    Sample* samples_ = nullptr;
    std::size_t base_ = 0; // a block's first row
    double* rate_ = nullptr;
    LargeVector<double>* times_ = nullptr;
    double* time_ = nullptr;
};

// ReadOptions::rowBlocks: rows in file order, at most kBlockRows at a time.
constexpr std::size_t kBlockRows = 65536;
using BlockConsumer = std::function<void(std::size_t firstRow, const Sample* rows, std::size_t count)>;

struct SkippedRow {
    long line = 0;
    std::string problem;
};

struct RowFailure {
    long line = 0; // 0: a read failed
    std::string problem;
};

class ChunkedReader {
public:
    // [begin, end) of `file`, whose first line is line `firstLine`; `buffer` is the calling thread's read
    // buffer, reused as one chunk's.
    ChunkedReader(QFile& file, std::uint64_t begin, std::uint64_t end, long firstLine,
                  LargeVector<char> buffer);

    unsigned threads() const { return static_cast<unsigned>(chunks_.size()); }
    // First pass: the chunk boundaries and every chunk's line count. False on a read error.
    bool countLines();
    std::size_t lines() const { return totalLines_; }
    long lastLine() const { return firstLine_ + static_cast<long>(totalLines_) - 1; }

    // Second pass: row k of the data lines goes to `sink` at k (lines that are no rows leave holes, closed by
    // compact). `intervals`, when given, gets each chunk's ChunkIntervals, in file order. The failure is the
    // first one in file order.
    // `skipped`, when given (a session's samples.csv), takes the rows that fail instead of failing: the
    // first kMaxSkippedRows of them in file order; skippedCount() counts all (the caller fails beyond
    // kMaxSkippedRows). A good row costs nothing more.
    std::optional<RowFailure> parse(const RowParser& parser, const RowSink& sink,
                                    std::vector<ChunkIntervals>* intervals,
                                    const std::function<void(double)>* progress,
                                    std::vector<SkippedRow>* skipped = nullptr);
    std::size_t skippedCount() const { return skippedCount_; }
    // The parse as blocks (after countLines): lines [k kBlockRows, (k + 1) kBlockRows) of each chunk are
    // parsed on the worker threads a few blocks at a time, each into its own buffer, and the rows handed to
    // `consumer` on the calling thread in file order, numbered (and seq) by their row in the record; nothing
    // as long as the record is held. The first failure in file order ends it (the rows before it were
    // handed on). rows(): the rows handed on.
    std::optional<RowFailure> parseBlocks(const RowParser& parser, const BlockConsumer& consumer,
                                          std::vector<ChunkIntervals>* intervals,
                                          const std::function<void(double)>* progress,
                                          std::vector<SkippedRow>* skipped, double stampTau0 = 0.0);
    std::size_t rows() const { return deliveredRows_; }
    // Closes the holes; the number of rows.
    std::size_t compact(const RowSink& sink) const;
    // The file line of row r, for messages about rows found wrong after parsing.
    long lineOfRow(std::size_t r);

private:
    struct Chunk {
        std::uint64_t begin = 0, end = 0; // byte range [begin, end), whole lines
        long firstLine = 0;               // 1-based line number of the chunk's first line
        std::size_t lines = 0;            // lines in it (a last line without '\n' counts)
        std::size_t firstRow = 0;         // where its rows go in the output
        std::size_t rows = 0;             // rows actually parsed
        long errorLine = 0;               // 0: none
        std::string error;
        bool readFailed = false;
        std::vector<SkippedRow> skipped; // the first kMaxSkippedRows of this chunk's
        std::size_t skippedCount = 0;
        std::vector<std::uint64_t> blockStarts; // countLines: byte offset of line k kBlockRows, k >= 1
    };
    bool placeBoundaries();
    void parseChunk(std::size_t i, const RowParser& parser, const RowSink& sink, ChunkIntervals* intervals,
                    const std::function<void(double)>* progress, bool skipBad);
    void parseRange(Chunk& ch, LargeVector<char>& buffer, const RowParser& parser, const RowSink& sink,
                    ChunkIntervals* intervals, const std::function<void(double)>* progress, bool skipBad);
    // parseRange for a sink that keeps only t_s or the rate: rows of the usual shape by RateLineScanner
    // straight from the buffer, the others line by line as parseRange takes them.
    void scanRange(Chunk& ch, LargeVector<char>& buffer, const RowParser& parser, const RowSink& sink,
                   ChunkIntervals* intervals, const std::function<void(double)>* progress, bool skipBad);
    // One line (without its '\n') the general way: a row parsed into the sink at ch.firstRow + row, a line
    // that is no row passed over, a bad row skipped (skipBad) or made ch's error. False: stop at that error.
    bool takeLine(Chunk& ch, std::string_view text, long& line, std::size_t& row, const RowParser& parser,
                  const RowSink& sink, ChunkIntervals* intervals, bool skipBad);
    std::vector<Chunk> blocks() const; // every chunk's blocks, in file order

    QFile& file_;
    std::uint64_t begin_, end_;
    long firstLine_;
    std::size_t totalLines_ = 0;
    std::size_t skippedCount_ = 0;
    std::size_t deliveredRows_ = 0;
    std::vector<Chunk> chunks_;
    // One per chunk, kept for both passes: the parse reuses the pages the count faulted in.
    std::vector<LargeVector<char>> buffers_;
};

} // namespace northseek::recording::detail
