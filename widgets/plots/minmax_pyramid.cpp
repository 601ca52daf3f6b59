#include "widgets/plots/minmax_pyramid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace northseek::widgets {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

MinMaxPyramid::MinMaxPyramid(int channels) : channels_(static_cast<std::size_t>(std::max(1, channels))) {}

void MinMaxPyramid::clear() {
    t_.clear();
    t_.shrink_to_fit();
    for (Channel& c : channels_) {
        c.y.clear();
        c.y.shrink_to_fit();
        c.levels.clear();
    }
}

void MinMaxPyramid::reserve(std::size_t n) {
    t_.reserve(n);
    for (Channel& c : channels_)
        c.y.reserve(n);
}

void MinMaxPyramid::pushBlock(Channel& c, std::size_t level, float lo, float hi) {
    // Each completed block may complete its parent: a binary counter carried up the levels.
    while (true) {
        if (c.levels.size() <= level)
            c.levels.emplace_back();
        Level& l = c.levels[level];
        l.lo.push_back(lo);
        l.hi.push_back(hi);
        if (l.lo.size() % 2 != 0)
            return;
        const std::size_t n = l.lo.size();
        lo = std::min(l.lo[n - 2], l.lo[n - 1]);
        hi = std::max(l.hi[n - 2], l.hi[n - 1]);
        ++level;
    }
}

bool MinMaxPyramid::append(double t, const double* values) {
    if (!t_.empty() && !(t >= t_.back()))
        return false;
    t_.push_back(t);
    const bool blockDone = t_.size() % blockSize == 0;
    for (std::size_t k = 0; k < channels_.size(); ++k) {
        Channel& c = channels_[k];
        c.y.push_back(static_cast<float>(values[k]));
        if (blockDone) {
            float lo = kInf, hi = -kInf;
            for (std::size_t i = c.y.size() - blockSize; i < c.y.size(); ++i) {
                const float v = c.y[i];
                if (v == v) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
            pushBlock(c, 0, lo, hi);
        }
    }
    return true;
}

std::pair<std::size_t, std::size_t> MinMaxPyramid::indexRange(double t0, double t1) const {
    const auto first = std::lower_bound(t_.begin(), t_.end(), t0);
    const auto last = std::upper_bound(first, t_.end(), t1);
    return {static_cast<std::size_t>(first - t_.begin()), static_cast<std::size_t>(last - t_.begin())};
}

bool MinMaxPyramid::minMax(int channel, std::size_t i, std::size_t j, double& lo, double& hi) const {
    const Channel& c = channels_[static_cast<std::size_t>(channel)];
    j = std::min(j, c.y.size());
    float l = kInf, h = -kInf;
    auto take = [&](float a, float b) {
        l = std::min(l, a);
        h = std::max(h, b);
    };
    // Raw samples up to the first block boundary and back from the last one, then whole blocks, climbing a
    // level whenever the range is aligned to the next block size (like a segment-tree query).
    while (i < j && i % blockSize != 0) {
        const float v = c.y[i++];
        if (v == v)
            take(v, v);
    }
    while (j > i && j % blockSize != 0) {
        const float v = c.y[--j];
        if (v == v)
            take(v, v);
    }
    std::size_t bi = i / blockSize, bj = j / blockSize, level = 0;
    while (bi < bj) {
        const Level& lv = c.levels[level];
        if (bi & 1u) {
            take(lv.lo[bi], lv.hi[bi]);
            ++bi;
        }
        if (bj & 1u) {
            --bj;
            take(lv.lo[bj], lv.hi[bj]);
        }
        bi >>= 1;
        bj >>= 1;
        ++level;
    }
    if (!(l <= h))
        return false;
    lo = l;
    hi = h;
    return true;
}

void MinMaxPyramid::decimate(int channel, double t0, double t1, int columns, std::vector<double>& keys,
                             std::vector<double>& values) const {
    keys.clear();
    values.clear();
    if (t_.empty() || columns <= 0 || !(t1 > t0) || channel < 0 || channel >= channels())
        return;
    const std::vector<float>& y = channels_[static_cast<std::size_t>(channel)].y;
    const auto [a, b] = indexRange(t0, t1);
    const std::size_t n = t_.size();
    auto raw = [&](std::size_t i) {
        keys.push_back(t_[i]);
        values.push_back(static_cast<double>(y[i]));
    };
    const std::size_t cols = static_cast<std::size_t>(columns);
    if (b - a <= 2 * cols) {
        keys.reserve(b - a + 2);
        values.reserve(b - a + 2);
        for (std::size_t i = a > 0 ? a - 1 : a; i < std::min(n, b + 1); ++i)
            raw(i);
        return;
    }
    keys.reserve(2 * cols + 2);
    values.reserve(2 * cols + 2);
    if (a > 0)
        raw(a - 1);
    const double dt = (t1 - t0) / static_cast<double>(columns);
    std::size_t idx = a;
    for (std::size_t c = 0; c < cols && idx < b; ++c) {
        const double tEnd = t0 + static_cast<double>(c + 1) * dt;
        const std::size_t end =
            c + 1 == cols
                ? b
                : static_cast<std::size_t>(std::lower_bound(t_.begin() + static_cast<long>(idx),
                                                            t_.begin() + static_cast<long>(b), tEnd) -
                                           t_.begin());
        if (end > idx) {
            const double key = t0 + (static_cast<double>(c) + 0.5) * dt;
            double lo = 0.0, hi = 0.0;
            if (minMax(channel, idx, end, lo, hi)) {
                keys.push_back(key);
                values.push_back(lo);
                keys.push_back(key);
                values.push_back(hi);
            } else {
                keys.push_back(key);
                values.push_back(kNaN);
            }
        }
        idx = end;
    }
    if (b < n)
        raw(b);
}

} // namespace northseek::widgets
