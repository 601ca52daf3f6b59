#include "core/math/clock/local_angle_fit.h"
#include "core/math/robust.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace northseek::clock {

namespace {

using robust::kBiweight;
using robust::median;

constexpr double kMad = 1.4826; // median |residual| -> standard deviation, Gaussian errors
// Below this the readings' scatter is their quantization (GRBL reports 0.001 deg) and what a quadratic
// cannot follow of the drive's ripple over the window: a smaller scale would reject readings for those.
constexpr double kScaleFloorDeg = 0.01;
constexpr int kIterations = 8;

} // namespace

std::optional<LocalAngleFit> fitLocalAngle(const double* t, const double* deg, const double* timeUncS,
                                           std::size_t n, double t0, std::size_t minEachSide) {
    minEachSide = std::max<std::size_t>(minEachSide, 1);
    if (n < 2 * minEachSide || !std::isfinite(t0))
        return std::nullopt;
    // Small numbers: hours of rotation unwrap to 1e5 deg.
    const double u0 = deg[n / 2];
    std::vector<double> x(n), y(n), r(n), w(n, 1.0), prior(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = t[i] - t0;
        y[i] = deg[i] - u0;
    }
    // The prior weights, and which readings the start is made from: the precisely timed ones.
    std::vector<char> sharp(n, 1);
    if (timeUncS) {
        std::vector<double> finite;
        for (std::size_t i = 0; i < n; ++i)
            if (std::isfinite(timeUncS[i]) && timeUncS[i] >= 0.0)
                finite.push_back(timeUncS[i]);
        if (!finite.empty()) {
            const double typical = std::max(median(finite), 1e-9);
            std::size_t nSharp = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const double u = std::isfinite(timeUncS[i]) ? std::max(timeUncS[i], typical) : 1e300;
                prior[i] = (typical / u) * (typical / u);
                sharp[i] = u <= 2.0 * typical;
                nSharp += sharp[i];
            }
            if (nSharp < 2 * minEachSide)
                std::fill(sharp.begin(), sharp.end(), 1);
        }
    }
    // The track unwraps each reading by its predecessors, so a reading placed far off can put those after
    // it a whole turn away; here every reading goes to the turn nearest a robust line through the window
    // first: the median of the steps between consecutive readings (each at most 90 deg: a rate), anchored
    // at the median of the wrapped residuals from the reading nearest t0.
    {
        std::vector<double> steps;
        std::size_t prev = n;
        for (std::size_t i = 0; i < n; ++i) {
            if (!sharp[i])
                continue;
            if (prev < n) {
                const double dy = std::remainder(y[i] - y[prev], 360.0), dx = x[i] - x[prev];
                if (dx > 0.0 && std::fabs(dy) <= 90.0)
                    steps.push_back(dy / dx);
            }
            prev = i;
        }
        if (steps.empty())
            return std::nullopt;
        const double w0 = median(steps);
        std::size_t k0 = n;
        for (std::size_t i = 0; i < n; ++i)
            if (sharp[i] && (k0 == n || std::fabs(x[i]) < std::fabs(x[k0])))
                k0 = i;
        const double a0 = y[k0] - w0 * x[k0];
        std::vector<double> rs;
        for (std::size_t i = 0; i < n; ++i)
            if (sharp[i])
                rs.push_back(std::remainder(y[i] - a0 - w0 * x[i], 360.0));
        const double a = a0 + median(rs);
        for (std::size_t i = 0; i < n; ++i)
            y[i] -= 360.0 * std::round((y[i] - a - w0 * x[i]) / 360.0);
    }
    // Theil-Sen start over at most 32 evenly strided readings (496 pairs): a median of slopes, which half of
    // the readings can be wrong without moving.
    std::vector<std::size_t> pick;
    for (std::size_t i = 0; i < n; ++i)
        if (sharp[i])
            pick.push_back(i);
    const std::size_t stride = std::max<std::size_t>(1, pick.size() / 32);
    std::vector<double> slopes;
    for (std::size_t a = 0; a < pick.size(); a += stride)
        for (std::size_t b = a + stride; b < pick.size(); b += stride)
            if (x[pick[b]] > x[pick[a]])
                slopes.push_back((y[pick[b]] - y[pick[a]]) / (x[pick[b]] - x[pick[a]]));
    if (slopes.empty())
        return std::nullopt;
    Eigen::Vector3d beta(0.0, median(slopes), 0.0);
    std::vector<double> r0;
    for (std::size_t i : pick)
        r0.push_back(y[i] - beta(1) * x[i]);
    beta(0) = median(r0);
    double scale = kScaleFloorDeg;
    for (int it = 0; it < kIterations; ++it) {
        std::vector<double> absr;
        for (std::size_t i = 0; i < n; ++i) {
            r[i] = y[i] - (beta(0) + beta(1) * x[i] + beta(2) * x[i] * x[i]);
            if (sharp[i])
                absr.push_back(std::fabs(r[i]));
        }
        // The scale from the start line's residuals and once more from the first quadratic's, then held:
        // re-estimated on every pass it shrinks onto whichever readings the fit already follows best and
        // rejects the rest.
        if (it < 2)
            scale = std::max(kMad * median(absr), kScaleFloorDeg);
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < n; ++i) {
            const double z = r[i] / (kBiweight * scale);
            w[i] = std::fabs(z) < 1.0 ? prior[i] * (1.0 - z * z) * (1.0 - z * z) : 0.0;
            const Eigen::Vector3d h(1.0, x[i], x[i] * x[i]);
            a += w[i] * h * h.transpose();
            v += w[i] * y[i] * h;
        }
        Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
        if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12))
            return std::nullopt;
        const Eigen::Vector3d next = ldlt.solve(v);
        const bool settled = (next - beta).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + beta.cwiseAbs().maxCoeff());
        beta = next;
        if (settled)
            break;
    }
    LocalAngleFit f;
    std::size_t before = 0, after = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (w[i] > 0.0) {
            ++f.used;
            before += x[i] < 0.0;
            after += x[i] > 0.0;
        } else {
            ++f.rejected;
        }
    }
    if (before < minEachSide || after < minEachSide)
        return std::nullopt;
    f.deg = u0 + beta(0);
    f.rateDps = beta(1);
    f.accelDps2 = 2.0 * beta(2);
    f.scaleDeg = scale;
    return f;
}

} // namespace northseek::clock
