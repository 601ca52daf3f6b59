#pragma once
// Level-of-detail store for long time series (hours at 1 kHz): one shared, non-decreasing time axis and any
// number of value channels. Each channel keeps a min/max pyramid (blocks of 16, 32, 64 ... samples), so the
// min/max over ANY index range costs O(16 + log n) instead of O(n). A redraw asks for one min/max pair per
// pixel column; its cost then depends on the plot's width, not on how many samples are stored (10 k or 25 M).
// Values are stored as float (display precision; halves the memory of 25 M samples), times as double.
// Pure C++, no Qt: tested and benchmarked on its own.
#include <cstddef>
#include <utility>
#include <vector>

namespace northseek::widgets {

class MinMaxPyramid {
public:
    static constexpr std::size_t blockSize = 16; // samples per level-0 block

    explicit MinMaxPyramid(int channels = 1);

    int channels() const { return static_cast<int>(channels_.size()); }
    std::size_t size() const { return t_.size(); }
    bool empty() const { return t_.empty(); }
    void clear();
    void reserve(std::size_t n);

    // Appends one sample; values has channels() entries (NaN = no value: the trace breaks there).
    // Times must not decrease; a sample older than the last one is dropped (returns false).
    bool append(double t, const double* values);
    bool append(double t, double value) { return append(t, &value); } // single-channel convenience

    double firstTime() const { return t_.empty() ? 0.0 : t_.front(); }
    double lastTime() const { return t_.empty() ? 0.0 : t_.back(); }
    double time(std::size_t i) const { return t_[i]; }
    float value(int channel, std::size_t i) const {
        return channels_[static_cast<std::size_t>(channel)].y[i];
    }

    // Index range [first, last) of the samples with t0 <= t <= t1.
    std::pair<std::size_t, std::size_t> indexRange(double t0, double t1) const;

    // Exact min and max of a channel over samples [i, j), NaNs skipped. False when there is no finite value.
    bool minMax(int channel, std::size_t i, std::size_t j, double& lo, double& hi) const;

    // Points to draw [t0, t1] on `columns` pixel columns: the raw samples when there are at most 2 per column
    // (plus the neighbours just outside, so lines reach the edges), otherwise a (min, max) pair per column at
    // the column's time. Output keys are sorted; a column whose samples are all NaN yields a NaN (a gap in
    // the line).
    void decimate(int channel, double t0, double t1, int columns, std::vector<double>& keys,
                  std::vector<double>& values) const;

private:
    struct Level {
        std::vector<float> lo, hi;
    };
    struct Channel {
        std::vector<float> y;
        std::vector<Level> levels; // levels[k] blocks hold blockSize << k samples; only complete blocks
    };
    void pushBlock(Channel& c, std::size_t level, float lo, float hi);

    std::vector<double> t_;
    std::vector<Channel> channels_;
};

} // namespace northseek::widgets
