// The weights of the N-position fit: the covariance of the dwell means, from the noise model (GLS), or from
// the dwells' own standard errors plus a bias-instability level fitted to the residuals when they demand one.
#include "core/math/northfinding/fit_internal.h"
#include "core/math/northfinding/noise_covariance.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>

namespace northseek::northfinding::detail {

namespace {

std::vector<Interval> dwellIntervals(const std::vector<PositionMean>& means, const std::vector<int>& use) {
    std::vector<Interval> iv;
    for (int i : use)
        iv.push_back(
            {means[i].t_mid_s - 0.5 * means[i].duration_s, means[i].t_mid_s + 0.5 * means[i].duration_s});
    return iv;
}

// Sigma = the noise model's covariance of the dwell means (noise_covariance.h).
std::string whitenByNoiseModel(const std::vector<PositionMean>& means, const NoiseModel& model,
                               const FitDesign& d, Weighting& w) {
    for (int i : d.use)
        if (!(means[i].duration_s > 0.0))
            return "position " + std::to_string(i) + " has no dwell duration for the noise model";
    const Eigen::MatrixXd cov = meanCovariance(model, dwellIntervals(means, d.use));
    Eigen::LLT<Eigen::MatrixXd> llt(cov);
    if (llt.info() != Eigen::Success || !(cov.diagonal().minCoeff() > 0.0))
        return "the noise model gives a singular covariance (is its ARW zero?)";
    w.xw = llt.matrixL().solve(d.x);
    w.yw = llt.matrixL().solve(d.y);
    w.sigmaBasis = "noise model";
    return {};
}

// Residuals larger than the dwells' own scatter predicts mean correlated bias (bias instability). Plain chi2
// inflation assumes it is white across the harmonics of the plan, but 1/f noise is strongest at the lowest
// one, where the heading lives: fit the flicker level B instead, so that the GLS chi2 per dof is 1 with
// Sigma(B) = diag(sem^2) + B^2 * (flicker covariance at B = 1 deg/h) (noise_covariance.h), and use that
// Sigma. Only when the excess is significant (one-sided 95 %): white noise alone would otherwise get a fitted
// flicker term in half of all runs and a needlessly wide interval. Leaves w alone when no B in [1e-4, 1e4]
// deg/h brings chi2 per dof down to 1.
void fitFlickerLevel(const std::vector<PositionMean>& means, const FitDesign& d, Weighting& w,
                     bool onlyWhenSignificant = true) {
    const int dofHere = d.n - d.p;
    Eigen::VectorXd sem2(d.n);
    for (int r = 0; r < d.n; ++r)
        sem2(r) = means[d.use[r]].sem_dps * means[d.use[r]].sem_dps;
    NoiseModel unit;
    unit.bias_instability_deg_per_h = 1.0;
    const Eigen::MatrixXd flickerUnit = meanCovariance(unit, dwellIntervals(means, d.use)); // scales with B^2
    auto chi2At = [&](double b2, Eigen::MatrixXd* lOut) {
        Eigen::MatrixXd cov = flickerUnit * b2;
        cov.diagonal() += sem2;
        Eigen::LLT<Eigen::MatrixXd> llt(cov);
        const Eigen::MatrixXd xl = llt.matrixL().solve(d.x);
        const Eigen::VectorXd yl = llt.matrixL().solve(d.y);
        const Eigen::VectorXd bl = xl.colPivHouseholderQr().solve(yl);
        if (lOut)
            *lOut = llt.matrixL();
        return (yl - xl * bl).squaredNorm() / dofHere;
    };
    const double threshold = onlyWhenSignificant ? 1.0 + 1.645 * std::sqrt(2.0 / dofHere) : 1.0;
    if (!(chi2At(0.0, nullptr) > threshold))
        return;
    // chi2(B) falls as B grows: bisect log B (deg/h) over [1e-4, 1e4].
    double lo = -4.0, hi = 4.0;
    if (!(chi2At(std::pow(10.0, 2 * hi), nullptr) <= 1.0))
        return;
    for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (chi2At(std::pow(10.0, 2 * mid), nullptr) > 1.0 ? lo : hi) = mid;
    }
    Eigen::MatrixXd l;
    chi2At(std::pow(10.0, 2 * hi), &l);
    w.xw = l.triangularView<Eigen::Lower>().solve(d.x);
    w.yw = l.triangularView<Eigen::Lower>().solve(d.y);
    w.fittedFlicker = std::pow(10.0, hi);
}

// Sigma = diag(sem^2), then the flicker level when there are enough dof (3) and every dwell has a duration.
void whitenBySem(const std::vector<PositionMean>& means, const FitDesign& d, Weighting& w) {
    Eigen::VectorXd inv(d.n);
    for (int r = 0; r < d.n; ++r)
        inv(r) = 1.0 / means[d.use[r]].sem_dps;
    w.xw = inv.asDiagonal() * d.x;
    w.yw = inv.asDiagonal() * d.y;
    w.sigmaBasis = "residuals";
    bool durations = true;
    for (int i : d.use)
        durations = durations && means[i].duration_s > 0.0;
    if (d.n - d.p >= 3 && durations)
        fitFlickerLevel(means, d, w);
}

} // namespace

std::string whitenFit(const std::vector<PositionMean>& means, const FitOptions& options, const FitDesign& d,
                      Weighting& w) {
    w.haveSem = true;
    for (int i : d.use)
        if (!(means[i].sem_dps > 0.0 && std::isfinite(means[i].sem_dps)))
            w.haveSem = false;
    if (options.noise)
        return whitenByNoiseModel(means, *options.noise, d, w);
    if (w.haveSem) {
        whitenBySem(means, d, w);
        return {};
    }
    w.xw = d.x;
    w.yw = d.y;
    w.sigmaBasis = "residuals";
    return {};
}

} // namespace northseek::northfinding::detail

namespace northseek::northfinding {

// ARW: the median over dwells of sem^2 * duration = N^2 (white noise: var(mean over tau) = N^2 / tau), robust
// to the odd disturbed dwell. B: the flicker level fitFlickerLevel() needs to explain the fit's residuals
// (the slow bias wander between dwells, which no single dwell's scatter shows), 0 when they need none.
std::optional<NoiseModel> noiseFromDwells(const std::vector<PositionMean>& means) {
    std::vector<double> v;
    for (const auto& m : means)
        if (m.sem_dps > 0.0 && std::isfinite(m.sem_dps) && m.duration_s > 0.0)
            v.push_back(m.sem_dps * m.sem_dps * m.duration_s);
    if (v.empty())
        return std::nullopt;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    NoiseModel model;
    model.arw_deg_per_sqrt_h = std::sqrt(v[v.size() / 2]) * 60.0;
    // No drift term: the methods this model serves (two-, four-position, Kalman) have none, so the slow
    // wander a time column would absorb is part of the noise they must be told about. Any excess of chi2
    // over 1 sets B, not only a significant one: the fit itself inflates by the residuals when the excess is
    // small, these methods have nothing else (a B of 0 whenever the excess is not significant made the
    // Kalman filter's interval cover 85 % on the simulated paper gyro).
    FitOptions fo;
    fo.drift = DriftModel::None;
    detail::FitDesign d;
    detail::Weighting w;
    if (!detail::buildFitDesign(means, fo, d).empty())
        return model;
    w.haveSem = true;
    bool durations = true;
    for (int i : d.use) {
        w.haveSem = w.haveSem && means[i].sem_dps > 0.0 && std::isfinite(means[i].sem_dps);
        durations = durations && means[i].duration_s > 0.0;
    }
    if (w.haveSem && durations && d.n - d.p >= 3) {
        detail::fitFlickerLevel(means, d, w, false);
        model.bias_instability_deg_per_h = w.fittedFlicker;
    }
    return model;
}

} // namespace northseek::northfinding
