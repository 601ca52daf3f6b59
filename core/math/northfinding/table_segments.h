#pragma once
// Private to core/math/northfinding: the measured table angles of a rotation cleaned against the steady
// segments they lie on (issue #16, METHOD.md section 3.5).
//
// A polled table angle carries each reading's own timing error. Through a loaded host at --accel 200 a few
// percent of the samples' angles are degrees to tens of degrees off — a reply read late, the clock model
// after a host stall — in clusters of a few tenths of a second that a local interpolation cannot see
// through. But a table turning steadily in one direction follows one line (plus a once-per-revolution
// ripple of its drive) for minutes: so the stream is cut into steady segments (runs of one-second blocks
// whose robust rates agree), a line and a once-per-revolution harmonic are fitted through ALL the angles of
// each segment with Tukey's biweight, and an angle further off that fit than the biweight's cut-off
// (4.685 robust scales) is replaced by the fit. The rest keep the angle measured. Samples off the fit at
// a segment's ends are on its ramps: they are marked, not replaced, and the estimator leaves them out.
#include "core/stream/sample.h"

#include <cstddef>
#include <vector>

namespace northseek::northfinding::detail {

struct CleanedAngles {
    std::vector<double> table_deg; // per sample: the measured angle, or the segment's fit where replaced
    std::vector<char> ramp;        // per sample: 1 when off the fit at a segment's end (a ramp)
    std::size_t segments = 0;      // steady segments fitted
    std::size_t replaced = 0;      // angles replaced by their segment's fit
    std::size_t inSegments = 0;    // samples within fitted segments
    double scatterDeg = 0.0;       // the largest segment's robust scatter of the angles about its fit
};

// `use` in time order with finite table angles.
CleanedAngles cleanTableAngles(const std::vector<const Sample*>& use);

} // namespace northseek::northfinding::detail
