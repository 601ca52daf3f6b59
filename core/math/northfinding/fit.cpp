// The N-position least-squares fit (METHOD.md section 3): the paper's sine fit with the covariance of the
// dwell means, an optional drift / temperature model, and a sigma the residuals can only widen.
#include "core/math/northfinding/fit_internal.h"

#include <Eigen/Dense>

#include <cmath>
#include <optional>

namespace northseek::northfinding {

using detail::invalid;

namespace {

struct Solution {
    Eigen::VectorXd beta;
    Eigen::MatrixXd covBeta; // (Xw^T Xw)^-1, before any residual scaling
    double chi2 = 0.0;       // whitened residual sum of squares
};

// By SVD, so that a design whose drift or temperature column mimics the sine is refused, not solved.
std::optional<Solution> solveWhitened(const detail::Weighting& w) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(w.xw, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto sv = svd.singularValues();
    if (!(sv(sv.size() - 1) > 1e-9 * sv(0)))
        return std::nullopt;
    Solution sol;
    sol.beta = svd.solve(w.yw);
    const Eigen::MatrixXd vinv = sv.cwiseInverse().asDiagonal() * svd.matrixV().transpose();
    sol.covBeta = vinv.transpose() * vinv;
    const Eigen::VectorXd rw = w.yw - w.xw * sol.beta;
    sol.chi2 = rw.squaredNorm();
    return sol;
}

// Every dwell goes back out, the ones left out of the fit included; residuals are against the fitted model.
void recordPositions(HeadingEstimate& e, const std::vector<PositionMean>& means, const FitOptions& options,
                     const detail::FitDesign& d, const Eigen::VectorXd& beta) {
    e.total_time_s = 0.0;
    const Eigen::VectorXd fitted = d.x * beta;
    e.positions = means;
    for (int r = 0; r < d.n; ++r)
        e.positions[d.use[r]].residual_dps = d.y(r) - fitted(r);
    for (int i : d.use)
        e.total_time_s += means[i].duration_s;
    if (!options.excluded_positions.empty())
        e.diagnostics.push_back(std::to_string(means.size() - d.use.size()) +
                                " position(s) excluded from the fit");
}

} // namespace

HeadingEstimate estimateFit(const std::vector<PositionMean>& means, const FitOptions& options) {
    const std::string method = "fit";
    if (std::isfinite(options.latitude_deg)) {
        if (auto msg = validateLatitude(options.latitude_deg); !msg.empty())
            return invalid(method, msg);
    }
    if (means.empty())
        return invalid(method, "no dwell data (no samples with phase dwell or a constant table angle)");
    detail::FitDesign d;
    if (std::string err = detail::buildFitDesign(means, options, d); !err.empty())
        return invalid(method, err);
    detail::Weighting w;
    if (std::string err = detail::whitenFit(means, options, d, w); !err.empty())
        return invalid(method, err);
    std::optional<Solution> sol = solveWhitened(w);
    if (!sol)
        return invalid(method,
                       "the design is singular: the drift/temperature terms cannot be told apart from the "
                       "heading with these positions (use drift none or more positions)");

    HeadingEstimate e;
    e.method = method;
    e.sigma_basis = w.sigmaBasis;
    e.dof = d.n - d.p;
    e.chi2_per_dof = e.dof > 0 ? sol->chi2 / e.dof : 0.0;
    detail::ResidualScale rs;
    if (std::string err = detail::scaleByResiduals(options, w, e, rs); !err.empty())
        return invalid(method, err);
    sol->covBeta *= rs.scale;

    const Eigen::VectorXd& beta = sol->beta;
    setHeadingFromComponents(e, beta(0), beta(1), sol->covBeta(0, 0), sol->covBeta(1, 1), sol->covBeta(0, 1),
                             options.latitude_deg, rs.z);
    e.bias_dps = beta(2);
    e.drift_dps_per_h = d.driftTerms >= 1 ? beta(3) : 0.0;
    recordPositions(e, means, options, d, beta);
    detail::addDriftDiagnostics(e, means, options, d, w, beta, sol->covBeta, rs.scale);
    return e;
}

HeadingEstimate estimateFit(const std::vector<Sample>& samples, const FitOptions& options,
                            const DwellOptions& dwell) {
    std::string where;
    if (!allFinite(samples, &where))
        return invalid("fit", where);
    return estimateFit(positionMeans(samples, dwell), options);
}

} // namespace northseek::northfinding
