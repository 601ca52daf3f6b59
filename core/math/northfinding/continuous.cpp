// Continuous rotation (carouseling): a per-sample least-squares fit of the sine on the measured table angles,
// with the table's rate read off those angles: ramps dropped, and the table-rate leak and a once-per-
// revolution wobble fitted when the rate changes (METHOD.md section 3.5). Sigma from the residuals or from
// batch means over whole revolutions, whichever is larger.
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/table_motion.h"
#include "core/math/northfinding/table_segments.h"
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

constexpr int kMaxP = 8;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxP, kMaxP>;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxP, 1>;

// One row of the design: cos(theta), -sin(theta), 1; with rate terms the table rate r (the leak: an axis
// out of the table plane sees -sin(misalignment) r) and r cos(theta), -r sin(theta) (the wobble: a rate seen
// once per revolution in proportion to the table rate); then (t - tbar) and its square in hours.
struct Regressors {
    bool rateTerms = false;
    int timeTerms = 1;
    double tbar = 0.0;
    int p() const { return 3 + (rateTerms ? 3 : 0) + timeTerms; }
    int timeColumn() const { return rateTerms ? 6 : 3; }
    void row(const Sample& s, double rate, double* h) const {
        const double th = degToRad(s.table_deg);
        const double c = std::cos(th), sn = std::sin(th);
        h[0] = c;
        h[1] = -sn;
        h[2] = 1.0;
        int k = 3;
        if (rateTerms) {
            h[k++] = rate;
            h[k++] = rate * c;
            h[k++] = -rate * sn;
        }
        const double th_h = (s.t_s - tbar) / units::secondsPerHour;
        if (timeTerms > 0)
            h[k++] = th_h;
        if (timeTerms > 1)
            h[k++] = th_h * th_h;
    }
};

struct Data {
    std::vector<const Sample*> s;
    std::vector<double> rate;   // table rate, deg/s
    std::vector<double> turned; // revolutions turned so far x 360 (unwrapped |d theta|)
};

struct OlsFit {
    Vec beta;
    Mat cov; // white-noise covariance: (X^T X)^-1 times the residual variance
};

// Normal equations accumulated sample by sample (no n x p matrix for hours of data).
std::optional<OlsFit> fitOls(const Data& d, const Regressors& r) {
    const int p = r.p();
    Mat xtx = Mat::Zero(p, p);
    Vec xty = Vec::Zero(p);
    double h[kMaxP];
    for (size_t k = 0; k < d.s.size(); ++k) {
        r.row(*d.s[k], d.rate[k], h);
        for (int i = 0; i < p; ++i) {
            xty(i) += h[i] * d.s[k]->rate_dps;
            for (int j = 0; j <= i; ++j)
                xtx(i, j) += h[i] * h[j];
        }
    }
    for (int i = 0; i < p; ++i)
        for (int j = i + 1; j < p; ++j)
            xtx(i, j) = xtx(j, i);
    Eigen::LDLT<Mat> ldlt(xtx);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12))
        return std::nullopt;
    OlsFit fit;
    fit.beta = ldlt.solve(xty);
    double rss = 0.0;
    for (size_t k = 0; k < d.s.size(); ++k) {
        r.row(*d.s[k], d.rate[k], h);
        double f = 0.0;
        for (int i = 0; i < p; ++i)
            f += h[i] * fit.beta(i);
        rss += (d.s[k]->rate_dps - f) * (d.s[k]->rate_dps - f);
    }
    const long n = static_cast<long>(d.s.size());
    const double s2 = rss / static_cast<double>(n - p);
    fit.cov = ldlt.solve(Mat::Identity(p, p)) * s2;
    return fit;
}

// Batch means: (c, s, b) fitted on each of `batches` equal stretches of turned angle, after the global fit's
// other terms (leak, wobble, drift) are taken out; the covariance of their mean is the scatter / (k (k - 1)).
// It sees noise correlated over less than a batch, which the per-sample residuals (assumed white) do not.
// Empty when fewer than minBatches batches solve.
std::optional<Eigen::Matrix2d> batchMeansCovariance(const Data& d, const Regressors& r, const Vec& beta,
                                                    int batches, int minBatches) {
    const double perBatch = d.turned.back() / batches;
    const int p = r.p();
    std::vector<Eigen::Vector2d> est;
    double h[kMaxP];
    size_t i = 0;
    for (int b = 0; b < batches; ++b) {
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        const double end = (b + 1 == batches) ? d.turned.back() + 1.0 : perBatch * (b + 1);
        for (; i < d.s.size() && d.turned[i] < end; ++i) {
            r.row(*d.s[i], d.rate[i], h);
            double other = 0.0;
            for (int j = 3; j < p; ++j)
                other += h[j] * beta(j);
            const Eigen::Vector3d hh(h[0], h[1], h[2]);
            a += hh * hh.transpose();
            v += hh * (d.s[i]->rate_dps - other);
        }
        Eigen::LDLT<Eigen::Matrix3d> l(a);
        if (l.info() == Eigen::Success && l.rcond() > 1e-9)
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

// The rate terms are identifiable only when the table rate is not one constant: its spread over the fitted
// samples must be a fair part of its rms (a reversal gives 1, one steady direction about 0).
bool rateVaries(const std::vector<double>& rate) {
    double sum = 0.0, sum2 = 0.0;
    for (double r : rate) {
        sum += r;
        sum2 += r * r;
    }
    const double n = static_cast<double>(rate.size());
    const double mean = sum / n, ms = sum2 / n;
    return ms > 0.0 && (ms - mean * mean) > 0.04 * ms;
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
    std::vector<const Sample*> all;
    all.reserve(samples.size());
    for (const auto& s : samples)
        if (std::isfinite(s.table_deg) && s.phase != Phase::Move && s.phase != Phase::Settle)
            all.push_back(&s);
    if (all.size() < 10)
        return invalid(method, "continuous rotation needs samples with a table angle (got " +
                                   std::to_string(all.size()) + ")");
    // The angles cleaned against the steady segments they lie on (table_segments.h): an angle far off its
    // segment's fit is replaced by the fit, and what lies off the fit at a segment's ends or between
    // segments is acceleration, left out.
    const detail::CleanedAngles cleaned = detail::cleanTableAngles(all);
    std::vector<Sample> cleanedSamples;
    cleanedSamples.reserve(all.size());
    double offFitS = 0.0;
    for (size_t i = 0; i < all.size(); ++i) {
        if (cleaned.ramp[i]) {
            if (i > 0)
                offFitS += std::min(all[i]->t_s - all[i - 1]->t_s, 1.0);
            continue;
        }
        cleanedSamples.push_back(*all[i]);
        cleanedSamples.back().table_deg = cleaned.table_deg[i];
    }
    all.clear();
    for (const Sample& s : cleanedSamples)
        all.push_back(&s);
    if (all.size() < 10)
        return invalid(method, "continuous rotation: no steady turning of the table found in its angles");
    // The table's rate from its own angles; samples on a ramp or at a reversal are left out (the gyro's
    // response to angular acceleration and the angle's interpolation error are largest there).
    const detail::TableMotion motion = detail::tableMotion(all);
    Data d;
    d.s.reserve(all.size());
    double rampS = offFitS, turned = 0.0;
    for (size_t i = 0; i < all.size(); ++i) {
        // Turned angle, not net angle: a reversal turns back over the same ground.
        if (i > 0)
            turned += std::fabs(motion.unwrapped_deg[i] - motion.unwrapped_deg[i - 1]);
        if (!motion.steady[i]) {
            if (i > 0)
                rampS += std::min(all[i]->t_s - all[i - 1]->t_s, motion.window_s);
            continue;
        }
        d.s.push_back(all[i]);
        d.rate.push_back(motion.rate_dps[i]);
        d.turned.push_back(turned);
    }
    if (d.s.size() < 10)
        return invalid(method, fmt("the table never turned steadily (%.0f samples, all on ramps)",
                                   static_cast<double>(all.size())));
    const double revs = d.turned.back() / 360.0;
    if (revs < 1.0)
        return invalid(
            method, fmt("continuous rotation needs at least one revolution of the table (got %.2f)", revs));

    const DriftModel drift = options.drift == DriftModel::Auto ? DriftModel::Linear : options.drift;
    Regressors r;
    r.timeTerms = drift == DriftModel::Linear ? 1 : drift == DriftModel::Quadratic ? 2 : 0;
    r.rateTerms = options.rate_terms && rateVaries(d.rate);
    for (const Sample* s : d.s)
        r.tbar += s->t_s;
    r.tbar /= static_cast<double>(d.s.size());

    std::optional<OlsFit> ols = fitOls(d, r);
    bool rateTermsDropped = false;
    if (!ols && r.rateTerms) { // e.g. a table that accelerates all along: its rate is the time term again
        r.rateTerms = false;
        rateTermsDropped = true;
        ols = fitOls(d, r);
    }
    if (!ols)
        return invalid(method, "continuous regression is singular");
    const Vec& beta = ols->beta;
    HeadingEstimate e;
    e.method = method;
    e.dof = static_cast<int>(std::min<long>(static_cast<long>(d.s.size()) - r.p(), 1L << 30));
    Eigen::Matrix2d cov = ols->cov.topLeftCorner(2, 2);
    e.sigma_basis = "residuals";
    const int batches = std::min(options.max_batches, static_cast<int>(std::floor(revs)));
    if (batches >= options.min_batches) {
        const auto covBatch = batchMeansCovariance(d, r, beta, batches, options.min_batches);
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
    if (cleaned.replaced > 0)
        e.diagnostics.push_back(fmt("table angle: %.2g %% of the samples' angles were more than %.2g deg off "
                                    "their steady segment's fit and replaced by it (%.0f segments)",
                                    100.0 * static_cast<double>(cleaned.replaced) /
                                        static_cast<double>(std::max<size_t>(cleaned.inSegments, 1)),
                                    4.685 * cleaned.scatterDeg, static_cast<double>(cleaned.segments)));
    if (rampS > 0.0)
        e.diagnostics.push_back(
            fmt("%.1f s of table acceleration (ramps, reversals) left out of the fit", rampS));
    if (r.rateTerms) {
        const double a = std::max(std::hypot(beta(0), beta(1)), 1e-12);
        e.diagnostics.push_back(fmt("table-rate leak %.3g +- %.2g (deg/s per deg/s: an axis %.3g deg out of "
                                    "the table plane)",
                                    beta(3), std::sqrt(ols->cov(3, 3)),
                                    -units::radToDeg(std::asin(std::clamp(beta(3), -1.0, 1.0)))));
        e.diagnostics.push_back(fmt("once-per-revolution wobble %.3g deg/s per deg/s (%.2g x the Earth "
                                    "signal at 1 deg/s)",
                                    std::hypot(beta(4), beta(5)), std::hypot(beta(4), beta(5)) / a));
    } else if (rateTermsDropped) {
        e.diagnostics.push_back("the table rate changes along with time alone: rate terms left out (leak and "
                                "wobble not fitted)");
    } else if (options.rate_terms) {
        e.diagnostics.push_back(
            "one direction at one rate: a table-rate leak is absorbed by the bias, and a once-per-revolution "
            "wobble in proportion to the table rate cannot be told from the Earth signal (alternate the "
            "direction to separate it)");
    }
    e.bias_dps = beta(2);
    e.drift_dps_per_h = r.timeTerms > 0 ? beta(r.timeColumn()) : 0.0;
    e.total_time_s = d.s.back()->t_s - d.s.front()->t_s;
    return e;
}

} // namespace northseek::northfinding
