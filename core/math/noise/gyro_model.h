#pragma once
// The simulated gyro: what the sensitive (X) axis of a SensorSpec reads on a turntable at a given heading and
// latitude. Deterministic for a seed. Conventions of METHOD.md section 1: heading psi = azimuth of the
// sensitive axis at table 0, table angle theta clockwise from above, so the axis points at psi + theta.
#include "core/math/noise/gyro_noise_blocks.h"
#include "core/math/noise/noise_processes.h"
#include "core/math/noise/random.h"
#include "core/math/noise/sensor_spec.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace northseek::noise {

// The parts of one sample, for tests and for "truth" columns in simulated logs (all deg/s).
struct GyroTruth {
    double earth_dps = 0.0;      // Earth rate on the axis, including tilt / misalignment leakage of it
    double table_leak_dps = 0.0; // table rotation seen through misalignment
    double bias_dps = 0.0;       // constant + temperature + bias instability + RRW + rate ramp
    double white_dps = 0.0;      // ARW sample
    double quantization_dps = 0.0;
    double vibration_dps = 0.0; // the vibration lines (spec.vibration), part of the true rate
    double temperature_c = 0.0;
};

class GyroModel {
public:
    GyroModel(const SensorSpec& spec, double heading_deg, double latitude_deg, std::uint64_t seed);

    // The next output sample at simulated time t_s (call once per sample interval, in increasing time; the
    // noise processes advance by the time since the previous call, 1 / rate_hz before the first). table_deg
    // is the true table angle, table_rate_dps its rate.
    double rateAt(double t_s, double table_deg, double table_rate_dps);
    // The same output for a true rate given by the caller (deg/s): earth_dps is the Earth rate on the axis,
    // table_leak_dps the table's rotation seen by it. The three-axis ImuModel drives one GyroModel per axis
    // through this, so each axis has the whole error model of the spec.
    double rateFromTrue(double t_s, double earth_dps, double table_leak_dps);
    // Draw the stochastic terms (white, flicker bank, rate random walk, popcorn, quantization) from `blocks`,
    // which generates the same processes ahead on all cores for a run sampled every blocks->dt(), instead of
    // sample by sample here (issue 20: `simulate` of 7 hours at 1 kHz). Set before the first sample; the
    // numbers then differ from this model's own for the same seed, the statistics do not.
    void useNoiseBlocks(std::shared_ptr<GyroNoiseBlocks> blocks) { blocks_ = std::move(blocks); }

    // Sensor temperature at t_s (the profile of the spec; deterministic).
    double temperatureC(double t_s) const;

    // Noise-free Earth-rate reading at a table angle: A cos(psi + theta) plus the tilt/misalignment leakage
    // of the Earth rate (no bias, no scale factor), exactly as imu_frames.h turns the Earth rate into the
    // body: tilt_deg leans the table axis' up end toward tilt_azimuth_deg.
    double earthRateDps(double table_deg) const;

    const GyroTruth& lastTruth() const { return truth_; }
    const SensorSpec& spec() const { return spec_; }
    double headingDeg() const { return heading_deg_; }
    double latitudeDeg() const { return latitude_deg_; }

private:
    SensorSpec spec_;
    double heading_deg_, latitude_deg_;
    double white_sigma_sqrt_s_; // N in deg/sqrt(s): sample sigma = N / sqrt(dt)
    double rrw_dps_per_sqrt_s_; // K
    double ramp_dps2_;          // R
    double quant_deg_;          // Q
    Random white_rng_, flicker_rng_, rrw_rng_, quant_rng_, popcorn_rng_, vibration_rng_;
    double sinMisalignment_; // sin(spec.misalignment_deg), for the table-rate leak
    double earthMemoDeg_ = std::numeric_limits<double>::quiet_NaN(); // rateAt's last table angle ...
    double earthMemoDps_ = 0.0;                                      // ... and its earthRateDps
    std::vector<double> vibration_phase_rad_; // one per spec.vibration line, drawn from the seed
    double popcorn_sign_ = 1.0;               // state of the random telegraph signal (spec.popcorn_*)
    FlickerBank flicker_;
    double rrw_state_ = 0.0;
    double last_quant_err_deg_ = 0.0;
    double last_t_ = 0.0;
    bool started_ = false;
    double lowpass_state_ = 0.0;                  // output of the on-chip low-pass (spec.lowpass_hz)
    double earthTilted_dps_[3] = {0.0, 0.0, 0.0}; // R_tilt^T w_n: the Earth rate in the unturned plate frame
    GyroTruth truth_;
    std::shared_ptr<GyroNoiseBlocks> blocks_;
};

} // namespace northseek::noise
