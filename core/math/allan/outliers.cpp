// Robust spike detection against block medians (outliers.h).
#include "core/math/allan/outliers.h"
#include "core/math/parallel_for.h"

#include <algorithm>
#include <cmath>

namespace northseek::allan {

namespace {

// The k-th smallest of a[0, n) (a is reordered), for the block medians: quickselect whose partition passes
// have no data-dependent branch (a swap every step, the boundary moved by the comparison), which on noise
// (every comparison a coin toss) is ~3x std::nth_element's mispredicted branches. The order statistic is
// one value, so the result is nth_element's exactly. Each round splits off the values below the pivot, then
// those equal to it (quantized rates repeat a lot), so it always shrinks. Finite values only.
double kthSmallest(double* a, std::size_t n, std::size_t k) {
    std::size_t lo = 0, hi = n;
    for (int round = 0; hi - lo > 12; ++round) {
        if (round == 64) { // input built to defeat the median of three: introselect's guarantee instead
            std::nth_element(a + lo, a + k, a + hi);
            return a[k];
        }
        const double x = a[lo], y = a[lo + (hi - lo) / 2], z = a[hi - 1];
        const double p = std::max(std::min(x, y), std::min(std::max(x, y), z)); // median of three
        std::size_t lt = lo;
        for (std::size_t j = lo; j < hi; ++j) {
            const double v = a[j];
            a[j] = a[lt];
            a[lt] = v;
            lt += v < p;
        }
        if (k < lt) {
            hi = lt;
            continue;
        }
        std::size_t eq = lt;
        for (std::size_t j = lt; j < hi; ++j) {
            const double v = a[j];
            a[j] = a[eq];
            a[eq] = v;
            eq += v == p;
        }
        if (k < eq)
            return p;
        lo = eq;
    }
    for (std::size_t i = lo + 1; i < hi; ++i) { // insertion sort of the last few
        const double v = a[i];
        std::size_t j = i;
        for (; j > lo && a[j - 1] > v; --j)
            a[j] = a[j - 1];
        a[j] = v;
    }
    return a[k];
}

// The k-th smallest of v (reordered): kthSmallest when every value has a rank, else nth_element's answer.
double orderStatistic(std::vector<double>& v, std::size_t k) {
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
        return kthSmallest(v.data(), v.size(), k);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

} // namespace

SpikeReport findSpikes(const double* rates, std::size_t n, const SpikeOptions& options) {
    SpikeReport report;
    const std::size_t block = std::max<std::size_t>(5, options.block);
    if (n < block)
        return report;
    // Block medians; the last partial block joins the one before it.
    const std::size_t blocks = n / block;
    std::vector<double> level(blocks);
    // On all cores, in stretches of blocks: each median is its own block's, so the result does not depend
    // on the thread count (a 25 M-sample record has 250,000 blocks: a quarter of `allan`'s time on one core).
    const unsigned threads = n < 200000 ? 1u : hardwareThreads();
    constexpr std::size_t perTask = 4096;
    parallelFor((blocks + perTask - 1) / perTask, threads, [&](std::size_t task) {
        std::vector<double> scratch;
        scratch.reserve(2 * block);
        for (std::size_t b = task * perTask; b < std::min(blocks, (task + 1) * perTask); ++b) {
            const std::size_t lo = b * block, hi = b + 1 == blocks ? n : lo + block;
            scratch.assign(rates + lo, rates + hi);
            level[b] = orderStatistic(scratch, scratch.size() / 2); // a NaN block: nth_element's answer
        }
    });
    auto levelOf = [&](std::size_t i) { return level[std::min(i / block, blocks - 1)]; };
    // MAD over at most ~1 M deviations (every k-th sample): enough for 0.1 % precision, O(n) either way.
    const std::size_t stride = std::max<std::size_t>(1, n / 1000000);
    std::vector<double> dev; // the sample of |rate - block median|
    dev.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride)
        if (std::isfinite(rates[i]))
            dev.push_back(std::fabs(rates[i] - levelOf(i)));
    if (dev.empty())
        return report;
    report.robust_sigma = 1.4826 * orderStatistic(dev, dev.size() / 2);
    const double q999 =
        orderStatistic(dev, static_cast<std::size_t>(0.999 * static_cast<double>(dev.size() - 1)));
    report.threshold_dps =
        std::max(options.threshold_sigma * report.robust_sigma, options.quantile_factor * q999);
    if (!(report.threshold_dps > 0.0)) // quantized output stuck on one value: no yardstick
        return report;
    // The scan in as many stretches as threads, each its own list, joined in order: indices stay ascending.
    struct Found {
        std::vector<std::size_t> indices;
        double largest = 0.0;
    };
    std::vector<Found> found(threads);
    parallelFor(threads, threads, [&](std::size_t t) {
        const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
        // Block by block: one level for a run of samples, not a division per sample.
        for (std::size_t i = lo; i < hi;) {
            const std::size_t b = std::min(i / block, blocks - 1);
            const std::size_t stop = std::min(hi, b + 1 == blocks ? n : (b + 1) * block);
            const double lv = level[b];
            for (; i < stop; ++i) {
                const double d = std::fabs(rates[i] - lv);
                if (d > report.threshold_dps || !std::isfinite(rates[i])) {
                    found[t].indices.push_back(i);
                    if (std::isfinite(d))
                        found[t].largest = std::max(found[t].largest, d);
                }
            }
        }
    });
    for (const Found& f : found) {
        report.indices.insert(report.indices.end(), f.indices.begin(), f.indices.end());
        report.largest_dps = std::max(report.largest_dps, f.largest);
    }
    return report;
}

} // namespace northseek::allan
