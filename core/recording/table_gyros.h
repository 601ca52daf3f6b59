#pragma once
// Several single-axis gyros on one table in one gyro log (issue 17, FILES.md "Gyro log CSV"): beside the
// rate column, one column rate_<name>_dps per further gyro, and its mounting azimuth on the table in a
// `# gyro_<name>_azimuth_deg: 90` metadata line. Found from the header; each column is read in a second pass
// over the file (t_s and that column only), so a single-axis log costs one header read and its samples
// nothing.
#include "core/recording/gyro_log.h"

#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace northseek::recording {

struct TableGyroColumn {
    std::string name;                                              // "b" for rate_b_dps
    std::string column;                                            // rate_b_dps
    double azimuth_deg = std::numeric_limits<double>::quiet_NaN(); // the metadata's; NaN when it has none
};

// The column of a gyro name: rate_<name>_dps.
std::string tableGyroColumnName(const std::string& name);
// The metadata key of a gyro's azimuth: gyro_<name>_azimuth_deg.
std::string tableGyroAzimuthKey(const std::string& name);

// The table gyro columns of `log`'s header: every rate_<name>_dps other than rate_dps and the three-axis
// IMU's rate_x_dps, rate_y_dps, rate_z_dps, in header order. A log that cannot be looked at twice (stdin, a
// pipe, gzip data: it was read from a spooled copy) has none here; name them with tableGyroRates' column.
std::variant<std::vector<TableGyroColumn>, LogError> tableGyroColumns(const GyroLog& log);

// One table gyro's column read from `source` (the file or session given to readGyroLog), with `options`'
// rate and non-uniformity rules (ratesOnly: 8 bytes a row). `rows` is the first read's row count: a column
// that gives another (a session's damaged rows parse differently) is refused, naming both.
std::variant<std::vector<double>, LogError> tableGyroRates(const std::string& source,
                                                           const std::string& column,
                                                           const ReadOptions& options, std::size_t rows);

} // namespace northseek::recording
