#include "core/math/northfinding/table_segments.h"
#include "core/math/angles.h"
#include "core/math/robust.h"
#include "core/math/units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace northseek::northfinding::detail {

namespace {

using robust::kBiweight;
using robust::median;

// The scale of the angles' errors from the lower quartile of |residual| (0.3186 sigma for Gaussian errors),
// not the median: through a loaded host at --accel 200 nearly half the angles of a stretch can be wrong, and
// a median of |residual| then measures those instead of the good ones.
constexpr double kQuartileOfAbsNormal = 0.3186;
double lowerQuartile(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    auto q = v.begin() + static_cast<long>(v.size() / 4);
    std::nth_element(v.begin(), q, v.end());
    return *q;
}

constexpr double kBlockS = 1.0;       // the blocks the rate is read over
constexpr std::size_t kMinBlock = 8;  // samples a block needs for its rate
constexpr std::size_t kMinBlocks = 5; // blocks a steady segment needs
// The run of one direction ends where this many blocks in a row turn the other way (a reversal); anything
// else on the way (a cluster of wrong angles, a hole) is bridged, and the run's fit sorts it out.
constexpr std::size_t kReversalBlocks = 3;
constexpr double kMinRateDps = 0.05;    // slower is not a rotation
constexpr double kScaleFloorDeg = 0.02; // below: the angles' quantization and the drive's own wobble
constexpr double kSteadyRunS = 1.0;     // a segment's ramp ends where its angles stay on the fit this long
constexpr double kMaxOffShare = 0.7;    // more off the fit than this: not one steady turning

struct Block {
    std::size_t a = 0, b = 0; // samples [a, b)
    double rate = 0.0;
    bool ok = false;
};

// Theil-Sen slope over at most 16 evenly strided samples of [a, b): a median of pairwise slopes, which
// nearly a third of the block's angles can be wrong without moving.
double blockRate(const std::vector<const Sample*>& use, const std::vector<double>& u, std::size_t a,
                 std::size_t b) {
    const std::size_t stride = std::max<std::size_t>(1, (b - a) / 16);
    std::vector<double> s;
    for (std::size_t i = a; i < b; i += stride)
        for (std::size_t j = i + stride; j < b; j += stride)
            if (use[j]->t_s > use[i]->t_s)
                s.push_back((u[j] - u[i]) / (use[j]->t_s - use[i]->t_s));
    return median(s);
}

// Fits the segment [a, b) at the rate `rate0` (its blocks' median) and cleans its angles into `out`.
void fitSegment(const std::vector<const Sample*>& use, const std::vector<double>& u, std::size_t a,
                std::size_t b, double rate0, CleanedAngles* out, double* scaleOut) {
    const std::size_t n = b - a;
    const std::size_t mid = a + n / 2;
    const double tc = use[mid]->t_s, uc = u[mid];
    std::vector<double> x(n), y(n);
    for (std::size_t k = 0; k < n; ++k) {
        x[k] = use[a + k]->t_s - tc;
        y[k] = u[a + k] - uc;
    }
    // The start: the median rate and the median wrapped offset; every angle then to the turn nearest the line
    // (a hole in the stream, or an angle far off, may have unwrapped it by whole turns).
    std::vector<double> r(n);
    for (std::size_t k = 0; k < n; ++k)
        r[k] = std::remainder(y[k] - rate0 * x[k], 360.0);
    const double c0 = median(r);
    for (std::size_t k = 0; k < n; ++k)
        y[k] -= 360.0 * std::round((y[k] - c0 - rate0 * x[k]) / 360.0);
    // The drive's once-per-revolution ripple, when the segment turns at least once (else it is the line).
    const bool harmonic = std::fabs(rate0) * (x.back() - x.front()) >= 360.0;
    const int p = harmonic ? 4 : 2;
    Eigen::Vector4d beta(c0, rate0, 0.0, 0.0);
    auto model = [&](std::size_t k, double* h) {
        const double th = units::degToRad(uc + c0 + rate0 * x[k]);
        h[0] = 1.0;
        h[1] = x[k];
        h[2] = std::cos(th);
        h[3] = std::sin(th);
    };
    double scale = kScaleFloorDeg;
    double h[4];
    for (int it = 0; it < 8; ++it) {
        for (std::size_t k = 0; k < n; ++k) {
            model(k, h);
            double f = 0.0;
            for (int j = 0; j < p; ++j)
                f += h[j] * beta(j);
            r[k] = std::fabs(y[k] - f);
        }
        scale = std::max(lowerQuartile(r) / kQuartileOfAbsNormal, kScaleFloorDeg);
        Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
        Eigen::Vector4d v = Eigen::Vector4d::Zero();
        for (std::size_t k = 0; k < n; ++k) {
            const double z = r[k] / (kBiweight * scale);
            if (z >= 1.0)
                continue;
            const double w = (1.0 - z * z) * (1.0 - z * z);
            model(k, h);
            for (int i = 0; i < p; ++i) {
                v(i) += w * h[i] * y[k];
                for (int j = 0; j < p; ++j)
                    m(i, j) += w * h[i] * h[j];
            }
        }
        Eigen::LDLT<Eigen::MatrixXd> ldlt(m.topLeftCorner(p, p));
        if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12))
            return; // nothing to clean against: the angles stay as measured
        const Eigen::VectorXd next = ldlt.solve(v.head(p));
        const double change = (next - beta.head(p)).cwiseAbs().maxCoeff();
        beta.head(p) = next;
        if (change < 1e-9)
            break;
    }
    std::vector<double> fit(n);
    std::vector<char> off(n);
    std::size_t nOff = 0;
    for (std::size_t k = 0; k < n; ++k) {
        model(k, h);
        fit[k] = 0.0;
        for (int j = 0; j < p; ++j)
            fit[k] += h[j] * beta(j);
        off[k] = std::fabs(y[k] - fit[k]) > kBiweight * scale;
        nOff += off[k];
    }
    // A segment this much off its own line did not turn at one speed (or its angles are mostly wrong): the
    // angles stay as measured.
    if (static_cast<double>(nOff) > kMaxOffShare * static_cast<double>(n))
        return;
    // Each end, up to the first kSteadyRunS in which most angles are on the fit, is the ramp into or out of
    // the segment (on a ramp none are; wrong angles elsewhere are a minority of any second).
    std::vector<std::size_t> onBefore(n + 1, 0); // angles on the fit among [0, k)
    for (std::size_t k = 0; k < n; ++k)
        onBefore[k + 1] = onBefore[k] + (off[k] ? 0 : 1);
    auto endZone = [&](bool fromStart) {
        std::size_t lo = 0, hi = 0; // the window [lo, hi) in steps from this end
        auto at = [&](std::size_t m) { return fromStart ? m : n - 1 - m; };
        for (lo = 0; lo < n; ++lo) {
            while (hi < n && std::fabs(use[a + at(hi)]->t_s - use[a + at(lo)]->t_s) < kSteadyRunS)
                ++hi;
            if (hi == n && std::fabs(use[a + at(n - 1)]->t_s - use[a + at(lo)]->t_s) < kSteadyRunS)
                return n; // no full window left
            const std::size_t i0 = std::min(at(lo), at(hi - 1)), i1 = std::max(at(lo), at(hi - 1)) + 1;
            if (2 * (onBefore[i1] - onBefore[i0]) > i1 - i0) {
                while (lo < n && off[at(lo)]) // the ramp's last part, inside the window
                    ++lo;
                return lo; // samples [0, lo) from this end are the ramp
            }
        }
        return n;
    };
    const std::size_t head = endZone(true), tail = endZone(false);
    for (std::size_t k = 0; k < n; ++k) {
        if (k < head || n - 1 - k < tail) {
            out->ramp[a + k] = 1; // the whole ramp, on the fit or not: its rate is not the segment's
        } else if (off[k]) {
            out->table_deg[a + k] = angles::wrap360(uc + fit[k]);
            ++out->replaced;
        }
    }
    out->inSegments += n;
    ++out->segments;
    *scaleOut = scale;
}

} // namespace

CleanedAngles cleanTableAngles(const std::vector<const Sample*>& use) {
    CleanedAngles out;
    const std::size_t n = use.size();
    out.table_deg.resize(n);
    out.ramp.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        out.table_deg[i] = use[i]->table_deg;
    if (n < kMinBlock * kMinBlocks)
        return out;
    std::vector<double> u(n);
    u[0] = use[0]->table_deg;
    for (std::size_t i = 1; i < n; ++i)
        u[i] = u[i - 1] + angles::signedDifference(use[i]->table_deg, use[i - 1]->table_deg);
    std::vector<Block> blocks;
    for (std::size_t a = 0; a < n;) {
        std::size_t b = a + 1;
        while (b < n && use[b]->t_s < use[a]->t_s + kBlockS && use[b]->t_s - use[b - 1]->t_s < kBlockS)
            ++b;
        Block bl;
        bl.a = a;
        bl.b = b;
        bl.ok = b - a >= kMinBlock;
        if (bl.ok)
            bl.rate = blockRate(use, u, a, b);
        blocks.push_back(bl);
        a = b;
    }
    // Segments: runs of blocks turning one way (a block's rate of the same sign, between half and 1.5 times
    // the typical rate), up to a reversal. One line is fitted through each run: a table driven at one
    // commanded speed keeps it (a crystal-timed drive) for as long as it turns that way, so every angle of
    // the run, however many, takes part.
    std::vector<double> absRates;
    for (const Block& bl : blocks)
        if (bl.ok)
            absRates.push_back(std::fabs(bl.rate));
    const double typical = median(absRates);
    auto turning = [&](const Block& bl, double sign) {
        return bl.ok && bl.rate * sign >= 0.5 * typical &&
               bl.rate * sign <= 1.5 * typical; // a rate 3x the typical is an angle gone wrong
    };
    std::vector<char> inSeg(n, 0);
    std::size_t largest = 0;
    for (std::size_t k = 0; k < blocks.size();) {
        const double sign = blocks[k].rate >= 0.0 ? 1.0 : -1.0;
        if (!(typical >= kMinRateDps) || !turning(blocks[k], sign)) {
            ++k;
            continue;
        }
        std::vector<double> rates{blocks[k].rate};
        std::size_t last = k, opposite = 0;
        for (std::size_t j = k + 1; j < blocks.size() && opposite < kReversalBlocks; ++j) {
            if (turning(blocks[j], sign)) {
                last = j;
                opposite = 0;
                rates.push_back(blocks[j].rate);
            } else if (turning(blocks[j], -sign)) {
                ++opposite;
            } else {
                opposite = 0; // neither way: a ramp, a stop or angles gone wrong; the fit sorts them out
            }
        }
        if (last + 1 - k >= kMinBlocks) {
            const std::size_t a = blocks[k].a, b = blocks[last].b;
            double scale = 0.0;
            fitSegment(use, u, a, b, median(rates), &out, &scale);
            std::fill(inSeg.begin() + static_cast<long>(a), inSeg.begin() + static_cast<long>(b), 1);
            if (b - a > largest) {
                largest = b - a;
                out.scatterDeg = scale;
            }
        }
        k = last + 1;
    }
    // Once steady segments are found, what lies between them is acceleration (or angles too wrong to read a
    // rate from): left out, as the ramps are.
    if (out.segments > 0)
        for (std::size_t i = 0; i < n; ++i)
            if (!inSeg[i])
                out.ramp[i] = 1;
    return out;
}

} // namespace northseek::northfinding::detail
