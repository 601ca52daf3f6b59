#include "core/math/filter/heading_kalman.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/noise_covariance.h"
#include "core/math/units.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace northseek::filter {
namespace {

// Prior on each heading component: a few times the full Earth rate (diffuse, but not so wide that the first
// updates lose precision).
double componentPriorVariance() {
    const double s = 2.0 * units::earthRateDegPerS;
    return s * s;
}

} // namespace

HeadingKalman::HeadingKalman(const Options& options) : options_(options) {
    const double b = units::degPerHToDegPerS(options.noise.bias_instability_deg_per_h);
    const int m = std::clamp(options.gauss_markov_states, 0, kMaxStates - 3);
    if (b > 0.0 && m > 0) {
        // Correlation times 10 s .. 10^(m) s, one per decade, scaled to the flicker floor 0.664 B. Slower
        // flicker than the last state is indistinguishable from the constant bias over a run.
        for (const auto& gm : northfinding::flickerAsGaussMarkov(b, 10.0, 10.0 * std::pow(10.0, m - 1), 1)) {
            gmTau_.push_back(gm.tau_s);
            gmVar_.push_back(gm.variance);
        }
    }
    const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(options.noise.rrw_deg_per_h_per_sqrt_h);
    rrwVarPerS_ = k * k;
    const double n = units::degPerSqrtHToDegPerSqrtS(options.noise.arw_deg_per_sqrt_h);
    whiteVarTimesS_ = n * n;
    const int states = 3 + static_cast<int>(gmTau_.size());
    x_ = Vector::Zero(states);
    p_ = Matrix::Zero(states, states);
    p_(0, 0) = p_(1, 1) = componentPriorVariance();
    p_(2, 2) = options.initial_bias_sigma_dps * options.initial_bias_sigma_dps;
    for (size_t j = 0; j < gmTau_.size(); ++j)
        p_(3 + j, 3 + j) = gmVar_[j];
}

void HeadingKalman::predict(double dt) {
    if (!(dt > 0.0))
        return;
    const int n = states();
    // F = diag(1, 1, 1, phi_j), phi_j = exp(-dt / T_j): P <- F P F^T + Q, in O(n^2).
    Vector f = Vector::Ones(n);
    for (size_t j = 0; j < gmTau_.size(); ++j)
        f(3 + j) = std::exp(-dt / gmTau_[j]);
    for (int i = 3; i < n; ++i)
        x_(i) *= f(i);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            p_(i, j) *= f(i) * f(j);
    p_(2, 2) += rrwVarPerS_ * dt;
    for (size_t j = 0; j < gmTau_.size(); ++j)
        p_(3 + j, 3 + j) += gmVar_[j] * (1.0 - f(3 + j) * f(3 + j));
}

void HeadingKalman::measure(double y, double hc, double hs, double r) {
    const int n = states();
    Vector h = Vector::Ones(n);
    h(0) = hc;
    h(1) = hs;
    const Vector ph = p_ * h;
    const double s = h.dot(ph) + r;
    const double innovation = y - h.dot(x_);
    x_ += ph * (innovation / s);
    // Scalar measurement: P <- P - P h h^T P / s (symmetric by construction).
    p_.noalias() -= ph * (ph.transpose() / s);
}

void HeadingKalman::noteAngle(double tableDeg) {
    if (distinctAngles_ >= 3)
        return;
    for (int i = 0; i < distinctAngles_; ++i)
        if (std::fabs(std::remainder(tableDeg - angles_[i], 360.0)) < 1e-6)
            return;
    angles_[distinctAngles_++] = tableDeg;
}

bool HeadingKalman::update(const Sample& sample) {
    if (!std::isfinite(sample.rate_dps) || !std::isfinite(sample.table_deg) || !std::isfinite(sample.t_s))
        return false;
    if (started_)
        predict(sample.t_s - lastT_);
    else
        firstT_ = sample.t_s;
    started_ = true;
    lastT_ = sample.t_s;
    noteAngle(sample.table_deg);
    const double th = units::degToRad(sample.table_deg);
    measure(sample.rate_dps, std::cos(th), -std::sin(th), whiteVarTimesS_ / options_.sample_interval_s);
    ++used_;
    return true;
}

HeadingEstimate HeadingKalman::current() const {
    HeadingEstimate e;
    e.method = "kalman";
    e.sigma_basis = "noise model";
    e.latitude_deg = options_.latitude_deg;
    const Eigen::Matrix2d pcs = p_.topLeftCorner(2, 2);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(pcs);
    if (used_ == 0 || distinctAngles_ < 3) {
        e.error = "heading not observable yet: the table must dwell at 3 or more angles (or rotate)";
        return e;
    }
    // With 3 or more angles the components are observable in principle; what is left of the prior then is
    // the noise model saying this much data cannot pin them down (large bias instability or rate random walk
    // against a short run). The prior is (2 omega_e)^2 per component: above a quarter of it, sigma_c exceeds
    // the whole Earth rate.
    if (eig.eigenvalues().maxCoeff() > 0.25 * componentPriorVariance()) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "the heading is not determined: with this noise model (bias instability %.3g deg/h, "
                      "rate random walk %.3g deg/h/sqrt h) the heading components' uncertainty %.3g deg/h "
                      "exceeds the Earth rate after %.0f s; measure longer or check the noise model",
                      options_.noise.bias_instability_deg_per_h, options_.noise.rrw_deg_per_h_per_sqrt_h,
                      units::degPerSToDegPerH(std::sqrt(eig.eigenvalues().maxCoeff())), lastT_ - firstT_);
        e.error = buf;
        return e;
    }
    northfinding::setHeadingFromComponents(e, x_(0), x_(1), pcs(0, 0), pcs(1, 1), pcs(0, 1),
                                           options_.latitude_deg);
    double bias = 0.0;
    for (int i = 2; i < states(); ++i)
        bias += x_(i);
    e.bias_dps = bias;
    e.total_time_s = lastT_ - firstT_;
    return e;
}

HeadingKalman::Smoothed HeadingKalman::smooth(const std::vector<Sample>& samples, const Options& options,
                                              double blockS, const std::vector<char>* mask) {
    Smoothed out;
    HeadingKalman kf(options);
    const int n = kf.states();
    struct Step {
        double t;
        Vector xp, xf;
        Matrix pp, pf;
        Vector f; // transition into this step from the previous
    };
    std::vector<Step> steps;

    // Block means: the measurement mean and the regressor means over the samples of a block (linear model, so
    // the block mean obeys the same equation with R / count; the bias states are taken constant within a
    // block).
    double sumY = 0.0, sumC = 0.0, sumS = 0.0, sumT = 0.0, blockStart = 0.0;
    long count = 0;
    bool havePrev = false;
    double prevT = 0.0;
    long used = 0;
    double firstT = 0.0, lastT = 0.0;
    auto flush = [&]() {
        if (count == 0)
            return;
        const double t = sumT / count;
        Step st;
        st.t = t;
        st.f = Vector::Ones(n);
        if (havePrev) {
            const double dt = t - prevT;
            for (size_t j = 0; j < kf.gmTau_.size(); ++j)
                st.f(3 + j) = std::exp(-dt / kf.gmTau_[j]);
            kf.predict(dt);
        }
        st.xp = kf.x_;
        st.pp = kf.p_;
        kf.measure(sumY / count, sumC / count, sumS / count,
                   kf.whiteVarTimesS_ / options.sample_interval_s / count);
        st.xf = kf.x_;
        st.pf = kf.p_;
        steps.push_back(std::move(st));
        havePrev = true;
        prevT = t;
        sumY = sumC = sumS = sumT = 0.0;
        count = 0;
    };
    for (size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        const bool ok = (mask == nullptr || (*mask)[i]) && std::isfinite(s.rate_dps) &&
                        std::isfinite(s.table_deg) && std::isfinite(s.t_s);
        if (!ok) {
            flush();
            continue;
        }
        if (count > 0 && s.t_s - blockStart >= blockS)
            flush();
        if (count == 0)
            blockStart = s.t_s;
        kf.noteAngle(s.table_deg);
        const double th = units::degToRad(s.table_deg);
        sumY += s.rate_dps;
        sumC += std::cos(th);
        sumS -= std::sin(th);
        sumT += s.t_s;
        ++count;
        if (used == 0)
            firstT = s.t_s;
        lastT = s.t_s;
        ++used;
    }
    flush();
    kf.used_ = used;
    kf.started_ = used > 0;
    kf.firstT_ = firstT;
    kf.lastT_ = lastT;
    out.estimate = kf.current();
    if (steps.empty())
        return out;

    // Rauch-Tung-Striebel: C_k = P_f,k F_{k+1}^T P_p,k+1^-1 (F diagonal), x_s,k = x_f,k + C_k (x_s,k+1 -
    // x_p,k+1), P_s,k = P_f,k + C_k (P_s,k+1 - P_p,k+1) C_k^T.
    const size_t m = steps.size();
    std::vector<Vector> xs(m);
    std::vector<Matrix> ps(m);
    xs[m - 1] = steps[m - 1].xf;
    ps[m - 1] = steps[m - 1].pf;
    for (size_t k = m - 1; k-- > 0;) {
        const Step& next = steps[k + 1];
        const Matrix pff = steps[k].pf * next.f.asDiagonal(); // P_f F^T
        const Matrix c = next.pp.ldlt().solve(pff.transpose()).transpose();
        xs[k] = steps[k].xf + c * (xs[k + 1] - next.xp);
        ps[k] = steps[k].pf + c * (ps[k + 1] - next.pp) * c.transpose();
    }
    Vector e = Vector::Ones(n);
    e(0) = e(1) = 0.0;
    out.t_s.reserve(m);
    out.bias_dps.reserve(m);
    out.bias_sigma_dps.reserve(m);
    for (size_t k = 0; k < m; ++k) {
        out.t_s.push_back(steps[k].t);
        out.bias_dps.push_back(e.dot(xs[k]));
        out.bias_sigma_dps.push_back(std::sqrt(std::max(0.0, e.dot(ps[k] * e))));
    }
    return out;
}

} // namespace northseek::filter
