#pragma once
// A three-axis IMU on the table (issue 17, METHOD.md sections 3.10 and 3.11): the horizontal gyro axes fused
// into one heading, the tilt of the table axis from the accelerometers, and the heading levelled for it.
//
// Frames (METHOD.md section 2): NED navigation frame; body x forward (the single-axis sensitive axis), y
// right, z down; at table angle theta C_b^n = R_tilt Rz(psi + theta). A horizontal axis at body azimuth
// gamma (x: 0, y: 90, clockwise from x seen from above) reads H cos(psi' + theta + gamma) + its own bias and
// noise, where (H, psi') is the horizontal Earth rate in the tilted plate frame: psi' = psi on a level table.
#include "core/math/northfinding/estimators.h"

#include <optional>
#include <string>
#include <vector>

namespace northseek::northfinding {

// The dwell means of every channel of the stream over the same dwells positionMeans() finds (the rule runs
// on the x rate, so every channel averages the same samples). A dwell in which a channel has fewer than 2
// finite values is left out of that channel; a channel the stream does not have is empty.
struct ChannelMeans {
    std::vector<PositionMean> rate_x, rate_y, rate_z; // deg/s
    std::vector<PositionMean> acc_x, acc_y, acc_z;    // g (mean_rate_dps and sem_dps hold g)
};
ChannelMeans channelMeans(const std::vector<Sample>& samples, const DwellOptions& options = {});

// The dwell means of one more rate column, values[i] read with samples[i] (several single-axis gyros on one
// table, issue 17: each gyro's column beside the samples' rate), over the same dwells; the same rule for
// non-finite values. values.size() must equal samples.size().
std::vector<PositionMean> columnMeans(const std::vector<Sample>& samples, const std::vector<double>& values,
                                      const DwellOptions& options = {});

// One horizontal sensing axis: its body-frame azimuth, its dwell means, and its own noise model (GLS with
// that model's covariance of the dwell means; none: its dwells' scatter and a fitted flicker level, as
// estimateFit does).
struct AxisInput {
    std::string name;         // "x", "y", or a gyro's name
    double azimuth_deg = 0.0; // clockwise from body x: y is 90
    std::vector<PositionMean> means;
    std::optional<NoiseModel> noise;
};

// The joint fit: one (c, s) for every axis, each axis its own bias and drift terms (options.drift,
// options.temperature_term) and its own noise covariance, the axes' noise independent (block-diagonal
// covariance). options.noise and options.excluded_positions are not used (each axis brings its own model).
// method "fit"; axes lists the names; axis_estimates holds each axis' own single-axis fit (heading of body
// x) and its bias and drift in the joint fit; positions are the first axis' dwells with residuals against
// the joint model. Invalid, with the reason, when any axis cannot be fitted on its own terms.
HeadingEstimate estimateAxesFit(const std::vector<AxisInput>& axes, const FitOptions& options);

// The classic estimates from several horizontal axes (METHOD.md section 3.10; classic_positions.cpp), each
// axis with its own noise model (none: its dwells' white standard errors). Four-position: each axis' own
// atan2 components, turned back by its azimuth, combined by their inverse covariances. Two-position: each
// axis' half difference (w1 - w2) / 2 = A cos(psi + gamma + theta1) is one linear measurement of (c, s); two
// axes that are not parallel solve for both, so the amplitude is measured, not assumed, and there is no
// east/west ambiguity (x and y: c from x, s from y). Parallel axes (within 10 deg) cannot, and the x axis'
// own two-position estimate is returned, saying so. Methods "four-position" / "two-position"; axes and
// axis_estimates as estimateAxesFit fills them (each axis alone: its own classic estimate of body x).
HeadingEstimate estimateFourPositionAxes(const std::vector<AxisInput>& axes, double latitudeDeg);
HeadingEstimate estimateTwoPositionAxes(const std::vector<AxisInput>& axes, double latitudeDeg);

// ---- Tilt of the table axis (METHOD.md section 3.11) ----
// With the table axis' up end leaning by beta toward azimuth alpha, the accelerometers read (in g)
//   f_x = -u cos(theta) - v sin(theta) + b_x,   f_y = u sin(theta) - v cos(theta) + b_y,
//   (u, v) = sin(beta) (cos phi, sin phi),   phi = alpha - psi
// (f_b = C_b^n^T (0, 0, -1) g); the biases hold the accelerometers' offsets and the sensor's fixed mounting
// on the plate, which do not turn with the table.
struct TableTilt {
    bool valid = false;
    std::string error;
    double u = 0.0, v = 0.0;                       // sin(beta) (cos phi, sin phi)
    double var_u = 0.0, var_v = 0.0, cov_uv = 0.0; // their covariance (the residuals widen it)
    double chi2_per_dof = 0.0;
    int dof = 0;
    double betaDeg() const;
    double phiDeg() const; // alpha - psi: the lean's direction from body x at table 0
};
// From the accelerometer dwell means (either axis may be empty, not both): the joint fit above, weighted by
// the dwells' scatter, with a fitted flicker level when the residuals demand one.
TableTilt estimateTableTilt(const std::vector<PositionMean>& accX, const std::vector<PositionMean>& accY);

// The heading of the horizontal Earth rate in the tilted plate frame, relative to north (deg): with w_p =
// R_tilt^T w_n (Rodrigues about h = (sin alpha, -cos alpha, 0), w_n = omega_e (cos lat, 0, -sin lat)),
// zeta = atan2(w_p,y, w_p,x). A fit on the tilted table finds psi - zeta; about -beta sin(alpha) tan(lat).
double tiltHeadingOffsetDeg(double betaDeg, double alphaDeg, double latitudeDeg);

// Levels a valid estimate: psi = psi_fit + zeta(beta, psi + phi) solved by fixed point, sigma^2 += the tilt's
// share (its (u, v) covariance through the exact zeta), the 95 % interval widened with it. Fills e.tilt
// (the azimuth alpha = psi + phi, its sigma including the heading's); apply = false fills e.tilt and its
// correction without changing the heading. An invalid estimate gets the tilt's magnitude only.
void levelEstimate(HeadingEstimate& e, const TableTilt& tilt, double latitudeDeg, bool apply);

// ---- Latitude from the vertical gyro ----
// The z axis reads w_p,z = -omega_e sin(lat) (level) + its bias; with the horizontal amplitude H of the fit,
// lat = atan2(-m_z, H) in the plate frame. Given the table tilt (valid, azimuth and heading correction
// known), the plate-frame vector (H cos zeta, H sin zeta, m_z) is turned back to NED by R_tilt first, zeta
// the levelling correction. Its sigma counts H's sigma, the z mean's noise (zNoise's covariance of the dwell
// means, else the dwells' scatter widened by their chi2 per dof), the tilt's sigma and, since turning the
// table about z cannot separate its constant bias from the Earth rate, zBiasDps (the sensor's turn-on bias,
// when known). NaN when no z dwell or H is not positive.
struct VerticalLatitude {
    double latitude_deg = kNaN;
    double sigma_deg = kNaN;
};
VerticalLatitude latitudeFromVertical(const std::vector<PositionMean>& rateZ, double horizontalAmplitudeDps,
                                      double horizontalAmplitudeSigmaDps,
                                      const std::optional<NoiseModel>& zNoise, double zBiasDps = 0.0,
                                      const TiltEstimate* tilt = nullptr);

} // namespace northseek::northfinding
