#include "core/experiment/sequencer.h"
#include "core/experiment/sequencer_timing.h"
#include "core/math/angles.h"

#include <QDateTime>

#include <utility>

#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace northseek::experiment {

using stream::Event;
using stream::EventKind;

using detail::nan;
using detail::phaseOver;
using detail::timerMs;

Sequencer::Sequencer(const Plan& plan, const Options& options, QObject* parent)
    : StreamSource(parent), plan_(plan), opt_(options), steps_(planSteps(plan)), tableDeg_(nan), lastT_(nan),
      track_(options.angleMaxGapS) {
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
        rotateRateDps_ = plan_.rate_dps;
        nextReverseT_ = nan;
        raise(EventKind::Move, QStringLiteral("rotate at %1 deg/s").arg(plan_.rate_dps), step_);
        // Spin-up counts as settling; the rotation's phase is counted from the first sample after the
        // command.
        setState(plan_.settle_s > 0.0 ? State::Settling : State::Dwelling);
        emit rotateRequested(plan_.rate_dps);
        return;
    }
    setState(State::Dwelling);
}

// Alternating direction: every reverse_every_revolutions x 360 / |rate| s of gyro time from the start of the
// rotation's data (after the spin-up's settling), the opposite rate is commanded at once (no stop: the table
// ramps through zero at its acceleration limit, which the continuous estimator reads off the angles and
// leaves out); none in the last half period, which would only add a ramp. Counted in gyro time, not in
// angle, so a reading late or missing never delays a reversal.
void Sequencer::reverseWhenDue(double t) {
    const double period = plan_.reverse_every_revolutions * 360.0 / std::fabs(plan_.rate_dps);
    if (!std::isfinite(nextReverseT_))
        nextReverseT_ = phaseStartT_ + period;
    if (t < nextReverseT_ || t + 0.5 * period > phaseStartT_ + planDataTimeS(plan_))
        return;
    nextReverseT_ += period;
    // The modelled angle (the fallback without readings) goes on from where the table is now.
    rotateStartDeg_ += rotateRateDps_ * (t - rotateStartT_);
    rotateStartT_ = t;
    rotateRateDps_ = -rotateRateDps_;
    raise(EventKind::Move, QStringLiteral("reverse: rotate at %1 deg/s").arg(rotateRateDps_), step_);
    emit rotateRequested(rotateRateDps_);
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

void Sequencer::tablePosition(double t_s, double deg, double timeUncS) {
    if (!std::isfinite(t_s) || !std::isfinite(deg))
        return;
    expectReadings_ = true;
    if (track_.add(t_s, deg, timeUncS))
        ++angleStats_.readings;
    if (!held_.empty() && isRunning()) {
        releaseHeld();
        flushOut();
    }
}

QString Sequencer::tableAngleSource() const {
    const AngleStats& a = angleStats_;
    return a.measured + a.extrapolated > a.commanded ? QStringLiteral("measured")
                                                     : QStringLiteral("commanded");
}

// A held sample goes on once a reading at or after it has arrived (its angle interpolated), or once later
// samples are angleHoldS ahead of it with none (extrapolated from the last readings, else modelled); when the
// rotation has ended meanwhile, everything held goes on.
void Sequencer::releaseHeld() {
    const double fitW = opt_.angleFitHalfWindowS;
    while (!held_.empty() && !isFinished()) {
        Sample s = held_.front();
        const bool waited = held_.back().t_s - s.t_s > opt_.angleHoldS;
        std::optional<double> at;
        if (rotating_ && fitW > 0.0) {
            if (const std::optional<clock::LocalAngleFit> f =
                    track_.fittedAt(s.t_s, fitW, opt_.angleFitMaxHalfWindowS, opt_.angleFitMinEachSide)) {
                at = f->deg;
                ++angleStats_.fitted;
                angleStats_.fitScaleSumDeg += f->scaleDeg;
                angleStats_.fitRejectedSum += static_cast<double>(f->rejected);
                angleStats_.fitUsedSum += static_cast<double>(f->used);
            } else if (!waited &&
                       !(track_.lastTimeS() >= s.t_s + std::max(fitW, opt_.angleFitMaxHalfWindowS))) {
                break; // the readings of the fit's window after it are still to come
            }
        }
        if (!at)
            at = track_.angleAt(s.t_s);
        std::optional<double> deg = at;
        if (!deg) {
            if (rotating_ && !waited && !(track_.lastTimeS() >= s.t_s))
                break;
            deg = track_.extrapolate(s.t_s, opt_.angleExtrapolateS); // past the last reading, or in a hole
        }
        held_.pop_front();
        if (deg && rotating_)
            ++(at ? angleStats_.measured : angleStats_.extrapolated);
        markAndRoute(s, deg && rotating_ ? *deg : nan);
        track_.dropBefore(
            s.t_s -
            std::max(5.0,
                     2.0 * opt_.angleFitMaxHalfWindowS)); // the rate's baseline and the fit's window stay
    }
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

void Sequencer::markAndRoute(Sample& s, double measuredDeg) {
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
    if (std::isfinite(measuredDeg)) {
        s.table_deg = angles::wrap360(measuredDeg);
    } else if (rotating_) {
        s.table_deg = angles::wrap360(rotateStartDeg_ + rotateRateDps_ * (s.t_s - rotateStartT_));
        ++angleStats_.commanded;
    }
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
    if (opt_.keepStream || plan_.scheme != Scheme::Static)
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
        if (plan_.scheme == Scheme::Continuous && plan_.reverse_every_revolutions > 0.0)
            reverseWhenDue(s.t_s);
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
        const double lastIn = held_.empty() ? lastT_ : held_.back().t_s;
        if (std::isfinite(lastIn) && !(r.t_s > lastIn))
            continue; // duplicate or out-of-order reading (a reconnect may resend one): keep time monotonic
        if ((rotating_ && expectReadings_) || !held_.empty()) {
            held_.push_back(r); // its angle is measured once a table reading after it has arrived
            releaseHeld();
            continue;
        }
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
        flushShortGaps(); // this position's short gaps are said before it is done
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
    flushShortGaps();
    setState(State::Computing);
    updateEstimate(true);
    finishMessage_ = estimate_.valid || plan_.scheme == Scheme::Static || !opt_.estimator
                         ? QString()
                         : QString::fromStdString(estimate_.error);
    emit progress(static_cast<int>(steps_.size()), static_cast<int>(steps_.size()), elapsedS(), 0.0);
    setState(State::Done);
    emit finished(State::Done, finishMessage_);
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
    flushShortGaps();
    raise(EventKind::Error, reason, step_);
    setState(State::Failed);
    emit finished(State::Failed, reason);
}

} // namespace northseek::experiment
