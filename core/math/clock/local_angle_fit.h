#pragma once
// The table angle at one time from ALL the position readings around it, robustly (issue #16). Pure C++17.
//
// A polled reading is placed on the gyro clock from host timestamps, so each one carries its own timing
// error: at --accel 200 a millisecond of host scheduling is 0.2 s of gyro time, 6 deg at 30 deg/s, and a
// loaded host gives a few percent of readings tens of degrees off (a reply read late, a clock-model step).
// Interpolating between the two readings either side passes each of those errors on to every sample
// between them. A table turning steadily follows a smooth curve instead, so the angle at t0 is taken from a
// local quadratic u(t) = a + b (t - t0) + c (t - t0)^2 through the readings of t0 +- the window (a quadratic,
// not a line, so a constant acceleration — the ramp of a reversal — is followed too), fitted by iteratively
// reweighted least squares with Tukey's biweight (Huber, "Robust Statistics", 1981; the 4.685 scale constant
// gives 95 % efficiency on Gaussian errors) started from a Theil-Sen line, so a minority of readings however
// far off get no weight at all. Averaging the N readings of the window also shrinks the jitter of the rest
// by about sqrt(N).
#include <cstddef>
#include <optional>

namespace northseek::clock {

struct LocalAngleFit {
    double deg = 0.0;         // the fitted angle at t0 (unwrapped, as the readings are)
    double rateDps = 0.0;     // its slope at t0
    double accelDps2 = 0.0;   // its curvature (twice the quadratic's coefficient)
    double scaleDeg = 0.0;    // robust scatter of the readings about the fit (1.4826 x median |residual|)
    std::size_t used = 0;     // readings with a non-zero final weight
    std::size_t rejected = 0; // readings the biweight gave no weight (further off than 4.685 scales)
};

// t (gyro s, ascending) and deg (unwrapped) of n readings around t0; timeUncS (may be null: all alike) how
// far each reading's time may be off, gyro s (half its query's round trip: the reading was taken somewhere
// between the query's sending and the reply's arrival). A reading whose round trip was longer than the
// window's median is given less weight (its weight (median / its own)^2), and the robust start is made
// from the readings whose uncertainty is within twice that median. nullopt when fewer than minEachSide
// readings lie on either side of t0 (before the final weights and after), or the fit is singular.
std::optional<LocalAngleFit> fitLocalAngle(const double* t, const double* deg, const double* timeUncS,
                                           std::size_t n, double t0, std::size_t minEachSide = 3);

} // namespace northseek::clock
