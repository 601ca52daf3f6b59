#pragma once
// The gyro noise model shared by the Allan fit (its output), the simulator (its input) and the estimators and
// planner (their tuning). Values in the units users read off datasheets (IEEE Std 952 terms, METHOD.md section 5).

namespace northseek {

struct NoiseModel {
    double quantization_deg = 0.0;              // Q
    double arw_deg_per_sqrt_h = 0.0;            // N, angle random walk
    double bias_instability_deg_per_h = 0.0;    // B, flicker floor: ADEV = 0.664 B
    double rrw_deg_per_h_per_sqrt_h = 0.0;      // K, rate random walk
    double rate_ramp_deg_per_h2 = 0.0;          // R
};

// Allan variance of the model at cluster time tau (s), in (deg/s)^2, IEEE Std 952 Annex C:
//   AVAR = 3 Q^2 / tau^2 + N^2 / tau + (2 ln2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2
// with Q in deg, N in deg/sqrt(s), B in deg/s, K in deg/s/sqrt(s), R in deg/s^2.
double allanVariance(const NoiseModel& model, double tauS);
double allanDeviation(const NoiseModel& model, double tauS);

// sqrt(2 ln 2 / pi): the height of the flicker floor relative to B.
inline constexpr double biasInstabilityFloorFactor = 0.66428;

// White rate noise standard deviation per sample at interval tau0 (deg/s): N / sqrt(tau0).
double whiteNoiseSigmaDegPerS(const NoiseModel& model, double tau0S);

} // namespace northseek
