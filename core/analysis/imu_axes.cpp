// The three-axis IMU part of analyze() (imu_axes.h).
#include "core/analysis/imu_axes.h"

#include "core/math/units.h"

#include <cmath>
#include <cstdio>

namespace northseek::analysis::detail {

using namespace northfinding;

ImuChannels imuChannels(const std::vector<Sample>& samples, const DwellOptions& dwell) {
    ImuChannels imu;
    for (const Sample& s : samples) {
        imu.haveY = imu.haveY || std::isfinite(s.rate_y_dps);
        imu.haveZ = imu.haveZ || std::isfinite(s.rate_z_dps);
        imu.haveAcc = imu.haveAcc || std::isfinite(s.acc_x_g) || std::isfinite(s.acc_y_g);
        if (imu.haveY && imu.haveZ && imu.haveAcc)
            break;
    }
    if (imu.haveY || imu.haveZ || imu.haveAcc)
        imu.means = channelMeans(samples, dwell);
    return imu;
}

std::string resolveAxes(Axes asked, const ImuChannels& imu, bool& useX, bool& useY) {
    useX = asked != Axes::Y;
    useY = asked == Axes::Y || asked == Axes::XY || (asked == Axes::Auto && imu.haveY);
    if (useY && !imu.haveY)
        return "--axes " + std::string(axesName(asked)) +
               ": the stream has no rate_y_dps values (a single-axis log; use --axes x)";
    return {};
}

NoiseModel raisedToRun(const NoiseModel& given, const std::optional<NoiseModel>& run, std::string* note) {
    NoiseModel m = given;
    if (!run)
        return m;
    std::string raised;
    char buf[160];
    if (run->arw_deg_per_sqrt_h > 1.2 * m.arw_deg_per_sqrt_h) {
        std::snprintf(buf, sizeof buf, "ARW %.3g deg/sqrt h (model %.3g)", run->arw_deg_per_sqrt_h,
                      m.arw_deg_per_sqrt_h);
        raised += buf;
        m.arw_deg_per_sqrt_h = run->arw_deg_per_sqrt_h;
    }
    if (run->bias_instability_deg_per_h > 2.0 * m.bias_instability_deg_per_h) {
        std::snprintf(buf, sizeof buf, "%sbias instability %.3g deg/h (model %.3g)",
                      raised.empty() ? "" : ", ", run->bias_instability_deg_per_h,
                      m.bias_instability_deg_per_h);
        raised += buf;
        m.bias_instability_deg_per_h = run->bias_instability_deg_per_h;
    }
    if (!raised.empty() && note)
        *note = raised;
    return m;
}

HeadingEstimate fitAxes(const ImuChannels& imu, bool useX, bool useY, const AnalysisOptions& options,
                        const std::vector<AxisInput>& tableGyros) {
    std::vector<AxisInput> axes;
    std::vector<std::string> notes;
    auto add = [&](const char* name, double azimuth, const std::vector<PositionMean>& means) {
        AxisInput a{name, azimuth, means, std::nullopt};
        if (options.noise) {
            std::string note;
            a.noise = raisedToRun(*options.noise, noiseFromDwells(means), &note);
            if (!note.empty())
                notes.push_back(std::string("the ") + name +
                                " axis is noisier than the given noise model: its weights use the run's " +
                                note);
        }
        axes.push_back(std::move(a));
    };
    if (useX)
        add("x", 0.0, imu.means.rate_x);
    if (useY)
        add("y", 90.0, imu.means.rate_y);
    axes.insert(axes.end(), tableGyros.begin(), tableGyros.end());
    FitOptions fo;
    fo.latitude_deg = options.latitude_deg;
    fo.drift = options.drift;
    fo.temperature_term = options.temperature_term;
    HeadingEstimate e = estimateAxesFit(axes, fo);
    // An axis the joint fit cannot use (too few dwells with its values) names itself. Asked for by default,
    // the fit goes on without it and says so; asked for by name (--axes xy), the refusal stands, with the
    // way out.
    if (!e.valid && useX && useY && e.error.rfind("y axis: ", 0) == 0) {
        if (options.axes != Axes::Auto) {
            e.error += " (--axes x fits the x axis alone)";
        } else {
            const std::string why = e.error;
            std::vector<AxisInput> withoutY{axes.front()};
            withoutY.insert(withoutY.end(), tableGyros.begin(), tableGyros.end());
            HeadingEstimate x = estimateAxesFit(withoutY, fo);
            if (withoutY.size() == 1)
                x.axis_estimates.clear();
            x.diagnostics.push_back("the y axis is left out: " + why.substr(8));
            e = std::move(x);
        }
    }
    e.diagnostics.insert(e.diagnostics.end(), notes.begin(), notes.end());
    return e;
}

std::vector<AxisInput> classicAxes(const ImuChannels& imu, bool useY, const std::vector<PositionMean>& xMeans,
                                   const std::optional<NoiseModel>& xNoise, const AnalysisOptions& options,
                                   const std::vector<AxisInput>& tableGyros) {
    std::vector<AxisInput> axes;
    if (!useY && tableGyros.empty())
        return axes;
    axes.push_back(AxisInput{"x", 0.0, xMeans, xNoise});
    auto ownOrInferred = [](const std::optional<NoiseModel>& own, const std::vector<PositionMean>& means) {
        return own ? own : noiseFromDwells(means);
    };
    if (useY) {
        std::optional<NoiseModel> y;
        if (options.noise)
            y = raisedToRun(*options.noise, noiseFromDwells(imu.means.rate_y), nullptr);
        axes.push_back(AxisInput{"y", 90.0, imu.means.rate_y, ownOrInferred(y, imu.means.rate_y)});
    }
    for (const AxisInput& g : tableGyros)
        axes.push_back(AxisInput{g.name, g.azimuth_deg, g.means, ownOrInferred(g.noise, g.means)});
    return axes;
}

namespace {

// The vertical gyro's latitude where it is good enough to say something: its sigma (noise only) within
// kMaxSigmaDeg. Its constant bias cannot be told from the vertical Earth rate by turning about z, so a
// disagreement is a diagnostic naming both causes, never a refusal.
constexpr double kVerticalMaxSigmaDeg = 2.0;

void checkVerticalLatitude(HeadingEstimate& e, const ImuChannels& imu, const AnalysisOptions& options) {
    if (!imu.haveZ || !e.valid || imu.means.rate_z.empty())
        return;
    std::optional<NoiseModel> zNoise;
    if (options.noise)
        zNoise = raisedToRun(*options.noise, noiseFromDwells(imu.means.rate_z), nullptr);
    const VerticalLatitude v = latitudeFromVertical(imu.means.rate_z, e.amplitude_dps, e.amplitude_sigma_dps,
                                                    zNoise, 0.0, e.tilt.valid ? &e.tilt : nullptr);
    if (!std::isfinite(v.latitude_deg) || !(v.sigma_deg <= kVerticalMaxSigmaDeg))
        return;
    e.latitude_from_vertical_deg = v.latitude_deg;
    e.latitude_from_vertical_sigma_deg = v.sigma_deg;
    const double miss = v.latitude_deg - options.latitude_deg;
    if (std::fabs(miss) > kAmplitudeZ * v.sigma_deg) {
        const double lat = units::degToRad(options.latitude_deg);
        const double biasDegPerH = (std::sin(units::degToRad(v.latitude_deg)) - std::sin(lat)) *
                                   units::earthRateDegPerS * units::secondsPerHour;
        char buf[360];
        std::snprintf(buf, sizeof buf,
                      "the vertical gyro implies latitude %.2f +- %.2f deg, not %.2f: a wrong latitude, or a "
                      "z-axis bias of about %.3g deg/h (turning about z cannot separate it)",
                      v.latitude_deg, v.sigma_deg, options.latitude_deg, biasDegPerH);
        e.diagnostics.push_back(buf);
    }
}

} // namespace

void levelAndCheckLatitude(std::vector<HeadingEstimate>& estimates, const ImuChannels& imu,
                           const AnalysisOptions& options, bool rotating) {
    if (imu.haveAcc) {
        TableTilt tilt;
        if (rotating)
            tilt.error = "levelling needs dwells (a continuous rotation is not levelled)";
        else
            tilt = estimateTableTilt(imu.means.acc_x, imu.means.acc_y);
        for (HeadingEstimate& e : estimates)
            levelEstimate(e, tilt, options.latitude_deg, options.level == Level::Auto);
    }
    for (HeadingEstimate& e : estimates)
        checkVerticalLatitude(e, imu, options);
}

} // namespace northseek::analysis::detail
