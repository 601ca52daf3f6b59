#include "core/experiment/sequencer.h"
#include "core/math/angles.h"

#include <QDateTime>

#include <utility>

#include <cmath>
#include <limits>
#include <numeric>

namespace northseek::experiment {

using stream::Event;
using stream::EventKind;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A phase of length L seconds holds round(L / dt) samples at interval dt, each standing for the dt before the
// next: it is complete with the sample at t once t - t0 + dt reaches L (half a sample of tolerance). dt is
// the last observed interval (drivers may change rate), so the count is exact for a steady stream.
bool phaseOver(double t, double t0, double length, double dt) {
    return t - t0 + dt >= length - 0.5 * dt - 1e-9;
}

// Host seconds as a QTimer interval: clamped to [0, INT_MAX] ms (about 24.8 days), so a huge timeout never
// overflows into a negative interval (which would never fire).
int timerMs(double seconds) {
    const double ms = seconds * 1000.0;
    if (!(ms > 0.0))
        return 0;
    return ms >= static_cast<double>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                      : static_cast<int>(ms);
}
} // namespace

Sequencer::Sequencer(const Plan& plan, const Options& options, QObject* parent)
    : StreamSource(parent), plan_(plan), opt_(options), steps_(planSteps(plan)), tableDeg_(nan), lastT_(nan) {
    deadline_.setSingleShot(true);
    connect(&deadline_, &QTimer::timeout, this, [this] {
        if (isFinished())
            return;
        if (state_ == State::Connecting) {
            fail(connectTimeoutMessage());
            return;
        }
        if (state_ == State::Moving && step_ >= 0) // name where the table got to, not where it was
            fail(QStringLiteral("turntable did not reach %1 deg within %2 s (at %3 deg)")
                     .arg(steps_[static_cast<size_t>(step_)].table_deg, 0, 'f', 3)
                     .arg(opt_.moveTimeoutS)
                     .arg(tableDeg_, 0, 'f', 3));
        else
            fail(deadlineWhat_);
    });
}

Sequencer::Sequencer(const Plan& plan, QObject* parent) : Sequencer(plan, Options{}, parent) {}

bool Sequencer::isRunning() const {
    return state_ != State::Idle && !isFinished();
}

bool Sequencer::isFinished() const {
    return state_ == State::Done || state_ == State::Failed || state_ == State::Aborted;
}

double Sequencer::elapsedS() const {
    return haveFirst_ ? lastT_ - firstT_ : 0.0;
}

double Sequencer::remainingS() const {
    if (isFinished())
        return 0.0;
    const double perStep =
        plan_.settle_s + (plan_.scheme == Scheme::Positions ? plan_.dwell_s : planDataTimeS(plan_));
    const int step = std::max(step_, 0);
    double rest = static_cast<double>(static_cast<int>(steps_.size()) - step) * perStep;
    if (step_ < 0)
        rest += plan_.warmup_s;
    if (phaseStarted_ && std::isfinite(lastT_)) {
        const double inPhase = lastT_ - phaseStartT_;
        if (state_ == State::Settling)
            rest -= std::min(inPhase, plan_.settle_s);
        else if (state_ == State::Dwelling)
            rest -= plan_.settle_s + std::min(inPhase, perStep - plan_.settle_s);
        else if (state_ == State::WarmUp)
            rest -= std::min(inPhase, plan_.warmup_s);
    }
    return std::max(rest, 0.0);
}

std::vector<Sample> Sequencer::dataSamples() const {
    std::vector<Sample> out;
    for (const Sample& s : stream_)
        if (s.phase == Phase::Dwell)
            out.push_back(s);
    return out;
}

double Sequencer::timeToTargetS() const {
    if (!(plan_.target_sigma_deg > 0.0) || !estimate_.valid || !(estimate_.total_time_s > 0.0))
        return nan;
    const double ratio = estimate_.sigma_deg / plan_.target_sigma_deg;
    return std::max(0.0, estimate_.total_time_s * (ratio * ratio - 1.0));
}

void Sequencer::setState(State s) {
    if (s == state_)
        return;
    const State previous = state_;
    state_ = s;
    raise(EventKind::State, stateName(s), (step_ >= 0 && !isFinished()) ? step_ : -1);
    emit stateChanged(s, previous);
}

void Sequencer::flushOut() {
    if (out_.isEmpty())
        return;
    const QVector<Sample> batch = std::exchange(out_, {});
    emit samplesReady(batch);
}

void Sequencer::raise(EventKind kind, const QString& message, int position) {
    flushOut(); // the stream stays in order: the samples before an event are out before it
    Event e;
    e.t_s = lastT_;
    e.host_ms = QDateTime::currentMSecsSinceEpoch();
    e.kind = kind;
    e.position = position;
    e.message = message;
    emit eventRaised(e);
}

void Sequencer::start() {
    if (state_ != State::Idle)
        return;
    if (steps_.empty()) {
        fail(QStringLiteral("the plan has no steps"));
        return;
    }
    raise(EventKind::Info, QStringLiteral("plan \"%1\" (%2): %3 step(s), %4 s of gyro time")
                               .arg(plan_.name, schemeName(plan_.scheme))
                               .arg(steps_.size())
                               .arg(planGyroTimeS(plan_)));
    setState(State::Connecting);
    deadlineWhat_ = QStringLiteral("devices did not connect within %1 s").arg(opt_.connectTimeoutS);
    deadline_.start(timerMs(opt_.connectTimeoutS));
}

void Sequencer::homingStarted() {
    if (state_ != State::Connecting)
        return;
    setState(State::Homing);
    deadlineWhat_ = QStringLiteral("turntable did not finish homing within %1 s").arg(opt_.moveTimeoutS);
    deadline_.start(timerMs(opt_.moveTimeoutS));
}

void Sequencer::devicesConnected() {
    if (state_ != State::Connecting && state_ != State::Homing)
        return;
    deadline_.stop();
    if (plan_.warmup_s > 0.0) {
        phaseStarted_ = false;
        setState(State::WarmUp);
    } else {
        beginStep(0);
    }
}

void Sequencer::beginStep(int step) {
    step_ = step;
    phaseStarted_ = false;
    attemptGapS_ = 0.0;
    attemptStartT_ = std::isfinite(lastT_) ? lastT_ : 0.0;
    settleRates_.clear();
    const PlanStep& s = steps_[static_cast<size_t>(step)];
    // Static plans without an angle stay where the table is.
    if (plan_.scheme == Scheme::Static && plan_.positions_deg.empty()) {
        beginData();
        return;
    }
    setState(State::Moving);
    raise(EventKind::Move, QStringLiteral("move to %1 deg").arg(s.table_deg, 0, 'f', 3), step);
    emit progress(step, static_cast<int>(steps_.size()), elapsedS(), remainingS());
    deadline_.start(timerMs(opt_.moveTimeoutS));
    emit moveRequested(s.table_deg);
}

void Sequencer::moveFinished(double tableDeg) {
    if (std::isfinite(tableDeg))
        tableDeg_ = tableDeg;
    if (state_ == State::Moving) {
        deadline_.stop();
        phaseStarted_ = false;
        attemptStartT_ = std::isfinite(lastT_) ? lastT_ : 0.0; // a repeat throws away settle and dwell
        // Continuous plans settle after the spin-up instead (beginData).
        if (plan_.settle_s > 0.0 && plan_.scheme != Scheme::Continuous)
            setState(State::Settling);
        else
            beginData();
    }
}

// Data phase of the current step: dwell at a position, the rotation, or the static recording.
void Sequencer::beginData() {
    phaseStarted_ = false;
    if (plan_.scheme == Scheme::Continuous) {
        rotating_ = true;
        rotateStarted_ = false;
        rotateStartDeg_ = std::isfinite(tableDeg_) ? tableDeg_ : steps_.front().table_deg;
        raise(EventKind::Move, QStringLiteral("rotate at %1 deg/s").arg(plan_.rate_dps), step_);
        // Spin-up counts as settling; the rotation's phase is counted from the first sample after the
        // command.
        setState(plan_.settle_s > 0.0 ? State::Settling : State::Dwelling);
        emit rotateRequested(plan_.rate_dps);
        return;
    }
    setState(State::Dwelling);
}

void Sequencer::moveFailed(const QString& reason) {
    if (isFinished() || state_ == State::Idle)
        return;
    // A lost link is handled as a fault (deviceLost); anything else that stops a move ends the run.
    if (state_ == State::Paused && !lost_.isEmpty())
        return;
    fail(reason);
}

void Sequencer::tableAngle(double deg) {
    if (std::isfinite(deg) && !rotating_)
        tableDeg_ = deg;
}

bool Sequencer::settleSteady() const {
    // The two halves of the settle so far (each at least 10 samples) have means that agree within 2 combined
    // standard errors.
    const size_t n = settleRates_.size();
    if (n < 20)
        return false;
    const size_t half = n / 2;
    auto stats = [this](size_t a, size_t b, double* mean, double* var) {
        const double m = std::accumulate(settleRates_.begin() + static_cast<long>(a),
                                         settleRates_.begin() + static_cast<long>(b), 0.0) /
                         static_cast<double>(b - a);
        double v = 0.0;
        for (size_t i = a; i < b; ++i)
            v += (settleRates_[i] - m) * (settleRates_[i] - m);
        *mean = m;
        *var = v / static_cast<double>(b - a - 1) / static_cast<double>(b - a);
    };
    double m1, v1, m2, v2;
    stats(n - 2 * half, n - half, &m1, &v1);
    stats(n - half, n, &m2, &v2);
    return std::fabs(m1 - m2) <= 2.0 * std::sqrt(v1 + v2);
}

// An interval over 1.5 times the last normal one is a hole in the stream (lost, corrupt or late lines) --
// unless the next interval is as long: then the gyro's rate changed and nothing was lost. So a long interval
// is decided one sample later; the hole's event follows the sample after it (the order contract holds).
void Sequencer::checkInterval(double t) {
    if (!std::isfinite(lastT_) || !(t > lastT_))
        return;
    const double step = t - lastT_;
    if (havePendingHole_) {
        havePendingHole_ = false;
        const double held = pendingHole_.to - pendingHole_.from;
        if (step > 1.5 * pendingHole_.dt && std::fabs(step - held) <= 0.2 * held) {
            raise(EventKind::Info,
                  QStringLiteral("gyro sample interval now %1 s (was %2 s): the output rate changed, no data "
                                 "lost")
                      .arg(step, 0, 'g', 6)
                      .arg(pendingHole_.dt, 0, 'g', 6),
                  step_);
            dt_ = step;
            return;
        }
        recordHole(pendingHole_, true);
        if (isFinished())
            return;
    }
    if (dt_ > 0.0 && step > 1.5 * dt_) {
        pendingHole_ = Hole{lastT_, t, dt_};
        havePendingHole_ = true;
    } else {
        dt_ = step;
    }
}

void Sequencer::recordHole(const Hole& h, bool applyPolicy) {
    const double interval = h.to - h.from;
    const double missing = std::max(0.0, interval - h.dt);
    const qint64 missed = std::max<qint64>(1, std::llround(interval / h.dt) - 1);
    ++gaps_.gaps;
    gaps_.missedSamples += missed;
    gaps_.missingS += missing;
    gaps_.longestS = std::max(gaps_.longestS, missing);
    const bool inData = state_ == State::Dwelling && step_ >= 0;
    if (inData)
        attemptGapS_ += missing;
    const double length = plan_.scheme == Scheme::Positions ? plan_.dwell_s : planDataTimeS(plan_);
    const double limit = std::min(opt_.gapRepeatFraction * length, opt_.gapRepeatS);
    QString what = QStringLiteral("gyro data gap of %1 s after t = %2 s (%3 sample(s) missing)")
                       .arg(interval, 0, 'f', 3)
                       .arg(h.from, 0, 'f', 3)
                       .arg(missed);
    if (inData)
        what += QStringLiteral("; this dwell has lost %1 s of %2 s (repeated past %3 s)")
                    .arg(attemptGapS_, 0, 'f', 3)
                    .arg(length, 0, 'g', 6)
                    .arg(limit, 0, 'g', 4);
    raise(EventKind::Fault, what, step_ >= 0 ? step_ : -1);
    if (!applyPolicy || !inData || !(attemptGapS_ > limit))
        return;
    const double lost = lastT_ - attemptStartT_;
    const double cap = opt_.maxGapRepeatTimeS > 0.0 ? opt_.maxGapRepeatTimeS : planGyroTimeS(plan_);
    if (gaps_.repeats >= opt_.maxGapRepeats || gaps_.repeatLostS + lost > cap) {
        fail(
            QStringLiteral("gyro data gaps: position %1/%2 lost %3 s of its %4 s dwell (limit %5 s) after %6 "
                           "repeat(s) (at most %7, throwing away at most %8 s of gyro time); check the gyro "
                           "link")
                .arg(step_ + 1)
                .arg(steps_.size())
                .arg(attemptGapS_, 0, 'f', 3)
                .arg(length, 0, 'g', 6)
                .arg(limit, 0, 'g', 4)
                .arg(gaps_.repeats)
                .arg(opt_.maxGapRepeats)
                .arg(cap, 0, 'g', 6));
        return;
    }
    ++gaps_.repeats;
    gaps_.repeatLostS += lost;
    repeatAfterGap(QStringLiteral("dwell lost %1 s to gaps (limit %2 s): repeating position %3/%4 (repeat "
                                  "%5 of at most %6)")
                       .arg(attemptGapS_, 0, 'f', 3)
                       .arg(limit, 0, 'g', 4)
                       .arg(step_ + 1)
                       .arg(steps_.size())
                       .arg(gaps_.repeats)
                       .arg(opt_.maxGapRepeats));
}

void Sequencer::markAndRoute(Sample& s) {
    checkInterval(s.t_s);
    if (isFinished())
        return;
    const double lastDt = dt_;
    lastT_ = s.t_s;
    if (!haveFirst_) {
        firstT_ = s.t_s;
        haveFirst_ = true;
    }
    if (!phaseStarted_) {
        phaseStartT_ = s.t_s;
        phaseStarted_ = true;
        if (rotating_ && !rotateStarted_) {
            rotateStartT_ = s.t_s;
            rotateStarted_ = true;
        }
    }
    s.position = -1;
    s.phase = Phase::Unknown;
    s.table_deg = tableDeg_;
    if (rotating_)
        s.table_deg = angles::wrap360(rotateStartDeg_ + plan_.rate_dps * (s.t_s - rotateStartT_));
    const double inPhase = s.t_s - phaseStartT_;

    // Mark first, hand the sample to the output, then act on it: a transition's events follow the sample
    // that caused it (raise() flushes the output first).
    switch (state_) {
    case State::Moving:
        s.phase = Phase::Move;
        s.position = step_;
        break;
    case State::Settling:
        s.phase = Phase::Settle;
        s.position = step_;
        break;
    case State::Dwelling:
        s.phase = Phase::Dwell;
        s.position = step_;
        if (!std::isfinite(s.table_deg) && plan_.scheme == Scheme::Positions) // a driver that never said
            s.table_deg = steps_[static_cast<size_t>(step_)].table_deg;
        break;
    default:
        break;
    }
    out_.append(s);
    stream_.push_back(s);

    switch (state_) {
    case State::WarmUp:
        if (phaseOver(s.t_s, phaseStartT_, plan_.warmup_s, lastDt)) {
            raise(EventKind::Info, QStringLiteral("warm-up done"));
            beginStep(0);
        }
        break;
    case State::Settling:
        if (plan_.settle_detect)
            settleRates_.push_back(s.rate_dps);
        if (phaseOver(s.t_s, phaseStartT_, plan_.settle_s, lastDt) ||
            (plan_.settle_detect && inPhase >= 1.0 && settleSteady())) {
            phaseStarted_ = false;
            setState(State::Dwelling);
        }
        break;
    case State::Dwelling: {
        const double length = plan_.scheme == Scheme::Positions ? plan_.dwell_s : planDataTimeS(plan_);
        if (plan_.scheme == Scheme::Continuous &&
            s.t_s - lastLiveEstimateT_ >= std::max(1.0, length / 100.0)) {
            lastLiveEstimateT_ = s.t_s;
            updateEstimate(false);
        }
        // A long interval still undecided (hole or new rate) is judged on the next sample first: a hole
        // that ate the end of the dwell must still be able to repeat it.
        if (phaseOver(s.t_s, phaseStartT_, length, lastDt) && !havePendingHole_)
            stepDataDone();
        break;
    }
    default:
        break;
    }
}

void Sequencer::addSamples(const QVector<Sample>& raw) {
    // Nothing is recorded before the table is ready: the first samples are those of the warm-up or first
    // move.
    if (state_ == State::Idle || state_ == State::Connecting || state_ == State::Homing || isFinished() ||
        raw.isEmpty())
        return;
    out_.reserve(raw.size());
    for (const Sample& r : raw) {
        if (isFinished())
            break;
        if (std::isfinite(lastT_) && !(r.t_s > lastT_))
            continue; // duplicate or out-of-order reading (a reconnect may resend one): keep time monotonic
        Sample s = r;
        markAndRoute(s); // appends s to out_
    }
    flushOut();
    if (isRunning() && lastT_ - lastProgressT_ >= 1.0) {
        lastProgressT_ = lastT_;
        emit progress(std::max(step_, 0), static_cast<int>(steps_.size()), elapsedS(), remainingS());
    }
}

void Sequencer::stepDataDone() {
    const int step = step_;
    ++positionsDone_;
    if (plan_.scheme == Scheme::Positions) {
        long n = 0;
        double sum = 0.0;
        // This step's dwell samples, every attempt (a repeated position's samples are contiguous).
        for (auto it = stream_.rbegin(); it != stream_.rend() && it->position == step; ++it)
            if (it->phase == Phase::Dwell) {
                sum += it->rate_dps;
                ++n;
            }
        raise(EventKind::Position,
              QStringLiteral("position %1/%2 at %3 deg done: %4 samples, mean %5 deg/s")
                  .arg(step + 1)
                  .arg(steps_.size())
                  .arg(steps_[static_cast<size_t>(step)].table_deg, 0, 'f', 3)
                  .arg(n)
                  .arg(n > 0 ? sum / static_cast<double>(n) : nan, 0, 'g', 6),
              step);
        updateEstimate(false);
        const bool atTarget =
            plan_.target_sigma_deg > 0.0 && estimate_.valid && estimate_.sigma_deg <= plan_.target_sigma_deg;
        if (atTarget)
            raise(EventKind::Info, QStringLiteral("sigma %1 deg reached the target %2 deg: stopping early")
                                       .arg(estimate_.sigma_deg, 0, 'f', 3)
                                       .arg(plan_.target_sigma_deg));
        if (!atTarget && step + 1 < static_cast<int>(steps_.size())) {
            beginStep(step + 1);
            return;
        }
    } else if (plan_.scheme == Scheme::Continuous) {
        rotating_ = false;
        raise(EventKind::Move, QStringLiteral("stop rotation"), step);
        emit stopRequested();
    }
    finishRun();
}

void Sequencer::updateEstimate(bool final) {
    if (!opt_.estimator || plan_.scheme == Scheme::Static)
        return;
    if (plan_.scheme == Scheme::Positions && positionsDone_ < 2 && !final)
        return;
    // The whole recorded stream, not just its dwell samples: the estimator splits it into dwells exactly as
    // `analyze` splits samples.csv (a dwell interrupted by a fault and repeated is two dwells, not one).
    HeadingEstimate e = opt_.estimator(stream_, final);
    estimate_ = e;
    if (e.valid)
        raise(EventKind::Estimate,
              QStringLiteral("%1: heading %2 deg, sigma %3 deg")
                  .arg(QString::fromStdString(e.method))
                  .arg(e.heading_deg, 0, 'f', 3)
                  .arg(e.sigma_deg, 0, 'f', 3),
              final ? -1 : step_);
    emit estimateUpdated(e);
}

void Sequencer::finishRun() {
    if (havePendingHole_) { // the last interval of the run was long: count it, nothing is left to repeat
        havePendingHole_ = false;
        recordHole(pendingHole_, false);
    }
    setState(State::Computing);
    updateEstimate(true);
    finishMessage_ = estimate_.valid || plan_.scheme == Scheme::Static || !opt_.estimator
                         ? QString()
                         : QString::fromStdString(estimate_.error);
    emit progress(static_cast<int>(steps_.size()), static_cast<int>(steps_.size()), elapsedS(), 0.0);
    setState(State::Done);
    emit finished(State::Done, finishMessage_);
}

void Sequencer::enterPaused(const QString& why) {
    if (state_ == State::Paused) {
        raise(EventKind::Info, why, step_);
        return;
    }
    pausedFrom_ = state_;
    raise(lost_.isEmpty() ? EventKind::Info : EventKind::Fault, why, step_);
    if (rotating_ || state_ == State::Moving)
        emit stopRequested();
    setState(State::Paused);
}

void Sequencer::resumeFromPause() {
    deadline_.stop();
    const State from = pausedFrom_;
    if (from == State::Connecting) {
        setState(State::Connecting);
        return;
    }
    if (from == State::WarmUp) {
        phaseStarted_ = false;
        setState(State::WarmUp);
        return;
    }
    if (step_ < 0) {
        beginStep(0);
        return;
    }
    // The interrupted position is done again from its move; its data so far stays (it is valid data at the
    // same angle, and it is in samples.csv, so the re-analysis sees it too).
    raise(EventKind::Info, QStringLiteral("repeating position %1/%2").arg(step_ + 1).arg(steps_.size()),
          step_);
    rotating_ = false;
    rotateStarted_ = false;
    // A rotation cannot be resumed mid-way with a consistent angle model: it starts over from its move.
    beginStep(step_);
}

void Sequencer::repeatAfterGap(const QString& why) {
    raise(EventKind::Recovery, why, step_);
    rotating_ = false;
    rotateStarted_ = false;
    beginStep(step_);
}

void Sequencer::dataGap(double, qint64 missedSamples) {
    if (missedSamples > 0)
        driverMissed_ += missedSamples;
}

void Sequencer::connectStatus(const QString& device, const QString& port, bool up, const QString& detail) {
    for (auto& [name, st] : connectStatus_)
        if (name == device) {
            st.port = port;
            st.up = up;
            if (!detail.isEmpty() || up)
                st.detail = detail;
            return;
        }
    connectStatus_.push_back({device, ConnectStatus{port, detail, up}});
}

QString Sequencer::connectTimeoutMessage() const {
    QStringList down;
    for (const auto& [name, st] : connectStatus_) {
        if (st.up)
            continue;
        // "opening PORT" is what the link says before the first attempt; still saying it means the port
        // opened and the driver never identified the device.
        const bool silent = st.detail.isEmpty() || st.detail.startsWith(QLatin1String("opening "));
        down << QStringLiteral("%1 on %2: %3")
                    .arg(name, st.port,
                         silent ? QStringLiteral(
                                      "the port opened, but nothing that arrived identified the device "
                                      "(wrong device, protocol or baud rate, or no device powered?)")
                                : st.detail);
    }
    QString m = QStringLiteral("devices did not connect within %1 s").arg(opt_.connectTimeoutS);
    if (!down.isEmpty())
        m += QStringLiteral(": ") + down.join(QStringLiteral("; "));
    return m;
}

void Sequencer::note(EventKind kind, const QString& message) {
    raise(kind, message, step_);
}

void Sequencer::pause() {
    if (!isRunning() || state_ == State::Computing)
        return;
    userPaused_ = true;
    enterPaused(QStringLiteral("paused by the operator"));
}

void Sequencer::resume() {
    if (state_ != State::Paused)
        return;
    userPaused_ = false;
    if (!lost_.isEmpty()) {
        raise(
            EventKind::Info,
            QStringLiteral("cannot resume yet: waiting for %1").arg(QStringList(lost_.values()).join(", ")));
        return;
    }
    resumeFromPause();
}

void Sequencer::deviceLost(const QString& device, const QString& reason) {
    if (!isRunning() || state_ == State::Computing)
        return;
    if (state_ == State::Connecting) {
        lost_.insert(device);
        return; // the connect timeout covers it
    }
    if (state_ == State::Homing) { // connect again (the bench homes again once both devices are up)
        raise(EventKind::Fault, QStringLiteral("%1 lost while homing: %2").arg(device, reason));
        setState(State::Connecting);
        deadlineWhat_ = QStringLiteral("devices did not connect within %1 s").arg(opt_.connectTimeoutS);
        deadline_.start(timerMs(opt_.connectTimeoutS));
        return;
    }
    lost_.insert(device);
    enterPaused(QStringLiteral("%1 lost: %2; waiting up to %3 s for it to come back")
                    .arg(device, reason)
                    .arg(opt_.reconnectTimeoutS));
    deadlineWhat_ = QStringLiteral("%1 did not come back within %2 s (%3)")
                        .arg(device)
                        .arg(opt_.reconnectTimeoutS)
                        .arg(reason);
    deadline_.start(timerMs(opt_.reconnectTimeoutS));
}

void Sequencer::deviceRestored(const QString& device) {
    if (!lost_.remove(device))
        return;
    raise(EventKind::Recovery, QStringLiteral("%1 reconnected").arg(device), step_);
    if (state_ == State::Paused && lost_.isEmpty() && !userPaused_)
        resumeFromPause();
}

void Sequencer::abort(const QString& reason) {
    if (isFinished())
        return;
    deadline_.stop();
    if (state_ != State::Idle && state_ != State::Connecting)
        emit stopRequested();
    finishMessage_ = reason.isEmpty() ? QStringLiteral("aborted by the operator") : reason;
    raise(EventKind::Info, finishMessage_, step_);
    setState(State::Aborted);
    emit finished(State::Aborted, finishMessage_);
}

void Sequencer::fail(const QString& reason) {
    if (isFinished())
        return;
    deadline_.stop();
    if (state_ != State::Idle && state_ != State::Connecting)
        emit stopRequested();
    finishMessage_ = reason;
    raise(EventKind::Error, reason, step_);
    setState(State::Failed);
    emit finished(State::Failed, reason);
}

} // namespace northseek::experiment
