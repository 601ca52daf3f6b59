#include "core/math/filter/paper_rate_filter.h"

namespace northseek::filter {

PaperRateFilter::PaperRateFilter() : PaperRateFilter(Options{}) {}

PaperRateFilter::PaperRateFilter(const Options& options) : options_(options) {
    reset();
}

void PaperRateFilter::reset() {
    x_ = Eigen::Vector2d::Constant(options_.initial_rate_dps);
    p_ = Eigen::Matrix2d::Identity(); // the paper's P_0
    gain_ = 0.0;
    steady_ = false;
}

double PaperRateFilter::update(double rateDps) {
    const Eigen::Matrix2d& a = options_.a;
    if (steady_) {
        // P no longer moves (below): the same gain as the step before, the same numbers without the algebra.
        const Eigen::Vector2d xp = a * x_;
        x_ = xp + steadyK_ * (rateDps - xp(0));
        return x_(0);
    }
    // Prediction (eq. 6, corrected): X_{k|k-1} = A X_{k-1|k-1}; P_{k|k-1} = A P_{k-1|k-1} A^T + B Q B^T, B =
    // [1 0]^T.
    const Eigen::Vector2d xp = a * x_;
    Eigen::Matrix2d pp = a * p_ * a.transpose();
    pp(0, 0) += options_.process_variance;
    // Update with C = [1 0]: K = P C^T (C P C^T + R)^-1.
    const double s = pp(0, 0) + options_.measurement_variance;
    const Eigen::Vector2d k = pp.col(0) / s;
    x_ = xp + k * (rateDps - xp(0));
    const Eigen::Matrix2d next = pp - k * pp.row(0);
    // The covariance does not depend on the data: once a step leaves it bit for bit as it was, every later
    // step repeats this one's gain (a long record's filter spends most of its samples there).
    steady_ = next == p_;
    p_ = next;
    steadyK_ = k;
    gain_ = k(0);
    return x_(0);
}

} // namespace northseek::filter
