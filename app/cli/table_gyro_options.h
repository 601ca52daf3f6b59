#pragma once
// `--gyro NAME=AZIMUTH_DEG[,SENSOR]` of analyze and simulate (issue 17: several single-axis gyros on one
// table, FILES.md "Gyro log CSV"): the gyro's column rate_NAME_dps, the azimuth of its sensitive axis on the
// table clockwise from the log's own gyro (body x), and its sensor (a preset or sensor / Allan JSON).
#include "core/analysis/analysis.h"
#include "core/recording/gyro_log.h"

#include <QJsonArray>
#include <QString>
#include <QStringList>

#include <vector>

namespace northseek::cli {

struct GyroSpec {
    QString name;
    double azimuth_deg = 0.0;
    QString sensor; // empty: none given
};

// One `--gyro` value; false with a one-line reason.
bool parseGyroSpec(const QString& text, GyroSpec* out, QString* error);

// analyze: the table gyros of a recording, each read in a second pass over `source`: every rate_NAME_dps
// column of its header at its `# gyro_NAME_azimuth_deg` azimuth, and every `--gyro` (which overrides a
// column's azimuth and gives its noise model; without one a gyro is weighted by its own dwells' scatter).
// `json` gets one object per gyro for analyze --json "gyros". False with a one-line reason (a column
// without an azimuth, a --gyro naming a column the log lacks, an unreadable sensor).
bool loadTableGyros(const QString& source, const recording::GyroLog& log, const recording::ReadOptions& read,
                    const QStringList& specs, std::vector<analysis::TableGyro>* out, QJsonArray* json,
                    QString* error);

} // namespace northseek::cli
