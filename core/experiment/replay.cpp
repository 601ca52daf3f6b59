#include "core/experiment/replay.h"

#include "core/analysis/recorded_run.h"
#include "core/experiment/plan_analysis.h"
#include "core/math/northfinding/dwell_tracker.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTimer>

#include <cmath>

namespace northseek::experiment {

using stream::Event;
using stream::EventKind;

struct Replay::Impl {
    recording::SampleColumns samples;
    QVector<Event> events;
    Plan plan;
    double latitude = NAN;
    QJsonObject session;
    std::optional<NoiseModel> noise; // the recorded sensor's
    QTimer timer;
    QElapsedTimer clock;
    double speed = 0.0;
    std::size_t next = 0; // next sample to emit
    int nextEvent = 0;    // next event to emit
    northfinding::DwellTracker dwells;
    int positions = 0; // dwells completed
};

namespace {

// A bare CSV's plan: positions when the table moved, else a static recording.
Plan inferredPlan(const QString& path, const recording::SampleColumns& samples) {
    std::vector<double> angles;
    samples.tableColumn().anyRun([&](double a) {
        if (std::isfinite(a) && (angles.empty() || angles.back() != a))
            angles.push_back(a);
        return false;
    });
    Plan p;
    p.name = QFileInfo(path).completeBaseName();
    if (angles.size() >= 2) {
        p.scheme = Scheme::Positions;
        p.positions_deg = angles;
        p.dwell_s = 1.0;
    } else {
        p.scheme = Scheme::Static;
        p.duration_s = samples.empty() ? 0.0 : samples.back().t_s - samples.front().t_s;
    }
    return p;
}

// The dwell rule of the record (northfinding::dwellRuleFor), block by block.
northfinding::DwellRule dwellRuleOf(const recording::SampleColumns& samples) {
    return samples.phaseColumn().anyRun([](Phase p) { return p != Phase::Unknown; })
               ? northfinding::DwellRule::PhaseMarked
               : northfinding::DwellRule::ConstantAngle;
}

// An event is due once the stream has reached its time; one raised before any sample (t_s NaN) first.
bool eventBefore(const Event& e, double t) {
    return !std::isfinite(e.t_s) || e.t_s < t;
}

} // namespace

Replay::Replay(QObject* parent) : StreamSource(parent), d(std::make_unique<Impl>()) {
    connect(&d->timer, &QTimer::timeout, this, &Replay::tick);
}

Replay::~Replay() = default;

const recording::SampleColumns& Replay::samples() const {
    return d->samples;
}
const QVector<Event>& Replay::events() const {
    return d->events;
}
const Plan& Replay::plan() const {
    return d->plan;
}
double Replay::latitudeDeg() const {
    return d->latitude;
}
std::optional<NoiseModel> Replay::sensorNoise() const {
    return d->noise;
}
QJsonObject Replay::sessionJson() const {
    return d->session;
}

bool Replay::open(const QString& path, double latitudeDeg, QString* error,
                  const std::function<void(double)>& progress) {
    auto failWith = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    // Every sample keeps its own t_s: lost lines (gaps) and a rate change are replayed as they were
    // recorded, as `analyze` and the report read them (issue #14: gaps are data).
    recording::ReadOptions ro;
    ro.allowNonUniform = true;
    ro.progress = progress;
    // Straight from the parallel parse into the columns, block by block in file order: the rows are never
    // all held as Sample objects (issue 20). A failed open leaves no record.
    d->samples.clear();
    ro.rowBlocks = [this](std::size_t, const Sample* rows, std::size_t count) {
        d->samples.append(rows, count);
    };
    auto opened = analysis::openRecordedRun(path, ro);
    if (auto* e = std::get_if<recording::LogError>(&opened)) {
        d->samples.clear(); // the rows handed on before the refusal
        return failWith(QString::fromStdString(e->message));
    }
    analysis::RecordedRun& run = std::get<analysis::RecordedRun>(opened);
    d->samples.shrinkToFit();
    d->events.clear();
    d->session = run.session;
    d->noise.reset();
    if (run.sensor)
        d->noise = run.sensor->noise;
    d->latitude = std::isfinite(latitudeDeg) ? latitudeDeg : run.latitude_deg;
    if (run.isSession) {
        QString e;
        QStringList skipped;
        if (!recording::readSessionEvents(path, &d->events, &e, &skipped))
            return failWith(e);
        // Damaged event rows are left out, and said so in the replayed log itself.
        for (const QString& s : skipped) {
            Event note;
            note.kind = EventKind::Error;
            note.message = QStringLiteral("event log row skipped: %1").arg(s);
            d->events.prepend(note);
        }
        // Likewise the damaged sample rows the reader left out (recording::GyroLog::skippedRows).
        for (auto it = run.log.skippedRows.rbegin(); it != run.log.skippedRows.rend(); ++it) {
            Event note;
            note.kind = EventKind::Error;
            note.message = QStringLiteral("sample row skipped: %1").arg(QString::fromStdString(*it));
            d->events.prepend(note);
        }
        PlanResult p = parsePlan(run.session.value(QLatin1String("plan")).toObject());
        if (!p)
            return failWith(QStringLiteral("%1: session.json plan: %2").arg(path, p.error));
        d->plan = *p.plan;
    } else {
        d->plan = inferredPlan(path, d->samples);
    }
    d->dwells = northfinding::DwellTracker(dwellRuleOf(d->samples));
    d->next = 0;
    d->nextEvent = 0;
    d->positions = 0;
    return true;
}

void Replay::play(double speed) {
    d->speed = speed > 0.0 ? speed : 1e30;
    d->clock.start();
    d->timer.start(speed > 0.0 ? 33 : 0);
}

void Replay::stop() {
    d->timer.stop();
}

void Replay::emitUpTo(std::size_t end) {
    const recording::SampleColumns& all = d->samples;
    const double t0 = all.empty() ? 0.0 : all.time(0);
    const double tEnd = all.empty() ? 0.0 : all.time(all.size() - 1);
    const int steps = static_cast<int>(planSteps(d->plan).size());
    while (d->next < end) {
        // The batch runs to the next event's time (or `end`, or kMaxBatch); the event follows the samples
        // before it.
        while (d->nextEvent < d->events.size() && eventBefore(d->events[d->nextEvent], all.time(d->next)))
            emit eventRaised(d->events[d->nextEvent++]);
        // Unpacked first, then cut at the event in the unpacked times (one pass over plain doubles, not a
        // column lookup per sample: a 7-hour session's last event is 25 M samples away). While an event is
        // pending the unpacking goes piece by piece, so an event costs at most one piece beyond it.
        constexpr std::size_t kPiece = 4096;
        const bool eventPending = d->nextEvent < d->events.size();
        const double te = eventPending ? d->events[d->nextEvent].t_s : 0.0;
        std::size_t cut = std::min(end, d->next + kMaxBatch) - d->next;
        QVector<Sample> batch(static_cast<qsizetype>(cut));
        Sample* const unpacked = batch.data();
        for (std::size_t have = 0; have < cut;) {
            const std::size_t n = eventPending ? std::min(kPiece, cut - have) : cut - have;
            all.copyTo(d->next + have, n, unpacked + have);
            if (eventPending)
                for (std::size_t k = have; k < have + n; ++k)
                    if (unpacked[k].t_s > te) {
                        cut = k;
                        break;
                    }
            have += n;
        }
        if (cut == 0) { // the event is due before the next sample
            emit eventRaised(d->events[d->nextEvent++]);
            continue;
        }
        batch.resize(static_cast<qsizetype>(cut));
        const std::size_t stop = d->next + static_cast<std::size_t>(batch.size());
        bool dwellDone = false;
        for (const Sample& s : batch)
            if (d->dwells.push(s)) {
                ++d->positions;
                dwellDone = true;
            }
        emit samplesReady(batch);
        d->next = stop;
        // The estimators take the stream so far as recorded, like analyze: a positions run's (a few dwells
        // at 100 Hz: small) is unpacked for them.
        if (dwellDone && d->positions >= 2 && d->plan.scheme == Scheme::Positions)
            emit estimateUpdated(estimateForPlan(d->plan, all.toVector(0, stop), d->latitude, d->noise));
        const double tLast = batch.back().t_s;
        emit progress(d->positions, steps, tLast - t0, tEnd - tLast);
    }
}

void Replay::tick() {
    // Emit what the recorded clock says is due, so a replay at speed X looks like the live run at accel X.
    // As fast as possible: kSamplesPerTick per tick, so the window draws what came in between ticks.
    const recording::SampleColumns& all = d->samples;
    const double t0 = all.empty() ? 0.0 : all.time(0);
    const double due = t0 + d->speed * static_cast<double>(d->clock.elapsed()) / 1000.0;
    const std::size_t limit = std::min(all.size(), d->next + kSamplesPerTick);
    std::size_t end = d->next;
    if (d->speed >= 1e30) // as fast as possible: everything is due
        end = limit;
    while (end < limit && all.time(end) <= due)
        ++end;
    emitUpTo(end);
    if (d->next < d->samples.size())
        return;
    d->timer.stop();
    if (d->dwells.finish())
        ++d->positions;
    while (d->nextEvent < d->events.size())
        emit eventRaised(d->events[d->nextEvent++]);
    if (d->plan.scheme != Scheme::Static)
        emit estimateUpdated(estimateForPlan(d->plan, all.toVector(), d->latitude, d->noise));
    emit finished(stream::RunState::Done, QString());
}

} // namespace northseek::experiment
