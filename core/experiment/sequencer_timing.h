#pragma once
// Time arithmetic the sequencer's files share (sequencer.cpp: phases; sequencer_faults.cpp: holes, pauses,
// reconnects). Private to core/experiment.
#include <limits>

namespace northseek::experiment::detail {
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A phase of length L seconds holds round(L / dt) samples at interval dt, each standing for the dt before the
// next: it is complete with the sample at t once t - t0 + dt reaches L (half a sample of tolerance). dt is
// the last observed interval (drivers may change rate), so the count is exact for a steady stream.
inline bool phaseOver(double t, double t0, double length, double dt) {
    return t - t0 + dt >= length - 0.5 * dt - 1e-9;
}

// Host seconds as a QTimer interval: clamped to [0, INT_MAX] ms (about 24.8 days), so a huge timeout never
// overflows into a negative interval (which would never fire).
inline int timerMs(double seconds) {
    const double ms = seconds * 1000.0;
    if (!(ms > 0.0))
        return 0;
    return ms >= static_cast<double>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                      : static_cast<int>(ms);
}
} // namespace northseek::experiment::detail
