// IEEE Std 952 noise-model fit of an Allan curve (METHOD.md section 5).
//
// Model: AVAR(tau) = sum_{n=-2..2} C_n tau^n, C_n >= 0. Estimator: iteratively reweighted least squares with
// the variance of each point from its own edf, var(AVAR_i) = 2 AVAR_i^2 / edf_i, evaluated at the model (so
// low points do not pull the fit down); the non-negativity constraint by exhaustive search over the 31 active
// sets (exact NNLS for 5 unknowns).
//
// Uncertainty: the points of an overlapping Allan curve are strongly correlated (neighbours share most of
// their data), so (A^T W A)^-1 would claim far too much. We take the sandwich covariance of this very
// estimator, Cov(C) = L Cov(AVAR) L^T, L = (A^T W A)^-1 A^T W, with Cov(AVAR_i, AVAR_j) = rho_ij sigma_i
// sigma_j: sigma_i from the edf and rho_ij from the spectral formula for quadratic estimators of a Gaussian
// process,
//   cov(AVAR_i, AVAR_j) ~ (1/T) int_0^fh P_i(f) P_j(f) df,   P_i(f) = S_y(f) 2 sin^4(pi f tau_i) / (pi f
//   tau_i)^2,
// with the one-sided rate PSD S_y of the fitted model (h2 f^2 + h0 + h-1 / f + h-2 / f^2; IEEE 952 Annex C).
// Above f = 4 / tau_i the oscillating sin^4 is replaced by its mean 3/8 (sin^8 by 35/128 on the diagonal).
#include "core/math/allan/noise_fit.h"
#include "core/math/units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace northseek::allan {

namespace {

constexpr double pi = units::pi;
constexpr double ln2 = 0.69314718055994531;

struct Solve {
    bool ok = false;
    std::array<double, termCount> c{};
    std::array<bool, termCount> active{};
    double chi2 = std::numeric_limits<double>::infinity();
};

// Weighted LS on the columns in `mask`, scaled to unit norm first (tau^n spans 20 orders of magnitude).
Solve solveSubset(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, const Eigen::VectorXd& sigma,
                  unsigned mask) {
    Solve s;
    std::vector<int> cols;
    for (int n = 0; n < termCount; ++n)
        if (mask & (1u << n))
            cols.push_back(n);
    const Eigen::Index p = static_cast<Eigen::Index>(y.size());
    if (static_cast<Eigen::Index>(cols.size()) > p)
        return s;
    Eigen::MatrixXd aw(p, static_cast<Eigen::Index>(cols.size()));
    Eigen::VectorXd scale(static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) {
        const Eigen::Index kk = static_cast<Eigen::Index>(k);
        aw.col(kk) = a.col(cols[k]).cwiseQuotient(sigma);
        scale(kk) = aw.col(kk).norm();
        if (!(scale(kk) > 0.0))
            return s;
        aw.col(kk) /= scale(kk);
    }
    const Eigen::VectorXd yw = y.cwiseQuotient(sigma);
    const Eigen::VectorXd sol = aw.colPivHouseholderQr().solve(yw);
    for (std::size_t k = 0; k < cols.size(); ++k) {
        const double v = sol(static_cast<Eigen::Index>(k)) / scale(static_cast<Eigen::Index>(k));
        if (!(v >= 0.0) || !std::isfinite(v))
            return s;
        s.c[static_cast<std::size_t>(cols[k])] = v;
        s.active[static_cast<std::size_t>(cols[k])] = true;
    }
    Eigen::VectorXd cv(termCount);
    for (int n = 0; n < termCount; ++n)
        cv(n) = s.c[static_cast<std::size_t>(n)];
    s.chi2 = ((a * cv - y).cwiseQuotient(sigma)).squaredNorm();
    s.ok = true;
    return s;
}

// solveSubset with upper bounds: a coefficient above its bound is fixed there (its column moved to the
// right-hand side) and the rest re-solved, until none exceeds its bound.
Solve solveBounded(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, const Eigen::VectorXd& sigma,
                   unsigned mask, const std::array<double, termCount>& bound,
                   std::array<bool, termCount>& fixedOut) {
    std::array<bool, termCount> fixed{};
    Solve s;
    for (int pass = 0; pass <= termCount; ++pass) {
        Eigen::VectorXd rhs = y;
        unsigned freeMask = mask;
        for (int n = 0; n < termCount; ++n)
            if (fixed[static_cast<std::size_t>(n)]) {
                rhs -= a.col(n) * bound[static_cast<std::size_t>(n)];
                freeMask &= ~(1u << n);
            }
        if (freeMask == 0) {
            s = Solve{};
            s.ok = true;
        } else {
            s = solveSubset(a, rhs, sigma, freeMask);
        }
        if (!s.ok)
            return s;
        bool changed = false;
        for (int n = 0; n < termCount; ++n) {
            const auto k = static_cast<std::size_t>(n);
            if (fixed[k]) {
                s.c[k] = bound[k];
                s.active[k] = true;
            } else if (s.active[k] && s.c[k] > bound[k]) {
                fixed[k] = true;
                changed = true;
            }
        }
        if (!changed)
            break;
    }
    Eigen::VectorXd cv(termCount);
    for (int n = 0; n < termCount; ++n)
        cv(n) = s.c[static_cast<std::size_t>(n)];
    s.chi2 = ((a * cv - y).cwiseQuotient(sigma)).squaredNorm();
    fixedOut = fixed;
    return s;
}

Solve nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, const Eigen::VectorXd& sigma,
           const std::array<double, termCount>& bound, std::array<bool, termCount>& atBound) {
    Solve best;
    for (unsigned mask = 1; mask < (1u << termCount); ++mask) {
        std::array<bool, termCount> fixed{};
        Solve s = solveBounded(a, y, sigma, mask, bound, fixed);
        if (s.ok && s.chi2 < best.chi2 * (1.0 - 1e-12))
            atBound = fixed;
        // Prefer fewer terms when chi2 is equal to rounding (a zero coefficient is not a term).
        if (s.ok && s.chi2 < best.chi2 * (1.0 - 1e-12))
            best = s;
    }
    return best;
}

// Correlation matrix of the AVAR estimates at taus `tau` for the model with coefficients c (see the header
// comment). tau0 gives the Nyquist frequency; terms gives the record length behind each point.
Eigen::MatrixXd avarCorrelation(const std::vector<double>& tau, const std::array<double, termCount>& c,
                                double tau0) {
    const Eigen::Index p = static_cast<Eigen::Index>(tau.size());
    const double fh = 0.5 / tau0;
    const double h2 = c[Quantization] * 4.0 * pi * pi / (3.0 * fh);
    const double h0 = 2.0 * c[AngleRandomWalk];
    const double hm1 = c[BiasInstability] / (2.0 * ln2);
    const double hm2 = 3.0 * c[RateRandomWalk] / (2.0 * pi * pi);
    // Rate ramp is deterministic: it adds no estimation noise. If nothing random is left, use white FM.
    const bool none = !(h2 > 0.0 || h0 > 0.0 || hm1 > 0.0 || hm2 > 0.0);
    const double tauMax = *std::max_element(tau.begin(), tau.end());
    const double flo = 1e-3 / tauMax;
    constexpr double step = 0.01; // in ln f
    const int nf = static_cast<int>(std::ceil(std::log(fh / flo) / step)) + 1;
    // cov = sum_f P P^T over ~2,000 frequencies, a block of them at a time: the whole p x nf matrix would be
    // a few MB of fresh pages for a 100-point curve, which costs more to fault in than to multiply.
    constexpr int blockColumns = 128;
    Eigen::MatrixXd block(p, blockColumns); // P_i(f) * sqrt(weight)
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(p); // the same with the exact oscillation
    const double averagedFourth = std::sqrt(35.0 / 128.0) / (3.0 / 8.0);
    for (int k0 = 0; k0 < nf; k0 += blockColumns) {
        const int width = std::min(blockColumns, nf - k0);
        for (int col = 0; col < width; ++col) {
            const int k = k0 + col;
            const double f = flo * std::exp(step * k);
            const double w =
                (k == 0 || k == nf - 1 ? 0.5 : 1.0) * step * f; // trapezoid in ln f: df = f dln f
            const double s = none ? 1.0 : h2 * f * f + h0 + hm1 / f + hm2 / (f * f);
            const double scale = s * 2.0 * std::sqrt(w);
            for (Eigen::Index i = 0; i < p; ++i) {
                const double u = pi * f * tau[static_cast<std::size_t>(i)];
                const bool exact = u < 4.0 * pi;
                const double sn = exact ? std::sin(u) : 0.0;
                const double osc = exact ? (sn * sn) * (sn * sn) : 3.0 / 8.0;
                const double val = scale * osc / (u * u);
                block(i, col) = val;
                const double d = exact ? val : val * averagedFourth;
                diagonal(i) += d * d;
            }
        }
        const auto used = block.leftCols(width);
        cov.noalias() += used * used.transpose();
    }
    for (Eigen::Index i = 0; i < p; ++i)
        cov(i, i) = diagonal(i);
    Eigen::MatrixXd rho(p, p);
    for (Eigen::Index i = 0; i < p; ++i)
        for (Eigen::Index j = 0; j < p; ++j)
            rho(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
    return rho;
}

// Converts C_n (and its sigma) to the NoiseModel field of term n. Below one sigma (or at zero) the sigma is
// the value C_n + sigma would give: a 1-sigma detection limit rather than the (undefined) slope of sqrt at 0.
double termValue(int n, double cn) {
    using namespace units;
    const double v = std::sqrt(std::max(0.0, cn));
    switch (n) {
    case Quantization:
        return v / std::sqrt(3.0); // C_-2 = 3 Q^2
    case AngleRandomWalk:
        return degPerSqrtSToDegPerSqrtH(v); // C_-1 = N^2
    case BiasInstability:
        return degPerSToDegPerH(v / biasInstabilityFloorFactor); // C_0 = (0.664 B)^2
    case RateRandomWalk:
        return degPerSPerSqrtSToDegPerHPerSqrtH(v * std::sqrt(3.0)); // C_1 = K^2 / 3
    case RateRamp:
        return degPerS2ToDegPerH2(v * std::sqrt(2.0)); // C_2 = R^2 / 2
    }
    return 0.0;
}

double termSigma(int n, double cn, double sc) {
    if (!(sc > 0.0))
        return 0.0;
    if (cn > sc) // delta method: d sqrt(C) = dC / (2 sqrt(C))
        return termValue(n, cn) * sc / (2.0 * cn);
    return termValue(n, cn + sc) - termValue(n, cn);
}

void setField(NoiseModel& m, int n, double v) {
    switch (n) {
    case Quantization:
        m.quantization_deg = v;
        break;
    case AngleRandomWalk:
        m.arw_deg_per_sqrt_h = v;
        break;
    case BiasInstability:
        m.bias_instability_deg_per_h = v;
        break;
    case RateRandomWalk:
        m.rrw_deg_per_h_per_sqrt_h = v;
        break;
    case RateRamp:
        m.rate_ramp_deg_per_h2 = v;
        break;
    }
}

// Single-slope readout: the points whose local log-log slope is within 0.15 of `slope`; the line of that
// slope through them (least squares in log dev), evaluated at tauRead. Returns the ADEV value there.
SlopeReadout readSlope(const AllanCurve& c, double slope, double tauRead) {
    SlopeReadout r;
    const std::size_t p = c.tau.size();
    if (p < 3)
        return r;
    double sum = 0.0, tauSum = 0.0;
    int used = 0;
    for (std::size_t i = 0; i < p; ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(p - 1, i + 1);
        if (!(c.dev[a] > 0.0) || !(c.dev[b] > 0.0) || a == b)
            continue;
        const double local = std::log(c.dev[b] / c.dev[a]) / std::log(c.tau[b] / c.tau[a]);
        if (std::fabs(local - slope) < 0.15 && c.dev[i] > 0.0) {
            sum += std::log(c.dev[i]) - slope * std::log(c.tau[i]);
            tauSum += std::log(c.tau[i]);
            ++used;
        }
    }
    if (used == 0)
        return r;
    r.valid = true;
    r.value = std::exp(sum / used + slope * std::log(tauRead));
    r.tau_s = std::exp(tauSum / used);
    return r;
}

} // namespace

NoiseFit fitNoiseModel(const AllanCurve& curve, const FitOptions& options) {
    NoiseFit fit;
    fit.fittedKind = curve.kind;
    if (curve.kind != Deviation::OADEV && curve.kind != Deviation::ADEV && curve.kind != Deviation::TOTDEV) {
        fit.message =
            "the IEEE 952 model is defined for the Allan variance: fit an oadev, adev or totdev curve";
        return fit;
    }
    std::vector<double> tau, avar, edf, avarHigh;
    for (std::size_t i = 0; i < curve.tau.size(); ++i) {
        const double e = i < curve.edf.size() ? curve.edf[i] : 0.0;
        if (curve.dev[i] > 0.0 && std::isfinite(curve.dev[i]) && e >= options.minEdf) {
            tau.push_back(curve.tau[i]);
            avar.push_back(curve.dev[i] * curve.dev[i]);
            edf.push_back(e);
            // The point's upper confidence bound (its chi-square interval; else one edf sigma above).
            const double hi =
                i < curve.ciHigh.size() && curve.ciHigh[i] > curve.dev[i] ? curve.ciHigh[i] : 0.0;
            avarHigh.push_back(hi > 0.0 ? hi * hi : avar.back() * (1.0 + std::sqrt(2.0 / e)));
        }
    }
    // The fit range. An on-chip anti-alias / decimation filter averages the shortest clusters, so there the
    // curve falls more slowly than the white-noise tau^-1/2 (sigma sqrt(tau) rises), which no IEEE 952 term
    // does at short tau (quantization is steeper, white is -1/2): leave those leading points out, up to the
    // first pair with a local slope of -0.475 or steeper (a one-pole filter of time constant T gives about
    // -1/2 + 0.75 T / tau: within 0.025 of white from tau = 30 T on), if that comes in the first half of the
    // curve. Their
    // edf is the largest of the curve, so left in they would bend the whole fit.
    if (options.trimFilteredShortTaus) {
        std::size_t first = 0;
        const std::size_t half = tau.size() / 2;
        while (first + 1 < tau.size() && first < half &&
               std::log(avar[first + 1] / avar[first]) / (2.0 * std::log(tau[first + 1] / tau[first])) >
                   -0.475)
            ++first;
        if (first > 0 && first < half) {
            fit.excludedShortTaus = static_cast<int>(first);
            fit.excludedBelowTauS = tau[first];
            for (auto* v : {&tau, &avar, &edf, &avarHigh})
                v->erase(v->begin(), v->begin() + static_cast<long>(first));
        }
    }
    const Eigen::Index p = static_cast<Eigen::Index>(tau.size());
    if (p < 3) {
        fit.message =
            "the curve has " + std::to_string(p) + " usable points (with confidence intervals); need 3";
        return fit;
    }
    Eigen::MatrixXd a(p, termCount);
    Eigen::VectorXd y(p), sigma(p);
    for (Eigen::Index i = 0; i < p; ++i) {
        const double t = tau[static_cast<std::size_t>(i)];
        for (int n = 0; n < termCount; ++n)
            a(i, n) = std::pow(t, n - 2);
        y(i) = avar[static_cast<std::size_t>(i)];
        sigma(i) = y(i) * std::sqrt(2.0 / edf[static_cast<std::size_t>(i)]);
    }
    // C_n tau_i^n <= AVAR_i for every point (the other terms are non-negative), at the point's upper bound.
    // Held for the long-tau terms B, K, R only: a short-tau filter lowers the first points below every
    // power law (a negative, tau^-2-like deficit of about 1.5 N^2 T / tau^2 for a one-pole low-pass of time
    // constant T), so there the premise fails and a bound on Q or N would pull them down with it.
    std::array<double, termCount> bound;
    for (int n = 0; n < termCount; ++n) {
        double b = std::numeric_limits<double>::infinity();
        for (Eigen::Index i = 0; i < p && n >= BiasInstability; ++i)
            b = std::min(b, avarHigh[static_cast<std::size_t>(i)] / a(i, n));
        bound[static_cast<std::size_t>(n)] = b;
    }
    std::array<bool, termCount> atBound{};
    Solve s;
    for (int iter = 0; iter < 6; ++iter) {
        s = nnls(a, y, sigma, bound, atBound);
        if (!s.ok)
            break;
        Eigen::VectorXd cv(termCount);
        for (int n = 0; n < termCount; ++n)
            cv(n) = s.c[static_cast<std::size_t>(n)];
        const Eigen::VectorXd model = a * cv;
        for (Eigen::Index i = 0; i < p; ++i)
            sigma(i) = std::max(model(i), 1e-6 * y(i)) * std::sqrt(2.0 / edf[static_cast<std::size_t>(i)]);
    }
    if (!s.ok) {
        fit.message = "no non-negative combination of the five IEEE 952 terms fits this curve";
        return fit;
    }
    fit.ok = true;
    fit.c = s.c;
    fit.active = s.active;
    int activeCount = 0;
    for (bool b : s.active)
        activeCount += b ? 1 : 0;
    fit.chi2PerDof = p > activeCount ? s.chi2 / static_cast<double>(p - activeCount) : 0.0;

    // Sandwich covariance over all five terms (inactive ones give their detection limit), with the spectral
    // correlation of the points.
    const Eigen::MatrixXd rho = avarCorrelation(tau, s.c, curve.tau0);
    Eigen::MatrixXd cov = rho;
    for (Eigen::Index i = 0; i < p; ++i)
        for (Eigen::Index j = 0; j < p; ++j)
            cov(i, j) *= sigma(i) * sigma(j);
    auto sandwich = [&](const std::vector<int>& cols) {
        const Eigen::Index q = static_cast<Eigen::Index>(cols.size());
        Eigen::MatrixXd aw(p, q);
        Eigen::VectorXd scale(q);
        for (Eigen::Index k = 0; k < q; ++k) {
            aw.col(k) = a.col(cols[static_cast<std::size_t>(k)]).cwiseQuotient(sigma);
            scale(k) = aw.col(k).norm();
            aw.col(k) /= scale(k);
        }
        // L = (Aw^T Aw)^-1 Aw^T W^(1/2), Cov = L Cov L^T, then undo the column scaling.
        const Eigen::MatrixXd pinv = aw.completeOrthogonalDecomposition().pseudoInverse();
        Eigen::MatrixXd l = pinv * sigma.cwiseInverse().asDiagonal();
        Eigen::MatrixXd cc = l * cov * l.transpose();
        for (Eigen::Index i = 0; i < q; ++i)
            for (Eigen::Index j = 0; j < q; ++j)
                cc(i, j) /= scale(i) * scale(j);
        return cc;
    };
    std::vector<int> activeCols;
    for (int n = 0; n < termCount; ++n)
        if (s.active[static_cast<std::size_t>(n)])
            activeCols.push_back(n);
    const Eigen::MatrixXd covActive = sandwich(activeCols);
    for (std::size_t k = 0; k < activeCols.size(); ++k) {
        const Eigen::Index kk = static_cast<Eigen::Index>(k);
        fit.cSigma[static_cast<std::size_t>(activeCols[k])] = std::sqrt(std::max(0.0, covActive(kk, kk)));
    }
    for (int n = 0; n < termCount; ++n) {
        if (s.active[static_cast<std::size_t>(n)])
            continue;
        std::vector<int> cols = activeCols;
        cols.push_back(n);
        std::sort(cols.begin(), cols.end());
        if (static_cast<Eigen::Index>(cols.size()) > p)
            continue;
        const Eigen::MatrixXd cc = sandwich(cols);
        const auto idx = static_cast<Eigen::Index>(std::find(cols.begin(), cols.end(), n) - cols.begin());
        fit.cSigma[static_cast<std::size_t>(n)] = std::sqrt(std::max(0.0, cc(idx, idx)));
    }
    // Model error: chi2/dof beyond its 99 % bound (1 + 2.326 sqrt(2 / dof)) means the five terms do not
    // describe the curve within its noise; the terms are then known only to within that misfit, so every
    // sigma is widened by sqrt(chi2/dof) (the usual scale-factor rule, e.g. Birge ratio / PDG).
    fit.atBound = atBound;
    const int dof = static_cast<int>(p) - activeCount;
    if (dof > 0 && fit.chi2PerDof > 1.0 + 2.326 * std::sqrt(2.0 / dof)) {
        fit.sigmaWidening = std::sqrt(fit.chi2PerDof);
        for (double& v : fit.cSigma)
            v *= fit.sigmaWidening;
        fit.quality = "widened";
    } else {
        fit.quality = "good";
    }
    for (int n = 0; n < termCount; ++n) {
        const auto k = static_cast<std::size_t>(n);
        setField(fit.model, n, termValue(n, fit.c[k]));
        setField(fit.sigma, n, termSigma(n, fit.c[k], fit.cSigma[k]));
        fit.resolved[k] = fit.c[k] >= 2.0 * fit.cSigma[k] && fit.c[k] > 0.0;
        const double limit = atBound[k] ? bound[k] : fit.c[k] + 2.0 * fit.cSigma[k];
        setField(fit.upperLimit, n, fit.resolved[k] ? 0.0 : termValue(n, limit));
    }

    fit.tau = curve.tau;
    for (auto& v : fit.termDev)
        v.resize(curve.tau.size());
    fit.fittedDev.resize(curve.tau.size());
    for (std::size_t i = 0; i < curve.tau.size(); ++i) {
        const double t = curve.tau[i];
        for (int n = 0; n < termCount; ++n)
            fit.termDev[static_cast<std::size_t>(n)][i] =
                std::sqrt(fit.c[static_cast<std::size_t>(n)] * std::pow(t, n - 2));
        fit.fittedDev[i] = allanDeviation(fit.model, t);
    }

    using namespace units;
    fit.readQ = readSlope(curve, -1.0, std::sqrt(3.0)); // sqrt(3) Q / tau at tau = sqrt(3) is Q (deg)
    SlopeReadout nn = readSlope(curve, -0.5, 1.0);
    if (nn.valid)
        nn.value = degPerSqrtSToDegPerSqrtH(nn.value);
    fit.readN = nn;
    SlopeReadout k = readSlope(curve, 0.5, 3.0);
    if (k.valid)
        k.value = degPerSPerSqrtSToDegPerHPerSqrtH(k.value);
    fit.readK = k;
    SlopeReadout r = readSlope(curve, 1.0, std::sqrt(2.0));
    if (r.valid)
        r.value = degPerS2ToDegPerH2(r.value);
    fit.readR = r;
    // B: the flat minimum of the curve over 0.664.
    std::size_t iMin = 0;
    for (std::size_t i = 1; i < curve.dev.size(); ++i)
        if (curve.dev[i] < curve.dev[iMin])
            iMin = i;
    if (!curve.dev.empty()) {
        fit.readB.valid = iMin > 0 && iMin + 1 < curve.dev.size(); // a minimum at an end is no floor
        fit.readB.value = degPerSToDegPerH(curve.dev[iMin] / biasInstabilityFloorFactor);
        fit.readB.tau_s = curve.tau[iMin];
    }
    fit.message = "fitted " + std::to_string(p) + " points";
    if (fit.excludedShortTaus > 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "; %d points below tau = %.3g s excluded (flatter than white noise: on-chip filtering)",
                      fit.excludedShortTaus, fit.excludedBelowTauS);
        fit.message += buf;
    }
    static const char* names[termCount] = {"Q", "N", "B", "K", "R"};
    for (int n = 0; n < termCount; ++n)
        if (atBound[static_cast<std::size_t>(n)])
            fit.message += std::string("; ") + names[n] +
                           " held at the curve's own bound (C tau^n <= AVAR at every point)";
    if (fit.sigmaWidening > 1.0) {
        char buf[200];
        std::snprintf(
            buf, sizeof buf,
            "; chi2/dof %.3g: the IEEE 952 terms do not describe this curve within its noise, every "
            "sigma widened by %.3g",
            fit.chi2PerDof, fit.sigmaWidening);
        fit.message += buf;
    }
    return fit;
}

} // namespace northseek::allan
