#include "core/math/northfinding/estimators.h"
#include "core/math/angles.h"
#include "core/math/northfinding/noise_covariance.h"
#include "core/math/units.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace northseek::northfinding {
namespace {

using units::degToRad;
using units::radToDeg;

std::string fmt(const char* format, double a) {
    char buf[256];
    std::snprintf(buf, sizeof buf, format, a);
    return buf;
}
std::string fmt(const char* format, double a, double b) {
    char buf[256];
    std::snprintf(buf, sizeof buf, format, a, b);
    return buf;
}

HeadingEstimate invalid(const std::string& method, const std::string& message) {
    HeadingEstimate e;
    e.method = method;
    e.valid = false;
    e.error = message;
    return e;
}

bool sameAngle(double a, double b, double tol) {
    return angles::absoluteDifference(a, b) <= tol;
}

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

// var(psi) in rad^2 from the (c, s) covariance, at the estimate itself.
double headingVariance(double c, double s, double varC, double varS, double covCS) {
    const double a2 = c * c + s * s;
    return (s * s * varC + c * c * varS - 2.0 * c * s * covCS) / (a2 * a2);
}

// Student-t 0.975 quantile (Cornish-Fisher expansion about the normal, good to ~1e-3 for dof >= 3).
double t975(int dof) {
    const double z = 1.959963984540054;
    if (dof <= 0)
        return z;
    const double n = dof, z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

int distinctAngles(const std::vector<PositionMean>& means, const std::vector<int>& use, double tol) {
    std::vector<double> seen;
    for (int i : use) {
        const double a = means[i].table_deg;
        if (std::none_of(seen.begin(), seen.end(), [&](double s) { return sameAngle(s, a, tol); }))
            seen.push_back(a);
    }
    return static_cast<int>(seen.size());
}

} // namespace

std::string validateLatitude(double latitudeDeg) {
    if (!std::isfinite(latitudeDeg))
        return "latitude is missing or not a number (give --latitude DEG or a '# latitude_deg:' line)";
    if (std::fabs(latitudeDeg) > kMaxAbsLatitudeDeg)
        return fmt("latitude %.3f deg is beyond +-89.9 deg: no horizontal Earth rate to measure there",
                   latitudeDeg);
    return {};
}

bool allFinite(const std::vector<Sample>& samples, std::string* where) {
    for (size_t i = 0; i < samples.size(); ++i) {
        if (!std::isfinite(samples[i].rate_dps) || !std::isfinite(samples[i].t_s)) {
            if (where)
                *where = "sample " + std::to_string(i) + " (t_s " + fmt("%.6g", samples[i].t_s) +
                         ") has a non-finite " + (std::isfinite(samples[i].t_s) ? "rate" : "time");
            return false;
        }
    }
    return true;
}

std::vector<char> dwellMask(const std::vector<Sample>& samples, const DwellOptions& options) {
    std::vector<char> mask(samples.size(), 0);
    const bool hasPhase = std::any_of(samples.begin(), samples.end(),
                                      [](const Sample& s) { return s.phase != Phase::Unknown; });
    const double tol = options.angle_tolerance_deg;
    double runAngle = std::numeric_limits<double>::quiet_NaN(), runStart = 0.0;
    for (size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        const bool finite = std::isfinite(s.rate_dps) && std::isfinite(s.table_deg) && std::isfinite(s.t_s);
        if (hasPhase) {
            mask[i] = finite && s.phase == Phase::Dwell;
        } else if (finite) {
            // Constant-angle run: starts at the first sample with this angle; dwell after settle_s, and never
            // the first sample of the run (the table may have been moving into it).
            if (!(std::isfinite(runAngle) && std::fabs(s.table_deg - runAngle) <= tol)) {
                runAngle = s.table_deg;
                runStart = s.t_s;
            } else {
                mask[i] = s.t_s - runStart >= options.settle_s;
            }
        } else {
            runAngle = std::numeric_limits<double>::quiet_NaN();
        }
    }
    return mask;
}

std::vector<PositionMean> positionMeans(const std::vector<Sample>& samples, const DwellOptions& options) {
    std::vector<PositionMean> out;
    const std::vector<char> mask = dwellMask(samples, options);
    const double tol = options.angle_tolerance_deg;

    // Running dwell (Welford for the variance).
    bool open = false;
    long n = 0;
    double mean = 0.0, m2 = 0.0, tFirst = 0.0, tLast = 0.0, angle = 0.0, tempSum = 0.0;
    bool tempOk = true;
    int position = -1;
    auto close = [&]() {
        if (open && n >= 2) {
            PositionMean pm;
            pm.table_deg = angle;
            pm.mean_rate_dps = mean;
            pm.sem_dps = std::sqrt(m2 / static_cast<double>(n - 1) / static_cast<double>(n));
            pm.samples = n;
            pm.t_mid_s = 0.5 * (tFirst + tLast);
            // n samples cover n intervals: the last sample's interval ends one tau0 after it.
            pm.duration_s = (tLast - tFirst) * static_cast<double>(n) / static_cast<double>(n - 1);
            pm.mean_temp_c =
                tempOk ? tempSum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
            pm.position = position;
            out.push_back(pm);
        }
        open = false;
        n = 0;
        mean = m2 = tempSum = 0.0;
        tempOk = true;
    };

    for (size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        if (!mask[i]) {
            close();
            continue;
        }
        if (open && (std::fabs(s.table_deg - angle) > tol || s.position != position))
            close();
        if (!open) {
            open = true;
            angle = s.table_deg;
            position = s.position;
            tFirst = s.t_s;
        }
        ++n;
        const double d = s.rate_dps - mean;
        mean += d / static_cast<double>(n);
        m2 += d * (s.rate_dps - mean);
        tLast = s.t_s;
        if (std::isfinite(s.temp_c))
            tempSum += s.temp_c;
        else
            tempOk = false;
    }
    close();
    return out;
}

void setHeadingFromComponents(HeadingEstimate& e, double c, double s, double varC, double varS, double covCS,
                              double latitudeDeg, double z) {
    e.c_dps = c;
    e.s_dps = s;
    e.var_c = varC;
    e.var_s = varS;
    e.cov_cs = covCS;
    const double amp = std::hypot(c, s);
    e.amplitude_dps = amp;
    e.amplitude_sigma_dps =
        amp > 0.0 ? std::sqrt(std::max(0.0, c * c * varC + s * s * varS + 2.0 * c * s * covCS)) / amp
                  : std::sqrt(0.5 * (varC + varS));
    e.heading_deg = angles::wrap360(radToDeg(std::atan2(s, c)));
    // The linearised sigma is the spread across the (c, s) vector divided by its length. Noise can stretch
    // the fitted amplitude far past the Earth rate (three dwells 20 deg apart once gave 240 deg/h for 13),
    // and the sigma then shrank with it: the heading is only as well known as the spread against the true
    // amplitude, so with the latitude known the smaller of the two divides. 180 deg: nothing known.
    double amplitudeForSigma = amp;
    if (std::isfinite(latitudeDeg))
        amplitudeForSigma = std::min(amp, units::horizontalEarthRateDegPerS(latitudeDeg));
    const double sigma =
        amplitudeForSigma > 0.0
            ? std::min(180.0, radToDeg(std::sqrt(std::max(0.0, headingVariance(c, s, varC, varS, covCS))) *
                                       amp / amplitudeForSigma))
            : 180.0;
    e.sigma_deg = sigma;
    const double half = std::min(180.0, z * sigma);
    e.ci95_low_deg = angles::wrap360(e.heading_deg - half);
    e.ci95_high_deg =
        half >= 180.0 ? angles::wrap360(e.heading_deg + half - 1e-9) : angles::wrap360(e.heading_deg + half);
    const double ratio = amp / units::earthRateDegPerS;
    e.latitude_from_amplitude_deg =
        ratio <= 1.0 ? radToDeg(std::acos(ratio)) : std::numeric_limits<double>::quiet_NaN();
    e.latitude_deg = latitudeDeg;
    e.valid = true;
    if (amp < 2.0 * e.amplitude_sigma_dps)
        e.diagnostics.push_back(fmt("the Earth-rate amplitude (%.3g deg/h) is not significant against its "
                                    "uncertainty (%.3g deg/h): the heading is unreliable; measure longer",
                                    units::degPerSToDegPerH(amp),
                                    units::degPerSToDegPerH(e.amplitude_sigma_dps)));
    else if (sigma > 20.0)
        e.diagnostics.push_back(fmt("sigma %.1f deg is large: the interval is only approximate", sigma));
    if (std::isfinite(latitudeDeg)) {
        const double expected = units::horizontalEarthRateDegPerS(latitudeDeg);
        const double rel = amp / expected - 1.0;
        // Flag when the amplitude misses the Earth rate by more than 3 sigma and by at least 10 %.
        if (std::fabs(rel) > 0.10 && std::fabs(amp - expected) > 3.0 * e.amplitude_sigma_dps)
            e.diagnostics.push_back(
                fmt("amplitude %.0f %% ", std::fabs(rel) * 100.0) + (rel < 0.0 ? "below" : "above") +
                " the Earth rate at this latitude: check latitude, leveling or scale factor");
    }
}

HeadingEstimate estimateFit(const std::vector<PositionMean>& means, const FitOptions& options) {
    const std::string method = "fit";
    if (std::isfinite(options.latitude_deg)) {
        if (auto msg = validateLatitude(options.latitude_deg); !msg.empty())
            return invalid(method, msg);
    }
    if (means.empty())
        return invalid(method, "no dwell data (no samples with phase dwell or a constant table angle)");
    std::vector<int> use;
    for (int i = 0; i < static_cast<int>(means.size()); ++i)
        if (std::find(options.excluded_positions.begin(), options.excluded_positions.end(), i) ==
            options.excluded_positions.end())
            use.push_back(i);
    for (int i : use)
        if (!std::isfinite(means[i].mean_rate_dps) || !std::isfinite(means[i].table_deg))
            return invalid(method,
                           "position " + std::to_string(i) + " has a non-finite mean rate or table angle");
    const int distinct = distinctAngles(means, use, 1e-6);
    if (distinct < 3)
        return invalid(method, "the fit needs dwells at 3 or more distinct table angles (got " +
                                   std::to_string(distinct) + (distinct == 1 ? " position only)" : ")"));

    const int n = static_cast<int>(use.size());
    DriftModel drift = options.drift;
    if (drift == DriftModel::Auto)
        drift = n >= 5 && (!options.noise || options.noise->rate_ramp_deg_per_h2 > 0.0) ? DriftModel::Linear
                                                                                        : DriftModel::None;
    const int driftTerms = drift == DriftModel::Linear ? 1 : drift == DriftModel::Quadratic ? 2 : 0;
    const int p = 3 + driftTerms + (options.temperature_term ? 1 : 0);
    if (n < p)
        return invalid(method, "the fit with these drift/temperature terms needs at least " +
                                   std::to_string(p) + " dwells (got " + std::to_string(n) + ")");

    // Time regressors in hours about the mean dwell mid-time keep the normal equations well scaled. The mean
    // of a dwell of the quadratic term is (t_mid - tbar)^2 + duration^2 / 12 (exact for the interval mean).
    double tbar = 0.0, tempBar = 0.0;
    for (int i : use) {
        tbar += means[i].t_mid_s;
        tempBar += means[i].mean_temp_c;
    }
    tbar /= n;
    tempBar /= n;
    if (options.temperature_term && !std::isfinite(tempBar))
        return invalid(method, "temperature term requested but the stream has no temperature at every dwell");

    Eigen::MatrixXd x(n, p);
    Eigen::VectorXd y(n);
    for (int r = 0; r < n; ++r) {
        const PositionMean& m = means[use[r]];
        const double th = degToRad(m.table_deg);
        const double th_h = (m.t_mid_s - tbar) / units::secondsPerHour;
        int col = 0;
        x(r, col++) = std::cos(th);
        x(r, col++) = -std::sin(th);
        x(r, col++) = 1.0;
        if (driftTerms >= 1)
            x(r, col++) = th_h;
        if (driftTerms >= 2) {
            const double d_h = m.duration_s / units::secondsPerHour;
            x(r, col++) = th_h * th_h + d_h * d_h / 12.0;
        }
        if (options.temperature_term)
            x(r, col++) = m.mean_temp_c - tempBar;
        y(r) = m.mean_rate_dps;
    }

    // Whitening: L^-1 with Sigma = L L^T (noise model), or diag(1 / sem).
    HeadingEstimate e;
    e.method = method;
    double fittedFlicker = 0.0; // deg/h, when the residuals set a bias-instability level
    Eigen::MatrixXd xw;
    Eigen::VectorXd yw;
    bool haveSem = true;
    for (int i : use)
        if (!(means[i].sem_dps > 0.0 && std::isfinite(means[i].sem_dps)))
            haveSem = false;
    if (options.noise) {
        std::vector<Interval> iv;
        for (int i : use) {
            if (!(means[i].duration_s > 0.0))
                return invalid(method, "position " + std::to_string(i) +
                                           " has no dwell duration for the noise model");
            iv.push_back(
                {means[i].t_mid_s - 0.5 * means[i].duration_s, means[i].t_mid_s + 0.5 * means[i].duration_s});
        }
        const Eigen::MatrixXd cov = meanCovariance(*options.noise, iv);
        Eigen::LLT<Eigen::MatrixXd> llt(cov);
        if (llt.info() != Eigen::Success || !(cov.diagonal().minCoeff() > 0.0))
            return invalid(method, "the noise model gives a singular covariance (is its ARW zero?)");
        xw = llt.matrixL().solve(x);
        yw = llt.matrixL().solve(y);
        e.sigma_basis = "noise model";
    } else if (haveSem) {
        Eigen::VectorXd w(n);
        for (int r = 0; r < n; ++r)
            w(r) = 1.0 / means[use[r]].sem_dps;
        xw = w.asDiagonal() * x;
        yw = w.asDiagonal() * y;
        e.sigma_basis = "residuals";
        // Residuals larger than the dwells' own scatter predicts mean correlated bias (bias instability).
        // Plain chi2 inflation assumes it is white across the harmonics of the plan, but 1/f noise is
        // strongest at the lowest one, where the heading lives: fit the flicker level B instead, so that the
        // GLS chi2 per dof is 1 with Sigma(B) = diag(sem^2) + flicker covariance (noise_covariance.h), and
        // use that Sigma.
        const int dofHere = n - p;
        bool durations = true;
        for (int i : use)
            durations = durations && means[i].duration_s > 0.0;
        if (dofHere >= 3 && durations) {
            std::vector<Interval> iv;
            for (int i : use)
                iv.push_back({means[i].t_mid_s - 0.5 * means[i].duration_s,
                              means[i].t_mid_s + 0.5 * means[i].duration_s});
            Eigen::VectorXd sem2(n);
            for (int r = 0; r < n; ++r)
                sem2(r) = means[use[r]].sem_dps * means[use[r]].sem_dps;
            NoiseModel unit;
            unit.bias_instability_deg_per_h = 1.0;
            const Eigen::MatrixXd flickerUnit = meanCovariance(unit, iv); // scales with B^2
            auto chi2At = [&](double b2, Eigen::MatrixXd* lOut) {
                Eigen::MatrixXd cov = flickerUnit * b2;
                cov.diagonal() += sem2;
                Eigen::LLT<Eigen::MatrixXd> llt(cov);
                const Eigen::MatrixXd xl = llt.matrixL().solve(x);
                const Eigen::VectorXd yl = llt.matrixL().solve(y);
                const Eigen::VectorXd bl = xl.colPivHouseholderQr().solve(yl);
                if (lOut)
                    *lOut = llt.matrixL();
                return (yl - xl * bl).squaredNorm() / dofHere;
            };
            // Only when the excess is significant (one-sided 95 %): white noise alone would otherwise get a
            // fitted flicker term in half of all runs and a needlessly wide interval.
            if (chi2At(0.0, nullptr) > 1.0 + 1.645 * std::sqrt(2.0 / dofHere)) {
                // chi2(B) falls as B grows: bisect log B (deg/h) over [1e-4, 1e4].
                double lo = -4.0, hi = 4.0;
                if (chi2At(std::pow(10.0, 2 * hi), nullptr) <= 1.0) {
                    for (int it = 0; it < 40; ++it) {
                        const double mid = 0.5 * (lo + hi);
                        (chi2At(std::pow(10.0, 2 * mid), nullptr) > 1.0 ? lo : hi) = mid;
                    }
                    Eigen::MatrixXd l;
                    chi2At(std::pow(10.0, 2 * hi), &l);
                    xw = l.triangularView<Eigen::Lower>().solve(x);
                    yw = l.triangularView<Eigen::Lower>().solve(y);
                    fittedFlicker = std::pow(10.0, hi);
                    e.sigma_basis = "residuals";
                }
            }
        }
    } else {
        xw = x;
        yw = y;
        e.sigma_basis = "residuals";
    }

    Eigen::JacobiSVD<Eigen::MatrixXd> svd(xw, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto sv = svd.singularValues();
    if (!(sv(sv.size() - 1) > 1e-9 * sv(0)))
        return invalid(method,
                       "the design is singular: the drift/temperature terms cannot be told apart from the "
                       "heading with these positions (use drift none or more positions)");
    const Eigen::VectorXd beta = svd.solve(yw);
    const Eigen::MatrixXd vinv = sv.cwiseInverse().asDiagonal() * svd.matrixV().transpose();
    Eigen::MatrixXd covBeta = vinv.transpose() * vinv; // (Xw^T Xw)^-1
    const Eigen::VectorXd rw = yw - xw * beta;
    const int dof = n - p;
    const double chi2 = rw.squaredNorm();
    e.dof = dof;
    e.chi2_per_dof = dof > 0 ? chi2 / dof : 0.0;

    double scale = 1.0, z = 1.959963984540054;
    if (!options.noise && !haveSem) {
        // No per-position uncertainty at all: the residuals are the only noise estimate (Student t interval).
        if (dof < 1)
            return invalid(method,
                           "no dwell standard errors and no degrees of freedom left: cannot give a sigma");
        scale = e.chi2_per_dof;
        z = t975(dof);
    } else if (fittedFlicker > 0.0) {
        // The flicker level was chosen to make chi2 / dof = 1: its scale is estimated, so a Student t
        // interval.
        z = t975(dof);
        e.diagnostics.push_back(
            fmt("residuals exceed the white noise of the dwells: sigma uses a bias instability "
                "of %.3g deg/h fitted to them",
                fittedFlicker));
    } else if (dof > 0) {
        // Residual-based inflation: with the white-noise SEM, correlated bias shows up as chi2/dof > 1. With
        // a noise model, inflate only beyond its 99 % chi-square bound (a mismatch of model and data).
        const double bound = options.noise ? 1.0 + 2.326 * std::sqrt(2.0 / dof) : 1.0;
        if (e.chi2_per_dof > bound) {
            scale = e.chi2_per_dof;
            if (options.noise)
                e.diagnostics.push_back(
                    fmt("residuals are %.1f x larger than the noise model predicts: sigma "
                        "inflated accordingly",
                        std::sqrt(e.chi2_per_dof)));
        }
    } else {
        e.sigma_basis = options.noise ? "noise model" : "white";
    }
    covBeta *= scale;

    setHeadingFromComponents(e, beta(0), beta(1), covBeta(0, 0), covBeta(1, 1), covBeta(0, 1),
                             options.latitude_deg, z);
    e.bias_dps = beta(2);
    e.drift_dps_per_h = driftTerms >= 1 ? beta(3) : 0.0;
    e.total_time_s = 0.0;
    const Eigen::VectorXd fitted = x * beta;
    e.positions = means;
    for (int r = 0; r < n; ++r)
        e.positions[use[r]].residual_dps = y(r) - fitted(r);
    for (int i : use)
        e.total_time_s += means[i].duration_s;
    if (!options.excluded_positions.empty())
        e.diagnostics.push_back(std::to_string(means.size() - use.size()) +
                                " position(s) excluded from the fit");

    // What the drift term costs, or what leaving it out risks, on this plan (METHOD.md section 4: a linear
    // bias change D over one monotonic sweep biases psi by up to D / (pi A); forward-then-back removes it).
    const double c = beta(0), s = beta(1), a2 = c * c + s * s;
    if (a2 > 0.0) {
        const Eigen::Vector2d grad(-s / a2, c / a2); // d psi / d(c, s), rad per deg/s
        if (driftTerms >= 1) {
            const Eigen::MatrixXd xr = xw.leftCols(3);
            const Eigen::Matrix3d covR = (xr.transpose() * xr).inverse() * scale;
            const double withDrift = std::sqrt(grad.dot(covBeta.topLeftCorner(2, 2) * grad));
            const double without = std::sqrt(grad.dot(covR.topLeftCorner(2, 2) * grad));
            if (without > 0.0 && withDrift / without > 1.05)
                e.diagnostics.push_back(
                    fmt("the linear drift term costs %.0f %% in sigma on this plan (%.2f deg "
                        "without it); a forward-then-back order avoids that cost",
                        (withDrift / without - 1.0) * 100.0, radToDeg(without)));
        } else if (n >= 4) {
            // Heading shift per unmodelled drift of 1 deg/h: the LS projection of the time column.
            Eigen::VectorXd tcol(n);
            Eigen::VectorXd wts = Eigen::VectorXd::Ones(n);
            for (int r = 0; r < n; ++r) {
                tcol(r) =
                    (means[use[r]].t_mid_s - tbar) / units::secondsPerHour * units::degPerHToDegPerS(1.0);
                if (haveSem && !options.noise)
                    wts(r) = 1.0 / (means[use[r]].sem_dps * means[use[r]].sem_dps);
            }
            const Eigen::MatrixXd xr = x.leftCols(3);
            const Eigen::MatrixXd xtw = xr.transpose() * wts.asDiagonal();
            const Eigen::Vector3d d = (xtw * xr).ldlt().solve(xtw * tcol);
            const double shift = std::fabs(radToDeg(grad.dot(d.head<2>())));
            if (shift > 0.1)
                e.diagnostics.push_back(
                    fmt("drift not modelled: a linear bias drift of 1 deg/h would shift this "
                        "heading by %.2f deg on this plan (use drift linear or a forward-then-back "
                        "order)",
                        shift));
        }
    }
    return e;
}

HeadingEstimate estimateFit(const std::vector<Sample>& samples, const FitOptions& options,
                            const DwellOptions& dwell) {
    std::string where;
    if (!allFinite(samples, &where))
        return invalid("fit", where);
    return estimateFit(positionMeans(samples, dwell), options);
}

HeadingEstimate estimateTwoPosition(const std::vector<PositionMean>& means, double latitudeDeg) {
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
    if (std::fabs(r) > 1.0)
        e.diagnostics.push_back(
            fmt("(w1 - w2) / 2A = %.3f exceeds 1 in magnitude (noise, wrong latitude or scale "
                "factor): clipped",
                r));
    const double rc = std::clamp(r, -1.0, 1.0);
    const double alpha = std::acos(rc); // azimuth of the axis at th1, in [0, pi]: east/west ambiguous
    const double sr = std::sqrt(p1.sem * p1.sem + p2.sem * p2.sem) / (2.0 * a);
    // d alpha / d r = 1 / sqrt(1 - r^2); at |r| -> 1 the error is sqrt(2 |dr|) instead, whose rms is
    // sqrt(0.8 sigma_r): the floor on 1 - r^2 joins the two regimes.
    const double sa = std::isfinite(sr) ? sr / std::sqrt(std::max(1.0 - rc * rc, 1.25 * sr)) : kNaN;
    e.heading_deg = angles::wrap360(radToDeg(alpha) - th1);
    e.alternative_headings_deg.push_back(angles::wrap360(-radToDeg(alpha) - th1));
    e.sigma_deg = std::isfinite(sa) ? std::min(180.0, radToDeg(sa)) : kNaN;
    const double half = std::isfinite(e.sigma_deg) ? std::min(180.0, 1.959963984540054 * e.sigma_deg) : 180.0;
    e.ci95_low_deg = angles::wrap360(e.heading_deg - half);
    e.ci95_high_deg = angles::wrap360(e.heading_deg + half);
    e.amplitude_dps = a; // assumed, not measured: two positions cannot separate A from cos(psi)
    e.amplitude_sigma_dps = 0.0;
    e.latitude_from_amplitude_deg = kNaN;
    e.bias_dps = 0.5 * (p1.mean + p2.mean);
    e.c_dps = a * std::cos(degToRad(e.heading_deg));
    e.s_dps = a * std::sin(degToRad(e.heading_deg));
    e.sigma_basis = "white";
    e.positions = means;
    for (const auto& m : means)
        if (sameAngle(m.table_deg, th1, tol) || sameAngle(m.table_deg, th1 + 180.0, tol))
            e.total_time_s += m.duration_s;
    if (!std::isfinite(sa)) {
        e.valid = false;
        e.error = "two-position needs the standard error of each dwell (at least 2 samples each)";
        return e;
    }
    e.diagnostics.push_back(fmt("two-position cannot tell east from west: %.2f deg is equally consistent",
                                e.alternative_headings_deg.front()));
    if (std::fabs(std::sin(alpha)) < 0.5)
        e.diagnostics.push_back(fmt("two-position near north/south (axis %.0f deg from the N-S line): "
                                    "ill-conditioned, sigma %.1f deg; use four-position or the fit",
                                    radToDeg(std::min(alpha, units::pi - alpha)), e.sigma_deg));
    e.diagnostics.push_back(
        "two-position assumes the amplitude A = omega_e cos(latitude) exactly (scale factor "
        "and latitude errors go into the heading)");
    return e;
}

HeadingEstimate estimateFourPosition(const std::vector<PositionMean>& means, double latitudeDeg) {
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
    const Eigen::Matrix2d cov = rot * Eigen::Vector2d(vcp, vsp).asDiagonal() * rot.transpose();
    HeadingEstimate e;
    e.method = method;
    setHeadingFromComponents(e, cs(0), cs(1), cov(0, 0), cov(1, 1), cov(0, 1), latitudeDeg);
    e.sigma_basis = "white";
    e.bias_dps = 0.25 * (p[0].mean + p[1].mean + p[2].mean + p[3].mean);
    e.positions = means;
    for (const auto& m : means)
        for (int k = 0; k < 4; ++k)
            if (sameAngle(m.table_deg, th0 + 90.0 * k, tol))
                e.total_time_s += m.duration_s;
    return e;
}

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
    const int p = 3 + (drift == DriftModel::Linear ? 1 : drift == DriftModel::Quadratic ? 2 : 0);

    double tbar = 0.0;
    for (const Sample* s : use)
        tbar += s->t_s;
    tbar /= static_cast<double>(use.size());
    // Revolutions turned (unwrapped |d theta|) and the batch each sample falls in.
    std::vector<double> turned(use.size(), 0.0);
    for (size_t i = 1; i < use.size(); ++i)
        turned[i] =
            turned[i - 1] + std::fabs(angles::signedDifference(use[i]->table_deg, use[i - 1]->table_deg));
    const double revs = turned.back() / 360.0;
    if (revs < 1.0)
        return invalid(
            method, fmt("continuous rotation needs at least one revolution of the table (got %.2f)", revs));

    auto row = [&](const Sample& s, double* h) {
        const double th = degToRad(s.table_deg);
        const double th_h = (s.t_s - tbar) / units::secondsPerHour;
        h[0] = std::cos(th);
        h[1] = -std::sin(th);
        h[2] = 1.0;
        if (p > 3)
            h[3] = th_h;
        if (p > 4)
            h[4] = th_h * th_h;
    };
    using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5>;
    using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 5, 1>;
    Mat xtx = Mat::Zero(p, p);
    Vec xty = Vec::Zero(p);
    double h[5];
    for (const Sample* s : use) {
        row(*s, h);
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
        return invalid(method, "continuous regression is singular");
    const Vec beta = ldlt.solve(xty);
    double rss = 0.0;
    for (const Sample* s : use) {
        row(*s, h);
        double f = 0.0;
        for (int i = 0; i < p; ++i)
            f += h[i] * beta(i);
        rss += (s->rate_dps - f) * (s->rate_dps - f);
    }
    const long n = static_cast<long>(use.size());
    const double s2 = rss / static_cast<double>(n - p);
    const Mat covOls = ldlt.solve(Mat::Identity(p, p)) * s2;

    HeadingEstimate e;
    e.method = method;
    e.dof = static_cast<int>(std::min<long>(n - p, 1L << 30));
    Eigen::Matrix2d cov = covOls.topLeftCorner(2, 2);
    e.sigma_basis = "residuals";
    // Batch means over whole revolutions: sees noise correlated over less than a batch, which the per-sample
    // residuals (assumed white) do not.
    const int batches = std::min(options.max_batches, static_cast<int>(std::floor(revs)));
    if (batches >= options.min_batches) {
        const double perBatch = turned.back() / batches;
        std::vector<Eigen::Vector2d> est;
        size_t i = 0;
        for (int b = 0; b < batches; ++b) {
            Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
            Eigen::Vector3d v = Eigen::Vector3d::Zero();
            const double end = (b + 1 == batches) ? turned.back() + 1.0 : perBatch * (b + 1);
            for (; i < use.size() && turned[i] < end; ++i) {
                row(*use[i], h);
                const Eigen::Vector3d hh(h[0], h[1], h[2]);
                a += hh * hh.transpose();
                v += hh * use[i]->rate_dps;
            }
            Eigen::LDLT<Eigen::Matrix3d> l(a);
            if (l.info() == Eigen::Success)
                est.push_back(l.solve(v).head<2>());
        }
        if (static_cast<int>(est.size()) >= options.min_batches) {
            Eigen::Vector2d mean = Eigen::Vector2d::Zero();
            for (const auto& v : est)
                mean += v;
            mean /= static_cast<double>(est.size());
            Eigen::Matrix2d sc = Eigen::Matrix2d::Zero();
            for (const auto& v : est)
                sc += (v - mean) * (v - mean).transpose();
            const double k = static_cast<double>(est.size());
            const Eigen::Matrix2d covBatch = sc / (k - 1.0) / k;
            const double c = beta(0), s = beta(1);
            if (headingVariance(c, s, covBatch(0, 0), covBatch(1, 1), covBatch(0, 1)) >
                headingVariance(c, s, cov(0, 0), cov(1, 1), cov(0, 1))) {
                cov = covBatch;
                e.sigma_basis = "batch means";
            }
        }
    } else {
        e.diagnostics.push_back(
            fmt("only %.1f revolutions: sigma assumes white noise (needs %.0f for batch means)", revs,
                static_cast<double>(options.min_batches)));
    }
    setHeadingFromComponents(e, beta(0), beta(1), cov(0, 0), cov(1, 1), cov(0, 1), options.latitude_deg);
    e.bias_dps = beta(2);
    e.drift_dps_per_h = p > 3 ? beta(3) : 0.0;
    e.total_time_s = use.back()->t_s - use.front()->t_s;
    return e;
}

} // namespace northseek::northfinding
