#pragma once
// Private to the gyro log reader: the sample interval tau0 and the rule that sampling be uniform. A dropped
// sample (2 tau0) or a stall must not pass; timestamp jitter of a few per cent may. The rule is written once
// here and applied in one of two ways: to the whole t_s column (the full read), or to what each chunk of rows
// leaves behind when the column itself is not kept (the ratesOnly read), with the same verdict.
#include "core/recording/gyro_log.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace northseek::recording::detail {

struct TimeBase {
    double tau0_s = 0.0;
    std::string problem; // empty: the time base is sound
    // The row whose interval is refused. 0 (never an interval's row) when the problem is the column's, shown
    // at the header.
    std::size_t row = 0;
    std::vector<GyroLog::Gap> gaps; // with ReadOptions::allowGaps
};

// The reference interval is the median of the intervals t[i] - t[i-1] for i = 1, 1 + stride, ... over `rows`
// rows: up to 4097 of them spread over the record, so that one gap cannot move it.
std::size_t sampledStride(std::size_t rows);

// ratesOnly with t_s: what the check needs from one chunk's rows, so that the time column itself is not kept
// (another 20 MB of fresh pages for 7 hours). `add` takes the rows in order, each with its row index in the
// whole record: the intervals sampled for the median are then those the full check would take.
class ChunkIntervals {
public:
    explicit ChunkIntervals(std::size_t stride = 1) : stride_(stride) {}

    void add(std::size_t row, double t_s) {
        // Rows come in ascending order: the next sampled one is kept rather than a division per row.
        if (row > nextSampled_)
            nextSampled_ = row <= 1 ? 1 : 1 + (row - 1 + stride_ - 1) / stride_ * stride_;
        const bool sampled = row == nextSampled_;
        if (sampled)
            nextSampled_ += stride_;
        if (count_ == 0) {
            first_ = t_s;
            firstSampled_ = sampled;
        } else {
            const double dt = t_s - last_;
            minDt_ = std::min(minDt_, dt);
            maxDt_ = std::max(maxDt_, dt);
            if (sampled)
                sampled_.push_back(dt);
        }
        last_ = t_s;
        ++count_;
    }

private:
    friend std::optional<double> tau0FromChunks(const std::vector<ChunkIntervals>&, std::size_t, bool,
                                                const ReadOptions&);
    std::size_t stride_;
    std::size_t nextSampled_ = 1; // rows 1, 1 + stride, ... are sampled
    std::size_t count_ = 0;
    double first_ = 0.0, last_ = 0.0;
    double minDt_ = std::numeric_limits<double>::infinity();
    double maxDt_ = -std::numeric_limits<double>::infinity();
    std::vector<double> sampled_;
    bool firstSampled_ = false; // the chunk's first row is a sampled one: its interval spans two chunks
};

// The full check of a t_s column of `rows` (>= 2) samples: tau0 = (t_last - t_first) / (rows - 1), or the
// first refused interval, or a --rate-hz that disagrees.
TimeBase checkTimeColumn(const Sample* samples, std::size_t rows, const ReadOptions& options);
// The same check on the t_s column alone (a streamed or ratesOnly read's second look, time_base.h).
TimeBase checkTimeColumn(const double* times, std::size_t rows, const ReadOptions& options);

// The full check's verdict from the chunks of a ratesOnly read (in file order, `rows` rows in all): the tau0
// it would give when it would accept; nullopt when the full check must decide, because it would refuse (and
// only it can name the row) or because lines were dropped (`linesAreRows` false: comment or blank lines
// among the rows shift the sampled intervals).
std::optional<double> tau0FromChunks(const std::vector<ChunkIntervals>& chunks, std::size_t rows,
                                     bool linesAreRows, const ReadOptions& options);

// No t_s column: tau0 is 1 / --rate-hz, which is then required.
TimeBase timeBaseFromRate(const ReadOptions& options);

// Without a t_s column, row i was taken at i tau0.
void stampTimes(Sample* samples, std::size_t rows, double tau0_s);

} // namespace northseek::recording::detail
