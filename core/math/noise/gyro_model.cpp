#include "core/math/noise/gyro_model.h"
#include "core/math/noise/imu_frames.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>

namespace northseek::noise {

namespace {
std::uint64_t subSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t s = seed ^ (stream * 0xD1B54A32D192ED03ull);
    return splitMix64(s);
}
} // namespace

GyroModel::GyroModel(const SensorSpec& spec, double heading_deg, double latitude_deg, std::uint64_t seed)
    : spec_(spec), heading_deg_(heading_deg), latitude_deg_(latitude_deg),
      white_sigma_sqrt_s_(units::degPerSqrtHToDegPerSqrtS(spec.noise.arw_deg_per_sqrt_h)),
      rrw_dps_per_sqrt_s_(units::degPerHPerSqrtHToDegPerSPerSqrtS(spec.noise.rrw_deg_per_h_per_sqrt_h)),
      ramp_dps2_(units::degPerH2ToDegPerS2(spec.noise.rate_ramp_deg_per_h2)),
      quant_deg_(spec.noise.quantization_deg), white_rng_(subSeed(seed, 1)), flicker_rng_(subSeed(seed, 2)),
      rrw_rng_(subSeed(seed, 3)), quant_rng_(subSeed(seed, 4)), popcorn_rng_(subSeed(seed, 5)),
      vibration_rng_(subSeed(seed, 6)), sinMisalignment_(std::sin(units::degToRad(spec.misalignment_deg))) {
    // Own stream: adding a line leaves every other process of the same seed unchanged.
    for (std::size_t i = 0; i < spec.vibration.size(); ++i)
        vibration_phase_rad_.push_back(2.0 * units::pi * vibration_rng_.uniform());
    const double floor =
        biasInstabilityFloorFactor * units::degPerHToDegPerS(spec.noise.bias_instability_deg_per_h);
    if (floor > 0.0)
        flicker_ = FlickerBank(designFlickerBank(floor, spec.flicker_tau_min_s, spec.flicker_tau_max_s),
                               flicker_rng_);
    // Quantization noise is white in angle with rms Q (IEEE Std 952: Q^2 = S^2 / 12 for a step S), so
    // uniform.
    last_quant_err_deg_ = quant_deg_ * std::sqrt(12.0) * (quant_rng_.uniform() - 0.5);
    const Eigen::Vector3d u =
        tiltRotation(spec.tilt_deg, spec.tilt_azimuth_deg).transpose() * earthRateNedDps(latitude_deg);
    for (int i = 0; i < 3; ++i)
        earthTilted_dps_[i] = u[i];
}

double GyroModel::temperatureC(double t) const {
    const TemperatureProfile& p = spec_.temperature;
    // Every sample asks: a term whose coefficient is zero adds exactly +0, so its exp or sin is skipped (the
    // same double, a tenth of a simulation's time for a sensor held at one temperature).
    double c = p.final_c;
    c = p.start_c != p.final_c ? c + (p.start_c - p.final_c) * std::exp(-t / p.warmup_tau_s) : c + 0.0;
    c = p.slow_amplitude_c != 0.0 ? c + p.slow_amplitude_c * std::sin(2.0 * units::pi * t / p.slow_period_s)
                                  : c + 0.0;
    return c;
}

// The Earth rate in the body (frames of imu_frames.h): w_b = Rz(psi + theta)^T R_tilt^T w_n, with
// R_tilt^T w_n fixed for the run (earthTilted_dps_). The sensitive axis is body x raised out of the table
// plane by the misalignment delta (toward up = -z), so it reads cos(delta) w_x - sin(delta) w_z; level and
// aligned, A cos(psi + theta).
double GyroModel::earthRateDps(double table_deg) const {
    const double az = units::degToRad(heading_deg_ + table_deg);
    const double wx = std::cos(az) * earthTilted_dps_[0] + std::sin(az) * earthTilted_dps_[1];
    const double d = units::degToRad(spec_.misalignment_deg);
    return std::cos(d) * wx - std::sin(d) * earthTilted_dps_[2];
}

double GyroModel::rateAt(double t, double table_deg, double table_rate_dps) {
    // The Earth rate is a pure function of the table angle: while the angle stays (a dwell, a static run)
    // the last one is reused, bit for bit, without its trigonometry.
    if (!(table_deg == earthMemoDeg_)) {
        earthMemoDeg_ = table_deg;
        earthMemoDps_ = earthRateDps(table_deg);
    }
    // Table rotation is clockwise from above (about -up); an axis raised by delta sees -sin(delta) of it.
    return rateFromTrue(t, earthMemoDps_, -sinMisalignment_ * table_rate_dps);
}

double GyroModel::rateFromTrue(double t, double earth_dps, double table_leak_dps) {
    double dt = 1.0 / spec_.rate_hz;
    if (started_ && t > last_t_)
        dt = t - last_t_;
    const bool first = !started_;
    started_ = true;
    last_t_ = t;

    GyroTruth g;
    g.temperature_c = temperatureC(t);
    g.earth_dps = earth_dps;
    g.table_leak_dps = table_leak_dps;

    if (blocks_) {
        // Every stochastic term at once, generated ahead on all cores (gyro_noise_blocks.h); the truth
        // counts it as white_dps.
        g.bias_dps = spec_.bias_dps +
                     spec_.bias_temp_coeff_dps_per_c * (g.temperature_c - spec_.temperature.start_c) +
                     ramp_dps2_ * t;
        g.white_dps = blocks_->next();
    } else {
        if (rrw_dps_per_sqrt_s_ > 0.0)
            rrw_state_ += rrw_dps_per_sqrt_s_ * std::sqrt(dt) * rrw_rng_.gaussian();
        const double flicker = flicker_.step(dt, flicker_rng_);
        // Random telegraph signal: a Poisson process of switches at rate lambda, so over dt the state flips
        // an odd number of times with probability (1 - exp(-2 lambda dt)) / 2 (the stationary chain, exact
        // for any dt). Started at a random sign.
        double popcorn = 0.0;
        if (spec_.popcorn_step_dps != 0.0 && spec_.popcorn_rate_hz > 0.0) {
            if (first)
                popcorn_sign_ = popcorn_rng_.uniform() < 0.5 ? -1.0 : 1.0;
            else if (popcorn_rng_.uniform() < 0.5 * (1.0 - std::exp(-2.0 * spec_.popcorn_rate_hz * dt)))
                popcorn_sign_ = -popcorn_sign_;
            popcorn = 0.5 * spec_.popcorn_step_dps * popcorn_sign_;
        }
        g.bias_dps = spec_.bias_dps +
                     spec_.bias_temp_coeff_dps_per_c * (g.temperature_c - spec_.temperature.start_c) +
                     flicker + rrw_state_ + ramp_dps2_ * t + popcorn;
        g.white_dps =
            white_sigma_sqrt_s_ > 0.0 ? white_sigma_sqrt_s_ / std::sqrt(dt) * white_rng_.gaussian() : 0.0;
        if (quant_deg_ > 0.0) {
            const double e = quant_deg_ * std::sqrt(12.0) * (quant_rng_.uniform() - 0.5);
            g.quantization_dps = (e - last_quant_err_deg_) / dt;
            last_quant_err_deg_ = e;
        }
    }
    for (std::size_t i = 0; i < spec_.vibration.size(); ++i) {
        const VibrationLine& v = spec_.vibration[i];
        g.vibration_dps +=
            v.amplitude_dps * std::sin(2.0 * units::pi * v.freq_hz * t + vibration_phase_rad_[i]);
    }
    truth_ = g;

    // The vibration is a true rate of the axis: it goes through the scale factor like the Earth rate.
    double out = (1.0 + spec_.scale_factor_ppm * 1e-6) * (g.earth_dps + g.table_leak_dps + g.vibration_dps) +
                 g.bias_dps + g.white_dps + g.quantization_dps;
    // One-pole low-pass, the exact discretisation of dy/dt = 2 pi fc (x - y) for x held over dt:
    //   y_k = y_{k-1} + a (x_k - y_{k-1}),  a = 1 - exp(-2 pi fc dt)
    // (unit gain at DC; on white input of variance s^2 the output variance is s^2 a / (2 - a)). Started at
    // the first input, so there is no turn-on transient.
    if (spec_.lowpass_hz > 0.0) {
        const double a = 1.0 - std::exp(-2.0 * units::pi * spec_.lowpass_hz * dt);
        lowpass_state_ = first ? out : lowpass_state_ + a * (out - lowpass_state_);
        out = lowpass_state_;
    }
    // Rounded to the output word, which saturates at the largest code inside the range. No dither is added
    // (the quantization_deg term is a separate white angle noise): a rate whose noise is below one LSB reads
    // the nearest code, stuck and biased, as a real part's output does.
    if (spec_.lsb_dps > 0.0) {
        double codes = std::round(out / spec_.lsb_dps);
        if (spec_.range_dps > 0.0) {
            const double top = std::floor(spec_.range_dps / spec_.lsb_dps + 1e-9);
            codes = std::clamp(codes, -top, top);
        }
        out = codes * spec_.lsb_dps + 0.0; // + 0.0: no "-0.000000" in the output lines
    } else if (spec_.range_dps > 0.0) {
        out = std::clamp(out, -spec_.range_dps, spec_.range_dps);
    }
    return out;
}

} // namespace northseek::noise
