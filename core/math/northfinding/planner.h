#pragma once
// The accuracy planner (METHOD.md section 4): given a noise model and latitude, predict sigma_psi versus
// total time for each scheme and recommend the fastest one to a target.
//
// How each figure is obtained (PlanPrediction::method says which):
//  - "closed form": white noise only: sigma = ARW sqrt(2 / T) / A for four-/N-position/continuous,
//    ARW / (A sqrt(T)) for two-position at its best heading (east or west), T = dwell (or rotation) time;
//  - "covariance model": with bias instability / rate random walk, the exact covariance of the GLS fit
//  computed
//    from the covariance of the dwell means (noise_covariance.h) for position schemes, and the PSD at the
//    rotation frequency, sigma^2 = 2 S(f_rot) / (A^2 T), for continuous rotation (valid for >= 2
//    revolutions);
//  - Monte Carlo with the simulated sensor where neither holds (see planner_monte_carlo in the tests / soak).
#include "core/math/noise_model.h"

#include <limits>
#include <string>
#include <vector>

namespace northseek::northfinding {

// Maytag: 180 deg flips with short dwells, 0/180 then 90/270, `sweeps` times (the maytag plan preset).
enum class Scheme { TwoPosition, FourPosition, NPosition, Continuous, Maytag };

// "two-position" | "four-position" | "n-position" | "continuous" | "maytag" (the plan JSON names).
std::string schemeName(Scheme scheme);

struct SchemeParameters {
    Scheme scheme = Scheme::NPosition;
    int positions = 36;             // n-position: evenly spaced over 360 deg
    int sweeps = 2;                 // n-position: number of passes; even counts alternate forward and back
    double overhead_s = 5.0;        // move + settle time per position change (not dwell)
    double rotation_rate_dps = 6.0; // continuous: table rate (deg/s); 6 deg/s = one revolution a minute
    // continuous: > 0 reverses the direction every this many revolutions (plan reverse_every_revolutions);
    // each reversal loses the ramp through zero, 2 |rate| / table_accel_dps2, plus the quarter second
    // either side the estimator's rate windows need twice over (table_motion.h): reversalLossS().
    double reverse_every_revolutions = 0.0;
    double table_accel_dps2 = 60.0;
};

// Seconds of data one reversal costs the continuous estimator (above).
double reversalLossS(const SchemeParameters& scheme);

struct PlanRequest {
    NoiseModel noise;
    double latitude_deg = 0.0;
    double target_deg = std::numeric_limits<double>::quiet_NaN(); // NaN: no target
    double time_s = 7200.0;                                       // the time budget sigma is reported at
    // The horizontal gyro axes the estimate fuses (issue 17, METHOD.md section 3.10): 1, 2 for a three-axis
    // IMU's x and y, more for several gyros on one table. Every axis has `noise` unless axis_noise holds
    // one model per axis (its size is then the axis count and `axes` is not read).
    int axes = 1;
    std::vector<NoiseModel> axis_noise;
};

// The axis count of a request (axis_noise.size() when given, else axes, at least 1).
int axisCount(const PlanRequest& request);

// How many of the request's axes a scheme's estimator uses: every one, but the continuous regression the x
// axis alone.
int axesUsed(Scheme scheme, const PlanRequest& request);

// The carousel for a sensor and a time budget (METHOD.md section 4): the rate from the candidates up to
// maxRateDps (and below 80 % of the sensor's range when known, rangeDps > 0) with the smallest predicted
// sigma at request.time_s, ties to the slower; direction reversed every whole number of revolutions, the
// fewest reversals that still keep the lost ramp time at or under 5 % (alternating is what separates the
// table-rate leak and a wobble from the bias and the heading; METHOD.md section 3.5).
SchemeParameters recommendCarousel(const PlanRequest& request, double maxRateDps, double accelDps2,
                                   double rangeDps = 0.0);

struct PlanPrediction {
    Scheme scheme = Scheme::NPosition;
    std::string name; // schemeName(scheme)
    SchemeParameters parameters;
    std::string description;    // human sentence: "36 positions x 2 sweeps (forward then back), 5 s per move"
    std::string method;         // "closed form" | "covariance model"
    int axes = 1;               // axesUsed(scheme, request)
    std::vector<double> time_s; // sigma versus total time (including moves), for plots
    std::vector<double> sigma_deg;
    double sigma_deg_at_time = 0.0;                                    // at PlanRequest::time_s
    double time_to_target_s = std::numeric_limits<double>::infinity(); // inf when the target is unreachable
};

// Predicted 1-sigma heading error (deg) of a scheme after totalTimeS (moves included). +inf when the time
// does not even cover the moves.
double predictSigmaDeg(const SchemeParameters& scheme, const NoiseModel& noise, double latitudeDeg,
                       double totalTimeS);

// The same for the request's axes (axesUsed of them): independent axes each with its own bias add their
// information on the Earth-rate components, 1 / sigma^2 = sum 1 / sigma_i^2 (exact when each axis'
// (c, s) covariance is isotropic, as for white noise and the symmetric schemes; request.noise is axis x).
// Two-position is not isotropic: each axis measures one component, so with axes 90 deg apart its best
// heading gives the quietest axis' own best-heading figure (min sigma_i; equal axes reach it everywhere).
double predictSigmaDeg(const SchemeParameters& scheme, const PlanRequest& request, double totalTimeS);

// Shortest total time (s) reaching targetDeg, by bisection over [60 s, 7 days]; +inf when unreachable.
double timeToTargetS(const SchemeParameters& scheme, const NoiseModel& noise, double latitudeDeg,
                     double targetDeg);
// The same with the request's axes, to request.target_deg.
double timeToTargetS(const SchemeParameters& scheme, const PlanRequest& request);

PlanPrediction predictScheme(const SchemeParameters& scheme, const PlanRequest& request);

// The default candidates (two-position, four-position, n-position 36 x 2 sweeps, continuous at 6 deg/s) and
// the fastest to the target (or the smallest sigma at time_s when there is no target).
struct Recommendation {
    std::vector<PlanPrediction> schemes;
    int recommended = -1; // index into schemes
    std::string reason;
};
Recommendation recommend(const PlanRequest& request);

} // namespace northseek::northfinding
