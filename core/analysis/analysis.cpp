#include "core/analysis/analysis.h"
#include "core/analysis/imu_axes.h"
#include "core/analysis/table_gyros.h"

#include "core/math/allan/outliers.h"
#include "core/math/filter/heading_kalman.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

// No gyro a turntable carries reads beyond a few thousand deg/s (a tactical MEMS part saturates at 2000,
// the fastest rate tables spin at 1e4): a rate beyond kMaxRateDps is a file in other units or garbage, and
// its squares (~1e12 per sample) are still far from overflowing the fit's normal equations, whereas values
// near 1e308 overflow every sum and reach the SVD as inf. Angles likewise (a week at 360 deg/s is 2.2e8
// deg) and temperatures (the fit's temperature term squares them).
constexpr double kMaxRateDps = 1e6;
constexpr double kMaxTableDeg = 1e9;
constexpr double kMaxTempC = 1e4;

// The first sample whose rate, angle or temperature is out of any physical range (empty: none). Runs
// before any estimator, so no decomposition ever sees an overflowing value.
std::string outOfRange(const std::vector<Sample>& samples) {
    char buf[240];
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        const char* what = nullptr;
        double v = 0.0, bound = 0.0;
        const char* unit = "";
        if (!(std::fabs(s.rate_dps) <= kMaxRateDps)) {
            what = "rate";
            v = s.rate_dps;
            bound = kMaxRateDps;
            unit = "deg/s";
        } else if (std::isfinite(s.table_deg) && std::fabs(s.table_deg) > kMaxTableDeg) {
            what = "table angle";
            v = s.table_deg;
            bound = kMaxTableDeg;
            unit = "deg";
        } else if (std::isfinite(s.temp_c) && std::fabs(s.temp_c) > kMaxTempC) {
            what = "temperature";
            v = s.temp_c;
            bound = kMaxTempC;
            unit = "degC";
        }
        if (what) {
            std::snprintf(buf, sizeof buf,
                          "sample %zu (t_s %.6g) has a %s of %.3g %s, beyond any gyro's (|%s| <= %.0e %s): "
                          "the file is not in %s?",
                          i, s.t_s, what, v, unit, what, bound, unit, unit);
            return buf;
        }
    }
    return {};
}

constexpr const char* kNoDwells = "no dwell data (no samples with phase dwell or a constant table angle)";

// The spikes of one rate channel replaced by the median of their block (allan::findSpikes), into `out`
// (a copy of the samples made when the first channel has any); the sentence each estimate carries, or
// empty when there are none. Replaced, not removed, so that every estimator keeps its time grid (the Kalman
// filter steps sample by sample).
template <class Get, class Set>
std::string replaceChannelSpikes(const std::vector<Sample>& samples, std::vector<Sample>& out,
                                 const char* what, Get get, Set set) {
    std::vector<double> rate(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        rate[i] = get(samples[i]);
    const allan::SpikeOptions so;
    const allan::SpikeReport spikes = allan::findSpikes(rate.data(), rate.size(), so);
    if (spikes.indices.empty())
        return {};
    if (out.empty())
        out = samples;
    for (std::size_t i : spikes.indices) {
        const std::size_t block = std::min(i / so.block, rate.size() / so.block - 1) * so.block;
        const std::size_t end = std::min(rate.size(), block + so.block);
        std::vector<double> local(rate.begin() + static_cast<std::ptrdiff_t>(block),
                                  rate.begin() + static_cast<std::ptrdiff_t>(end));
        std::nth_element(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(local.size() / 2),
                         local.end());
        set(out[i], local[local.size() / 2]);
    }
    char buf[260];
    std::snprintf(
        buf, sizeof buf,
        "%s%zu spike%s (more than %.3g deg/s from the local median, the largest %.3g deg/s) replaced by "
        "the local median",
        what, spikes.indices.size(), spikes.indices.size() == 1 ? "" : "s", spikes.threshold_dps,
        spikes.largest_dps);
    return buf;
}

// The rate column's spikes and, in a three-axis stream whose y rates are all finite (the joint fit uses
// them), the y axis' too.
std::string replaceSpikes(const std::vector<Sample>& samples, std::vector<Sample>& out) {
    std::string note = replaceChannelSpikes(
        samples, out, "", [](const Sample& s) { return s.rate_dps; },
        [](Sample& s, double v) { s.rate_dps = v; });
    const bool yRates = !samples.empty() && std::all_of(samples.begin(), samples.end(), [](const Sample& s) {
        return std::isfinite(s.rate_y_dps);
    });
    if (yRates) {
        const std::string y = replaceChannelSpikes(
            samples, out, "y axis: ", [](const Sample& s) { return double(s.rate_y_dps); },
            [](Sample& s, double v) { s.rate_y_dps = static_cast<float>(v); });
        note += (!note.empty() && !y.empty() ? "; " : "") + y;
    }
    return note;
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
    // Without a given noise model: the one the run's dwells imply (noiseFromDwells), for the methods that
    // cannot see correlated bias in their own residuals (two-, four-position, Kalman).
    std::optional<NoiseModel> inferred;
    // The given model, with a term raised to the run's own where the run is clearly noisier (checkedModel).
    std::optional<NoiseModel> checked;
    std::string checkNote;
    // The three-axis part (imu_axes.h): the channels' dwell means and the gyro axes the fit uses.
    detail::ImuChannels imu;
    bool useX = true, useY = false;
    std::vector<AxisInput> tableGyros;  // several gyros on one table (table_gyros.h), fused by the fit
    std::vector<AxisInput> classicAxes; // the two-/four-position axes beyond x (imu_axes.h); empty: x alone
    const std::optional<NoiseModel>& noise() const { return options.noise ? checked : inferred; }
};

// A given noise model that is quieter than the run itself (another part, a warmer day, a vibrating bench)
// makes every sigma too small, and the no-signal test with it. The two-, four-position and Kalman estimators
// cannot see that in their own residuals, so their model is checked against the run's: the ARW against the
// dwells' scatter (a median over thousands of samples: 20 % is far beyond its sampling error), the bias
// instability against the level the fit's residuals need (a factor 2: that level is estimated from a few
// dozen residuals). A term the run exceeds is raised to the run's value, and said.
void checkModel(Context& c) {
    c.checked = c.options.noise;
    if (!c.options.noise || !c.inferred)
        return;
    std::string raised;
    c.checked = detail::raisedToRun(*c.options.noise, c.inferred, &raised);
    if (!raised.empty())
        c.checkNote = "this run is noisier than the given noise model: sigma uses the run's " + raised;
}

constexpr const char* kInferredBasis = "inferred noise model";

// A method run on the inferred model says so: its sigma rests on the run's own scatter, not a sensor's Allan
// characterisation.
void markInferred(const Context& c, HeadingEstimate& e) {
    if (!c.checkNote.empty())
        e.diagnostics.push_back(c.checkNote);
    if (c.options.noise || !c.inferred)
        return;
    if (e.sigma_basis == "noise model")
        e.sigma_basis = kInferredBasis;
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "sigma rests on the noise inferred from this run: ARW %.3g deg/sqrt h from the dwells' "
                  "scatter, bias instability %.3g deg/h from the fit's residuals (give --sensor for the "
                  "sensor's own model)",
                  c.inferred->arw_deg_per_sqrt_h, c.inferred->bias_instability_deg_per_h);
    e.diagnostics.push_back(buf);
}

HeadingEstimate continuous(const Context& c) {
    ContinuousOptions co;
    co.latitude_deg = c.options.latitude_deg;
    co.drift = c.options.drift;
    return estimateContinuous(c.samples, co);
}

HeadingEstimate fit(const Context& c) {
    if (c.rotating)
        return continuous(c);
    // More than the x axis: the joint fit, each axis with its own noise weighting (METHOD.md section 3.10).
    if (c.useY || !c.tableGyros.empty())
        return detail::fitAxes(c.imu, c.useX, c.useY, c.options, c.tableGyros);
    FitOptions fo;
    fo.latitude_deg = c.options.latitude_deg;
    fo.drift = c.options.drift;
    fo.temperature_term = c.options.temperature_term;
    // The given model as checked against the run (never the inferred one: the fit reads its residuals
    // itself).
    fo.noise = c.options.noise ? c.checked : std::nullopt;
    HeadingEstimate e = estimateFit(c.means, fo);
    if (!c.checkNote.empty())
        e.diagnostics.push_back(c.checkNote);
    return e;
}

HeadingEstimate kalman(const Context& c) {
    filter::HeadingKalman::Options ko;
    ko.latitude_deg = c.options.latitude_deg;
    if (c.noise())
        ko.noise = *c.noise();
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
    markInferred(c, e);
    return e;
}

// Two- or four-position on every axis (METHOD.md section 3.10), or x alone. An axis that cannot take part
// (too few dwells with its values) leaves the estimate to x when the axes were not named (--axes auto), and
// says so; named, the refusal stands.
HeadingEstimate classic(const Context& c, Method m) {
    const double lat = c.options.latitude_deg;
    auto xAlone = [&] {
        return m == Method::TwoPosition ? estimateTwoPosition(c.means, lat, c.noise())
                                        : estimateFourPosition(c.means, lat, c.noise());
    };
    HeadingEstimate e = xAlone();
    if (!c.classicAxes.empty()) {
        HeadingEstimate all = m == Method::TwoPosition ? estimateTwoPositionAxes(c.classicAxes, lat)
                                                       : estimateFourPositionAxes(c.classicAxes, lat);
        if (all.valid || !e.valid || c.options.axes != Axes::Auto)
            e = std::move(all);
        else
            e.diagnostics.push_back("the other axes are left out: " + all.error);
    }
    markInferred(c, e);
    return e;
}

HeadingEstimate run(const Context& c, Method m) {
    switch (m) {
    case Method::Default:
    case Method::Fit:
        return fit(c);
    case Method::TwoPosition:
    case Method::FourPosition:
        return classic(c, m);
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

std::string_view axesName(Axes axes) {
    switch (axes) {
    case Axes::X:
        return "x";
    case Axes::Y:
        return "y";
    case Axes::XY:
        return "xy";
    case Axes::Auto:
        break;
    }
    return "auto";
}

std::optional<Axes> parseAxes(std::string_view name) {
    for (Axes a : {Axes::Auto, Axes::X, Axes::Y, Axes::XY})
        if (name == axesName(a))
            return a;
    return std::nullopt;
}

std::string_view levelName(Level level) {
    return level == Level::Off ? "off" : "auto";
}

std::optional<Level> parseLevel(std::string_view name) {
    for (Level l : {Level::Auto, Level::Off})
        if (name == levelName(l))
            return l;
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
    return analyze(samples, options, {});
}

AnalysisResult analyze(const std::vector<Sample>& samples, const AnalysisOptions& options,
                       const std::vector<TableGyro>& gyros) {
    AnalysisResult r;
    if (const std::string bad = validateLatitude(options.latitude_deg); !bad.empty()) {
        r.error = bad;
        return r;
    }
    if (std::string where; !allFinite(samples, &where)) {
        r.error = where;
        return r;
    }
    if (std::string bad = outOfRange(samples); !bad.empty()) {
        r.error = std::move(bad);
        return r;
    }
    std::vector<Sample> despiked;
    const std::string spikeNote = options.replace_spikes ? replaceSpikes(samples, despiked) : std::string();
    Context c{spikeNote.empty() ? samples : despiked,
              options,
              {},
              false,
              std::nullopt,
              std::nullopt,
              {},
              {},
              true,
              false,
              {},
              {}};
    // A positions run is never a rotation (its moves add up to turns); a rotation is one whatever its
    // samples say; a bare log is a rotation when the table turned a revolution with no dwell in it.
    if (options.shape != RunShape::Continuous)
        c.means = positionMeans(c.samples, options.dwell);
    c.rotating = options.shape == RunShape::Continuous ||
                 (options.shape == RunShape::Unknown && c.means.empty() && isRotating(c.samples));
    r.rotating = c.rotating;
    if (!c.rotating)
        c.inferred = noiseFromDwells(c.means);
    checkModel(c);
    c.imu = detail::imuChannels(c.samples, options.dwell);
    if (std::string bad = detail::resolveAxes(options.axes, c.imu, c.useX, c.useY); !bad.empty()) {
        r.error = std::move(bad);
        return r;
    }
    // A rotation is fitted on the x axis alone (the continuous regression runs on the samples' rate).
    if (c.rotating)
        c.useX = true, c.useY = false;
    // The table gyros join the fit of every axis (--axes auto); an axis named explicitly keeps to itself.
    std::vector<std::string> gyroNotes;
    if (!gyros.empty() && !c.rotating && options.axes == Axes::Auto) {
        if (std::string bad = detail::tableGyroAxes(c.samples, gyros, options.dwell, options.replace_spikes,
                                                    c.tableGyros, gyroNotes);
            !bad.empty()) {
            r.error = std::move(bad);
            return r;
        }
        // A single-axis stream has no channel means (imuChannels skips them): the x axis' are the fit's own.
        if (c.imu.means.rate_x.empty())
            c.imu.means.rate_x = c.means;
    }
    if (!c.rotating && c.useX)
        c.classicAxes = detail::classicAxes(c.imu, c.useY, c.means, c.noise(), options, c.tableGyros);
    if (!gyros.empty() && (c.rotating || options.axes != Axes::Auto)) {
        gyroNotes.push_back(c.rotating
                                ? "the table gyros are not used: a rotation is fitted on the x axis alone"
                                : "the table gyros are not used: --axes " +
                                      std::string(axesName(options.axes)) + " fits those axes alone");
    }
    if (options.method != Method::All) {
        HeadingEstimate e = run(c, options.method);
        r.estimates.push_back(std::move(e));
    } else {
        const std::vector<Method> methods =
            c.rotating
                ? std::vector<Method>{Method::Continuous, Method::Kalman}
                : std::vector<Method>{Method::Fit, Method::TwoPosition, Method::FourPosition, Method::Kalman};
        for (Method m : methods)
            r.estimates.push_back(run(c, m));
    }
    for (HeadingEstimate& e : r.estimates)
        if (e.axes.empty())
            e.axes = {"x"};
    detail::levelAndCheckLatitude(r.estimates, c.imu, options, c.rotating);
    // What the gyros' own checks found belongs to the estimates that used them; that they were left out, to
    // all.
    for (HeadingEstimate& e : r.estimates)
        if (c.tableGyros.empty() || e.axes.size() > 1)
            e.diagnostics.insert(e.diagnostics.end(), gyroNotes.begin(), gyroNotes.end());
    if (!spikeNote.empty())
        for (HeadingEstimate& e : r.estimates)
            e.diagnostics.push_back(spikeNote);
    return r;
}

} // namespace northseek::analysis
