#pragma once
// Second-order statistics of the gyro noise model (core/math/noise_model.h) that the estimators and the
// planner need: the covariance of rate means over disjoint intervals, the two-sided PSD, and the
// approximation of the flicker (bias instability) floor by a sum of first-order Gauss-Markov processes
// (METHOD.md section 6).
#include "core/math/noise_model.h"

#include <Eigen/Core>

#include <vector>

namespace northseek::northfinding {

struct GaussMarkov {
    double tau_s;    // correlation time
    double variance; // stationary variance, (deg/s)^2
};

// Equal-variance Gauss-Markov components with correlation times log-spaced from tauMinS to tauMaxS
// (perDecade per decade), scaled so that their summed Allan deviation matches the flicker floor 0.664 B
// in least squares over tau in [tauMinS * 3, tauMaxS / 3]. Empty when B == 0.
std::vector<GaussMarkov> flickerAsGaussMarkov(double biasInstabilityDegPerS, double tauMinS = 1.0,
                                              double tauMaxS = 1e6, int perDecade = 2);

// Allan variance of one Gauss-Markov component at cluster time tau, (deg/s)^2 (from the mean covariances
// below: AVAR = var(mean over tau) - cov(adjacent means)).
double gaussMarkovAllanVariance(const GaussMarkov& gm, double tauS);

struct Interval {
    double begin_s, end_s; // end > begin; intervals must not overlap
};

// Covariance matrix of the noise means over the intervals, (deg/s)^2, for the model's white (N^2 / tau),
// quantization (2 Q^2 / tau^2, diagonal), bias instability (Gauss-Markov sum, exact double integrals
//   cov = var T^2 exp(-gap / T) (1 - exp(-tau_i / T)) (1 - exp(-tau_j / T)) / (tau_i tau_j),
//   var(mean) = 2 var T (tau - T (1 - exp(-tau / T))) / tau^2 )
// and rate random walk (K^2 (min(t,u) - t0), t0 = earliest begin) terms. Rate ramp is deterministic: it
// belongs to the drift terms of the fit, not here.
Eigen::MatrixXd meanCovariance(const NoiseModel& model, const std::vector<Interval>& intervals);

// Two-sided power spectral density of the model's rate noise at frequency f (Hz), (deg/s)^2 / Hz:
// white N^2, flicker B^2 / (2 pi f) (AVAR floor 2 ln2 h_-1 with one-sided h_-1 / f), rate random walk
// K^2 / (2 pi f)^2 (quantization adds (2 pi f)^2 Q^2 tau0-free approximation is ignored: it is negligible
// here).
double twoSidedPsd(const NoiseModel& model, double frequencyHz);

} // namespace northseek::northfinding
