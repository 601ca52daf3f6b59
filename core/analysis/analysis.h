#pragma once
// The one analysis path (docs/METHOD.md section 3): which estimator runs on a recorded or live sample stream,
// with which options and which noise model. `northseek-cli analyze`, the live estimate and the final result
// of a run (and session.json "results"), `simulate`, the report, the GUI's re-analysis and replay all call
// analyze(), so one method gives one heading whoever asks.
#include "core/math/noise_model.h"
#include "core/math/northfinding/estimators.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/sample.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace northseek::analysis {

enum class Method {
    Default,      // what the plan calls for: the N-position fit, or the continuous regression for a rotation
    Fit,          // N-position least squares (GLS with a noise model); a rotation without dwells: continuous
    TwoPosition,  // the paper's arccos, for comparison
    FourPosition, // atan2 of opposite pairs
    Kalman,       // the heading Kalman filter over the dwell samples (a rotation: over every sample)
    Continuous,   // carouseling regression
    All, // every method that applies: fit, two-, four-position, kalman (a rotation: continuous, kalman)
};
// "default", "fit", "two-position", "four-position", "kalman", "continuous", "all".
std::string_view methodName(Method method);
std::optional<Method> parseMethod(std::string_view name);

// Which horizontal gyro axes the fit uses (issue 17): Auto is every one the stream has (x, and y when its
// rate_y_dps column has values).
enum class Axes { Auto, X, Y, XY };
// "auto", "x", "y", "xy".
std::string_view axesName(Axes axes);
std::optional<Axes> parseAxes(std::string_view name);

// Levelling (METHOD.md section 3.11): Auto corrects every heading for the table tilt the accelerometers
// measure, when the stream has them; Off reports the tilt and the correction without applying it.
enum class Level { Auto, Off };
std::string_view levelName(Level level);
std::optional<Level> parseLevel(std::string_view name);

// The shape of the run the samples come from: a session knows it from its plan; a bare log does not.
enum class RunShape { Unknown, Positions, Continuous, Static };

struct AnalysisOptions {
    Method method = Method::Default;
    double latitude_deg = northfinding::kNaN; // required (validateLatitude)
    northfinding::DriftModel drift = northfinding::DriftModel::Auto;
    bool temperature_term = false;
    northfinding::DwellOptions dwell;
    // The gyro's noise model (a sensor preset, an `allan --json` result, or the session's recorded sensor):
    // GLS weights for the fit, Q and R for the Kalman filter. Without it the fit infers the noise from the
    // dwells' scatter and the Kalman filter is tuned from their white noise only.
    std::optional<NoiseModel> noise;
    RunShape shape = RunShape::Unknown; // Unknown: a rotation when the table turned 360 deg without a dwell
    // Spikes (allan::findSpikes: far outside the record's spread; a real part's 17 deg/s spike moves a
    // 300 s dwell mean by 2 deg/h, a sixth of the Earth rate at 30 deg latitude) are replaced by the median
    // of their neighbourhood before any estimator sees them, and each estimate says how many. False: kept.
    bool replace_spikes = true;
    Axes axes = Axes::Auto;
    Level level = Level::Auto;
};

struct AnalysisResult {
    // The method asked for (one entry) or, for All, every method that applies, in the order listed above.
    // Entries may be invalid (their `error` says why); a method that cannot apply at all is still listed.
    std::vector<HeadingEstimate> estimates;
    bool rotating = false; // the run was analysed as a rotation
    std::string error;     // set when nothing could be analysed at all (bad latitude, non-finite samples)

    // The first valid estimate (the one to show), or null.
    const HeadingEstimate* best() const;
    // The first estimate, valid or not (for Default and single methods: the estimate).
    HeadingEstimate first() const;
};

AnalysisResult analyze(const std::vector<Sample>& samples, const AnalysisOptions& options);

// One more single-axis gyro on the same table (issue 17, METHOD.md section 3.10): its rate on every row of
// the samples (rates_dps[i] read with samples[i]), the azimuth of its sensitive axis on the table clockwise
// from the samples' own gyro (body x, whose heading is the one reported), and its own noise model (none:
// weighted by its dwells' scatter, never by options.noise, which is the x gyro's).
struct TableGyro {
    std::string name; // not x, y or z
    double azimuth_deg = 0.0;
    std::vector<double> rates_dps;
    std::optional<NoiseModel> noise;
};

// The same with several gyros: the fit (method fit, and fit in All) fuses them with the samples' x (and y)
// axes when options.axes is Auto; an explicit --axes keeps to those axes. The other methods use x alone.
AnalysisResult analyze(const std::vector<Sample>& samples, const AnalysisOptions& options,
                       const std::vector<TableGyro>& gyros);

// True when the table turned at least one revolution (sum of |angle steps| >= 360 deg).
bool isRotating(const std::vector<Sample>& samples);

} // namespace northseek::analysis
