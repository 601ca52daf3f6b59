#include "core/math/northfinding/noise_covariance.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>

namespace northseek::northfinding {
namespace {

// 1 - exp(-x) without cancellation for small x.
double oneMinusExp(double x) {
    return -std::expm1(-x);
}

// Unit-variance Gauss-Markov, correlation time T: variance of the mean over an interval of length tau,
//   (1 / tau^2) int int exp(-|t - u| / T) = 2 T (tau - T (1 - exp(-tau / T))) / tau^2.
double gmMeanVariance(double T, double tau) {
    const double x = tau / T;
    if (x < 1e-4) // series: 1 - x/3 + x^2/12, avoids 0 * inf and cancellation
        return 1.0 - x / 3.0 + x * x / 12.0;
    return 2.0 * T * (tau - T * oneMinusExp(x)) / (tau * tau);
}

// Covariance of the means over two disjoint intervals of lengths ti, tj separated by `gap` (>= 0):
//   T^2 exp(-gap / T) (1 - exp(-ti / T)) (1 - exp(-tj / T)) / (ti tj).
double gmMeanCovariance(double T, double ti, double tj, double gap) {
    const double fi = ti / T < 1e-8 ? 1.0 : T * oneMinusExp(ti / T) / ti;
    const double fj = tj / T < 1e-8 ? 1.0 : T * oneMinusExp(tj / T) / tj;
    return std::exp(-gap / T) * fi * fj;
}

} // namespace

double gaussMarkovAllanVariance(const GaussMarkov& gm, double tauS) {
    return gm.variance * (gmMeanVariance(gm.tau_s, tauS) - gmMeanCovariance(gm.tau_s, tauS, tauS, 0.0));
}

std::vector<GaussMarkov> flickerAsGaussMarkov(double biasInstabilityDegPerS, double tauMinS, double tauMaxS,
                                              int perDecade) {
    std::vector<GaussMarkov> out;
    if (!(biasInstabilityDegPerS > 0.0) || !(tauMaxS > tauMinS) || perDecade < 1)
        return out;
    const int count = static_cast<int>(std::lround(std::log10(tauMaxS / tauMinS) * perDecade)) + 1;
    for (int j = 0; j < count; ++j)
        out.push_back({tauMinS * std::pow(10.0, static_cast<double>(j) / perDecade), 1.0});
    // Least-squares scale v of the unit-variance sum g(tau) to the floor F^2: v = F^2 sum g / sum g^2.
    const double floor = biasInstabilityFloorFactor * biasInstabilityDegPerS;
    const double lo = std::log10(tauMinS * 3.0), hi = std::log10(tauMaxS / 3.0);
    double sg = 0.0, sgg = 0.0;
    const int points = 60;
    for (int k = 0; k < points; ++k) {
        const double tau = std::pow(10.0, lo + (hi - lo) * k / (points - 1));
        double g = 0.0;
        for (const auto& gm : out)
            g += gaussMarkovAllanVariance(gm, tau);
        sg += g;
        sgg += g * g;
    }
    const double v = floor * floor * sg / sgg;
    for (auto& gm : out)
        gm.variance = v;
    return out;
}

Eigen::MatrixXd meanCovariance(const NoiseModel& model, const std::vector<Interval>& intervals) {
    using namespace units;
    const int n = static_cast<int>(intervals.size());
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
    if (n == 0)
        return cov;
    const double arw = degPerSqrtHToDegPerSqrtS(model.arw_deg_per_sqrt_h);
    const double q = model.quantization_deg;
    const double k = degPerHPerSqrtHToDegPerSPerSqrtS(model.rrw_deg_per_h_per_sqrt_h);
    const auto gms = flickerAsGaussMarkov(degPerHToDegPerS(model.bias_instability_deg_per_h));
    double t0 = intervals[0].begin_s;
    for (const auto& iv : intervals)
        t0 = std::min(t0, iv.begin_s);

    for (int i = 0; i < n; ++i) {
        const double ti = intervals[i].end_s - intervals[i].begin_s;
        for (int j = i; j < n; ++j) {
            const double tj = intervals[j].end_s - intervals[j].begin_s;
            double c = 0.0;
            if (i == j) {
                c += arw * arw / ti + 2.0 * q * q / (ti * ti);
                for (const auto& gm : gms)
                    c += gm.variance * gmMeanVariance(gm.tau_s, ti);
                // Random walk from t0: (1/tau^2) int int (min(t,u) - t0) = (begin - t0) + tau / 3.
                c += k * k * ((intervals[i].begin_s - t0) + ti / 3.0);
            } else {
                const bool iFirst = intervals[i].begin_s <= intervals[j].begin_s;
                const Interval& a = iFirst ? intervals[i] : intervals[j];
                const Interval& b = iFirst ? intervals[j] : intervals[i];
                const double gap = std::max(0.0, b.begin_s - a.end_s);
                for (const auto& gm : gms)
                    c += gm.variance * gmMeanCovariance(gm.tau_s, ti, tj, gap);
                // Earlier interval entirely before the later one: cov = K^2 (mid(earlier) - t0).
                c += k * k * (0.5 * (a.begin_s + a.end_s) - t0);
            }
            cov(i, j) = c;
            cov(j, i) = c;
        }
    }
    return cov;
}

double twoSidedPsd(const NoiseModel& model, double f) {
    using namespace units;
    const double arw = degPerSqrtHToDegPerSqrtS(model.arw_deg_per_sqrt_h);
    const double b = degPerHToDegPerS(model.bias_instability_deg_per_h);
    const double k = degPerHPerSqrtHToDegPerSPerSqrtS(model.rrw_deg_per_h_per_sqrt_h);
    const double w = 2.0 * units::pi * f;
    return arw * arw + b * b / (2.0 * units::pi * f) + k * k / (w * w);
}

} // namespace northseek::northfinding
