// Continuous rotation (carouseling): a per-sample least-squares fit of the sine, sigma from the residuals or
// from batch means over whole revolutions, whichever is larger.
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>

namespace northseek::northfinding {

using detail::fmt;
using detail::headingVariance;
using detail::invalid;
using units::degToRad;

namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5>;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;

// One row of the design: cos(theta), -sin(theta), 1, then (t - tbar) and its square in hours.
struct Regressors {
    int p = 3;
    double tbar = 0.0;
    void row(const Sample& s, double* h) const {
        const double th = degToRad(s.table_deg);
        const double th_h = (s.t_s - tbar) / units::secondsPerHour;
        h[0] = std::cos(th);
        h[1] = -std::sin(th);
        h[2] = 1.0;
        if (p > 3)
            h[3] = th_h;
        if (p > 4)
            h[4] = th_h * th_h;
    }
};

struct OlsFit {
    Vec beta;
    Mat cov; // white-noise covariance: (X^T X)^-1 times the residual variance
};

// Normal equations accumulated sample by sample (no n x p matrix for hours of data).
std::optional<OlsFit> fitOls(const std::vector<const Sample*>& use, const Regressors& r) {
    const int p = r.p;
    Mat xtx = Mat::Zero(p, p);
    Vec xty = Vec::Zero(p);
    double h[5];
    for (const Sample* s : use) {
        r.row(*s, h);
        for (int i = 0; i < p; ++i) {
            xty(i) += h[i] * s->rate_dps;
            for (int j = 0; j <= i; ++j)
                xtx(i, j) += h[i] * h[j];
        }
    }
    for (int i = 0; i < p; ++i)
        for (int j = i + 1; j < p; ++j)
            xtx(i, j) = xtx(j, i);
    Eigen::LDLT<Mat> ldlt(xtx);
    if (ldlt.info() != Eigen::Success)
        return std::nullopt;
    OlsFit fit;
    fit.beta = ldlt.solve(xty);
    double rss = 0.0;
    for (const Sample* s : use) {
        r.row(*s, h);
        double f = 0.0;
        for (int i = 0; i < p; ++i)
            f += h[i] * fit.beta(i);
        rss += (s->rate_dps - f) * (s->rate_dps - f);
    }
    const long n = static_cast<long>(use.size());
    const double s2 = rss / static_cast<double>(n - p);
    fit.cov = ldlt.solve(Mat::Identity(p, p)) * s2;
    return fit;
}

// Batch means: (c, s) fitted (without the time terms) on each of `batches` equal stretches of turned angle;
// the covariance of their mean is the scatter / (k (k - 1)). It sees noise correlated over less than a batch,
// which the per-sample residuals (assumed white) do not. Empty when fewer than minBatches batches solve.
std::optional<Eigen::Matrix2d> batchMeansCovariance(const std::vector<const Sample*>& use,
                                                    const std::vector<double>& turned, const Regressors& r,
                                                    int batches, int minBatches) {
    const double perBatch = turned.back() / batches;
    std::vector<Eigen::Vector2d> est;
    double h[5];
    size_t i = 0;
    for (int b = 0; b < batches; ++b) {
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        const double end = (b + 1 == batches) ? turned.back() + 1.0 : perBatch * (b + 1);
        for (; i < use.size() && turned[i] < end; ++i) {
            r.row(*use[i], h);
            const Eigen::Vector3d hh(h[0], h[1], h[2]);
            a += hh * hh.transpose();
            v += hh * use[i]->rate_dps;
        }
        Eigen::LDLT<Eigen::Matrix3d> l(a);
        if (l.info() == Eigen::Success)
            est.push_back(l.solve(v).head<2>());
    }
    if (static_cast<int>(est.size()) < minBatches)
        return std::nullopt;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& v : est)
        mean += v;
    mean /= static_cast<double>(est.size());
    Eigen::Matrix2d sc = Eigen::Matrix2d::Zero();
    for (const auto& v : est)
        sc += (v - mean) * (v - mean).transpose();
    const double k = static_cast<double>(est.size());
    return Eigen::Matrix2d(sc / (k - 1.0) / k);
}

} // namespace

HeadingEstimate estimateContinuous(const std::vector<Sample>& samples, const ContinuousOptions& options) {
    const std::string method = "continuous";
    if (std::isfinite(options.latitude_deg))
        if (auto msg = validateLatitude(options.latitude_deg); !msg.empty())
            return invalid(method, msg);
    std::string where;
    if (!allFinite(samples, &where))
        return invalid(method, where);
    std::vector<const Sample*> use;
    use.reserve(samples.size());
    for (const auto& s : samples)
        if (std::isfinite(s.table_deg) && s.phase != Phase::Move && s.phase != Phase::Settle)
            use.push_back(&s);
    if (use.size() < 10)
        return invalid(method, "continuous rotation needs samples with a table angle (got " +
                                   std::to_string(use.size()) + ")");
    const DriftModel drift = options.drift == DriftModel::Auto ? DriftModel::Linear : options.drift;
    Regressors r;
    r.p = 3 + (drift == DriftModel::Linear ? 1 : drift == DriftModel::Quadratic ? 2 : 0);
    for (const Sample* s : use)
        r.tbar += s->t_s;
    r.tbar /= static_cast<double>(use.size());
    // Revolutions turned (unwrapped |d theta|): the batches are cut along it.
    std::vector<double> turned(use.size(), 0.0);
    for (size_t i = 1; i < use.size(); ++i)
        turned[i] =
            turned[i - 1] + std::fabs(angles::signedDifference(use[i]->table_deg, use[i - 1]->table_deg));
    const double revs = turned.back() / 360.0;
    if (revs < 1.0)
        return invalid(
            method, fmt("continuous rotation needs at least one revolution of the table (got %.2f)", revs));

    const std::optional<OlsFit> ols = fitOls(use, r);
    if (!ols)
        return invalid(method, "continuous regression is singular");
    const Vec& beta = ols->beta;
    HeadingEstimate e;
    e.method = method;
    e.dof = static_cast<int>(std::min<long>(static_cast<long>(use.size()) - r.p, 1L << 30));
    Eigen::Matrix2d cov = ols->cov.topLeftCorner(2, 2);
    e.sigma_basis = "residuals";
    const int batches = std::min(options.max_batches, static_cast<int>(std::floor(revs)));
    if (batches >= options.min_batches) {
        const auto covBatch = batchMeansCovariance(use, turned, r, batches, options.min_batches);
        const double c = beta(0), s = beta(1);
        if (covBatch && headingVariance(c, s, (*covBatch)(0, 0), (*covBatch)(1, 1), (*covBatch)(0, 1)) >
                            headingVariance(c, s, cov(0, 0), cov(1, 1), cov(0, 1))) {
            cov = *covBatch;
            e.sigma_basis = "batch means";
        }
    } else {
        e.diagnostics.push_back(
            fmt("only %.1f revolutions: sigma assumes white noise (needs %.0f for batch means)", revs,
                static_cast<double>(options.min_batches)));
    }
    setHeadingFromComponents(e, beta(0), beta(1), cov(0, 0), cov(1, 1), cov(0, 1), options.latitude_deg);
    e.bias_dps = beta(2);
    e.drift_dps_per_h = r.p > 3 ? beta(3) : 0.0;
    e.total_time_s = use.back()->t_s - use.front()->t_s;
    return e;
}

} // namespace northseek::northfinding
