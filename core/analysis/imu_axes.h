#pragma once
// Private to core/analysis: the three-axis IMU part of analyze() (issue 17, METHOD.md sections 3.10-3.11):
// which horizontal gyro axes the fit uses, their joint fit, and the levelling of every estimate.
#include "core/analysis/analysis.h"
#include "core/math/northfinding/axes.h"

#include <optional>
#include <string>
#include <vector>

namespace northseek::analysis::detail {

// What a stream carries beyond the single rate column, and its dwell means per channel (computed only when
// it carries anything: a single-axis log costs one scan).
struct ImuChannels {
    bool haveY = false, haveZ = false, haveAcc = false;
    northfinding::ChannelMeans means;
};
ImuChannels imuChannels(const std::vector<Sample>& samples, const northfinding::DwellOptions& dwell);

// The gyro axes the fit uses for `asked`: Auto is x, and y when the stream has it. Empty on success, else why
// (an axis asked for that the stream lacks).
std::string resolveAxes(Axes asked, const ImuChannels& imu, bool& useX, bool& useY);

// A given noise model with each term the run clearly exceeds raised to the run's (analysis.cpp's rule:
// ARW by 20 %, bias instability by 2x), `note` saying which; the model unchanged when nothing is inferred.
NoiseModel raisedToRun(const NoiseModel& given, const std::optional<NoiseModel>& run, std::string* note);

// The joint fit of the chosen axes, each with the given model checked against its own dwells (or, without
// one, weighted by its own scatter), and the table gyros (table_gyros.h) after them.
HeadingEstimate fitAxes(const ImuChannels& imu, bool useX, bool useY, const AnalysisOptions& options,
                        const std::vector<northfinding::AxisInput>& tableGyros = {});

// The axes of the two- and four-position estimates when there is more than x (y when used, then the table
// gyros): x with xNoise (the model those methods use for x: given and checked, or inferred), every other
// axis with its own model (y: the given one raised to y's dwells; a table gyro: its own) or, without one,
// the one its dwells imply (noiseFromDwells), as x's is inferred. Empty when x is alone.
std::vector<northfinding::AxisInput> classicAxes(const ImuChannels& imu, bool useY,
                                                 const std::vector<PositionMean>& xMeans,
                                                 const std::optional<NoiseModel>& xNoise,
                                                 const AnalysisOptions& options,
                                                 const std::vector<northfinding::AxisInput>& tableGyros);

// Levels every estimate for the tilt the accelerometers measure (options.level: applied or only reported)
// and adds the vertical gyro's latitude check; nothing when the stream has neither.
void levelAndCheckLatitude(std::vector<HeadingEstimate>& estimates, const ImuChannels& imu,
                           const AnalysisOptions& options, bool rotating);

} // namespace northseek::analysis::detail
