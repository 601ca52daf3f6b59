// positionMeans / dwellMask / allFinite over a whole stream: the dwell rule itself is DwellTracker's.
#include "core/math/northfinding/dwell_tracker.h"
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"

#include <cmath>

namespace northseek::northfinding {

bool allFinite(const std::vector<Sample>& samples, std::string* where) {
    for (size_t i = 0; i < samples.size(); ++i) {
        if (!std::isfinite(samples[i].rate_dps) || !std::isfinite(samples[i].t_s)) {
            if (where)
                *where = "sample " + std::to_string(i) + " (t_s " + detail::fmt("%.6g", samples[i].t_s) +
                         ") has a non-finite " + (std::isfinite(samples[i].t_s) ? "rate" : "time");
            return false;
        }
    }
    return true;
}

std::vector<char> dwellMask(const std::vector<Sample>& samples, const DwellOptions& options) {
    std::vector<char> mask(samples.size(), 0);
    DwellTracker tracker(dwellRuleFor(samples), options);
    for (size_t i = 0; i < samples.size(); ++i) {
        tracker.push(samples[i]);
        mask[i] = tracker.isDwellSample();
    }
    return mask;
}

std::vector<PositionMean> positionMeans(const std::vector<Sample>& samples, const DwellOptions& options) {
    std::vector<PositionMean> out;
    DwellTracker tracker(dwellRuleFor(samples), options);
    // A single-sample dwell has no standard error: it is not a position.
    auto keep = [&](const std::optional<DwellSpan>& span) {
        if (span && span->samples >= 2)
            out.push_back(dwellMean(samples, *span));
    };
    for (const Sample& s : samples)
        keep(tracker.push(s));
    keep(tracker.finish());
    return out;
}

} // namespace northseek::northfinding
