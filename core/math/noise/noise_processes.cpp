#include "core/math/noise/noise_processes.h"

#include <algorithm>
#include <cmath>

namespace northseek::noise {

double GaussMarkov::step(double dtS, Random& rng) {
    // Sample times i / rate differ from one interval in the last bits; a relative 1e-12 is the same interval.
    if (std::fabs(dtS - cachedDt) > 1e-12 * dtS || sigma != cachedSigma || tauC != cachedTau) {
        cachedDt = dtS;
        cachedSigma = sigma;
        cachedTau = tauC;
        phi = std::exp(-dtS / tauC);
        gain = sigma * std::sqrt(std::max(0.0, 1.0 - phi * phi));
    }
    value = phi * value + gain * rng.gaussian();
    return value;
}

double gaussMarkovAllanVariance(double sigma, double tauC, double tau) {
    const double x = tau / tauC;
    if (x < 1e-4) // series of the bracket, avoids cancellation: 1 - ... = x^2/3 - x^3/4
        return 2.0 * sigma * sigma / tauC * tau * (1.0 / 3.0 - x / 4.0);
    const double q = 2.0 * sigma * sigma / tauC;
    const double bracket = 1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x);
    return q * tauC * tauC / tau * bracket;
}

double flickerBankAllanVariance(const FlickerBankDesign& d, double tau) {
    double sum = 0.0;
    for (double t : d.tauC)
        sum += gaussMarkovAllanVariance(d.sigma, t, tau);
    return sum;
}

FlickerBankDesign designFlickerBank(double floorAdevDps, double tauMinS, double tauMaxS, int perDecade) {
    FlickerBankDesign d;
    if (!(floorAdevDps > 0.0) || !(tauMinS > 0.0) || !(tauMaxS > tauMinS) || perDecade < 1)
        return d;
    // A member's ADEV peaks near tau = 1.9 T and falls off within about a decade each side, so members extend
    // a decade below and half a decade above the band to keep its edges flat.
    const double lo = std::log10(tauMinS / 10.0);
    const double hi = std::log10(tauMaxS * 3.0);
    const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) * perDecade)) + 1);
    for (int i = 0; i < n; ++i)
        d.tauC.push_back(std::pow(10.0, lo + (hi - lo) * i / std::max(1, n - 1)));
    d.sigma = 1.0;
    // Scale: geometric mean of the unit bank's AVAR over the band, sampled 10 points per decade.
    double logSum = 0.0;
    int count = 0;
    const double a = std::log10(tauMinS), b = std::log10(tauMaxS);
    for (double e = a; e <= b + 1e-9; e += 0.1) {
        logSum += std::log(flickerBankAllanVariance(d, std::pow(10.0, e)));
        ++count;
    }
    const double unitAvar = std::exp(logSum / count);
    d.sigma = floorAdevDps / std::sqrt(unitAvar);
    return d;
}

FlickerBank::FlickerBank(const FlickerBankDesign& design, Random& rng) {
    for (double t : design.tauC) {
        GaussMarkov g{design.sigma, t, design.sigma * rng.gaussian()};
        value_ += g.value;
        members_.push_back(g);
    }
}

double FlickerBank::step(double dtS, Random& rng) {
    value_ = 0.0;
    for (auto& m : members_)
        value_ += m.step(dtS, rng);
    return value_;
}

} // namespace northseek::noise
