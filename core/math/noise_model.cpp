#include "core/math/noise_model.h"
#include "core/math/units.h"

#include <cmath>

namespace northseek {

double allanVariance(const NoiseModel& m, double tau) {
    using namespace units;
    const double q = m.quantization_deg;
    const double n = degPerSqrtHToDegPerSqrtS(m.arw_deg_per_sqrt_h);
    const double b = degPerHToDegPerS(m.bias_instability_deg_per_h);
    const double k = degPerHPerSqrtHToDegPerSPerSqrtS(m.rrw_deg_per_h_per_sqrt_h);
    const double r = degPerH2ToDegPerS2(m.rate_ramp_deg_per_h2);
    const double f = biasInstabilityFloorFactor;
    return 3.0 * q * q / (tau * tau) + n * n / tau + f * f * b * b + k * k * tau / 3.0 + r * r * tau * tau / 2.0;
}

double allanDeviation(const NoiseModel& model, double tauS) { return std::sqrt(allanVariance(model, tauS)); }

double whiteNoiseSigmaDegPerS(const NoiseModel& model, double tau0S) {
    return units::degPerSqrtHToDegPerSqrtS(model.arw_deg_per_sqrt_h) / std::sqrt(tau0S);
}

} // namespace northseek
