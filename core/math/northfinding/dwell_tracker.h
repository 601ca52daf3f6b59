#pragma once
// Where a dwell starts and ends (ARCHITECTURE.md "Gyro log CSV"): the one place that rule lives.
// positionMeans() and dwellMask() run on it over a whole vector; replay and the live view feed it one sample
// at a time and get the same dwells.
#include "core/math/northfinding/estimators.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/sample.h"

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace northseek::northfinding {

// PhaseMarked: the dwell samples are exactly those with phase == Dwell. ConstantAngle (the fallback for a
// stream without a phase column): a run is the samples whose table_deg stays within angle_tolerance_deg of
// the run's first sample; its samples from options.settle_s after that first one on are dwell samples (the
// first one never is: the table may still have been moving into it).
enum class DwellRule { PhaseMarked, ConstantAngle };

// PhaseMarked when any sample carries a phase, else ConstantAngle.
DwellRule dwellRuleFor(const std::vector<Sample>& samples);

struct DwellSpan {         // one completed dwell
    std::size_t first = 0; // index (in the order fed) of its first sample
    std::size_t last = 0;  // ... and of its last sample (inclusive)
    // Dwell samples in it. A non-finite sample ends the dwell it falls in, so this is last - first + 1.
    long samples = 0;
    double t_first_s = 0.0, t_last_s = 0.0;
    double table_deg = 0.0; // of its first sample
    int position = -1;      // Sample::position of the dwell
};

// A dwell ends when the sample is not a dwell sample (phase left Dwell, still settling, or a non-finite rate,
// table angle or time), when the table angle leaves angle_tolerance_deg of the dwell's first sample, or when
// the position index changes. Every dwell is reported, even one of a single sample (positionMeans() keeps
// only those with at least 2, which have a standard error).
class DwellTracker {
public:
    explicit DwellTracker(DwellRule rule = DwellRule::PhaseMarked, const DwellOptions& options = {});
    // Feeds the next sample of the stream (index = number of samples fed before it). Returns the dwell this
    // sample closed, if any (the sample itself is not part of that dwell; it may open the next one).
    std::optional<DwellSpan> push(const Sample& s);
    // Closes the dwell still open at the end of the stream, if any.
    std::optional<DwellSpan> finish();
    bool inDwell() const { return in_dwell_; }       // the last sample fed is a dwell sample
    bool isDwellSample() const { return in_dwell_; } // same, named for mask building
    std::size_t fed() const { return fed_; }

private:
    bool classify(const Sample& s);
    std::optional<DwellSpan> close();

    DwellRule rule_;
    DwellOptions options_;
    std::size_t fed_ = 0;
    bool in_dwell_ = false;
    bool open_ = false;
    DwellSpan span_;
    // ConstantAngle: the current run's angle (NaN: no run) and its first sample time.
    double run_angle_ = std::numeric_limits<double>::quiet_NaN();
    double run_start_s_ = 0.0;
};

// The PositionMean of one dwell of `samples` (the vector the span's indices refer to): Welford mean and
// variance in sample order, sem = std / sqrt(n). Needs span.samples >= 2.
PositionMean dwellMean(const std::vector<Sample>& samples, const DwellSpan& span);

} // namespace northseek::northfinding
