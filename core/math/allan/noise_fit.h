#pragma once
// IEEE Std 952 noise identification from an Allan curve (METHOD.md section 5):
//   AVAR(tau) = sum_{n=-2..2} C_n tau^n,  C_n >= 0,
// fitted by weighted least squares over the whole curve, and the classic single-slope readouts. The result is
// a northseek::NoiseModel (the simulator's input, the estimators' and planner's tuning) with 1-sigma
// uncertainties.
#include "core/math/allan/allan.h"
#include "core/math/noise_model.h"

#include <array>
#include <string>
#include <vector>

namespace northseek::allan {

// Index of each term in the arrays below (C_n for n = -2..2).
enum Term : int {
    Quantization = 0,
    AngleRandomWalk = 1,
    BiasInstability = 2,
    RateRandomWalk = 3,
    RateRamp = 4
};
inline constexpr int termCount = 5;

struct SlopeReadout {
    bool valid = false; // false: the curve has no stretch with that slope
    double value = 0.0; // in the NoiseModel unit of that term
    double tau_s = 0.0; // where it was read (or the tau of the flat minimum for B)
};

struct NoiseFit {
    bool ok = false;
    std::string message;                     // why not ok ("curve has 2 points; need 3"); a note when ok
    Deviation fittedKind = Deviation::OADEV; // the curve the fit used (an Allan-type curve)

    NoiseModel model;                       // Q, N, B, K, R in NoiseModel units
    NoiseModel sigma;                       // 1-sigma uncertainty of each (same fields, same units)
    std::array<double, termCount> c{};      // C_-2 .. C_2 in (deg/s)^2 * s^n
    std::array<double, termCount> cSigma{}; // their 1-sigma
    std::array<bool, termCount> active{};   // term kept by the non-negative fit (false: C_n = 0)
    double chi2PerDof = 0.0;                // weighted residual chi-square / (points - active terms)

    // Fit range: the leading points left out because the curve there is flatter than white noise (an
    // on-chip anti-alias / decimation filter), 0 when none; the tau below which points were excluded.
    int excludedShortTaus = 0;
    double excludedBelowTauS = 0.0;
    // The long-tau terms B, K, R obey C_n tau_i^n <= AVAR_i (all terms are non-negative): one the fit would
    // push past the curve's own upper confidence bound is held at that bound (`atBound`).
    std::array<bool, termCount> atBound{};
    // Quality: chi2/dof within its 99 % chi-square bound is "good"; beyond, the five terms do not describe
    // the curve within its noise and every sigma is widened by sqrt(chi2/dof) ("widened"; sigmaWidening > 1).
    std::string quality;
    double sigmaWidening = 1.0;
    // The one way to state a term the curve does not resolve (C_n < 2 sigma): an upper limit (value in
    // NoiseModel units: the curve's bound when the term is held there, else the value at C_n + 2 sigma).
    // resolved[n] false then; 0 in upperLimit for resolved terms.
    std::array<bool, termCount> resolved{};
    NoiseModel upperLimit;

    // For plotting: at each tau of the input curve, the fitted ADEV and each term's ADEV line (deg/s).
    std::vector<double> tau, fittedDev;
    std::array<std::vector<double>, termCount> termDev;

    // Single-slope readouts (IEEE Std 952 "read at" rules): N on the -1/2 line at tau = 1 s, K on the +1/2
    // line at tau = 3 s, B = flat minimum / 0.664, Q on the -1 line at tau = sqrt(3) s, R on the +1 line at
    // tau = sqrt(2) s.
    SlopeReadout readQ, readN, readB, readK, readR;
};

struct FitOptions {
    // Use only points whose edf is at least this (the last few points of a curve carry little information).
    double minEdf = 1.0;
    // Leave out the leading points where the curve is flatter than white noise (local slope above -0.475)
    // before a white stretch in the first half of the curve.
    bool trimFilteredShortTaus = true;
};

// Fits an Allan-type curve (OADEV, ADEV or TOTDEV; others give ok = false: their tau^n coefficients differ).
NoiseFit fitNoiseModel(const AllanCurve& curve, const FitOptions& options = {});

} // namespace northseek::allan
