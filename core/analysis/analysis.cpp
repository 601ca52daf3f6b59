#include "core/analysis/analysis.h"

#include "core/math/filter/heading_kalman.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace northseek::analysis {

namespace {

using namespace northfinding;

constexpr std::array<std::pair<Method, std::string_view>, 7> kMethodNames{
    {{Method::Default, "default"},
     {Method::Fit, "fit"},
     {Method::TwoPosition, "two-position"},
     {Method::FourPosition, "four-position"},
     {Method::Kalman, "kalman"},
     {Method::Continuous, "continuous"},
     {Method::All, "all"}}};

constexpr const char* kNoDwells = "no dwell data (no samples with phase dwell or a constant table angle)";

// White-noise ARW from the dwells themselves (median of sem^2 * duration = N^2): the Kalman filter's R when
// no noise model is given.
double arwFromDwells(const std::vector<PositionMean>& means) {
    std::vector<double> v;
    for (const auto& m : means)
        if (m.sem_dps > 0.0 && m.duration_s > 0.0)
            v.push_back(m.sem_dps * m.sem_dps * m.duration_s);
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return std::sqrt(v[v.size() / 2]) * 60.0;
}

// The sample interval the Kalman filter's R = N^2 / tau0 needs: the median positive step of t_s (robust to
// the holes a fault leaves), 0.01 s when the stream has fewer than two samples.
double medianInterval(const std::vector<Sample>& samples) {
    std::vector<double> dt;
    dt.reserve(samples.size());
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double d = samples[i].t_s - samples[i - 1].t_s;
        if (d > 0.0)
            dt.push_back(d);
    }
    if (dt.empty())
        return 0.01;
    std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
    return dt[dt.size() / 2];
}

// What every method of one analysis shares, computed once.
struct Context {
    const std::vector<Sample>& samples;
    const AnalysisOptions& options;
    std::vector<PositionMean> means;
    bool rotating = false;
};

HeadingEstimate continuous(const Context& c) {
    ContinuousOptions co;
    co.latitude_deg = c.options.latitude_deg;
    co.drift = c.options.drift;
    return estimateContinuous(c.samples, co);
}

HeadingEstimate fit(const Context& c) {
    if (c.rotating)
        return continuous(c);
    FitOptions fo;
    fo.latitude_deg = c.options.latitude_deg;
    fo.drift = c.options.drift;
    fo.temperature_term = c.options.temperature_term;
    fo.noise = c.options.noise;
    return estimateFit(c.means, fo);
}

HeadingEstimate kalman(const Context& c) {
    filter::HeadingKalman::Options ko;
    ko.latitude_deg = c.options.latitude_deg;
    if (c.options.noise)
        ko.noise = *c.options.noise;
    else
        ko.noise.arw_deg_per_sqrt_h = arwFromDwells(c.means);
    ko.sample_interval_s = medianInterval(c.samples);
    if (!(ko.noise.arw_deg_per_sqrt_h > 0.0)) {
        HeadingEstimate e;
        e.method = "kalman";
        e.error = c.means.empty() ? kNoDwells
                                  : "cannot tune the Kalman filter: the dwells show no noise (give --sensor)";
        return e;
    }
    filter::HeadingKalman kf(ko);
    // A rotation feeds every sample; otherwise exactly the dwell samples positionMeans averages.
    const std::vector<char> mask =
        c.rotating ? std::vector<char>(c.samples.size(), 1) : dwellMask(c.samples, c.options.dwell);
    for (std::size_t i = 0; i < c.samples.size(); ++i) {
        const Sample& s = c.samples[i];
        if (mask[i] && s.phase != Phase::Move && s.phase != Phase::Settle)
            kf.update(s);
    }
    HeadingEstimate e = kf.current();
    if (!e.valid && c.means.empty() && !c.rotating)
        e.error = kNoDwells;
    e.positions = c.means;
    if (!c.options.noise)
        e.diagnostics.push_back(
            "tuned from the dwells' white noise only (give --sensor for bias instability)");
    return e;
}

HeadingEstimate run(const Context& c, Method m) {
    switch (m) {
    case Method::Default:
    case Method::Fit:
        return fit(c);
    case Method::TwoPosition:
        return estimateTwoPosition(c.means, c.options.latitude_deg);
    case Method::FourPosition:
        return estimateFourPosition(c.means, c.options.latitude_deg);
    case Method::Kalman:
        return kalman(c);
    case Method::Continuous:
        return continuous(c);
    case Method::All:
        break;
    }
    return fit(c);
}

} // namespace

std::string_view methodName(Method method) {
    for (const auto& [m, name] : kMethodNames)
        if (m == method)
            return name;
    return "default";
}

std::optional<Method> parseMethod(std::string_view name) {
    for (const auto& [m, text] : kMethodNames)
        if (name == text)
            return m;
    return std::nullopt;
}

const HeadingEstimate* AnalysisResult::best() const {
    for (const HeadingEstimate& e : estimates)
        if (e.valid)
            return &e;
    return nullptr;
}

HeadingEstimate AnalysisResult::first() const {
    if (!estimates.empty())
        return estimates.front();
    HeadingEstimate e;
    e.error = error;
    return e;
}

bool isRotating(const std::vector<Sample>& samples) {
    double turned = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i)
        if (std::isfinite(samples[i].table_deg) && std::isfinite(samples[i - 1].table_deg))
            turned += std::fabs(std::remainder(samples[i].table_deg - samples[i - 1].table_deg, 360.0));
    return turned >= 360.0;
}

AnalysisResult analyze(const std::vector<Sample>& samples, const AnalysisOptions& options) {
    AnalysisResult r;
    if (const std::string bad = validateLatitude(options.latitude_deg); !bad.empty()) {
        r.error = bad;
        return r;
    }
    if (std::string where; !allFinite(samples, &where)) {
        r.error = where;
        return r;
    }
    Context c{samples, options, {}, false};
    // A positions run is never a rotation (its moves add up to turns); a rotation is one whatever its
    // samples say; a bare log is a rotation when the table turned a revolution with no dwell in it.
    if (options.shape != RunShape::Continuous)
        c.means = positionMeans(samples, options.dwell);
    c.rotating = options.shape == RunShape::Continuous ||
                 (options.shape == RunShape::Unknown && c.means.empty() && isRotating(samples));
    r.rotating = c.rotating;
    if (options.method != Method::All) {
        HeadingEstimate e = run(c, options.method);
        r.estimates.push_back(std::move(e));
        return r;
    }
    const std::vector<Method> methods =
        c.rotating
            ? std::vector<Method>{Method::Continuous, Method::Kalman}
            : std::vector<Method>{Method::Fit, Method::TwoPosition, Method::FourPosition, Method::Kalman};
    for (Method m : methods)
        r.estimates.push_back(run(c, m));
    return r;
}

} // namespace northseek::analysis
