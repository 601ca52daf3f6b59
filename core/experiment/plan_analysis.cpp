#include "core/experiment/plan_analysis.h"

namespace northseek::experiment {

analysis::AnalysisOptions planAnalysisOptions(const Plan& plan, double latitudeDeg,
                                              const std::optional<NoiseModel>& noise,
                                              analysis::Method method) {
    analysis::AnalysisOptions o;
    o.method = method;
    o.latitude_deg = latitudeDeg;
    o.noise = noise;
    switch (plan.scheme) {
    case Scheme::Positions:
        o.shape = analysis::RunShape::Positions;
        break;
    case Scheme::Continuous:
        o.shape = analysis::RunShape::Continuous;
        break;
    case Scheme::Static:
        o.shape = analysis::RunShape::Static;
        break;
    }
    return o;
}

HeadingEstimate estimateForPlan(const Plan& plan, const std::vector<Sample>& samples, double latitudeDeg,
                                const std::optional<NoiseModel>& noise) {
    return analysis::analyze(samples, planAnalysisOptions(plan, latitudeDeg, noise)).first();
}

} // namespace northseek::experiment
