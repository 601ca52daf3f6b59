// Several single-axis gyros on one table as axes of the joint fit (table_gyros.h).
#include "core/analysis/table_gyros.h"
#include "core/analysis/imu_axes.h"

#include "core/math/allan/outliers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace northseek::analysis::detail {

namespace {

// The bound analyze() holds the x rate to (analysis.cpp kMaxRateDps): beyond it the column is in other
// units or garbage, and its squares would reach the fit as inf.
constexpr double kMaxRateDps = 1e6;

std::string checkGyro(const TableGyro& g, std::size_t rows, std::set<std::string>& seen) {
    if (g.name.empty())
        return "a table gyro without a name";
    if (g.name == "x" || g.name == "y" || g.name == "z")
        return "table gyro '" + g.name + "': x, y and z are the IMU's axes; give the gyro another name";
    if (!seen.insert(g.name).second)
        return "table gyro '" + g.name + "' is given twice";
    if (!std::isfinite(g.azimuth_deg))
        return "table gyro '" + g.name + "': its azimuth is not a number";
    if (g.rates_dps.size() != rows) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "table gyro '%s': %zu rates for %zu samples (one per row needed)",
                      g.name.c_str(), g.rates_dps.size(), rows);
        return buf;
    }
    for (std::size_t i = 0; i < rows; ++i)
        if (!(std::fabs(g.rates_dps[i]) <= kMaxRateDps)) {
            char buf[200];
            std::snprintf(
                buf, sizeof buf,
                "table gyro '%s': sample %zu has a rate of %.3g deg/s (not finite, or beyond |%.0e| "
                "deg/s: not in deg/s?)",
                g.name.c_str(), i, g.rates_dps[i], kMaxRateDps);
            return buf;
        }
    return {};
}

// Spikes replaced by the median of their block, as analysis.cpp does for the x rate (replaced, not removed:
// the column stays aligned with the samples). The sentence, or empty when there are none.
std::string despikeColumn(const std::string& name, std::vector<double>& rate) {
    const allan::SpikeOptions so;
    const allan::SpikeReport spikes = allan::findSpikes(rate.data(), rate.size(), so);
    if (spikes.indices.empty())
        return {};
    const std::vector<double> original = rate;
    for (std::size_t i : spikes.indices) {
        const std::size_t block = std::min(i / so.block, rate.size() / so.block - 1) * so.block;
        const std::size_t end = std::min(rate.size(), block + so.block);
        std::vector<double> local(original.begin() + static_cast<std::ptrdiff_t>(block),
                                  original.begin() + static_cast<std::ptrdiff_t>(end));
        std::nth_element(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(local.size() / 2),
                         local.end());
        rate[i] = local[local.size() / 2];
    }
    char buf[260];
    std::snprintf(buf, sizeof buf,
                  "gyro %s: %zu spike%s (more than %.3g deg/s from the local median, the largest %.3g deg/s) "
                  "replaced by the local median",
                  name.c_str(), spikes.indices.size(), spikes.indices.size() == 1 ? "" : "s",
                  spikes.threshold_dps, spikes.largest_dps);
    return buf;
}

} // namespace

std::string tableGyroAxes(const std::vector<Sample>& samples, const std::vector<TableGyro>& gyros,
                          const northfinding::DwellOptions& dwell, bool despike,
                          std::vector<northfinding::AxisInput>& axes, std::vector<std::string>& notes) {
    std::set<std::string> seen;
    for (const TableGyro& g : gyros) {
        if (std::string bad = checkGyro(g, samples.size(), seen); !bad.empty())
            return bad;
        northfinding::AxisInput a;
        a.name = g.name;
        a.azimuth_deg = g.azimuth_deg;
        if (despike) {
            std::vector<double> rates = g.rates_dps;
            if (std::string note = despikeColumn(g.name, rates); !note.empty()) {
                notes.push_back(std::move(note));
                a.means = northfinding::columnMeans(samples, rates, dwell);
            }
        }
        if (a.means.empty())
            a.means = northfinding::columnMeans(samples, g.rates_dps, dwell);
        if (g.noise) {
            std::string raised;
            a.noise = raisedToRun(*g.noise, northfinding::noiseFromDwells(a.means), &raised);
            if (!raised.empty())
                notes.push_back("gyro " + g.name +
                                " is noisier than its noise model: its weights use the run's " + raised);
        }
        axes.push_back(std::move(a));
    }
    return {};
}

} // namespace northseek::analysis::detail
