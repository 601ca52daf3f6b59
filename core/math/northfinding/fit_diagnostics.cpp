// What the residuals of the N-position fit say about its sigma, and what the drift model costs or risks, in
// sentences a user can act on.
#include "core/math/northfinding/fit_internal.h"
#include "core/math/units.h"

#include <Eigen/Dense>

#include <cmath>

namespace northseek::northfinding::detail {

using units::radToDeg;

namespace {

// Student-t 0.975 quantile (Cornish-Fisher expansion about the normal, good to ~1e-3 for dof >= 3).
double t975(int dof) {
    const double z = kZ95;
    if (dof <= 0)
        return z;
    const double n = dof, z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

// With the drift term: its cost in sigma against the same fit without it (whitened columns).
void addDriftCost(HeadingEstimate& e, const Weighting& w, const Eigen::Vector2d& grad,
                  const Eigen::MatrixXd& covBeta, double scale) {
    const Eigen::MatrixXd xr = w.xw.leftCols(3);
    const Eigen::Matrix3d covR = (xr.transpose() * xr).inverse() * scale;
    const double withDrift = std::sqrt(grad.dot(covBeta.topLeftCorner(2, 2) * grad));
    const double without = std::sqrt(grad.dot(covR.topLeftCorner(2, 2) * grad));
    if (without > 0.0 && withDrift / without > 1.05)
        e.diagnostics.push_back(fmt("the linear drift term costs %.0f %% in sigma on this plan (%.2f deg "
                                    "without it); a forward-then-back order avoids that cost",
                                    (withDrift / without - 1.0) * 100.0, radToDeg(without)));
}

// Without it: the heading shift per unmodelled drift of 1 deg/h, the LS projection of the time column onto
// the (c, s, bias) columns (weighted by 1/sem^2 when those weights were used).
void addDriftRisk(HeadingEstimate& e, const std::vector<PositionMean>& means, const FitOptions& options,
                  const FitDesign& d, const Weighting& w, const Eigen::Vector2d& grad) {
    const int n = d.n;
    Eigen::VectorXd tcol(n);
    Eigen::VectorXd wts = Eigen::VectorXd::Ones(n);
    for (int r = 0; r < n; ++r) {
        tcol(r) = (means[d.use[r]].t_mid_s - d.tbar) / units::secondsPerHour * units::degPerHToDegPerS(1.0);
        if (w.haveSem && !options.noise)
            wts(r) = 1.0 / (means[d.use[r]].sem_dps * means[d.use[r]].sem_dps);
    }
    const Eigen::MatrixXd xr = d.x.leftCols(3);
    const Eigen::MatrixXd xtw = xr.transpose() * wts.asDiagonal();
    const Eigen::Vector3d dir = (xtw * xr).ldlt().solve(xtw * tcol);
    const double shift = std::fabs(radToDeg(grad.dot(dir.head<2>())));
    if (shift > 0.1)
        e.diagnostics.push_back(
            fmt("drift not modelled: a linear bias drift of 1 deg/h would shift this "
                "heading by %.2f deg on this plan (use drift linear or a forward-then-back "
                "order)",
                shift));
}

} // namespace

std::string scaleByResiduals(const FitOptions& options, const Weighting& w, HeadingEstimate& e,
                             ResidualScale& out) {
    const int dof = e.dof;
    if (!options.noise && !w.haveSem) {
        // No per-position uncertainty at all: the residuals are the only noise estimate (Student t interval).
        if (dof < 1)
            return "no dwell standard errors and no degrees of freedom left: cannot give a sigma";
        out.scale = e.chi2_per_dof;
        out.z = t975(dof);
    } else if (w.fittedFlicker > 0.0) {
        // The flicker level was chosen to make chi2 / dof = 1: its scale is estimated, so a Student t
        // interval.
        out.z = t975(dof);
        e.diagnostics.push_back(fmt("residuals exceed the white noise of the dwells: sigma uses a bias "
                                    "instability of %.3g deg/h fitted to them",
                                    w.fittedFlicker));
    } else if (dof > 0) {
        // Residual-based inflation: with the white-noise SEM, correlated bias shows up as chi2/dof > 1. With
        // a noise model, inflate only beyond its 99 % chi-square bound (a mismatch of model and data).
        const double bound = options.noise ? 1.0 + 2.326 * std::sqrt(2.0 / dof) : 1.0;
        if (e.chi2_per_dof > bound) {
            out.scale = e.chi2_per_dof;
            if (options.noise)
                e.diagnostics.push_back(
                    fmt("residuals are %.1f x larger than the noise model predicts: sigma "
                        "inflated accordingly",
                        std::sqrt(e.chi2_per_dof)));
        }
    } else {
        e.sigma_basis = options.noise ? "noise model" : "white";
    }
    return {};
}

// A linear bias change D over one monotonic sweep biases psi by up to D / (pi A) (METHOD.md section 4); a
// forward-then-back order removes it. The gradient d psi / d(c, s) = (-s, c) / A^2 is in rad per deg/s.
void addDriftDiagnostics(HeadingEstimate& e, const std::vector<PositionMean>& means,
                         const FitOptions& options, const FitDesign& d, const Weighting& w,
                         const Eigen::VectorXd& beta, const Eigen::MatrixXd& covBeta, double scale) {
    const double c = beta(0), s = beta(1), a2 = c * c + s * s;
    if (!(a2 > 0.0))
        return;
    const Eigen::Vector2d grad(-s / a2, c / a2);
    if (d.driftTerms >= 1)
        addDriftCost(e, w, grad, covBeta, scale);
    else if (d.n >= 4)
        addDriftRisk(e, means, options, d, w, grad);
}

} // namespace northseek::northfinding::detail
