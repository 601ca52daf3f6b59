#pragma once
// The paper's 2-state rate filter (Liu et al. 2014, eq. 3-6) as a rate smoother for the "filtered rate"
// trace.
//   X_k = A X_{k-1} + B V_k,  Y_k = C X_k + W_k,  X_k = [x_k, x_{k-1}]^T,  V_k = [alpha_k, 0]^T
// with C = [1 0], B = [1 0]^T. Eq. 6 as printed predicts P_{k|k-1} = A P_{k|k-1} A^T + B Q B^T (a typo: it
// uses itself); the correct prediction, used here (METHOD.md section 3), is P_{k|k-1} = A P_{k-1|k-1} A^T + B
// Q B^T. The paper does not give A; the default [[1, 0], [1, 0]] is a random-walk rate with its delayed copy,
// which is what eq. 5 describes. P_0 = I as in the paper.
#include <Eigen/Core>

namespace northseek::filter {

class PaperRateFilter {
public:
    struct Options {
        double process_variance = 1e-10;      // Q: variance of alpha_k per step, (deg/s)^2
        double measurement_variance = 3.6e-3; // R: per-sample rate noise variance, (deg/s)^2 (0.06 deg/s rms)
        Eigen::Matrix2d a = (Eigen::Matrix2d() << 1.0, 0.0, 1.0, 0.0).finished();
        double initial_rate_dps = 0.0;
    };

    PaperRateFilter();
    explicit PaperRateFilter(const Options& options);

    // One step of eq. 6 (corrected); returns the filtered rate Y_hat = C X_{k|k}.
    double update(double rateDps);

    double filteredRate() const { return x_(0); }
    double gain() const { return gain_; } // K_k(0), the weight of the newest sample
    const Eigen::Matrix2d& covariance() const { return p_; }
    void reset();

private:
    Options options_;
    Eigen::Vector2d x_;
    Eigen::Matrix2d p_;
    double gain_ = 0.0;
    bool steady_ = false;     // P reached its fixed point: update() reuses steadyK_
    Eigen::Vector2d steadyK_; // the Kalman gain of the last full step
};

} // namespace northseek::filter
