#include "core/experiment/sequencer.h"
#include "core/math/angles.h"

#include <QDateTime>

#include <utility>

#include <cmath>
#include <limits>
#include <numeric>

namespace northseek::experiment {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A phase of length L seconds holds round(L / dt) samples at interval dt, each standing for the dt before the
// next: it is complete with the sample at t once t - t0 + dt reaches L (half a sample of tolerance). dt is
// the last observed interval (drivers may change rate), so the count is exact for a steady stream.
bool phaseOver(double t, double t0, double length, double dt) {
    return t - t0 + dt >= length - 0.5 * dt - 1e-9;
}
} // namespace

Sequencer::Sequencer(const Plan& plan, const Options& options, QObject* parent)
    : QObject(parent), m_plan(plan), m_opt(options), m_steps(planSteps(plan)), m_tableDeg(nan), m_lastT(nan) {
    m_deadline.setSingleShot(true);
    connect(&m_deadline, &QTimer::timeout, this, [this] {
        if (isFinished())
            return;
        if (m_state == State::Moving && m_step >= 0) // name where the table got to, not where it was
            fail(QStringLiteral("turntable did not reach %1 deg within %2 s (at %3 deg)")
                     .arg(m_steps[static_cast<size_t>(m_step)].table_deg, 0, 'f', 3)
                     .arg(m_opt.moveTimeoutS)
                     .arg(m_tableDeg, 0, 'f', 3));
        else
            fail(m_deadlineWhat);
    });
}

Sequencer::Sequencer(const Plan& plan, QObject* parent) : Sequencer(plan, Options{}, parent) {}

QString Sequencer::stateName(State s) {
    switch (s) {
    case State::Idle:
        return QStringLiteral("idle");
    case State::Connecting:
        return QStringLiteral("connecting");
    case State::WarmUp:
        return QStringLiteral("warm-up");
    case State::Moving:
        return QStringLiteral("moving");
    case State::Settling:
        return QStringLiteral("settling");
    case State::Dwelling:
        return QStringLiteral("dwelling");
    case State::Computing:
        return QStringLiteral("computing");
    case State::Done:
        return QStringLiteral("done");
    case State::Paused:
        return QStringLiteral("paused");
    case State::Failed:
        return QStringLiteral("failed");
    case State::Aborted:
        return QStringLiteral("aborted");
    }
    return {};
}

bool Sequencer::isRunning() const {
    return m_state != State::Idle && !isFinished();
}

bool Sequencer::isFinished() const {
    return m_state == State::Done || m_state == State::Failed || m_state == State::Aborted;
}

double Sequencer::elapsedS() const {
    return m_haveFirst ? m_lastT - m_firstT : 0.0;
}

double Sequencer::remainingS() const {
    if (isFinished())
        return 0.0;
    const double perStep =
        m_plan.settle_s + (m_plan.scheme == Scheme::Positions ? m_plan.dwell_s : planDataTimeS(m_plan));
    const int step = std::max(m_step, 0);
    double rest = static_cast<double>(static_cast<int>(m_steps.size()) - step) * perStep;
    if (m_step < 0)
        rest += m_plan.warmup_s;
    if (m_phaseStarted && std::isfinite(m_lastT)) {
        const double inPhase = m_lastT - m_phaseStartT;
        if (m_state == State::Settling)
            rest -= std::min(inPhase, m_plan.settle_s);
        else if (m_state == State::Dwelling)
            rest -= m_plan.settle_s + std::min(inPhase, perStep - m_plan.settle_s);
        else if (m_state == State::WarmUp)
            rest -= std::min(inPhase, m_plan.warmup_s);
    }
    return std::max(rest, 0.0);
}

double Sequencer::timeToTargetS() const {
    if (!(m_plan.target_sigma_deg > 0.0) || !m_estimate.valid || !(m_estimate.total_time_s > 0.0))
        return nan;
    const double ratio = m_estimate.sigma_deg / m_plan.target_sigma_deg;
    return std::max(0.0, m_estimate.total_time_s * (ratio * ratio - 1.0));
}

void Sequencer::setState(State s) {
    if (s == m_state)
        return;
    const State previous = m_state;
    m_state = s;
    raise(QStringLiteral("state"), stateName(s), (m_step >= 0 && !isFinished()) ? m_step : -1);
    emit stateChanged(s, previous);
}

void Sequencer::flushOut() {
    if (m_out.isEmpty())
        return;
    const QVector<Sample> batch = std::exchange(m_out, {});
    emit samplesReady(batch);
}

void Sequencer::raise(const QString& kind, const QString& message, int position) {
    flushOut(); // the stream stays in order: the samples before an event are out before it
    Event e;
    e.t_s = m_lastT;
    e.host_ms = QDateTime::currentMSecsSinceEpoch();
    e.kind = kind;
    e.position = position;
    e.message = message;
    emit eventRaised(e);
}

void Sequencer::start() {
    if (m_state != State::Idle)
        return;
    if (m_steps.empty()) {
        fail(QStringLiteral("the plan has no steps"));
        return;
    }
    raise(QStringLiteral("info"), QStringLiteral("plan \"%1\" (%2): %3 step(s), %4 s of gyro time")
                                      .arg(m_plan.name, schemeName(m_plan.scheme))
                                      .arg(m_steps.size())
                                      .arg(planGyroTimeS(m_plan)));
    setState(State::Connecting);
    m_deadlineWhat = QStringLiteral("devices did not connect within %1 s").arg(m_opt.connectTimeoutS);
    m_deadline.start(static_cast<int>(m_opt.connectTimeoutS * 1000.0));
}

void Sequencer::devicesConnected() {
    if (m_state != State::Connecting)
        return;
    m_deadline.stop();
    if (m_plan.warmup_s > 0.0) {
        m_phaseStarted = false;
        setState(State::WarmUp);
    } else {
        beginStep(0);
    }
}

void Sequencer::beginStep(int step) {
    m_step = step;
    m_phaseStarted = false;
    m_settleRates.clear();
    const PlanStep& s = m_steps[static_cast<size_t>(step)];
    // Static plans without an angle stay where the table is.
    if (m_plan.scheme == Scheme::Static && m_plan.positions_deg.empty()) {
        beginData();
        return;
    }
    setState(State::Moving);
    raise(QStringLiteral("move"), QStringLiteral("move to %1 deg").arg(s.table_deg, 0, 'f', 3), step);
    emit progress(step, static_cast<int>(m_steps.size()), elapsedS(), remainingS());
    m_deadline.start(static_cast<int>(m_opt.moveTimeoutS * 1000.0));
    emit moveRequested(s.table_deg);
}

void Sequencer::moveFinished(double tableDeg) {
    if (std::isfinite(tableDeg))
        m_tableDeg = tableDeg;
    if (m_state == State::Moving) {
        m_deadline.stop();
        m_phaseStarted = false;
        // Continuous plans settle after the spin-up instead (beginData).
        if (m_plan.settle_s > 0.0 && m_plan.scheme != Scheme::Continuous)
            setState(State::Settling);
        else
            beginData();
    }
}

// Data phase of the current step: dwell at a position, the rotation, or the static recording.
void Sequencer::beginData() {
    m_phaseStarted = false;
    if (m_plan.scheme == Scheme::Continuous) {
        m_rotating = true;
        m_rotateStarted = false;
        m_rotateStartDeg = std::isfinite(m_tableDeg) ? m_tableDeg : m_steps.front().table_deg;
        raise(QStringLiteral("move"), QStringLiteral("rotate at %1 deg/s").arg(m_plan.rate_dps), m_step);
        // Spin-up counts as settling; the rotation's phase is counted from the first sample after the
        // command.
        setState(m_plan.settle_s > 0.0 ? State::Settling : State::Dwelling);
        emit rotateRequested(m_plan.rate_dps);
        return;
    }
    setState(State::Dwelling);
}

void Sequencer::moveFailed(const QString& reason) {
    if (isFinished() || m_state == State::Idle)
        return;
    // A lost link is handled as a fault (deviceLost); anything else that stops a move ends the run.
    if (m_state == State::Paused && !m_lost.isEmpty())
        return;
    fail(reason);
}

void Sequencer::tableAngle(double deg) {
    if (std::isfinite(deg) && !m_rotating)
        m_tableDeg = deg;
}

bool Sequencer::settleSteady() const {
    // Two consecutive 1 s windows whose means agree within 2 combined standard errors.
    const size_t n = m_settleRates.size();
    if (n < 20)
        return false;
    const size_t half = n / 2;
    auto stats = [this](size_t a, size_t b, double* mean, double* var) {
        const double m = std::accumulate(m_settleRates.begin() + static_cast<long>(a),
                                         m_settleRates.begin() + static_cast<long>(b), 0.0) /
                         static_cast<double>(b - a);
        double v = 0.0;
        for (size_t i = a; i < b; ++i)
            v += (m_settleRates[i] - m) * (m_settleRates[i] - m);
        *mean = m;
        *var = v / static_cast<double>(b - a - 1) / static_cast<double>(b - a);
    };
    double m1, v1, m2, v2;
    stats(n - 2 * half, n - half, &m1, &v1);
    stats(n - half, n, &m2, &v2);
    return std::fabs(m1 - m2) <= 2.0 * std::sqrt(v1 + v2);
}

void Sequencer::markAndRoute(Sample& s) {
    // A jump of more than 5 intervals (and 50 ms) is a hole in the stream, not a new rate: see
    // repeatAfterGap.
    bool gap = false;
    if (std::isfinite(m_lastT) && s.t_s > m_lastT) {
        const double step = s.t_s - m_lastT;
        gap = m_dt > 0.0 && step > 5.0 * m_dt && step > 0.05;
        if (!gap)
            m_dt = step;
    }
    const double gapFrom = m_lastT;
    const double lastDt = m_dt;
    m_lastT = s.t_s;
    if (gap && (m_state == State::Settling || m_state == State::Dwelling))
        repeatAfterGap(QStringLiteral("gyro data gap of %1 s after t = %2 s")
                           .arg(s.t_s - gapFrom, 0, 'f', 3)
                           .arg(gapFrom, 0, 'f', 3));
    if (!m_haveFirst) {
        m_firstT = s.t_s;
        m_haveFirst = true;
    }
    if (!m_phaseStarted) {
        m_phaseStartT = s.t_s;
        m_phaseStarted = true;
        if (m_rotating && !m_rotateStarted) {
            m_rotateStartT = s.t_s;
            m_rotateStarted = true;
        }
    }
    s.position = -1;
    s.phase = Phase::Unknown;
    s.table_deg = m_tableDeg;
    if (m_rotating)
        s.table_deg = angles::wrap360(m_rotateStartDeg + m_plan.rate_dps * (s.t_s - m_rotateStartT));
    const double inPhase = s.t_s - m_phaseStartT;

    // Mark first, hand the sample to the output, then act on it: a transition's events follow the sample
    // that caused it (raise() flushes the output first).
    switch (m_state) {
    case State::Moving:
        s.phase = Phase::Move;
        s.position = m_step;
        break;
    case State::Settling:
        s.phase = Phase::Settle;
        s.position = m_step;
        break;
    case State::Dwelling:
        s.phase = Phase::Dwell;
        s.position = m_step;
        if (!std::isfinite(s.table_deg) && m_plan.scheme == Scheme::Positions) // a driver that never said
            s.table_deg = m_steps[static_cast<size_t>(m_step)].table_deg;
        m_data.push_back(s);
        break;
    default:
        break;
    }
    m_out.append(s);
    m_stream.push_back(s);

    switch (m_state) {
    case State::WarmUp:
        if (phaseOver(s.t_s, m_phaseStartT, m_plan.warmup_s, lastDt)) {
            raise(QStringLiteral("info"), QStringLiteral("warm-up done"));
            beginStep(0);
        }
        break;
    case State::Settling:
        if (m_plan.settle_detect)
            m_settleRates.push_back(s.rate_dps);
        if (phaseOver(s.t_s, m_phaseStartT, m_plan.settle_s, lastDt) ||
            (m_plan.settle_detect && inPhase >= 1.0 && settleSteady())) {
            m_phaseStarted = false;
            setState(State::Dwelling);
        }
        break;
    case State::Dwelling: {
        const double length = m_plan.scheme == Scheme::Positions ? m_plan.dwell_s : planDataTimeS(m_plan);
        if (m_plan.scheme == Scheme::Continuous &&
            s.t_s - m_lastLiveEstimateT >= std::max(1.0, length / 100.0)) {
            m_lastLiveEstimateT = s.t_s;
            updateEstimate(false);
        }
        if (phaseOver(s.t_s, m_phaseStartT, length, lastDt))
            stepDataDone();
        break;
    }
    default:
        break;
    }
}

void Sequencer::addSamples(const QVector<Sample>& raw) {
    if (m_state == State::Idle || m_state == State::Connecting || isFinished() || raw.isEmpty())
        return;
    m_out.reserve(raw.size());
    for (const Sample& r : raw) {
        if (isFinished())
            break;
        if (std::isfinite(m_lastT) && !(r.t_s > m_lastT))
            continue; // duplicate or out-of-order reading (a reconnect may resend one): keep time monotonic
        Sample s = r;
        markAndRoute(s); // appends s to m_out
    }
    flushOut();
    if (isRunning() && m_lastT - m_lastProgressT >= 1.0) {
        m_lastProgressT = m_lastT;
        emit progress(std::max(m_step, 0), static_cast<int>(m_steps.size()), elapsedS(), remainingS());
    }
}

void Sequencer::stepDataDone() {
    const int step = m_step;
    ++m_positionsDone;
    if (m_plan.scheme == Scheme::Positions) {
        long n = 0;
        double sum = 0.0;
        for (auto it = m_data.rbegin(); it != m_data.rend() && it->position == step; ++it, ++n)
            sum += it->rate_dps;
        raise(QStringLiteral("position"),
              QStringLiteral("position %1/%2 at %3 deg done: %4 samples, mean %5 deg/s")
                  .arg(step + 1)
                  .arg(m_steps.size())
                  .arg(m_steps[static_cast<size_t>(step)].table_deg, 0, 'f', 3)
                  .arg(n)
                  .arg(n > 0 ? sum / static_cast<double>(n) : nan, 0, 'g', 6),
              step);
        updateEstimate(false);
        const bool atTarget = m_plan.target_sigma_deg > 0.0 && m_estimate.valid &&
                              m_estimate.sigma_deg <= m_plan.target_sigma_deg;
        if (atTarget)
            raise(QStringLiteral("info"),
                  QStringLiteral("sigma %1 deg reached the target %2 deg: stopping early")
                      .arg(m_estimate.sigma_deg, 0, 'f', 3)
                      .arg(m_plan.target_sigma_deg));
        if (!atTarget && step + 1 < static_cast<int>(m_steps.size())) {
            beginStep(step + 1);
            return;
        }
    } else if (m_plan.scheme == Scheme::Continuous) {
        m_rotating = false;
        raise(QStringLiteral("move"), QStringLiteral("stop rotation"), step);
        emit stopRequested();
    }
    finishRun();
}

void Sequencer::updateEstimate(bool final) {
    if (!m_opt.estimator || m_plan.scheme == Scheme::Static)
        return;
    if (m_plan.scheme == Scheme::Positions && m_positionsDone < 2 && !final)
        return;
    // The whole recorded stream, not just its dwell samples: the estimator splits it into dwells exactly as
    // `analyze` splits samples.csv (a dwell interrupted by a fault and repeated is two dwells, not one).
    HeadingEstimate e = m_opt.estimator(m_stream, final);
    m_estimate = e;
    if (e.valid)
        raise(QStringLiteral("estimate"),
              QStringLiteral("%1: heading %2 deg, sigma %3 deg")
                  .arg(QString::fromStdString(e.method))
                  .arg(e.heading_deg, 0, 'f', 3)
                  .arg(e.sigma_deg, 0, 'f', 3),
              final ? -1 : m_step);
    emit estimateUpdated(e);
}

void Sequencer::finishRun() {
    setState(State::Computing);
    updateEstimate(true);
    m_finishMessage = m_estimate.valid || m_plan.scheme == Scheme::Static || !m_opt.estimator
                          ? QString()
                          : QString::fromStdString(m_estimate.error);
    emit progress(static_cast<int>(m_steps.size()), static_cast<int>(m_steps.size()), elapsedS(), 0.0);
    setState(State::Done);
    emit finished(State::Done, m_finishMessage);
}

void Sequencer::enterPaused(const QString& why) {
    if (m_state == State::Paused) {
        raise(QStringLiteral("info"), why, m_step);
        return;
    }
    m_pausedFrom = m_state;
    raise(m_lost.isEmpty() ? QStringLiteral("info") : QStringLiteral("fault"), why, m_step);
    if (m_rotating || m_state == State::Moving)
        emit stopRequested();
    setState(State::Paused);
}

void Sequencer::resumeFromPause() {
    m_deadline.stop();
    const State from = m_pausedFrom;
    if (from == State::Connecting) {
        setState(State::Connecting);
        return;
    }
    if (from == State::WarmUp) {
        m_phaseStarted = false;
        setState(State::WarmUp);
        return;
    }
    if (m_step < 0) {
        beginStep(0);
        return;
    }
    // The interrupted position is done again from its move; its data so far stays (it is valid data at the
    // same angle, and it is in samples.csv, so the re-analysis sees it too).
    raise(QStringLiteral("info"),
          QStringLiteral("repeating position %1/%2").arg(m_step + 1).arg(m_steps.size()), m_step);
    m_rotating = false;
    m_rotateStarted = false;
    if (m_plan.scheme == Scheme::Continuous) {
        // A rotation cannot be resumed mid-way with a consistent angle model: start the rotation over.
        m_data.clear();
    }
    beginStep(m_step);
}

void Sequencer::repeatAfterGap(const QString& why) {
    raise(QStringLiteral("fault"), why, m_step);
    raise(QStringLiteral("recovery"),
          QStringLiteral("data flows again: repeating position %1/%2").arg(m_step + 1).arg(m_steps.size()),
          m_step);
    m_rotating = false;
    m_rotateStarted = false;
    if (m_plan.scheme == Scheme::Continuous)
        m_data.clear();
    beginStep(m_step);
}

void Sequencer::dataGap(double t_s, qint64 missedSamples) {
    if (m_state != State::Settling && m_state != State::Dwelling)
        return;
    // The jump check in markAndRoute sees the same hole when the next sample comes; act once.
    if (std::isfinite(m_lastT) && t_s < m_lastT - 1e-9)
        return;
    repeatAfterGap(QStringLiteral("gyro reported %1 missing samples after t = %2 s")
                       .arg(missedSamples)
                       .arg(t_s, 0, 'f', 3));
}

void Sequencer::note(const QString& kind, const QString& message) {
    raise(kind, message, m_step);
}

void Sequencer::pause() {
    if (!isRunning() || m_state == State::Computing)
        return;
    m_userPaused = true;
    enterPaused(QStringLiteral("paused by the operator"));
}

void Sequencer::resume() {
    if (m_state != State::Paused)
        return;
    m_userPaused = false;
    if (!m_lost.isEmpty()) {
        raise(
            QStringLiteral("info"),
            QStringLiteral("cannot resume yet: waiting for %1").arg(QStringList(m_lost.values()).join(", ")));
        return;
    }
    resumeFromPause();
}

void Sequencer::deviceLost(const QString& device, const QString& reason) {
    if (!isRunning() || m_state == State::Computing)
        return;
    if (m_state == State::Connecting) {
        m_lost.insert(device);
        return; // the connect timeout covers it
    }
    m_lost.insert(device);
    enterPaused(QStringLiteral("%1 lost: %2; waiting up to %3 s for it to come back")
                    .arg(device, reason)
                    .arg(m_opt.reconnectTimeoutS));
    m_deadlineWhat = QStringLiteral("%1 did not come back within %2 s (%3)")
                         .arg(device)
                         .arg(m_opt.reconnectTimeoutS)
                         .arg(reason);
    m_deadline.start(static_cast<int>(m_opt.reconnectTimeoutS * 1000.0));
}

void Sequencer::deviceRestored(const QString& device) {
    if (!m_lost.remove(device))
        return;
    raise(QStringLiteral("recovery"), QStringLiteral("%1 reconnected").arg(device), m_step);
    if (m_state == State::Paused && m_lost.isEmpty() && !m_userPaused)
        resumeFromPause();
}

void Sequencer::abort(const QString& reason) {
    if (isFinished())
        return;
    m_deadline.stop();
    if (m_state != State::Idle && m_state != State::Connecting)
        emit stopRequested();
    m_finishMessage = reason.isEmpty() ? QStringLiteral("aborted by the operator") : reason;
    raise(QStringLiteral("info"), m_finishMessage, m_step);
    setState(State::Aborted);
    emit finished(State::Aborted, m_finishMessage);
}

void Sequencer::fail(const QString& reason) {
    if (isFinished())
        return;
    m_deadline.stop();
    if (m_state != State::Idle && m_state != State::Connecting)
        emit stopRequested();
    m_finishMessage = reason;
    raise(QStringLiteral("error"), reason, m_step);
    setState(State::Failed);
    emit finished(State::Failed, reason);
}

} // namespace northseek::experiment
