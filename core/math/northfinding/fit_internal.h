#pragma once
// Private to core/math/northfinding: the steps of the N-position fit (estimateFit, fit.cpp), shared by
// fit_design.cpp, fit_weighting.cpp and fit_diagnostics.cpp.
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace northseek::northfinding::detail {

// The regression w_i = c cos(theta_i) - s sin(theta_i) + b0 [+ drift terms] [+ temperature] over the dwells.
struct FitDesign {
    std::vector<int> use; // indices into the means that enter the fit, ascending
    int n = 0;            // use.size()
    int driftTerms = 0;   // 0: none, 1: linear, 2: linear + quadratic
    int p = 0;            // columns: c, s, bias, the drift terms, temperature
    double tbar = 0.0;    // mean dwell mid-time, s: the origin of the time columns
    Eigen::MatrixXd x;    // n x p, unweighted
    Eigen::VectorXd y;    // the dwell means, deg/s
};

// Checks the dwells and builds the design; empty on success, else why the fit cannot be made.
std::string buildFitDesign(const std::vector<PositionMean>& means, const FitOptions& options, FitDesign& d);

// The whitened problem: xw = L^-1 x and yw = L^-1 y with Sigma = L L^T the covariance of the dwell means.
struct Weighting {
    Eigen::MatrixXd xw;
    Eigen::VectorXd yw;
    bool haveSem = true;        // every dwell in the fit has a finite, positive sem
    double fittedFlicker = 0.0; // deg/h, when the residuals set a bias-instability level
    std::string sigmaBasis;     // HeadingEstimate::sigma_basis
};

// Empty on success, else why the dwells cannot be weighted.
std::string whitenFit(const std::vector<PositionMean>& means, const FitOptions& options, const FitDesign& d,
                      Weighting& w);

// How the parameter covariance is scaled and which quantile makes the 95 % interval.
struct ResidualScale {
    double scale = 1.0;
    double z = kZ95;
};

// From e.dof and e.chi2_per_dof: the residual inflation (or the Student t interval when the noise level was
// estimated from the residuals), with its diagnostic; may set e.sigma_basis. Empty on success, else why no
// sigma can be given.
std::string scaleByResiduals(const FitOptions& options, const Weighting& w, HeadingEstimate& e,
                             ResidualScale& out);

// What the drift term costs on this plan, or what leaving it out risks (METHOD.md section 4).
void addDriftDiagnostics(HeadingEstimate& e, const std::vector<PositionMean>& means,
                         const FitOptions& options, const FitDesign& d, const Weighting& w,
                         const Eigen::VectorXd& beta, const Eigen::MatrixXd& covBeta, double scale);

} // namespace northseek::northfinding::detail
