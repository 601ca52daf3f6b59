#include "core/live/live_view.h"

#include "core/analysis/model_residual.h"
#include "core/experiment/experiment.h"
#include "core/experiment/plan_analysis.h"
#include "core/experiment/replay.h"
#include "core/math/allan/streaming.h"
#include "core/math/filter/paper_rate_filter.h"
#include "core/math/northfinding/dwell_tracker.h"
#include "core/stream/stream_source.h"

#include <QDateTime>

#include <algorithm>
#include <cmath>

namespace northseek::live {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

struct LiveView::Filter {
    filter::PaperRateFilter filter;
    filter::PaperRateFilter y, z; // a three-axis IMU's other gyros, restarted with x
    Phase lastPhase = Phase::Unknown;
    int lastPosition = -2; // no sample yet: the first sample always (re)starts the filter
};

// Positions plan: where the dwells end is the one dwell rule (DwellTracker, phase-marked as the sequencer and
// the replay mark them); `rates` collects the open dwell's rates for its Allan curve.
struct LiveView::Dwells {
    northfinding::DwellTracker tracker{northfinding::DwellRule::PhaseMarked};
    std::vector<double> rates;
};

struct LiveView::Streaming {
    allan::StreamingAllan engine;
};

namespace {

// A replayed static run's Allan curve: every sample but a move's, on the grid the streaming engine would
// have used (sized for the planned record), by the batch engine on all cores.
allan::AllanCurve staticReplayAllan(const recording::SampleColumns& all, double tau0, double plannedS) {
    const double expected = std::max(plannedS / tau0, 1000.0);
    const std::vector<long> grid =
        allan::octaveGrid(allan::maxClusterSize(allan::Deviation::OADEV, static_cast<std::size_t>(expected)));
    if (!all.phaseColumn().anyRun([](Phase p) { return p == Phase::Move; }))
        return allan::allanDeviation(all.rates(), tau0, grid); // the rate column itself, no copy
    std::vector<double> rates;
    rates.reserve(all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all.phaseColumn().at(i) != Phase::Move)
            rates.push_back(all.rate(i));
    return allan::allanDeviation(rates, tau0, grid);
}

} // namespace

LiveView::LiveView(QObject* parent)
    : QObject(parent), filter_(std::make_unique<Filter>()), dwells_(std::make_unique<Dwells>()) {
    allanClock_.start();
}

LiveView::~LiveView() = default;

void LiveView::reset(const experiment::Plan& plan, double latitudeDeg, const std::optional<NoiseModel>& noise,
                     bool replay) {
    plan_ = plan;
    latitudeDeg_ = latitudeDeg;
    noise_ = noise;
    replay_ = replay;
    staticPlan_ = plan.scheme == experiment::Scheme::Static;
    plannedDurationS_ = experiment::planDataTimeS(plan);
    filter_ = std::make_unique<Filter>();
    filtered_.clear();
    filteredY_.clear();
    filteredZ_.clear();
    stats_ = StreamStats{};
    lastSeq_ = 0;
    haveSeq_ = false;
    tau0_ = 0.0;
    dwells_ = std::make_unique<Dwells>();
    longestDwell_ = 0;
    residualAllan_ = false;
    streaming_.reset();
    allanClock_.restart();
    curve_ = allan::AllanCurve{};
    fit_ = allan::NoiseFit{};
    convergence_.clear();
    last_ = HeadingEstimate{};
    result_ = HeadingEstimate{};
    events_.clear();
    finished_ = false;
    own_.clear();
    // A replay has no run states of its own: it is "replay" until it ends. A live run keeps its state until
    // the new run reports one.
    if (replay)
        setState(stream::RunState::Idle);
}

void LiveView::attach(stream::StreamSource* source) {
    if (source_)
        source_->disconnect(this);
    source_ = source;
    if (!source)
        return;
    using S = stream::StreamSource;
    connect(source, &S::samplesReady, this, &LiveView::addSamples);
    connect(source, &S::estimateUpdated, this, &LiveView::addEstimate);
    connect(source, &S::eventRaised, this, &LiveView::addEvent);
    connect(source, &S::progress, this, &LiveView::setProgress);
    connect(source, &S::stateChanged, this, &LiveView::onRunState);
    connect(source, &S::finished, this, &LiveView::onSourceFinished);
}

std::vector<Sample> LiveView::recordedSamples() const {
    if (const auto* r = qobject_cast<const experiment::Replay*>(source_.data()))
        return r->samples().toVector();
    if (const auto* x = qobject_cast<const experiment::Experiment*>(source_.data()); x && x->sequencer())
        return x->sequencer()->recordedSamples();
    return own_.toVector();
}

std::size_t LiveView::recordedCount() const {
    if (const auto* r = qobject_cast<const experiment::Replay*>(source_.data()))
        return r->samples().size();
    if (const auto* x = qobject_cast<const experiment::Experiment*>(source_.data()); x && x->sequencer())
        return x->sequencer()->recordedSamples().size();
    return own_.size();
}

void LiveView::addSamples(const QVector<Sample>& batch) {
    if (batch.isEmpty())
        return;
    const bool recordedElsewhere = qobject_cast<const experiment::Replay*>(source_.data()) ||
                                   qobject_cast<const experiment::Experiment*>(source_.data());
    if (!recordedElsewhere)
        own_.append(batch.constData(), static_cast<std::size_t>(batch.size()));
    // tau0: the mean sample interval of the first batch, (t_last - t_first) / (n - 1), counted from the
    // previous batch's last sample when there is one (so batches of one sample give it too).
    if (tau0_ <= 0.0) {
        const bool havePrevious = std::isfinite(stats_.lastT_s);
        const double from = havePrevious ? stats_.lastT_s : batch.front().t_s;
        const qsizetype intervals = havePrevious ? batch.size() : batch.size() - 1;
        const double dt = intervals > 0 ? (batch.back().t_s - from) / static_cast<double>(intervals) : 0.0;
        if (dt > 0.0)
            tau0_ = dt;
    }
    Filter& f = *filter_;
    filtered_.resize(static_cast<std::size_t>(batch.size()));
    // The y and z gyros only when the batch carries them: a single-axis stream costs nothing more.
    const bool hasY =
        std::any_of(batch.begin(), batch.end(), [](const Sample& x) { return std::isfinite(x.rate_y_dps); });
    const bool hasZ =
        std::any_of(batch.begin(), batch.end(), [](const Sample& x) { return std::isfinite(x.rate_z_dps); });
    filteredY_.assign(hasY ? filtered_.size() : 0, kNaN);
    filteredZ_.assign(hasZ ? filtered_.size() : 0, kNaN);
    std::vector<double> fresh; // static plan: this batch's rates for the streaming Allan engine
    // A replay holds the whole record already: its static curve is computed once at the end, on all cores
    // over the record (staticReplayAllan: the batch engine, the numbers the streaming engine would reach),
    // instead of pushing hours of samples through the streaming engine on the GUI thread (issue 20).
    const bool streamAllan = staticPlan_ && !qobject_cast<const experiment::Replay*>(source_.data());
    for (int i = 0; i < batch.size(); ++i) {
        const Sample& x = batch[i];
        // The paper's filter smooths within one position: it restarts when the table arrives at a new one (a
        // new position index, or the first sample after a move), starting from that sample's rate, and shows
        // nothing while the table moves (its lag would smear the step).
        const bool moving = x.phase == Phase::Move;
        if (x.position != f.lastPosition || (f.lastPhase == Phase::Move && !moving)) {
            filter::PaperRateFilter::Options o;
            o.initial_rate_dps = x.rate_dps;
            f.filter = filter::PaperRateFilter(o);
            o.initial_rate_dps = std::isfinite(x.rate_y_dps) ? x.rate_y_dps : 0.0;
            f.y = filter::PaperRateFilter(o);
            o.initial_rate_dps = std::isfinite(x.rate_z_dps) ? x.rate_z_dps : 0.0;
            f.z = filter::PaperRateFilter(o);
        }
        const auto k = static_cast<std::size_t>(i);
        filtered_[k] = moving ? kNaN : f.filter.update(x.rate_dps);
        if (hasY && !moving && std::isfinite(x.rate_y_dps))
            filteredY_[k] = f.y.update(x.rate_y_dps);
        if (hasZ && !moving && std::isfinite(x.rate_z_dps))
            filteredZ_[k] = f.z.update(x.rate_z_dps);
        f.lastPhase = x.phase;
        f.lastPosition = x.position;

        if (staticPlan_) {
            // A static run is one long dwell: every sample but a move's goes into the curve.
            if (!moving && streamAllan)
                fresh.push_back(x.rate_dps);
        } else {
            // The sample that closes a dwell is not part of it; it may open the next one.
            if (dwells_->tracker.push(x))
                closeDwell();
            if (dwells_->tracker.inDwell())
                dwells_->rates.push_back(x.rate_dps);
        }

        // Dropped samples: the stream numbers its samples; a jump of k > 1 lost k - 1 of them (one gap).
        if (haveSeq_ && x.seq > lastSeq_ + 1) {
            stats_.dropped += x.seq - lastSeq_ - 1;
            ++stats_.gaps;
        }
        lastSeq_ = x.seq;
        haveSeq_ = true;
    }
    if (!std::isfinite(stats_.firstT_s))
        stats_.firstT_s = batch.front().t_s;
    stats_.lastT_s = batch.back().t_s;
    stats_.samples += static_cast<quint64>(batch.size());
    // Mean rate over the whole stream: (samples - 1) intervals between the first and the last time.
    const double span = stats_.lastT_s - stats_.firstT_s;
    stats_.hz = span > 0 ? static_cast<double>(stats_.samples - 1) / span : 0.0;

    emit samplesAdded(batch, filtered_);

    if (staticPlan_ && tau0_ > 0.0 && !fresh.empty()) {
        if (!streaming_) {
            // The grid is sized for the planned record (at least 1000 samples), so the curve grows into it.
            const double expected = std::max(plannedDurationS_ / tau0_, 1000.0);
            const long maxM =
                allan::maxClusterSize(allan::Deviation::OADEV, static_cast<std::size_t>(expected));
            streaming_.reset(new Streaming{allan::StreamingAllan(tau0_, allan::octaveGrid(maxM))});
        }
        streaming_->engine.push(fresh.data(), fresh.size());
        // The curve and its fit at 2 Hz: plenty for a curve that changes slowly.
        if (allanClock_.elapsed() > kAllanRefreshMs) {
            allanClock_.restart();
            publishStreamingAllan();
        }
    }
    emit statsChanged(stats_);
}

// A completed dwell: until the stream brings an N-position fit, the longest so far of at least
// kMinAllanDwell samples is the Allan view of a positions run (OADEV on the octave grid, IEEE Std 952 fit).
void LiveView::closeDwell() {
    std::vector<double>& rates = dwells_->rates;
    if (!residualAllan_ && rates.size() > longestDwell_ && tau0_ > 0.0 && rates.size() >= kMinAllanDwell) {
        longestDwell_ = rates.size();
        const long maxM = allan::maxClusterSize(allan::Deviation::OADEV, rates.size());
        publishAllan(allan::oadev(rates, tau0_, allan::octaveGrid(maxM)), true);
    }
    rates.clear();
}

// A positions run's Allan view over the whole run so far: its dwell samples less the fitted model (one dwell
// alone never shows the bias instability: core/analysis/model_residual.h). One curve per fit, i.e. per
// dwell: a batch OADEV of the run so far (a few ms for hours at 100 Hz).
void LiveView::publishResidualAllan(const HeadingEstimate& fit) {
    if (tau0_ <= 0.0)
        return;
    // The samples this view has been fed: a replay holds its whole record from the start.
    const bool replay = qobject_cast<const experiment::Replay*>(source_.data()) != nullptr;
    std::vector<Sample> all;
    if (replay) {
        const recording::SampleColumns& record =
            qobject_cast<const experiment::Replay*>(source_.data())->samples();
        all = record.toVector(0, std::min<std::size_t>(record.size(), stats_.samples));
    } else {
        all = recordedSamples();
    }
    const analysis::ModelResidual r = analysis::modelResidualRates(all.data(), all.size(), fit);
    if (!r.error.empty() || r.rates_dps.size() < kMinAllanDwell)
        return; // keep the view there is (a fit lagging the stream, a fit of too few dwells)
    const long maxM = allan::maxClusterSize(allan::Deviation::OADEV, r.rates_dps.size());
    residualAllan_ = true;
    publishAllan(allan::oadev(r.rates_dps, tau0_, allan::octaveGrid(maxM)), true);
}

void LiveView::publishStreamingAllan() {
    // While it grows, the fit waits for four points (fewer leave the five IEEE-952 terms unconstrained).
    publishAllan(streaming_->engine.curve(), false);
}

void LiveView::publishAllan(allan::AllanCurve curve, bool fitAlways) {
    curve_ = std::move(curve);
    fit_ = fitAlways || curve_.tau.size() >= 4 ? allan::fitNoiseModel(curve_) : allan::NoiseFit{};
    emit allanChanged(curve_, fit_);
}

void LiveView::addEstimate(const HeadingEstimate& e) {
    if (!staticPlan_ && ((e.method == "fit" && !e.positions.empty()) || e.method == "continuous"))
        publishResidualAllan(e);
    if (!staticPlan_)
        result_ = e;
    if (!e.valid)
        return;
    last_ = e;
    // Convergence is plotted against the gyro time since the first sample.
    const double elapsed = std::isfinite(stats_.firstT_s) ? stats_.lastT_s - stats_.firstT_s : 0.0;
    convergence_.push_back({elapsed, e});
    emit estimateChanged(e, elapsed);
}

void LiveView::addEvent(const stream::Event& e) {
    events_.push_back(e);
    emit eventAdded(e);
    if (events_.size() > kMaxEventRows) {
        const int removed = events_.size() - kMaxEventRows;
        events_.remove(0, removed);
        emit eventsTrimmed(removed);
    }
}

void LiveView::addInfo(stream::EventKind kind, const QString& message) {
    stream::Event e;
    e.t_s = std::isfinite(stats_.lastT_s) ? stats_.lastT_s : kNaN;
    e.host_ms = QDateTime::currentMSecsSinceEpoch();
    e.kind = kind;
    e.message = message;
    addEvent(e);
}

void LiveView::setProgress(int position, int count, double elapsedS, double remainingS) {
    emit progressChanged(position, count, elapsedS, remainingS);
}

void LiveView::setState(stream::RunState state) {
    state_ = replay_ ? QStringLiteral("replay") : stream::runStateName(state);
    emit stateChanged(state_);
}

void LiveView::onRunState(stream::RunState state, stream::RunState) {
    setState(state);
}

void LiveView::onSourceFinished(stream::RunState state, const QString& message) {
    finish(state, message);
}

void LiveView::finish(stream::RunState state, const QString& message) {
    // The final result: a live run's is the experiment's (the analysis of the whole session, as session.json
    // records it); a replay (or a directly fed stream) that brought no estimate gets its plan's default
    // estimate over every sample, through the one analysis path.
    if (const auto* x = qobject_cast<const experiment::Experiment*>(source_.data())) {
        addEstimate(x->result());
    } else if (!staticPlan_ && !last_.valid && recordedCount() > 0) {
        addEstimate(experiment::estimateForPlan(plan_, recordedSamples(), latitudeDeg_, noise_));
    }
    // A dwell still open at the end was completed by the run's end.
    if (!staticPlan_ && dwells_->tracker.finish())
        closeDwell();
    // A static run's final curve over every sample (the streaming engine gives the batch numbers, so this
    // only makes sure the last samples are drawn), fitted whatever its length.
    if (streaming_)
        publishAllan(streaming_->engine.curve(), true);
    else if (const auto* r = qobject_cast<const experiment::Replay*>(source_.data());
             r && staticPlan_ && tau0_ > 0.0)
        publishAllan(staticReplayAllan(r->samples(), tau0_, plannedDurationS_), true);
    finished_ = true;
    const QString name = stream::runStateName(state);
    state_ = state == stream::RunState::Done && replay_ ? QStringLiteral("done (replay)") : name;
    emit stateChanged(state_);
    emit finished(name, message);
}

} // namespace northseek::live
