#pragma once
// Private to core/analysis: several single-axis gyros on one table (issue 17, METHOD.md section 3.10) made
// into axes of the joint fit.
#include "core/analysis/analysis.h"
#include "core/math/northfinding/axes.h"

#include <string>
#include <vector>

namespace northseek::analysis::detail {

// Each gyro checked (a name that is not x, y or z and not repeated, a finite azimuth, one finite rate in
// physical range per sample), its spikes replaced as the x rate's are (when `despike`), its dwell means over
// the samples' dwells, and its own noise model raised to what its dwells show (raisedToRun). Empty on
// success, else the one-line reason naming the gyro; `notes` gets what each estimate should say.
std::string tableGyroAxes(const std::vector<Sample>& samples, const std::vector<TableGyro>& gyros,
                          const northfinding::DwellOptions& dwell, bool despike,
                          std::vector<northfinding::AxisInput>& axes, std::vector<std::string>& notes);

} // namespace northseek::analysis::detail
