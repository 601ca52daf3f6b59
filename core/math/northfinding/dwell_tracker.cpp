#include "core/math/northfinding/dwell_tracker.h"

#include <algorithm>
#include <cmath>

namespace northseek::northfinding {

DwellRule dwellRuleFor(const std::vector<Sample>& samples) {
    return std::any_of(samples.begin(), samples.end(),
                       [](const Sample& s) { return s.phase != Phase::Unknown; })
               ? DwellRule::PhaseMarked
               : DwellRule::ConstantAngle;
}

DwellTracker::DwellTracker(DwellRule rule, const DwellOptions& options) : rule_(rule), options_(options) {}

bool DwellTracker::classify(const Sample& s) {
    const bool finite = std::isfinite(s.rate_dps) && std::isfinite(s.table_deg) && std::isfinite(s.t_s);
    if (rule_ == DwellRule::PhaseMarked)
        return finite && s.phase == Phase::Dwell;
    if (!finite) {
        run_angle_ = std::numeric_limits<double>::quiet_NaN();
        return false;
    }
    if (!(std::isfinite(run_angle_) && std::fabs(s.table_deg - run_angle_) <= options_.angle_tolerance_deg)) {
        run_angle_ = s.table_deg;
        run_start_s_ = s.t_s;
        return false;
    }
    return s.t_s - run_start_s_ >= options_.settle_s;
}

std::optional<DwellSpan> DwellTracker::push(const Sample& s) {
    const std::size_t index = fed_++;
    in_dwell_ = classify(s);
    if (!in_dwell_)
        return close();
    std::optional<DwellSpan> closed;
    if (open_ && (std::fabs(s.table_deg - span_.table_deg) > options_.angle_tolerance_deg ||
                  s.position != span_.position))
        closed = close();
    if (!open_) {
        open_ = true;
        span_ = DwellSpan{};
        span_.first = index;
        span_.t_first_s = s.t_s;
        span_.table_deg = s.table_deg;
        span_.position = s.position;
    }
    span_.last = index;
    span_.t_last_s = s.t_s;
    ++span_.samples;
    return closed;
}

std::optional<DwellSpan> DwellTracker::finish() {
    in_dwell_ = false;
    return close();
}

std::optional<DwellSpan> DwellTracker::close() {
    if (!open_)
        return std::nullopt;
    open_ = false;
    return span_;
}

PositionMean dwellMean(const std::vector<Sample>& samples, const DwellSpan& span) {
    long n = 0;
    double mean = 0.0, m2 = 0.0, tempSum = 0.0;
    bool tempOk = true;
    for (std::size_t i = span.first; i <= span.last; ++i) {
        const Sample& s = samples[i];
        ++n;
        const double d = s.rate_dps - mean;
        mean += d / static_cast<double>(n);
        m2 += d * (s.rate_dps - mean);
        if (std::isfinite(s.temp_c))
            tempSum += s.temp_c;
        else
            tempOk = false;
    }
    PositionMean pm;
    pm.table_deg = span.table_deg;
    pm.mean_rate_dps = mean;
    pm.sem_dps = std::sqrt(m2 / static_cast<double>(n - 1) / static_cast<double>(n));
    pm.samples = n;
    pm.t_mid_s = 0.5 * (span.t_first_s + span.t_last_s);
    // n samples cover n intervals: the last sample's interval ends one tau0 after it.
    pm.duration_s = (span.t_last_s - span.t_first_s) * static_cast<double>(n) / static_cast<double>(n - 1);
    pm.mean_temp_c = tempOk ? tempSum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
    pm.position = span.position;
    return pm;
}

} // namespace northseek::northfinding
