#pragma once
// The headless live-view model (docs/ARCHITECTURE.md "core/live"): everything the main window shows that is
// derived from the stream — the filtered rate, the stream statistics, the Allan curve and its noise fit, the
// convergence points, the last estimate, the event rows, the state and the progress — computed here, from any
// StreamSource (a live Experiment or a Replay), so the window only draws and the rules can be tested
// offscreen without widgets. QtCore only.
#include "core/experiment/plan.h"
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/noise_model.h"
#include "core/recording/sample_columns.h"
#include "core/stream/event.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/run_state.h"
#include "core/stream/sample.h"
#include "core/stream/stream_source.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QVector>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace northseek::live {

// What the status bar and the device panel show about the stream itself.
struct StreamStats {
    quint64 samples = 0;
    quint64 dropped = 0; // samples missing by seq (sum of every jump's size - 1)
    quint64 gaps = 0;    // seq jumps (each jump counts once, however many samples it lost)
    double hz = 0.0;     // (samples - 1) / (last t - first t); 0 until two distinct times
    double firstT_s = std::numeric_limits<double>::quiet_NaN();
    double lastT_s = std::numeric_limits<double>::quiet_NaN();
};

// One point of the heading-convergence plot: the estimate and the gyro time since the first sample.
struct ConvergencePoint {
    double elapsed_s = 0.0;
    HeadingEstimate estimate;
};

class LiveView : public QObject {
    Q_OBJECT
public:
    // The log keeps the newest rows only: a long run with a flapping link must not grow the window unbounded.
    static constexpr int kMaxEventRows = 5000;
    // A dwell shorter than this gives too few clusters for a useful Allan curve (octave grid with >= 10
    // clusters per point: maxClusterSize); shorter dwells are left out of the positions-plan Allan view.
    static constexpr std::size_t kMinAllanDwell = 200;
    // The streaming Allan curve and its fit are redrawn at most this often (ms of wall clock): the curve
    // changes slowly and the fit costs more than a batch.
    static constexpr qint64 kAllanRefreshMs = 500;

    explicit LiveView(QObject* parent = nullptr);
    ~LiveView() override;

    // Starts a new run (clears everything). The plan decides the Allan view (static: streaming over every
    // non-move sample; else, once the stream brings an N-position fit, the residual of every dwell so far
    // about its model (analysis::modelResidualRates), and the longest completed dwell before that) and,
    // with the latitude and noise model, the final estimate of a replay that carried none. `replay`: the
    // state is shown as "replay" / "done (replay)".
    void reset(const experiment::Plan& plan, double latitudeDeg,
               const std::optional<NoiseModel>& noise = std::nullopt, bool replay = false);
    // Connects the source's signals to the slots below (once; a previous source is detached). Null: detach.
    void attach(stream::StreamSource* source);
    stream::StreamSource* source() const { return source_; }

    // The stream, fed by attach() or directly.
    void addSamples(const QVector<Sample>& batch);
    // Invalid estimates are not drawn (as the window did), but the last one is the result so far
    // (finalResult()); an N-position fit, valid or not, redraws a positions run's Allan curve.
    void addEstimate(const HeadingEstimate& e);
    void addEvent(const stream::Event& e);
    void setProgress(int position, int count, double elapsedS, double remainingS);
    void setState(stream::RunState state);
    // The run is over: decides the final result (finalResult()), closes the open dwell, draws the last
    // static Allan curve, then emits finished().
    void finish(stream::RunState state, const QString& message);

    // Where the window's own messages go (so they share the log's cap and its time column).
    void addInfo(stream::EventKind kind, const QString& message);

    const experiment::Plan& plan() const { return plan_; }
    bool isStaticPlan() const { return staticPlan_; }
    const StreamStats& stats() const { return stats_; }
    double tau0() const { return tau0_; }
    const std::vector<double>& lastFiltered() const { return filtered_; } // of the last batch
    // A three-axis IMU's y and z gyros through the same filter (issue 17): one entry per sample of the last
    // batch (NaN where the sample has no such axis or the table moves); empty when the batch has none.
    const std::vector<double>& lastFilteredY() const { return filteredY_; }
    const std::vector<double>& lastFilteredZ() const { return filteredZ_; }
    const allan::AllanCurve& allanCurve() const { return curve_; }
    const allan::NoiseFit& allanFit() const { return fit_; }
    std::size_t allanDwellSamples() const { return longestDwell_; } // positions plan: dwell behind the curve
    const std::vector<ConvergencePoint>& convergence() const { return convergence_; }
    const HeadingEstimate& lastEstimate() const { return last_; } // the last valid one
    // The run's result: the last estimate the stream brought, valid or not (after finish(): the final one,
    // whose `error` says why there is no heading). Empty (method "") for a static run or before any.
    const HeadingEstimate& finalResult() const { return result_; }
    // Positions plan: true once the Allan curve is that of the model residual over the run, not one dwell.
    bool allanIsModelResidual() const { return residualAllan_; }
    const QVector<stream::Event>& events() const { return events_; }
    QString stateName() const { return state_; }
    bool isFinished() const { return finished_; }
    // Every sample of the run: the replay's or the experiment's record, or (fed directly) this model's own,
    // unpacked into Sample objects for the analysis (a copy: 72 bytes a sample; the record itself is kept as
    // columns where this model holds it). recordedCount() is their number without the copy.
    std::vector<Sample> recordedSamples() const;
    std::size_t recordedCount() const;

signals:
    // Per batch: `filtered` has one entry per sample (NaN while the table moves); the y and z gyros'
    // filtered rates are lastFilteredY() / lastFilteredZ() while the signal is delivered.
    void samplesAdded(const QVector<northseek::Sample>& batch, const std::vector<double>& filtered);
    void statsChanged(const northseek::live::StreamStats& stats);
    void allanChanged(const northseek::allan::AllanCurve& curve, const northseek::allan::NoiseFit& fit);
    void estimateChanged(const northseek::HeadingEstimate& e, double elapsedS);
    void eventAdded(const northseek::stream::Event& e);
    void eventsTrimmed(int removed); // the oldest rows fell out of the cap
    void stateChanged(const QString& state);
    void progressChanged(int position, int count, double elapsedS, double remainingS);
    void finished(const QString& state, const QString& message);

private:
    void onRunState(stream::RunState state, stream::RunState previous);
    void onSourceFinished(stream::RunState state, const QString& message);
    void closeDwell();
    void publishStreamingAllan();
    void publishAllan(allan::AllanCurve curve, bool fitAlways);
    void publishResidualAllan(const HeadingEstimate& fit);

    struct Dwells; // the dwell tracker and the current dwell's rates (positions plan)

    QPointer<stream::StreamSource> source_;
    experiment::Plan plan_;
    double latitudeDeg_ = 0.0;
    std::optional<NoiseModel> noise_;
    bool replay_ = false;
    bool staticPlan_ = false;
    double plannedDurationS_ = 0.0;

    // Filtered rate: the paper's filter state and the last sample's phase / position (restart rule).
    struct Filter;
    std::unique_ptr<Filter> filter_;
    std::vector<double> filtered_, filteredY_, filteredZ_;

    StreamStats stats_;
    std::uint64_t lastSeq_ = 0;
    bool haveSeq_ = false;
    double tau0_ = 0.0;

    std::unique_ptr<Dwells> dwells_;
    std::size_t longestDwell_ = 0;
    bool residualAllan_ = false;
    struct Streaming;
    std::unique_ptr<Streaming> streaming_;
    QElapsedTimer allanClock_;
    allan::AllanCurve curve_;
    allan::NoiseFit fit_;

    std::vector<ConvergencePoint> convergence_;
    HeadingEstimate last_;
    HeadingEstimate result_;
    QVector<stream::Event> events_;
    QString state_ = QStringLiteral("idle");
    bool finished_ = false;
    recording::SampleColumns own_; // the record when fed directly (a source that records is asked instead)
};

} // namespace northseek::live
