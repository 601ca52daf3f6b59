// The dwell means of every axis of a three-axis IMU over the dwells of the x rate (axes.h).
#include "core/math/northfinding/axes.h"
#include "core/math/northfinding/dwell_tracker.h"

#include <array>
#include <cmath>
#include <limits>

namespace northseek::northfinding {

namespace {

constexpr int kChannels = 6;

std::array<double, kChannels> channelValues(const Sample& s) {
    return {s.rate_dps, s.rate_y_dps, s.rate_z_dps, s.acc_x_g, s.acc_y_g, s.acc_z_g};
}

// Welford mean and variance of one channel over a dwell, its non-finite values skipped (a field the sensor
// dropped in one message); the time span is the dwell's, as for the x rate.
struct Accumulator {
    long n = 0;
    double mean = 0.0, m2 = 0.0;
    void add(double x) {
        if (!std::isfinite(x))
            return;
        ++n;
        const double d = x - mean;
        mean += d / static_cast<double>(n);
        m2 += d * (x - mean);
    }
};

} // namespace

ChannelMeans channelMeans(const std::vector<Sample>& samples, const DwellOptions& options) {
    ChannelMeans out;
    std::array<std::vector<PositionMean>*, kChannels> dest{&out.rate_x, &out.rate_y, &out.rate_z,
                                                           &out.acc_x,  &out.acc_y,  &out.acc_z};
    DwellTracker tracker(dwellRuleFor(samples), options);
    auto keep = [&](const std::optional<DwellSpan>& span) {
        if (!span || span->samples < 2)
            return;
        // The x rate's own mean is positionMeans()' exactly (dwellMean); the other channels alike.
        const PositionMean base = dwellMean(samples, *span);
        out.rate_x.push_back(base);
        std::array<Accumulator, kChannels> acc;
        for (std::size_t i = span->first; i <= span->last; ++i) {
            const auto v = channelValues(samples[i]);
            for (int c = 1; c < kChannels; ++c)
                acc[c].add(v[c]);
        }
        for (int c = 1; c < kChannels; ++c) {
            if (acc[c].n < 2)
                continue;
            PositionMean pm = base;
            pm.mean_rate_dps = acc[c].mean;
            const double n = static_cast<double>(acc[c].n);
            pm.sem_dps = std::sqrt(acc[c].m2 / (n - 1.0) / n);
            pm.samples = acc[c].n;
            pm.residual_dps = 0.0;
            dest[c]->push_back(pm);
        }
    };
    for (const Sample& s : samples)
        keep(tracker.push(s));
    keep(tracker.finish());
    return out;
}

std::vector<PositionMean> columnMeans(const std::vector<Sample>& samples, const std::vector<double>& values,
                                      const DwellOptions& options) {
    std::vector<PositionMean> out;
    if (values.size() != samples.size())
        return out;
    DwellTracker tracker(dwellRuleFor(samples), options);
    auto keep = [&](const std::optional<DwellSpan>& span) {
        if (!span || span->samples < 2)
            return;
        Accumulator acc;
        for (std::size_t i = span->first; i <= span->last; ++i)
            acc.add(values[i]);
        if (acc.n < 2)
            return;
        PositionMean pm = dwellMean(samples, *span);
        pm.mean_rate_dps = acc.mean;
        const double n = static_cast<double>(acc.n);
        pm.sem_dps = std::sqrt(acc.m2 / (n - 1.0) / n);
        pm.samples = acc.n;
        pm.residual_dps = 0.0;
        out.push_back(pm);
    };
    for (const Sample& s : samples)
        keep(tracker.push(s));
    keep(tracker.finish());
    return out;
}

} // namespace northseek::northfinding
