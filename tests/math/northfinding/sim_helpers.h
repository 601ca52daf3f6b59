#pragma once
// Simulation helpers for the estimator tests: position-mean level (exact for white noise: the mean of n white
// samples over tau is normal with variance N^2 / tau) and sample level (white noise, or the simulated
// sensor).
#include "core/math/angles.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/noise/random.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/sample.h"
#include "core/math/units.h"

#include <cmath>
#include <vector>

namespace nstest {

using namespace northseek;

// Table angles of n evenly spaced positions, `sweeps` passes alternating forward and back.
inline std::vector<double> sweepAngles(int n, int sweeps, double start = 0.0) {
    std::vector<double> out;
    for (int k = 0; k < sweeps; ++k)
        for (int i = 0; i < n; ++i)
            out.push_back(angles::wrap360(start + 360.0 / n * ((k % 2 == 0) ? i : n - 1 - i)));
    return out;
}

struct MeanSim {
    double heading_deg = 0.0;
    double latitude_deg = 29.5;
    double arw_deg_per_sqrt_h = 0.45;
    double dwell_s = 200.0;
    double overhead_s = 5.0;
    double bias_dps = 0.01;
    double drift_deg_per_h_per_h = 0.0; // linear bias drift rate, (deg/h) per hour
};

// Dwell means: truth A cos(psi + theta) + b(t_mid) + N(0, N^2 / dwell); sem exact.
inline std::vector<PositionMean> simulateMeans(const std::vector<double>& tableDeg, const MeanSim& s,
                                               noise::Random& rng) {
    const double a = units::horizontalEarthRateDegPerS(s.latitude_deg);
    const double n = units::degPerSqrtHToDegPerSqrtS(s.arw_deg_per_sqrt_h);
    const double sem = n / std::sqrt(s.dwell_s);
    std::vector<PositionMean> out;
    double t = 0.0;
    for (double th : tableDeg) {
        t += s.overhead_s;
        PositionMean m;
        m.table_deg = th;
        m.t_mid_s = t + 0.5 * s.dwell_s;
        m.duration_s = s.dwell_s;
        m.samples = static_cast<long>(s.dwell_s * 100.0);
        const double drift = units::degPerHToDegPerS(s.drift_deg_per_h_per_h) * (m.t_mid_s / 3600.0);
        m.mean_rate_dps =
            a * std::cos(units::degToRad(s.heading_deg + th)) + s.bias_dps + drift + sem * rng.gaussian();
        m.sem_dps = sem;
        m.mean_temp_c = std::numeric_limits<double>::quiet_NaN();
        out.push_back(m);
        t += s.dwell_s;
    }
    return out;
}

// Sample stream for a step plan: per position `settle_s` of Settle then `dwell_s` of Dwell at rateHz; the
// rate comes from `rate(t, table)`.
template <class RateFn>
std::vector<Sample> stepPlanSamples(const std::vector<double>& tableDeg, double settleS, double dwellS,
                                    double rateHz, RateFn&& rate, bool phases = true) {
    std::vector<Sample> out;
    out.reserve(static_cast<size_t>(tableDeg.size() * (settleS + dwellS) * rateHz) + 8);
    const double dt = 1.0 / rateHz;
    long k = 0;
    int pos = 0;
    for (double th : tableDeg) {
        const long ns = std::lround(settleS * rateHz), nd = std::lround(dwellS * rateHz);
        for (long i = 0; i < ns + nd; ++i, ++k) {
            Sample s;
            s.t_s = k * dt;
            s.table_deg = th;
            s.rate_dps = rate(s.t_s, th);
            s.phase = phases ? (i < ns ? Phase::Settle : Phase::Dwell) : Phase::Unknown;
            s.position = pos;
            s.seq = static_cast<std::uint64_t>(k);
            out.push_back(s);
        }
        ++pos;
    }
    return out;
}

// Continuous rotation at rateDps for durationS.
template <class RateFn>
std::vector<Sample> continuousSamples(double rateDps, double durationS, double rateHz, RateFn&& rate) {
    std::vector<Sample> out;
    const long n = std::lround(durationS * rateHz);
    out.reserve(static_cast<size_t>(n));
    for (long k = 0; k < n; ++k) {
        Sample s;
        s.t_s = k / rateHz;
        s.table_deg = angles::wrap360(rateDps * s.t_s);
        s.rate_dps = rate(s.t_s, s.table_deg);
        s.seq = static_cast<std::uint64_t>(k);
        out.push_back(s);
    }
    return out;
}

inline double headingError(double estimate, double truth) {
    return angles::signedDifference(estimate, truth);
}

// True when the 95 % interval [lo, hi] (possibly wrapping across north) contains the truth.
inline bool covers(const HeadingEstimate& e, double truth) {
    const double half = 0.5 * angles::wrap360(e.ci95_high_deg - e.ci95_low_deg);
    return angles::absoluteDifference(e.heading_deg, truth) <= half + 1e-9 ||
           (e.ci95_high_deg == e.ci95_low_deg); // full circle
}

} // namespace nstest
