#pragma once
// What session.json holds (docs/FILES.md), built in one place: the manifest a run opens with, the device
// identities as they arrive, and the final state with the results of every method (through core/analysis,
// so session.json says what `analyze SESSION --method all` says).
#include "core/analysis/analysis.h"
#include "core/io/device_state.h"
#include "core/stream/run_state.h"
#include "core/stream/sample.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <utility>
#include <vector>

namespace northseek::experiment {

struct ExperimentConfig;

// The manifest at the start: format, "running", software, start time, latitude, notes, plan, devices and,
// when known, the sensor with its noise model.
QJsonObject initialManifest(const ExperimentConfig& config, const QJsonObject& devices,
                            const QJsonObject& sensor);

// `# key: value` lines at the top of samples.csv: latitude, plan, software, start time.
std::vector<std::pair<QString, QString>> samplesMetadata(const ExperimentConfig& config,
                                                         const QJsonObject& manifest);

// devices.<device>.identity as the driver reported it.
void recordIdentity(QJsonObject* manifest, const QString& device, const io::DeviceIdentity& identity);

// The results of a finished run: every method that applies; the default (first) one always, the others when
// they produced a heading.
QJsonArray resultsPerMethod(const std::vector<Sample>& samples, const analysis::AnalysisOptions& options);

// session.json "gaps": what the holes in the gyro stream cost the run (Sequencer::GapStats).
void recordGaps(QJsonObject* manifest, qint64 gaps, qint64 missedSamples, double missingS, double longestS,
                int repeats, double repeatLostS);

// The end of a run: its state, end time, message (when any) and the number of samples written.
void recordEnd(QJsonObject* manifest, stream::RunState state, const QString& message, qint64 samplesWritten);

} // namespace northseek::experiment
