// The classic closed-form estimators (paper eq. 9 and the four-position atan2), kept for comparison with the
// fit.
#include "core/math/northfinding/axes.h"
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/noise_covariance.h"
#include "core/math/units.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace northseek::northfinding {

using detail::fmt;
using detail::invalid;
using detail::sameAngle;
using units::degToRad;
using units::radToDeg;

namespace {

// Pools repeats of one table angle: inverse-variance weighted mean (equal weights when a sem is missing).
struct Pooled {
    double mean = 0.0, sem = 0.0;
    long samples = 0;
    int count = 0;
};
Pooled pool(const std::vector<PositionMean>& means, double angle, double tol) {
    Pooled p;
    double sw = 0.0, swy = 0.0;
    bool haveSem = true;
    for (const auto& m : means)
        if (sameAngle(m.table_deg, angle, tol) && !(m.sem_dps > 0.0 && std::isfinite(m.sem_dps)))
            haveSem = false;
    for (const auto& m : means) {
        if (!sameAngle(m.table_deg, angle, tol))
            continue;
        const double w = haveSem ? 1.0 / (m.sem_dps * m.sem_dps) : 1.0;
        sw += w;
        swy += w * m.mean_rate_dps;
        p.samples += m.samples;
        ++p.count;
    }
    if (p.count == 0)
        return p;
    p.mean = swy / sw;
    p.sem = haveSem ? std::sqrt(1.0 / sw) : std::numeric_limits<double>::quiet_NaN();
    return p;
}

// The weights pool() gives each dwell of `angle` (zero elsewhere), so that a noise model's covariance of the
// dwell means can be carried through the pooling: cov(pool_k, pool_l) = w_k^T Sigma w_l.
Eigen::VectorXd poolWeights(const std::vector<PositionMean>& means, double angle, double tol) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<long>(means.size()));
    bool haveSem = true;
    for (const auto& m : means)
        if (sameAngle(m.table_deg, angle, tol) && !(m.sem_dps > 0.0 && std::isfinite(m.sem_dps)))
            haveSem = false;
    for (std::size_t i = 0; i < means.size(); ++i)
        if (sameAngle(means[i].table_deg, angle, tol))
            w(static_cast<long>(i)) = haveSem ? 1.0 / (means[i].sem_dps * means[i].sem_dps) : 1.0;
    const double sum = w.sum();
    return sum > 0.0 ? Eigen::VectorXd(w / sum) : w;
}

// Covariance of the pooled means under the noise model (noise_covariance.h); empty when a dwell has no
// duration (the model needs each dwell's interval).
std::optional<Eigen::MatrixXd> pooledCovariance(const std::vector<PositionMean>& means,
                                                const std::vector<Eigen::VectorXd>& weights,
                                                const NoiseModel& model) {
    std::vector<Interval> iv;
    for (const auto& m : means) {
        if (!(m.duration_s > 0.0))
            return std::nullopt;
        iv.push_back({m.t_mid_s - 0.5 * m.duration_s, m.t_mid_s + 0.5 * m.duration_s});
    }
    const Eigen::MatrixXd sigma = meanCovariance(model, iv);
    const long k = static_cast<long>(weights.size());
    Eigen::MatrixXd w(static_cast<long>(means.size()), k);
    for (long j = 0; j < k; ++j)
        w.col(j) = weights[static_cast<std::size_t>(j)];
    return Eigen::MatrixXd(w.transpose() * sigma * w);
}

// Two positions cannot see whether the Earth rate modulates the signal at all (w1 - w2 = 0 is heading east).
// When the run dwelt at 3 or more angles, the sine fit over all of them can: a run whose dwells show no
// significant Earth-rate amplitude has no two-position heading either.
std::string otherDwellsShowNoSignal(const std::vector<PositionMean>& means, double latitudeDeg,
                                    const std::optional<NoiseModel>& noise, double tol) {
    std::vector<double> angles;
    for (const auto& m : means) {
        bool seen = false;
        for (double a : angles)
            seen = seen || sameAngle(a, m.table_deg, tol);
        if (!seen)
            angles.push_back(m.table_deg);
    }
    if (angles.size() < 3)
        return {};
    FitOptions fo;
    fo.latitude_deg = latitudeDeg;
    fo.noise = noise;
    const HeadingEstimate fit = estimateFit(means, fo);
    if (fit.valid || fit.error.empty() || !(fit.var_c > 0.0 || fit.var_s > 0.0))
        return {};
    return "the run's dwells at " + std::to_string(angles.size()) +
           " angles show no Earth-rate modulation, so two-position has nothing to measure: " + fit.error;
}

void addTwoPositionDiagnostics(HeadingEstimate& e, double alpha) {
    e.diagnostics.push_back(fmt("two-position cannot tell east from west: %.2f deg is equally consistent",
                                e.alternative_headings_deg.front()));
    if (std::fabs(std::sin(alpha)) < 0.5)
        e.diagnostics.push_back(fmt("two-position near north/south (axis %.0f deg from the N-S line): "
                                    "ill-conditioned, sigma %.1f deg; use four-position or the fit",
                                    radToDeg(std::min(alpha, units::pi - alpha)), e.sigma_deg));
    e.diagnostics.push_back(
        "two-position assumes the amplitude A = omega_e cos(latitude) exactly (scale factor "
        "and latitude errors go into the heading)");
}

} // namespace

HeadingEstimate estimateTwoPosition(const std::vector<PositionMean>& means, double latitudeDeg,
                                    const std::optional<NoiseModel>& noise) {
    const std::string method = "two-position";
    if (auto msg = validateLatitude(latitudeDeg); !msg.empty())
        return invalid(method, msg);
    if (means.empty())
        return invalid(method, "no dwell data (no samples with phase dwell or a constant table angle)");
    const double tol = 0.5;
    const double th1 = means.front().table_deg;
    const Pooled p1 = pool(means, th1, tol);
    const Pooled p2 = pool(means, th1 + 180.0, tol);
    if (p2.count == 0)
        return invalid(
            method,
            fmt("two-position needs a dwell 180 deg from the first one (at %.1f deg); none found", th1));
    const double a = units::horizontalEarthRateDegPerS(latitudeDeg);
    HeadingEstimate e;
    e.method = method;
    e.valid = true;
    e.latitude_deg = latitudeDeg;
    const double r = (p1.mean - p2.mean) / (2.0 * a);
    const double rc = std::clamp(r, -1.0, 1.0);
    const double alpha = std::acos(rc); // azimuth of the axis at th1, in [0, pi]: east/west ambiguous
    // var(w1 - w2): from the noise model's covariance of the dwell means when given (correlated bias between
    // the two dwells), else the dwells' white standard errors.
    double varDiff = p1.sem * p1.sem + p2.sem * p2.sem;
    e.sigma_basis = "white";
    if (noise) {
        const auto cov = pooledCovariance(
            means, {poolWeights(means, th1, tol), poolWeights(means, th1 + 180.0, tol)}, *noise);
        if (cov) {
            varDiff = (*cov)(0, 0) + (*cov)(1, 1) - 2.0 * (*cov)(0, 1);
            e.sigma_basis = "noise model";
        }
    }
    const double sr = std::sqrt(varDiff) / (2.0 * a);
    // d alpha / d r = 1 / sqrt(1 - r^2); at |r| -> 1 the error is sqrt(2 |dr|) instead, whose rms is
    // sqrt(0.8 sigma_r): the floor on 1 - r^2 joins the two regimes.
    const double sa = std::isfinite(sr) ? sr / std::sqrt(std::max(1.0 - rc * rc, 1.25 * sr)) : kNaN;
    e.heading_deg = angles::wrap360(radToDeg(alpha) - th1);
    e.alternative_headings_deg.push_back(angles::wrap360(-radToDeg(alpha) - th1));
    e.sigma_deg = std::isfinite(sa) ? std::min(180.0, radToDeg(sa)) : kNaN;
    const double half = std::isfinite(e.sigma_deg) ? std::min(180.0, detail::kZ95 * e.sigma_deg) : 180.0;
    e.ci95_low_deg = angles::wrap360(e.heading_deg - half);
    e.ci95_high_deg = angles::wrap360(e.heading_deg + half);
    e.amplitude_dps = a; // assumed, not measured: two positions cannot separate A from cos(psi)
    e.amplitude_sigma_dps = 0.0;
    e.latitude_from_amplitude_deg = kNaN;
    e.bias_dps = 0.5 * (p1.mean + p2.mean);
    e.c_dps = a * std::cos(degToRad(e.heading_deg));
    e.s_dps = a * std::sin(degToRad(e.heading_deg));
    e.positions = means;
    for (const auto& m : means)
        if (sameAngle(m.table_deg, th1, tol) || sameAngle(m.table_deg, th1 + 180.0, tol))
            e.total_time_s += m.duration_s;
    if (!std::isfinite(sa)) {
        e.valid = false;
        e.error = "two-position needs the standard error of each dwell (at least 2 samples each)";
        return e;
    }
    // |r| = |cos(psi + theta1)| <= 1: beyond 1 by more than 3.29 sigma_r (two-sided 0.1 %) the difference of
    // the dwells is not the Earth rate; within that, noise (clipped).
    if (std::fabs(r) > 1.0 + 3.2905267314919255 * sr) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "(w1 - w2) / 2A = %.3f +- %.3f is outside [-1, 1] beyond its noise: the difference of "
                      "the two dwells is not the Earth rate (wrong latitude or scale factor, a saturated "
                      "gyro, bias wander between the dwells, or the table did not turn)",
                      r, sr);
        e.valid = false;
        e.error = buf;
        return e;
    }
    if (std::fabs(r) > 1.0)
        e.diagnostics.push_back(
            fmt("(w1 - w2) / 2A = %.3f exceeds 1 in magnitude within its noise: clipped", r));
    if (std::string why = otherDwellsShowNoSignal(means, latitudeDeg, noise, tol); !why.empty()) {
        e.valid = false;
        e.error = why;
        return e;
    }
    addTwoPositionDiagnostics(e, alpha);
    return e;
}

HeadingEstimate estimateFourPosition(const std::vector<PositionMean>& means, double latitudeDeg,
                                     const std::optional<NoiseModel>& noise) {
    const std::string method = "four-position";
    if (std::isfinite(latitudeDeg))
        if (auto msg = validateLatitude(latitudeDeg); !msg.empty())
            return invalid(method, msg);
    if (means.empty())
        return invalid(method, "no dwell data (no samples with phase dwell or a constant table angle)");
    const double tol = 0.5;
    const double th0 = means.front().table_deg;
    Pooled p[4];
    for (int k = 0; k < 4; ++k) {
        p[k] = pool(means, th0 + 90.0 * k, tol);
        if (p[k].count == 0)
            return invalid(method,
                           fmt("four-position needs dwells at %.1f deg + 0/90/180/270; none at %.1f deg", th0,
                               angles::wrap360(th0 + 90.0 * k)));
        if (!std::isfinite(p[k].sem))
            return invalid(method,
                           "four-position needs the standard error of each dwell (at least 2 samples each)");
    }
    // In the frame of the axis at th0: c' = (w0 - w180) / 2, s' = (w270 - w90) / 2 (METHOD.md section 3).
    const double cp = 0.5 * (p[0].mean - p[2].mean), sp = 0.5 * (p[3].mean - p[1].mean);
    const double vcp = 0.25 * (p[0].sem * p[0].sem + p[2].sem * p[2].sem);
    const double vsp = 0.25 * (p[3].sem * p[3].sem + p[1].sem * p[1].sem);
    // Rotate back by -th0: psi = psi' - th0, c = c' cos th0 + s' sin th0, s = s' cos th0 - c' sin th0.
    const double t = degToRad(th0), ct = std::cos(t), st = std::sin(t);
    Eigen::Matrix2d rot;
    rot << ct, st, -st, ct;
    const Eigen::Vector2d cs = rot * Eigen::Vector2d(cp, sp);
    Eigen::Matrix2d covP = Eigen::Vector2d(vcp, vsp).asDiagonal();
    std::string basis = "white";
    if (noise) {
        // (c', s') = L (w0, w90, w180, w270) with the pooled means' covariance from the noise model: the
        // correlated bias between dwells is what the white standard errors miss.
        std::vector<Eigen::VectorXd> wts;
        for (int k = 0; k < 4; ++k)
            wts.push_back(poolWeights(means, th0 + 90.0 * k, tol));
        if (const auto cov4 = pooledCovariance(means, wts, *noise)) {
            Eigen::Matrix<double, 2, 4> l;
            l << 0.5, 0.0, -0.5, 0.0, 0.0, -0.5, 0.0, 0.5;
            covP = l * (*cov4) * l.transpose();
            basis = "noise model";
        }
    }
    const Eigen::Matrix2d cov = rot * covP * rot.transpose();
    HeadingEstimate e;
    e.method = method;
    setHeadingFromComponents(e, cs(0), cs(1), cov(0, 0), cov(1, 1), cov(0, 1), latitudeDeg);
    e.sigma_basis = basis;
    e.bias_dps = 0.25 * (p[0].mean + p[1].mean + p[2].mean + p[3].mean);
    e.positions = means;
    for (const auto& m : means)
        for (int k = 0; k < 4; ++k)
            if (sameAngle(m.table_deg, th0 + 90.0 * k, tol))
                e.total_time_s += m.duration_s;
    return e;
}

// ---- Several horizontal axes (axes.h) ----

namespace {

// An axis at body azimuth g sees the heading psi + g: body x's components are its own turned back by -g.
Eigen::Matrix2d turnBack(double azimuthDeg) {
    const double g = degToRad(azimuthDeg), cg = std::cos(g), sg = std::sin(g);
    Eigen::Matrix2d r;
    r << cg, sg, -sg, cg;
    return r;
}

// Each axis alone: its own classic estimate, as the heading of body x.
AxisEstimate alone(const AxisInput& a, const HeadingEstimate& own) {
    AxisEstimate ae;
    ae.axis = a.name;
    ae.azimuth_deg = a.azimuth_deg;
    ae.valid = own.valid;
    ae.error = own.error;
    if (own.valid) {
        ae.heading_deg = angles::wrap360(own.heading_deg - a.azimuth_deg);
        ae.sigma_deg = own.sigma_deg;
    }
    ae.sigma_basis = own.sigma_basis;
    ae.bias_dps = own.bias_dps;
    ae.positions = a.means;
    return ae;
}

// The weighted least squares of (c, s) from measurements h_k . (c, s) = d_k with covariances: information
// sum H_k^T C_k^-1 H_k. False when it is singular to 1e-4 of its largest eigenvalue.
bool solveComponents(const std::vector<Eigen::Matrix2d>& infoParts,
                     const std::vector<Eigen::Vector2d>& rhsParts, Eigen::Vector2d& cs,
                     Eigen::Matrix2d& cov) {
    Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < infoParts.size(); ++k) {
        info += infoParts[k];
        rhs += rhsParts[k];
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(info);
    if (!(eig.eigenvalues()(0) > 1e-4 * eig.eigenvalues()(1)))
        return false;
    cov = info.inverse();
    cs = cov * rhs;
    return true;
}

// What every combined estimate carries besides its components: the axes, each alone, the first axis'
// bias, dwells and time, and the basis of its sigma (every axis' noise model, or white).
void describeAxes(HeadingEstimate& e, const std::vector<AxisInput>& axes,
                  const std::vector<HeadingEstimate>& own, bool allModels) {
    e.sigma_basis = allModels ? "noise model" : "white";
    for (std::size_t k = 0; k < axes.size(); ++k) {
        e.axes.push_back(axes[k].name);
        e.axis_estimates.push_back(alone(axes[k], own[k]));
    }
    e.bias_dps = own.front().bias_dps;
    e.positions = own.front().positions;
    e.total_time_s = own.front().total_time_s;
}

// Half the difference of one axis' dwells 180 deg apart (the first dwell's angle and its opposite), and its
// variance: the noise model's covariance of the pooled means when given, else their white standard errors.
struct HalfDifference {
    std::string error;
    double theta1_deg = 0.0, value_dps = 0.0, var = 0.0;
    bool model = false;
};
HalfDifference halfDifference(const std::vector<PositionMean>& means,
                              const std::optional<NoiseModel>& noise) {
    HalfDifference h;
    const double tol = 0.5;
    if (means.empty()) {
        h.error = "no dwell data";
        return h;
    }
    h.theta1_deg = means.front().table_deg;
    const Pooled p1 = pool(means, h.theta1_deg, tol), p2 = pool(means, h.theta1_deg + 180.0, tol);
    if (p2.count == 0) {
        h.error = fmt("two-position needs a dwell 180 deg from the first one (at %.1f deg); none found",
                      h.theta1_deg);
        return h;
    }
    h.value_dps = 0.5 * (p1.mean - p2.mean);
    h.var = 0.25 * (p1.sem * p1.sem + p2.sem * p2.sem);
    if (noise) {
        const auto cov = pooledCovariance(
            means, {poolWeights(means, h.theta1_deg, tol), poolWeights(means, h.theta1_deg + 180.0, tol)},
            *noise);
        if (cov) {
            h.var = 0.25 * ((*cov)(0, 0) + (*cov)(1, 1) - 2.0 * (*cov)(0, 1));
            h.model = true;
        }
    }
    if (!(h.var > 0.0) || !std::isfinite(h.var))
        h.error = "two-position needs the standard error of each dwell (at least 2 samples each)";
    return h;
}

} // namespace

HeadingEstimate estimateFourPositionAxes(const std::vector<AxisInput>& axes, double latitudeDeg) {
    const std::string method = "four-position";
    if (axes.empty())
        return invalid(method, "no axis to estimate from");
    std::vector<HeadingEstimate> own;
    std::vector<Eigen::Matrix2d> info;
    std::vector<Eigen::Vector2d> rhs;
    bool allModels = true;
    for (const AxisInput& a : axes) {
        HeadingEstimate e = estimateFourPosition(a.means, latitudeDeg, a.noise);
        // An axis alone may refuse for want of a signal its noise hides; its components still count.
        if (!(e.var_c > 0.0 && e.var_s > 0.0))
            return invalid(method, a.name + " axis: " + e.error);
        const Eigen::Matrix2d r = turnBack(a.azimuth_deg);
        Eigen::Matrix2d c;
        c << e.var_c, e.cov_cs, e.cov_cs, e.var_s;
        const Eigen::Matrix2d w = (r * c * r.transpose()).inverse();
        info.push_back(w);
        rhs.push_back(w * (r * Eigen::Vector2d(e.c_dps, e.s_dps)));
        allModels = allModels && e.sigma_basis == "noise model";
        own.push_back(std::move(e));
    }
    Eigen::Vector2d cs;
    Eigen::Matrix2d cov;
    if (!solveComponents(info, rhs, cs, cov))
        return invalid(method, "the axes' components are singular");
    HeadingEstimate e;
    e.method = method;
    setHeadingFromComponents(e, cs(0), cs(1), cov(0, 0), cov(1, 1), cov(0, 1), latitudeDeg);
    describeAxes(e, axes, own, allModels);
    return e;
}

HeadingEstimate estimateTwoPositionAxes(const std::vector<AxisInput>& axes, double latitudeDeg) {
    const std::string method = "two-position";
    if (axes.empty())
        return invalid(method, "no axis to estimate from");
    if (auto msg = validateLatitude(latitudeDeg); !msg.empty())
        return invalid(method, msg);
    std::vector<HeadingEstimate> own;
    std::vector<Eigen::Matrix2d> info;
    std::vector<Eigen::Vector2d> rhs;
    std::vector<double> phis;
    bool allModels = true;
    for (const AxisInput& a : axes) {
        const HalfDifference h = halfDifference(a.means, a.noise);
        if (!h.error.empty())
            return invalid(method, a.name + " axis: " + h.error);
        // d = A cos(psi + gamma + theta1) = c cos(phi) - s sin(phi), phi = gamma + theta1.
        const double phi = degToRad(a.azimuth_deg + h.theta1_deg);
        const Eigen::Vector2d row(std::cos(phi), -std::sin(phi));
        phis.push_back(phi);
        info.push_back(row * row.transpose() / h.var);
        rhs.push_back(row * h.value_dps / h.var);
        allModels = allModels && h.model;
        own.push_back(estimateTwoPosition(a.means, latitudeDeg, a.noise));
    }
    if (axes.size() == 1)
        return own.front();
    Eigen::Vector2d cs;
    Eigen::Matrix2d cov;
    // Parallel axes (within 10 deg, or 180 apart) measure one component twice: no pair spans the plane.
    double spread = 0.0;
    for (std::size_t i = 0; i < phis.size(); ++i)
        for (std::size_t j = i + 1; j < phis.size(); ++j)
            spread = std::max(spread, std::fabs(std::sin(phis[i] - phis[j])));
    if (spread < std::sin(degToRad(10.0)) || !solveComponents(info, rhs, cs, cov)) {
        HeadingEstimate x = own.front();
        x.diagnostics.push_back("the axes are parallel (within 10 deg): two-position uses the " +
                                axes.front().name + " axis alone");
        return x;
    }
    HeadingEstimate e;
    e.method = method;
    setHeadingFromComponents(e, cs(0), cs(1), cov(0, 0), cov(1, 1), cov(0, 1), latitudeDeg);
    describeAxes(e, axes, own, allModels);
    e.diagnostics.push_back(
        "two-position on " + std::to_string(axes.size()) +
        " axes: both Earth-rate components measured (no east/west ambiguity, the amplitude "
        "measured, not assumed)");
    return e;
}

} // namespace northseek::northfinding
