// How the drivers and the sequencer meet (Experiment::wireBench): commands one way, samples, positions,
// device states and identities the other. The way to the first move is explicit (BenchPhase): both devices
// connect (bounded by the connect timeout), then a turntable without a reference is homed (the sequencer's
// Homing state, bounded by the move timeout), then the sequencer owns the run.
#include "core/experiment/experiment.h"
#include "core/experiment/experiment_impl.h"
#include "core/experiment/session_manifest.h"
#include "core/math/clock/angle_track.h"

#include <algorithm>
#include <cmath>

namespace northseek::experiment {

using stream::EventKind;

void Experiment::wireBench() {
    Sequencer* seq = seq_.get();
    io::Turntable* table = d->table.get();
    io::GyroSource* gyro = d->gyro.get();

    // Sequencer -> bench.
    connect(seq, &Sequencer::moveRequested, table, [table](double deg) { table->moveAbsolute(deg); });
    connect(seq, &Sequencer::rotateRequested, table, [table](double dps) { table->rotateAt(dps); });
    connect(seq, &Sequencer::stopRequested, table, [table] { table->stop(); });

    // Bench -> sequencer.
    // A position reply's reading is placed on the gyro clock once the gyro arrivals of the clock model's
    // localS after it are in (ClockModel::gyroTimeAt), then recorded in positions.csv and given to the
    // sequencer, which gives the rotating samples their measured angles. Replies wait in d->replies.
    auto placeReplies = [this, seq](bool all) {
        const double newest = d->clockModel.newestArrivalHostS();
        while (!d->replies.empty()) {
            const Impl::Reply r = d->replies.front();
            if (!all && std::isfinite(r.host) &&
                (!d->clockModel.ready() || !(newest >= r.host + d->clockModel.localS())))
                break;
            // Off the queue first: the sequencer may finish the run on this reading, and the finish places
            // the rest (re-entering here).
            d->replies.pop_front();
            const double gyroT = d->clockModel.gyroTimeAt(r.host);
            d->positions.append(r.host, gyroT, r.deg, r.sent, r.received);
            // The reading was taken between the query and the reply: half the round trip either side of
            // its placement, in gyro seconds (the clock model's rate: the speed-up of a simulated bench).
            const double rate = d->clockModel.rate();
            const double unc = 0.5 * (r.received - r.sent) * (std::isfinite(rate) ? rate : 1.0);
            // A reading cannot have been taken after the gyro samples that arrived after it: one placed
            // later than the newest sample in is the clock model's error (a host stall), and a reading that
            // far ahead would let the sequencer give every sample before it an extrapolated angle.
            if (std::isfinite(gyroT) && gyroT <= d->newestGyroT)
                seq->tablePosition(gyroT, r.deg, unc);
        }
    };
    connect(gyro, &io::GyroSource::readingsReady, seq,
            [this, seq, placeReplies](const QVector<io::GyroReading>& r) {
                QVector<Sample> s;
                s.reserve(r.size());
                for (const io::GyroReading& x : r) {
                    d->clockModel.addArrival(x.host_t_s, x.t_s);
                    if (std::isfinite(x.t_s))
                        d->newestGyroT = std::max(d->newestGyroT, x.t_s);
                    s.append(x.toSample());
                }
                placeReplies(false);
                seq->addSamples(s);
            });
    // Every position reply: its reading's host time (ReplyTimer: half the smallest round trip after its
    // query).
    connect(table, &io::Turntable::positionMeasured, seq,
            [this, placeReplies](double sent, double received, double deg) {
                d->replies.push_back({d->replyTimer.readingHostS(sent, received), deg, sent, received});
                if (d->replies.size() > 100000) // the gyro stopped: place them on what the model knows
                    placeReplies(true);
            });
    d->placeReplies = placeReplies; // the rest at the end of the run (Experiment::finish)
    seq->expectTableReadings();     // every turntable driver answers position polls while rotating

    // Both devices up: home the table when it has no reference (the heading is relative to the table's zero,
    // so that zero must be the device's reference mark), else start.
    auto advance = [this, seq] {
        if (d->phase != BenchPhase::Connecting || !d->tableUp || !d->gyroUp)
            return;
        if (config_.homeFirst && !d->homed && !d->table->status().homed) {
            d->phase = BenchPhase::Homing;
            seq->homingStarted();
            seq->note(EventKind::Move, QStringLiteral("homing the turntable"));
            d->table->home();
            return;
        }
        d->phase = BenchPhase::Ready;
        seq->devicesConnected();
    };
    connect(table, &io::Turntable::moveFinished, seq, [this, seq](double deg) {
        if (d->phase == BenchPhase::Homing) {
            d->homed = true;
            d->phase = BenchPhase::Ready;
            seq->note(EventKind::Move, QStringLiteral("turntable homed (at %1 deg)").arg(deg, 0, 'f', 3));
            seq->devicesConnected();
            return;
        }
        seq->moveFinished(deg);
    });
    connect(table, &io::Turntable::positionChanged, seq, &Sequencer::tableAngle);
    connect(table, &io::Turntable::error, seq, [seq, table](const QString& m) {
        // A lost link is a fault (stateChanged Reconnecting); any other error during a move, the homing or a
        // rotation ends the run (a refused rotation left the table still while the run modelled it turning).
        const bool moving = seq->state() == Sequencer::State::Moving ||
                            seq->state() == Sequencer::State::Homing || seq->isRotating();
        if (table->state() == io::DeviceState::Connected && moving)
            seq->moveFailed(m);
        else
            seq->note(EventKind::Fault, QStringLiteral("turntable: %1").arg(m));
    });
    auto onDevice = [this, seq, advance](const QString& name, io::DeviceState st, const QString& detail) {
        emit deviceStateChanged(name, st, detail);
        const QString port = d->session.value(QStringLiteral("devices"))
                                 .toObject()
                                 .value(name)
                                 .toObject()
                                 .value(QStringLiteral("port"))
                                 .toString();
        seq->connectStatus(name, port, st == io::DeviceState::Connected, detail);
        bool& up = name == QLatin1String("turntable") ? d->tableUp : d->gyroUp;
        switch (st) {
        case io::DeviceState::Connected:
            up = true;
            if (d->lost.remove(name) && d->phase == BenchPhase::Ready)
                seq->deviceRestored(name);
            advance();
            break;
        case io::DeviceState::Reconnecting:
            up = false;
            if (d->phase ==
                BenchPhase::Homing) { // back to connecting (the sequencer too); home once both are up
                d->phase = BenchPhase::Connecting;
                seq->deviceLost(name, detail.isEmpty() ? QStringLiteral("link lost") : detail);
            } else if (d->phase == BenchPhase::Ready && !d->lost.contains(name)) {
                d->lost.insert(name);
                seq->deviceLost(name, detail.isEmpty() ? QStringLiteral("link lost") : detail);
            }
            break;
        case io::DeviceState::Failed:
            up = false;
            seq->fail(
                QStringLiteral("%1: %2").arg(name, detail.isEmpty() ? QStringLiteral("failed") : detail));
            break;
        default:
            break;
        }
    };
    connect(table, &io::Turntable::stateChanged, this, [onDevice](io::DeviceState st, const QString& detail) {
        onDevice(QStringLiteral("turntable"), st, detail);
    });
    connect(gyro, &io::GyroSource::stateChanged, this, [onDevice](io::DeviceState st, const QString& detail) {
        onDevice(QStringLiteral("gyro"), st, detail);
    });
    auto onIdentity = [this](const QString& name, const io::DeviceIdentity& id) {
        recordIdentity(&d->session, name, id);
        d->writer.updateSession(d->session);
    };
    connect(table, &io::Turntable::identified, this,
            [onIdentity](const io::DeviceIdentity& id) { onIdentity(QStringLiteral("turntable"), id); });
    connect(gyro, &io::GyroSource::identified, this,
            [onIdentity](const io::DeviceIdentity& id) { onIdentity(QStringLiteral("gyro"), id); });
    auto logFrom = [seq](const QString& device, EventKind kind) {
        return [seq, device, kind](const QString& m) {
            seq->note(kind,
                      m.startsWith(device + QLatin1Char(':')) ? m : QStringLiteral("%1: %2").arg(device, m));
        };
    };
    connect(gyro, &io::GyroSource::warning, seq, logFrom(QStringLiteral("gyro"), EventKind::Info));
    connect(gyro, &io::GyroSource::error, seq, logFrom(QStringLiteral("gyro"), EventKind::Fault));
    connect(table, &io::Turntable::warning, seq, logFrom(QStringLiteral("turntable"), EventKind::Info));
    connect(gyro, &io::GyroSource::gapDetected, seq,
            [seq](double t, quint64 missed) { seq->dataGap(t, static_cast<qint64>(missed)); });
}

} // namespace northseek::experiment
