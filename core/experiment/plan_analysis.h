#pragma once
// A plan's analysis through the one analysis path (core/analysis): the options a plan implies, and its
// default estimate, which is what the live estimate, the run's result and `analyze SESSION` give.
#include "core/analysis/analysis.h"
#include "core/experiment/plan.h"

#include <optional>
#include <vector>

namespace northseek::experiment {

// latitude, the noise model (the session's recorded sensor, when it has one) and the plan's shape.
analysis::AnalysisOptions planAnalysisOptions(const Plan& plan, double latitudeDeg,
                                              const std::optional<NoiseModel>& noise = std::nullopt,
                                              analysis::Method method = analysis::Method::Default);

// The default estimate of a plan's stream (all phases, as recorded: the analysis finds the dwells itself).
HeadingEstimate estimateForPlan(const Plan& plan, const std::vector<Sample>& samples, double latitudeDeg,
                                const std::optional<NoiseModel>& noise = std::nullopt);

} // namespace northseek::experiment
