#include "core/math/noise/sensor_spec.h"

#include <cmath>

namespace northseek {

std::vector<std::string> sensorPresetNames() {
    return {"scc1300", "adis16495", "fog"};
}

std::optional<SensorSpec> sensorPreset(const std::string& name) {
    SensorSpec s;
    s.name = name;
    if (name == "scc1300") {
        // Murata SCC1300-D02: 50 LSB/(deg/s), +-100 deg/s; ARW 0.45 deg/sqrt(h), bias instability ~1 deg/h
        // (METHOD.md section 6). 0.45 deg/sqrt(h) at 100 Hz is 0.075 deg/s rms per sample.
        s.noise.arw_deg_per_sqrt_h = 0.45;
        s.noise.bias_instability_deg_per_h = 1.0;
        s.rate_hz = 100.0;
        s.lsb_dps = 0.02;
        s.range_dps = 100.0;
        return s;
    }
    if (name == "adis16495") {
        // ADIS16495-1 (+-125 deg/s grade): 0.09 deg/sqrt(h), 0.8 deg/h; 32-bit output, LSB 0.00625 / 2^16
        // deg/s.
        s.noise.arw_deg_per_sqrt_h = 0.09;
        s.noise.bias_instability_deg_per_h = 0.8;
        s.rate_hz = 100.0;
        s.lsb_dps = 0.00625 / 65536.0;
        s.range_dps = 125.0;
        return s;
    }
    if (name == "fog") {
        // Tactical FOG (KVH 1750 class): 0.012 deg/sqrt(h), 0.05 deg/h, float output, +-490 deg/s.
        s.noise.arw_deg_per_sqrt_h = 0.012;
        s.noise.bias_instability_deg_per_h = 0.05;
        s.rate_hz = 100.0;
        s.range_dps = 490.0;
        return s;
    }
    return std::nullopt;
}

std::string validateSensorSpec(const SensorSpec& s) {
    auto finite = [](double v) { return std::isfinite(v); };
    const NoiseModel& n = s.noise;
    if (!finite(s.rate_hz) || s.rate_hz <= 0.0 || s.rate_hz > 100000.0)
        return "rate_hz must be in (0, 100000]";
    for (double v : {n.quantization_deg, n.arw_deg_per_sqrt_h, n.bias_instability_deg_per_h,
                     n.rrw_deg_per_h_per_sqrt_h, n.rate_ramp_deg_per_h2})
        if (!finite(v) || v < 0.0)
            return "noise terms must be finite and >= 0";
    if (!finite(s.lsb_dps) || s.lsb_dps < 0.0)
        return "lsb_dps must be >= 0";
    if (!finite(s.range_dps) || s.range_dps < 0.0)
        return "range_dps must be >= 0";
    if (!finite(s.lowpass_hz) || s.lowpass_hz < 0.0)
        return "lowpass_hz must be >= 0";
    if (!finite(s.popcorn_step_dps) || !finite(s.popcorn_rate_hz) || s.popcorn_rate_hz < 0.0)
        return "popcorn_step_dps must be finite and popcorn_rate_hz >= 0";
    for (double v : {s.bias_dps, s.scale_factor_ppm, s.misalignment_deg, s.tilt_deg, s.tilt_azimuth_deg,
                     s.bias_temp_coeff_dps_per_c, s.temperature.start_c, s.temperature.final_c,
                     s.temperature.slow_amplitude_c})
        if (!finite(v))
            return "sensor parameters must be finite numbers";
    if (std::fabs(s.misalignment_deg) > 90.0 || std::fabs(s.tilt_deg) > 90.0)
        return "misalignment_deg and tilt_deg must be within +-90";
    if (!finite(s.temperature.warmup_tau_s) || s.temperature.warmup_tau_s <= 0.0 ||
        !finite(s.temperature.slow_period_s) || s.temperature.slow_period_s <= 0.0)
        return "temperature warmup_tau_s and slow_period_s must be > 0";
    if (!finite(s.flicker_tau_min_s) || !finite(s.flicker_tau_max_s) || s.flicker_tau_min_s <= 0.0 ||
        s.flicker_tau_max_s <= s.flicker_tau_min_s)
        return "flicker_tau_min_s must be > 0 and < flicker_tau_max_s";
    return {};
}

} // namespace northseek
