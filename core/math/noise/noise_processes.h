#pragma once
// Stochastic processes of a gyro's bias and rate noise, each with its closed-form Allan variance so the
// simulator can be checked against what its parameters claim (METHOD.md sections 5 and 6). Pure C++17, no Qt.
#include "core/math/noise/random.h"

#include <vector>

namespace northseek::noise {

// First-order Gauss-Markov process: stationary variance sigma^2, correlation time tauC, exact discretisation
//   x_{k+1} = phi x_k + sigma sqrt(1 - phi^2) w_k,  phi = exp(-dt / tauC)
// (Gelb, Applied Optimal Estimation, 1974, table 3.8-1).
struct GaussMarkov {
    double sigma = 0.0;
    double tauC = 1.0;
    double value = 0.0;
    double step(double dtS, Random& rng);
    // Coefficients of the last interval: exp() only when the interval (or sigma, tauC) changes.
    double cachedDt = -1.0, cachedSigma = 0.0, cachedTau = 0.0, phi = 0.0, gain = 0.0;
};

// Allan variance of a first-order Gauss-Markov process of variance sigma^2 and correlation time T (continuous
// time):
//   AVAR(tau) = (q T^2 / tau) [1 - (T / (2 tau)) (3 - 4 e^{-tau/T} + e^{-2 tau/T})],  q = 2 sigma^2 / T
// (IEEE Std 952-1997 Annex C.6; El-Sheimy, Hou, Niu 2008). For tau >> T it is white noise 2 sigma^2 T / tau,
// for tau << T a rate random walk 2 sigma^2 tau / (3 T).
double gaussMarkovAllanVariance(double sigma, double tauC, double tauS);

// Bias instability as flicker-like noise: a bank of Gauss-Markov processes with correlation times spaced
// evenly in log between tauMinS and tauMaxS and equal variance (equal power per decade is what makes a 1/f
// spectrum), scaled so that the Allan deviation of the sum is flat at floorDps = 0.664 B across (tauMinS,
// tauMaxS) to a few percent.
struct FlickerBankDesign {
    std::vector<double> tauC;
    double sigma = 0.0; // of each member
};
FlickerBankDesign designFlickerBank(double floorAdevDps, double tauMinS, double tauMaxS, int perDecade = 3);
double flickerBankAllanVariance(const FlickerBankDesign& design, double tauS);

class FlickerBank {
public:
    FlickerBank() = default;
    FlickerBank(const FlickerBankDesign& design,
                Random& rng);             // members start from their stationary distribution
    double step(double dtS, Random& rng); // returns the sum after the step
    double value() const { return value_; }

private:
    std::vector<GaussMarkov> members_;
    double value_ = 0.0;
};

} // namespace northseek::noise
