#pragma once
// Heading Kalman filter + RTS smoother (METHOD.md section 3). States x = [c, s, b, g_1..g_M]:
// heading components c = A cos psi, s = A sin psi (constant), the bias b (random walk with q = K^2 per
// second, rate random walk from the Allan model) and M first-order Gauss-Markov states approximating the
// bias-instability floor. Measurement w = c cos(theta) - s sin(theta) + b + sum g_j + v, R = N^2 / dt (white
// rate noise). Linear, so a plain KF: it gives psi and its variance after every sample. Per-sample cost is
// O(n^2) (scalar measurement, diagonal transition), n = 3 + M <= 9.
#include "core/math/noise_model.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/sample.h"

#include <Eigen/Core>

#include <vector>

namespace northseek::filter {

class HeadingKalman {
public:
    static constexpr int kMaxStates = 9;
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;

    struct Options {
        double latitude_deg = 0.0;
        NoiseModel noise;                // ARW must be > 0 (it sets R); B and K may be 0
        double sample_interval_s = 0.01; // gyro sample interval tau0: R = N^2 / tau0 per sample
        int gauss_markov_states =
            4; // bias-instability states (correlation times 10 s .. 1e4 s, 1 per decade)
        double initial_bias_sigma_dps = 1.0; // prior on b (diffuse: the first samples set it)
    };

    explicit HeadingKalman(const Options& options);

    // Feeds one sample. Samples with a non-finite rate or table angle are ignored (returns false). Time
    // between accepted samples propagates the bias states, so skipped move/settle samples are handled
    // correctly.
    bool update(const Sample& sample);

    // The heading and its variance now (method "kalman"); invalid until the two components are observable.
    HeadingEstimate current() const;

    long samplesUsed() const { return used_; }
    const Vector& state() const { return x_; }
    const Matrix& covariance() const { return p_; }
    int states() const { return static_cast<int>(x_.size()); }

    struct Smoothed {
        HeadingEstimate estimate;     // heading from all the data (constant states: equals the final filter)
        std::vector<double> t_s;      // block mid-times
        std::vector<double> bias_dps; // smoothed total bias b + sum g_j
        std::vector<double> bias_sigma_dps;
    };
    // Offline: forward filter over blocks of blockS seconds (means of the measurement and of the regressors
    // within a block, R / n), then the Rauch-Tung-Striebel backward pass for the bias trajectory. Memory
    // O(blocks * n^2). `mask` (same length as samples, e.g. northfinding::dwellMask) selects the samples;
    // null: every finite one. A block also ends where the mask has a gap, so moves never mix into a block.
    static Smoothed smooth(const std::vector<Sample>& samples, const Options& options, double blockS = 1.0,
                           const std::vector<char>* mask = nullptr);

private:
    void predict(double dt);
    void measure(double y, double hc, double hs, double r);
    // Remembers up to 3 distinct table angles: fewer cannot separate c, s and the bias, so "not observable"
    // then means the plan, not the noise.
    void noteAngle(double tableDeg);

    Options options_;
    Vector x_;
    Matrix p_;
    std::vector<double> gmTau_, gmVar_;
    double rrwVarPerS_ = 0.0;
    double whiteVarTimesS_ = 0.0; // N^2 (deg/s)^2 s: R = N^2 / dt
    double lastT_ = 0.0;
    bool started_ = false;
    long used_ = 0;
    double firstT_ = 0.0;
    double angles_[3] = {0.0, 0.0, 0.0};
    int distinctAngles_ = 0;
};

} // namespace northseek::filter
