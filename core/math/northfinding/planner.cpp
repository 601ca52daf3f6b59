#include "core/math/northfinding/planner.h"
#include "core/math/northfinding/noise_covariance.h"
#include "core/math/units.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace northseek::northfinding {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool whiteOnly(const NoiseModel& m) {
    return m.bias_instability_deg_per_h == 0.0 && m.rrw_deg_per_h_per_sqrt_h == 0.0 &&
           m.quantization_deg == 0.0;
}

// Table angles of the dwells in order: sweeps alternate forward and back.
std::vector<double> dwellAngles(const SchemeParameters& p) {
    std::vector<double> out;
    if (p.scheme == Scheme::TwoPosition)
        return {90.0, 270.0}; // the best heading (east/west): the first dwell's axis points east
    if (p.scheme == Scheme::FourPosition)
        return {0.0, 90.0, 180.0, 270.0};
    if (p.scheme == Scheme::Maytag) {
        for (int k = 0; k < std::max(1, p.sweeps); ++k)
            out.insert(out.end(), {0.0, 180.0, 90.0, 270.0});
        return out;
    }
    const int m = std::max(3, p.positions);
    for (int k = 0; k < std::max(1, p.sweeps); ++k)
        for (int i = 0; i < m; ++i)
            out.push_back(360.0 / m * ((k % 2 == 0) ? i : m - 1 - i));
    return out;
}

// rms over heading of sigma_psi (rad), from the covariance of (c, s): (var_c + var_s) / (2 A^2).
double rmsHeadingSigma(double varC, double varS, double a) {
    return std::sqrt(0.5 * (varC + varS)) / a;
}

} // namespace

std::string schemeName(Scheme scheme) {
    switch (scheme) {
    case Scheme::TwoPosition:
        return "two-position";
    case Scheme::FourPosition:
        return "four-position";
    case Scheme::NPosition:
        return "n-position";
    case Scheme::Continuous:
        return "continuous";
    case Scheme::Maytag:
        return "maytag";
    }
    return "";
}

double reversalLossS(const SchemeParameters& p) {
    const double ramp =
        p.table_accel_dps2 > 0.0 ? 2.0 * std::fabs(p.rotation_rate_dps) / p.table_accel_dps2 : 0.0;
    return ramp + 4.0 * 0.25;
}

double predictSigmaDeg(const SchemeParameters& p, const NoiseModel& noise, double latitudeDeg,
                       double totalTimeS) {
    const double a = units::horizontalEarthRateDegPerS(latitudeDeg);
    if (!(a > 0.0) || !(totalTimeS > 0.0))
        return kInf;
    const double arw = units::degPerSqrtHToDegPerSqrtS(noise.arw_deg_per_sqrt_h);

    if (p.scheme == Scheme::Continuous) {
        const double rotS = totalTimeS - p.overhead_s;
        const double f = std::fabs(p.rotation_rate_dps) / 360.0;
        if (!(rotS > 0.0) || !(f > 0.0) || rotS * f < 1.0)
            return kInf;
        // Each reversal's ramp is data left out (the estimator drops it), so T is the steady time.
        double steadyS = rotS;
        if (p.reverse_every_revolutions > 0.0)
            steadyS -= std::floor(rotS * f / p.reverse_every_revolutions) * reversalLossS(p);
        if (!(steadyS * f >= 1.0))
            return kInf;
        // Demodulation at the rotation frequency: var(c) = var(s) = 2 S(f_rot) / T (two-sided PSD).
        return units::radToDeg(std::sqrt(2.0 * twoSidedPsd(noise, f) / steadyS) / a);
    }

    const auto angles = dwellAngles(p);
    const int d = static_cast<int>(angles.size());
    const double dwell = totalTimeS / d - p.overhead_s;
    if (!(dwell > 0.0))
        return kInf;
    if (whiteOnly(noise)) {
        // METHOD.md section 4: two-position ARW / (A sqrt(T)) at east/west, the others ARW sqrt(2 / T) / A.
        const double t = dwell * d;
        if (p.scheme == Scheme::TwoPosition)
            return units::radToDeg(arw / (a * std::sqrt(t)));
        return units::radToDeg(arw * std::sqrt(2.0 / t) / a);
    }
    std::vector<Interval> iv;
    double t = 0.0;
    for (int i = 0; i < d; ++i) {
        t += p.overhead_s;
        iv.push_back({t, t + dwell});
        t += dwell;
    }
    const Eigen::MatrixXd cov = meanCovariance(noise, iv);
    if (p.scheme == Scheme::TwoPosition) {
        // psi near east: sigma = sqrt(var(w1 - w2)) / (2 A).
        const double v = cov(0, 0) + cov(1, 1) - 2.0 * cov(0, 1);
        return units::radToDeg(std::sqrt(v) / (2.0 * a));
    }
    if (p.scheme == Scheme::FourPosition) {
        // c' = (w0 - w180) / 2, s' = (w270 - w90) / 2.
        const double vc = 0.25 * (cov(0, 0) + cov(2, 2) - 2.0 * cov(0, 2));
        const double vs = 0.25 * (cov(3, 3) + cov(1, 1) - 2.0 * cov(1, 3));
        return units::radToDeg(rmsHeadingSigma(vc, vs, a));
    }
    // N-position: the GLS fit on [cos, -sin, 1] with the noise model (what estimateFit does with a model: its
    // Auto drift adds a time term only for a rate ramp), covariance (X^T S^-1 X)^-1.
    const int cols = noise.rate_ramp_deg_per_h2 > 0.0 ? 4 : 3;
    Eigen::MatrixXd x(d, cols);
    const double tmid = 0.5 * t;
    for (int i = 0; i < d; ++i) {
        const double th = units::degToRad(angles[i]);
        x(i, 0) = std::cos(th);
        x(i, 1) = -std::sin(th);
        x(i, 2) = 1.0;
        if (cols > 3)
            x(i, 3) = (0.5 * (iv[i].begin_s + iv[i].end_s) - tmid) / units::secondsPerHour;
    }
    Eigen::LLT<Eigen::MatrixXd> llt(cov);
    if (llt.info() != Eigen::Success)
        return kInf;
    const Eigen::MatrixXd xw = llt.matrixL().solve(x);
    const Eigen::MatrixXd info = xw.transpose() * xw;
    const Eigen::MatrixXd cb = info.ldlt().solve(Eigen::MatrixXd::Identity(cols, cols));
    return units::radToDeg(rmsHeadingSigma(cb(0, 0), cb(1, 1), a));
}

namespace {

// Shortest time with sigmaAt(t) <= targetDeg over [60 s, 7 days] (sigma falls with time): a log-spaced scan,
// then bisection in log time.
template <class SigmaAt> double firstTimeBelow(const SigmaAt& sigmaAt, double targetDeg) {
    if (!(targetDeg > 0.0))
        return kInf;
    const double lo = 60.0, hi = 7.0 * 86400.0;
    const int points = 80;
    double prevT = lo;
    for (int k = 0; k < points; ++k) {
        const double t = lo * std::pow(hi / lo, static_cast<double>(k) / (points - 1));
        if (sigmaAt(t) <= targetDeg) {
            if (k == 0)
                return t;
            double a = prevT, b = t; // sigma(a) > target >= sigma(b)
            for (int it = 0; it < 40; ++it) {
                const double m = std::sqrt(a * b);
                (sigmaAt(m) <= targetDeg ? b : a) = m;
            }
            return b;
        }
        prevT = t;
    }
    return kInf;
}

} // namespace

double timeToTargetS(const SchemeParameters& p, const NoiseModel& noise, double latitudeDeg,
                     double targetDeg) {
    return firstTimeBelow([&](double t) { return predictSigmaDeg(p, noise, latitudeDeg, t); }, targetDeg);
}

double timeToTargetS(const SchemeParameters& p, const PlanRequest& request) {
    return firstTimeBelow([&](double t) { return predictSigmaDeg(p, request, t); }, request.target_deg);
}

int axisCount(const PlanRequest& request) {
    return request.axis_noise.empty() ? std::max(1, request.axes)
                                      : static_cast<int>(request.axis_noise.size());
}

int axesUsed(Scheme scheme, const PlanRequest& request) {
    return scheme == Scheme::Continuous ? 1 : axisCount(request);
}

double predictSigmaDeg(const SchemeParameters& p, const PlanRequest& request, double totalTimeS) {
    const int used = axesUsed(p.scheme, request);
    double info = 0.0, quietest = kInf;
    for (int k = 0; k < used; ++k) {
        const NoiseModel& m = request.axis_noise.empty() ? request.noise : request.axis_noise[k];
        const double s = predictSigmaDeg(p, m, request.latitude_deg, totalTimeS);
        quietest = std::min(quietest, s);
        if (s > 0.0 && std::isfinite(s))
            info += 1.0 / (s * s);
    }
    if (p.scheme == Scheme::TwoPosition)
        return quietest;
    return info > 0.0 ? 1.0 / std::sqrt(info) : kInf;
}

PlanPrediction predictScheme(const SchemeParameters& p, const PlanRequest& request) {
    PlanPrediction out;
    out.scheme = p.scheme;
    out.name = schemeName(p.scheme);
    out.parameters = p;
    char buf[256];
    switch (p.scheme) {
    case Scheme::TwoPosition:
        std::snprintf(buf, sizeof buf,
                      "2 positions 180 deg apart at the best heading (axis east or west; near north/south it "
                      "degrades as 1/|sin psi|), %.0f s per move",
                      p.overhead_s);
        break;
    case Scheme::FourPosition:
        std::snprintf(buf, sizeof buf, "0/90/180/270 deg, %.0f s per move", p.overhead_s);
        break;
    case Scheme::NPosition:
        std::snprintf(buf, sizeof buf, "%d positions x %d sweep(s)%s, %.0f s per move",
                      std::max(3, p.positions), std::max(1, p.sweeps),
                      p.sweeps >= 2 ? " (alternating forward and back)" : "", p.overhead_s);
        break;
    case Scheme::Continuous:
        if (p.reverse_every_revolutions > 0.0)
            std::snprintf(buf, sizeof buf,
                          "continuous rotation at %.2f deg/s (%.1f rev/min), direction reversed every %g "
                          "revolutions (%.1f s of ramp each)",
                          p.rotation_rate_dps, p.rotation_rate_dps / 6.0, p.reverse_every_revolutions,
                          reversalLossS(p));
        else
            std::snprintf(buf, sizeof buf, "continuous rotation at %.2f deg/s (%.1f rev/min), one direction",
                          p.rotation_rate_dps, p.rotation_rate_dps / 6.0);
        break;
    case Scheme::Maytag:
        std::snprintf(buf, sizeof buf,
                      "maytagging: 180 deg flips 0/180 then 90/270, x %d, %.0f s per move (GLS fit)",
                      std::max(1, p.sweeps), p.overhead_s);
        break;
    }
    out.description = buf;
    out.axes = axesUsed(p.scheme, request);
    bool white = whiteOnly(request.noise);
    for (const NoiseModel& m : request.axis_noise)
        white = white && whiteOnly(m);
    out.method = white ? "closed form" : "covariance model";
    out.sigma_deg_at_time = predictSigmaDeg(p, request, request.time_s);
    out.time_to_target_s = timeToTargetS(p, request);
    double hi = std::max(4.0 * request.time_s, 3600.0);
    if (std::isfinite(out.time_to_target_s))
        hi = std::max(hi, 2.0 * out.time_to_target_s);
    const double lo = 60.0;
    for (int k = 0; k < 40; ++k) {
        const double t = lo * std::pow(hi / lo, k / 39.0);
        const double s = predictSigmaDeg(p, request, t);
        if (std::isfinite(s)) {
            out.time_s.push_back(t);
            out.sigma_deg.push_back(s);
        }
    }
    return out;
}

SchemeParameters recommendCarousel(const PlanRequest& request, double maxRateDps, double accelDps2,
                                   double rangeDps) {
    double top = maxRateDps;
    if (rangeDps > 0.0)
        top = std::min(top, 0.8 * rangeDps);
    SchemeParameters best{Scheme::Continuous, 0, 0, 5.0, std::min(6.0, top)};
    best.table_accel_dps2 = accelDps2;
    double bestSigma = kInf;
    // One revolution a minute up to the table's limit; a faster rate wins only by 1 % or more (a slower
    // table is gentler on the bench, the cable and the gyro's g-sensitivity).
    for (double rate : {6.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0, 120.0}) {
        if (rate > top + 1e-9)
            break;
        SchemeParameters p = best;
        p.rotation_rate_dps = rate;
        // The fewest reversals with at most 5 % of the time lost: N revolutions take N 360 / rate s.
        const double period = 360.0 / rate;
        p.reverse_every_revolutions = std::max(1.0, std::ceil(reversalLossS(p) / (0.05 * period)));
        const double sigma = predictSigmaDeg(p, request.noise, request.latitude_deg, request.time_s);
        if (sigma < 0.99 * bestSigma) {
            bestSigma = sigma;
            best = p;
        }
    }
    return best;
}

Recommendation recommend(const PlanRequest& request) {
    Recommendation r;
    SchemeParameters two{Scheme::TwoPosition, 2, 1, 5.0, 6.0};
    SchemeParameters four{Scheme::FourPosition, 4, 1, 5.0, 6.0};
    SchemeParameters npos{Scheme::NPosition, 36, 2, 5.0, 6.0};
    // Maytag: 15 s dwells, moves of 5 s, as many flip cycles as the time budget holds.
    SchemeParameters may{Scheme::Maytag, 4, 1, 5.0, 6.0};
    may.sweeps = std::max(1, static_cast<int>(request.time_s / (4.0 * (15.0 + may.overhead_s))));
    SchemeParameters cont = recommendCarousel(request, 30.0, 60.0);
    for (const auto& p : {two, four, npos, may, cont})
        r.schemes.push_back(predictScheme(p, request));
    const bool haveTarget = request.target_deg > 0.0;
    double best = kInf;
    for (int i = 0; i < static_cast<int>(r.schemes.size()); ++i) {
        const double v = haveTarget ? r.schemes[i].time_to_target_s : r.schemes[i].sigma_deg_at_time;
        if (v < best) {
            best = v;
            r.recommended = i;
        }
    }
    char buf[256];
    if (r.recommended < 0) {
        r.reason =
            haveTarget ? "no scheme reaches the target within 7 days with this sensor" : "no scheme applies";
        // Still point at the smallest sigma at the time budget.
        double s = kInf;
        for (int i = 0; i < static_cast<int>(r.schemes.size()); ++i)
            if (r.schemes[i].sigma_deg_at_time < s) {
                s = r.schemes[i].sigma_deg_at_time;
                r.recommended = i;
            }
    } else if (haveTarget) {
        std::snprintf(buf, sizeof buf, "%s reaches %.3g deg fastest (%.0f s)",
                      r.schemes[r.recommended].name.c_str(), request.target_deg, best);
        r.reason = buf;
    } else {
        std::snprintf(buf, sizeof buf, "%s gives the smallest sigma (%.3g deg) in %.0f s",
                      r.schemes[r.recommended].name.c_str(), best, request.time_s);
        r.reason = buf;
    }
    return r;
}

} // namespace northseek::northfinding
