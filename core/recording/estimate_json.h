#pragma once
// The `analyze` JSON of ARCHITECTURE.md for one HeadingEstimate: heading_deg, sigma_deg, ci95_deg [lo, hi],
// method, amplitude_dps, latitude_from_amplitude_deg, positions [{table_deg, mean_rate_dps, samples, ...}],
// plus the extensions (valid, error, diagnostics, sigma_basis, ...). Used by `analyze`, `run` output and
// session.json. Non-finite numbers are written as null (JSON has no NaN).
#include "core/math/northfinding/heading_estimate.h"

#include <QJsonObject>

namespace northseek::recording {

QJsonObject headingEstimateToJson(const HeadingEstimate& estimate);

} // namespace northseek::recording
