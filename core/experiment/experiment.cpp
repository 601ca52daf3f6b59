#include "core/experiment/experiment.h"

#include "core/io/devices.h"
#include "core/io/emulators/simulated_bench.h"
#include "core/math/northfinding/estimators.h"
#include "core/recording/estimate_json.h"
#include "core/recording/gyro_log.h"
#include "core/recording/session_reader.h"
#include "core/recording/session_writer.h"
#include "core/version.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTimer>

#include <cmath>

namespace northseek::experiment {

HeadingEstimate estimateForPlan(const Plan& plan, const std::vector<Sample>& samples, double latitudeDeg,
                                const std::optional<NoiseModel>& noise) {
    if (plan.scheme == Scheme::Continuous) {
        northfinding::ContinuousOptions o;
        o.latitude_deg = latitudeDeg;
        return northfinding::estimateContinuous(samples, o);
    }
    northfinding::FitOptions o;
    o.latitude_deg = latitudeDeg;
    o.noise = noise;
    return northfinding::estimateFit(samples, o);
}

namespace {

QString isoNow() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

QJsonObject identityJson(const io::DeviceIdentity& id) {
    return QJsonObject{{"protocol", id.protocol}, {"model", id.model}, {"serial", id.serial},
                       {"firmware", id.firmware}, {"port", id.port},   {"text", id.text()}};
}

// Results of every method that applies to the recorded dwell data, for session.json.
QJsonArray resultsPerMethod(const Plan& plan, const std::vector<Sample>& data, double latitudeDeg,
                            const std::optional<NoiseModel>& noise) {
    QJsonArray out;
    out.append(recording::headingEstimateToJson(estimateForPlan(plan, data, latitudeDeg, noise)));
    if (plan.scheme != Scheme::Positions)
        return out;
    const std::vector<PositionMean> means = northfinding::positionMeans(data);
    const HeadingEstimate four = northfinding::estimateFourPosition(means, latitudeDeg);
    if (four.valid)
        out.append(recording::headingEstimateToJson(four));
    const HeadingEstimate two = northfinding::estimateTwoPosition(means, latitudeDeg);
    if (two.valid)
        out.append(recording::headingEstimateToJson(two));
    return out;
}

} // namespace

struct Experiment::Impl {
    recording::SessionWriter writer;
    QJsonObject session;
    std::unique_ptr<QTemporaryDir> linkDir;
    std::unique_ptr<emulators::SimulatedBench> bench;
    std::unique_ptr<io::Turntable> table;
    std::unique_ptr<io::GyroSource> gyro;
    bool tableUp = false, gyroUp = false, connectedOnce = false;
    bool homing = false, homed = false;
    QSet<QString> lost;
    HeadingEstimate result;
    bool finished = false;
    std::optional<NoiseModel> sensorNoise; // the recorded sensor's
};

Experiment::Experiment(const ExperimentConfig& config, QObject* parent)
    : QObject(parent), m_config(config), d(std::make_unique<Impl>()) {}

Experiment::~Experiment() {
    if (m_seq && m_seq->isRunning())
        m_seq->abort(QStringLiteral("the experiment was closed"));
    if (d->gyro)
        d->gyro->close();
    if (d->table)
        d->table->close();
    if (d->bench)
        d->bench->stop();
    d->writer.close();
}

QString Experiment::sessionDir() const {
    return d->writer.dir();
}
Sequencer::State Experiment::state() const {
    return m_seq ? m_seq->state() : Sequencer::State::Idle;
}
HeadingEstimate Experiment::result() const {
    return d->result;
}
QJsonObject Experiment::sessionJson() const {
    return d->session;
}
bool Experiment::isFinished() const {
    return d->finished;
}

QJsonObject Experiment::resultJson() const {
    QJsonObject o = recording::headingEstimateToJson(d->result);
    o.insert(QStringLiteral("session_dir"), sessionDir());
    o.insert(QStringLiteral("state"), Sequencer::stateName(state()));
    if (m_seq && !m_seq->finishMessage().isEmpty())
        o.insert(QStringLiteral("message"), m_seq->finishMessage());
    return o;
}

void Experiment::pause() {
    if (m_seq)
        m_seq->pause();
}
void Experiment::resume() {
    if (m_seq)
        m_seq->resume();
}
void Experiment::abort(const QString& reason) {
    if (m_seq)
        m_seq->abort(reason);
}

bool Experiment::start(QString* error) {
    auto failWith = [this, error](const QString& m) {
        if (error)
            *error = m;
        if (d->bench)
            d->bench->stop();
        d->writer.close();
        return false;
    };
    if (m_seq)
        return failWith(QStringLiteral("this experiment was already started"));
    const ExperimentConfig& c = m_config;
    if (const std::string bad = northfinding::validateLatitude(c.latitude_deg); !bad.empty())
        return failWith(QString::fromStdString(bad));

    // Devices: the simulated bench on ptys (followed through stable links, which survive a hang-up), or
    // ports.
    DeviceSettings dev = c.devices;
    QJsonObject devicesJson;
    if (c.simulated) {
        QString e;
        const std::optional<SensorSpec> sensor = emulators::resolveSensor(c.sim.sensor, &e);
        if (!sensor)
            return failWith(e);
        d->linkDir = std::make_unique<QTemporaryDir>();
        if (!d->linkDir->isValid())
            return failWith(QStringLiteral("cannot create a folder for the simulated bench's port links"));
        emulators::SimulatedBench::Options o;
        o.turntableProtocol = c.sim.turntableProtocol;
        o.gyroProtocol = c.sim.gyroProtocol;
        o.heading_deg = c.sim.heading_deg;
        o.latitude_deg = c.latitude_deg;
        o.sensor = *sensor;
        o.seed = c.sim.seed;
        o.accel = c.sim.accel;
        o.rateHz = c.sim.rateHz;
        o.faults = c.sim.faults;
        o.linkDir = d->linkDir->path();
        d->bench = std::make_unique<emulators::SimulatedBench>(o);
        if (!d->bench->start(&e))
            return failWith(QStringLiteral("simulated bench: %1").arg(e));
        dev.turntableProtocol = c.sim.turntableProtocol;
        dev.gyroProtocol = c.sim.gyroProtocol;
        dev.turntablePort = QDir(d->linkDir->path()).filePath(QStringLiteral("turntable"));
        dev.gyroPort = QDir(d->linkDir->path()).filePath(QStringLiteral("gyro"));
        QJsonArray faults;
        for (const QString& f : c.sim.faults)
            faults.append(f);
        devicesJson.insert(QStringLiteral("simulated_bench"),
                           QJsonObject{{"heading_deg", c.sim.heading_deg},
                                       {"sensor", QString::fromStdString(sensor->name)},
                                       {"seed", QString::number(c.sim.seed)},
                                       {"accel", c.sim.accel},
                                       {"rate_hz", c.sim.rateHz > 0 ? c.sim.rateHz : sensor->rate_hz},
                                       {"faults", faults}});
    }
    // The sensor, before anything moves: a wrong name stops here, not after an hour of dwells.
    QJsonObject sensorJson;
    if (const QString spec = !c.sensor.isEmpty() ? c.sensor
                             : c.simulated       ? c.sim.sensor
                                                 : QString();
        !spec.isEmpty()) {
        QString e;
        const std::optional<SensorSpec> sensor = emulators::resolveSensor(spec, &e);
        if (!sensor)
            return failWith(QStringLiteral("sensor: %1").arg(e));
        sensorJson = recording::sensorJson(QString::fromStdString(sensor->name), spec, sensor->noise);
    }
    QString e;
    d->table = io::makeTurntable(dev.turntableProtocol, dev.turntablePort, dev.turntable, &e);
    if (!d->table)
        return failWith(QStringLiteral("turntable: %1").arg(e));
    d->gyro = io::makeGyroSource(dev.gyroProtocol, dev.gyroPort, dev.gyro, &e);
    if (!d->gyro)
        return failWith(QStringLiteral("gyro: %1").arg(e));
    devicesJson.insert(QStringLiteral("turntable"),
                       QJsonObject{{"protocol", dev.turntableProtocol}, {"port", dev.turntablePort}});
    devicesJson.insert(QStringLiteral("gyro"),
                       QJsonObject{{"protocol", dev.gyroProtocol}, {"port", dev.gyroPort}});

    // The session folder, before any device moves, so nothing that happens is unrecorded.
    d->session = QJsonObject{{"format", "northseek-session-1"},
                             {"state", "running"},
                             {"software", QString::fromStdString(versionLine("northseek"))},
                             {"software_version", QString::fromLatin1(versionString())},
                             {"git_revision", QString::fromLatin1(gitRevision())},
                             {"start_time", isoNow()},
                             {"latitude_deg", c.latitude_deg},
                             {"notes", c.notes},
                             {"plan", planToJson(c.plan)},
                             {"devices", devicesJson}};
    if (!sensorJson.isEmpty()) {
        d->session.insert(QStringLiteral("sensor"), sensorJson);
        if (const auto recorded = recording::recordedSensor(d->session)) // the model as analyze will read it
            d->sensorNoise = recorded->noise;
    }
    const QString dir =
        !c.sessionDir.isEmpty()
            ? c.sessionDir
            : recording::newSessionDirName(c.outDir.isEmpty() ? QStringLiteral(".") : c.outDir);
    const std::vector<std::pair<QString, QString>> meta{
        {QStringLiteral("latitude_deg"),
         QString::number(c.latitude_deg, 'g', QLocale::FloatingPointShortest)},
        {QStringLiteral("plan"), c.plan.name},
        {QStringLiteral("software"), QString::fromStdString(versionLine("northseek"))},
        {QStringLiteral("start_time"), d->session.value(QLatin1String("start_time")).toString()}};
    if (!d->writer.open(dir, d->session, meta, &e))
        return failWith(e);

    Sequencer::Options so;
    so.reconnectTimeoutS = c.reconnectTimeoutS;
    so.connectTimeoutS = c.connectTimeoutS;
    const Plan plan = c.plan;
    const double lat = c.latitude_deg;
    so.estimator = [plan, lat, noise = d->sensorNoise](const std::vector<Sample>& data, bool) {
        return estimateForPlan(plan, data, lat, noise);
    };
    m_seq = std::make_unique<Sequencer>(c.plan, so);
    Sequencer* seq = m_seq.get();
    io::Turntable* table = d->table.get();
    io::GyroSource* gyro = d->gyro.get();

    // Sequencer -> recorder and out.
    connect(seq, &Sequencer::samplesReady, this, [this](const QVector<Sample>& s) {
        d->writer.append(s);
        emit samplesReady(s);
    });
    connect(seq, &Sequencer::eventRaised, this, [this](const Event& ev) {
        d->writer.append(ev);
        emit eventRaised(ev);
    });
    connect(seq, &Sequencer::stateChanged, this, &Experiment::stateChanged);
    connect(seq, &Sequencer::progress, this, &Experiment::progress);
    connect(seq, &Sequencer::estimateUpdated, this, &Experiment::estimateUpdated);

    // Sequencer -> bench.
    connect(seq, &Sequencer::moveRequested, table, [table](double deg) { table->moveAbsolute(deg); });
    connect(seq, &Sequencer::rotateRequested, table, [table](double dps) { table->rotateAt(dps); });
    connect(seq, &Sequencer::stopRequested, table, [table] { table->stop(); });

    // Bench -> sequencer.
    connect(gyro, &io::GyroSource::readingsReady, seq, [seq](const QVector<io::GyroReading>& r) {
        QVector<Sample> s;
        s.reserve(r.size());
        for (const io::GyroReading& x : r)
            s.append(x.toSample());
        seq->addSamples(s);
    });
    connect(table, &io::Turntable::moveFinished, seq, [this, seq, onDeviceRef = &d->tableUp](double deg) {
        if (d->homing) {
            d->homing = false;
            d->homed = true;
            seq->note(QStringLiteral("move"),
                      QStringLiteral("turntable homed (at %1 deg)").arg(deg, 0, 'f', 3));
            *onDeviceRef = true;
            if (!d->connectedOnce && d->gyroUp) {
                d->connectedOnce = true;
                seq->devicesConnected();
            }
            return;
        }
        seq->moveFinished(deg);
    });
    connect(table, &io::Turntable::positionChanged, seq, &Sequencer::tableAngle);
    connect(table, &io::Turntable::error, seq, [seq, table](const QString& m) {
        // A lost link is a fault (stateChanged Reconnecting); any other error during a move ends the run.
        if (table->state() == io::DeviceState::Connected && seq->state() == Sequencer::State::Moving)
            seq->moveFailed(m);
        else
            seq->note(QStringLiteral("fault"), QStringLiteral("turntable: %1").arg(m));
    });
    auto onDevice = [this, seq](const QString& name, io::DeviceState st, const QString& detail) {
        emit deviceStateChanged(name, st, detail);
        bool& up = name == QLatin1String("turntable") ? d->tableUp : d->gyroUp;
        switch (st) {
        case io::DeviceState::Connected:
            // A table without a reference is homed once before the first move: the heading is relative to
            // the table's zero, so that zero must be the device's reference mark.
            if (name == QLatin1String("turntable") && !d->homed && m_config.homeFirst &&
                !d->table->status().homed) {
                if (!d->homing) {
                    d->homing = true;
                    seq->note(QStringLiteral("move"), QStringLiteral("homing the turntable"));
                    d->table->home();
                }
                break;
            }
            up = true;
            if (d->lost.remove(name))
                seq->deviceRestored(name);
            if (!d->connectedOnce && d->tableUp && d->gyroUp) {
                d->connectedOnce = true;
                seq->devicesConnected();
            }
            break;
        case io::DeviceState::Reconnecting:
            up = false;
            if (d->connectedOnce && !d->lost.contains(name)) {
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
        QJsonObject devices = d->session.value(QLatin1String("devices")).toObject();
        QJsonObject one = devices.value(name).toObject();
        one.insert(QStringLiteral("identity"), identityJson(id));
        devices.insert(name, one);
        d->session.insert(QStringLiteral("devices"), devices);
        d->writer.updateSession(d->session);
    };
    connect(table, &io::Turntable::identified, this,
            [onIdentity](const io::DeviceIdentity& id) { onIdentity(QStringLiteral("turntable"), id); });
    connect(gyro, &io::GyroSource::identified, this,
            [onIdentity](const io::DeviceIdentity& id) { onIdentity(QStringLiteral("gyro"), id); });
    auto logFrom = [seq](const QString& device, const QString& kind) {
        return [seq, device, kind](const QString& m) {
            seq->note(kind,
                      m.startsWith(device + QLatin1Char(':')) ? m : QStringLiteral("%1: %2").arg(device, m));
        };
    };
    connect(gyro, &io::GyroSource::warning, seq, logFrom(QStringLiteral("gyro"), QStringLiteral("info")));
    connect(gyro, &io::GyroSource::error, seq, logFrom(QStringLiteral("gyro"), QStringLiteral("fault")));
    connect(table, &io::Turntable::warning, seq,
            logFrom(QStringLiteral("turntable"), QStringLiteral("info")));
    connect(gyro, &io::GyroSource::gapDetected, seq,
            [seq](double t, quint64 missed) { seq->dataGap(t, static_cast<qint64>(missed)); });

    connect(seq, &Sequencer::finished, this, [this, seq](Sequencer::State st, const QString& message) {
        d->result = seq->lastEstimate();
        if (st == Sequencer::State::Done && seq->plan().scheme != Scheme::Static)
            d->session.insert(
                QStringLiteral("results"),
                resultsPerMethod(seq->plan(), seq->recordedSamples(), m_config.latitude_deg, d->sensorNoise));
        d->session.insert(QStringLiteral("state"), Sequencer::stateName(st));
        d->session.insert(QStringLiteral("end_time"), isoNow());
        if (!message.isEmpty())
            d->session.insert(QStringLiteral("message"), message);
        d->session.insert(QStringLiteral("samples"), static_cast<double>(d->writer.stats().samples));
        d->writer.updateSession(d->session);
        d->gyro->stop();
        d->table->stop();
        QString werr;
        if (!d->writer.close(&werr))
            werr = QStringLiteral("recording: %1").arg(werr);
        d->gyro->close();
        d->table->close();
        if (d->bench)
            d->bench->stop();
        d->finished = true;
        emit finished(st, message.isEmpty() ? werr : message);
    });

    seq->start();
    // Known limit, said where the operator reads: during a rotation the table angle is modelled from the
    // first gyro sample after the rotate command, so host latency (times the speed-up) and the spin-up lag
    // shift it, and with it the heading, by a constant the sigma does not contain. Measured: -7.5 deg at 20x,
    // -75 at 400x.
    if (c.simulated && c.plan.scheme == Scheme::Continuous && c.sim.accel > 5.0)
        seq->note(
            QStringLiteral("info"),
            QStringLiteral("warning: continuous rotation at %1x: the table angle is modelled from host "
                           "timing, which a speed-up magnifies; expect a heading bias of degrees that the "
                           "sigma does not include (run continuous plans at 5x or less)")
                .arg(c.sim.accel));
    table->open();
    gyro->start();
    return true;
}

} // namespace northseek::experiment

// ---- Replay ----

namespace northseek::experiment {

struct Replay::Impl {
    std::vector<Sample> samples;
    QVector<Event> events;
    Plan plan;
    double latitude = NAN;
    QJsonObject session;
    QTimer timer;
    size_t next = 0;
    int nextEvent = 0;
    double speed = 0.0;
    QElapsedTimer clock;
    std::vector<Sample> data;        // dwell samples so far (what the live estimator would have seen)
    std::optional<NoiseModel> noise; // the recorded sensor's
    int lastPosition = -1;
    int positions = 0;
};

Replay::Replay(QObject* parent) : QObject(parent), d(std::make_unique<Impl>()) {
    connect(&d->timer, &QTimer::timeout, this, [this] {
        // Emit what the recorded clock says is due, so a replay at speed X looks like the live run at accel
        // X.
        const double t0 = d->samples.empty() ? 0.0 : d->samples.front().t_s;
        const double due = t0 + d->speed * static_cast<double>(d->clock.elapsed()) / 1000.0;
        size_t end = d->next;
        while (end < d->samples.size() && d->samples[end].t_s <= due)
            ++end;
        QVector<Sample> batch(d->samples.begin() + static_cast<long>(d->next),
                              d->samples.begin() + static_cast<long>(end));
        d->next = end;
        if (!batch.isEmpty()) {
            bool positionDone = false;
            for (const Sample& s : batch) {
                // A dwell is complete when the stream leaves it (the next move, or the next position).
                const bool inDwell = s.phase == Phase::Dwell;
                if (d->lastPosition >= 0 && (!inDwell || s.position != d->lastPosition)) {
                    ++d->positions;
                    positionDone = true;
                    d->lastPosition = -1;
                }
                d->data.push_back(s); // the estimators take the stream as recorded, like analyze
                if (inDwell)
                    d->lastPosition = s.position;
            }
            const double tLast = batch.last().t_s;
            while (d->nextEvent < d->events.size() &&
                   (!std::isfinite(d->events[d->nextEvent].t_s) || d->events[d->nextEvent].t_s <= tLast))
                emit eventRaised(d->events[d->nextEvent++]);
            emit samplesReady(batch);
            if (positionDone && d->positions >= 2 && d->plan.scheme == Scheme::Positions)
                emit estimateUpdated(estimateForPlan(d->plan, d->data, d->latitude, d->noise));
            emit progress(d->positions, static_cast<int>(planSteps(d->plan).size()), tLast - t0,
                          d->samples.back().t_s - tLast);
        }
        if (d->next >= d->samples.size()) {
            d->timer.stop();
            while (d->nextEvent < d->events.size())
                emit eventRaised(d->events[d->nextEvent++]);
            if (d->plan.scheme != Scheme::Static)
                emit estimateUpdated(estimateForPlan(d->plan, d->data, d->latitude, d->noise));
            emit finished(Sequencer::State::Done, QString());
        }
    });
}

Replay::~Replay() = default;

const std::vector<Sample>& Replay::samples() const {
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

bool Replay::open(const QString& path, double latitudeDeg, QString* error) {
    auto failWith = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    auto log = recording::readGyroLog(path.toStdString());
    if (auto* e = std::get_if<recording::LogError>(&log))
        return failWith(QString::fromStdString(e->message));
    recording::GyroLog& g = std::get<recording::GyroLog>(log);
    d->samples = std::move(g.samples);
    d->events.clear();
    d->session = {};
    d->noise.reset();
    d->latitude = std::isfinite(latitudeDeg) ? latitudeDeg : recording::metadataNumber(g, "latitude_deg");
    if (recording::isSessionDir(path)) {
        recording::SessionInfo info;
        QString e;
        if (!recording::readSessionInfo(path, &info, &e))
            return failWith(e);
        d->session = info.json;
        if (const auto sensor = recording::recordedSensor(info.json))
            d->noise = sensor->noise;
        QStringList skipped;
        if (!recording::readSessionEvents(path, &d->events, &e, &skipped))
            return failWith(e);
        // Damaged event rows are left out, and said so in the replayed log itself.
        for (const QString& s : skipped) {
            Event note;
            note.kind = QStringLiteral("error");
            note.message = QStringLiteral("event log row skipped: %1").arg(s);
            d->events.prepend(note);
        }
        PlanResult p = parsePlan(info.json.value(QLatin1String("plan")).toObject());
        if (!p)
            return failWith(QStringLiteral("%1: session.json plan: %2").arg(path, p.error));
        d->plan = *p.plan;
    } else {
        // A bare CSV: a positions plan when the table moved, else a static recording.
        std::vector<double> angles;
        for (const Sample& s : d->samples)
            if (std::isfinite(s.table_deg) && (angles.empty() || angles.back() != s.table_deg))
                angles.push_back(s.table_deg);
        d->plan = Plan{};
        d->plan.name = QFileInfo(path).completeBaseName();
        if (angles.size() >= 2) {
            d->plan.scheme = Scheme::Positions;
            d->plan.positions_deg = angles;
            d->plan.dwell_s = 1.0;
        } else {
            d->plan.scheme = Scheme::Static;
            d->plan.duration_s = d->samples.empty() ? 0.0 : d->samples.back().t_s - d->samples.front().t_s;
        }
    }
    d->data.clear();
    d->next = 0;
    d->nextEvent = 0;
    d->lastPosition = -1;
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

} // namespace northseek::experiment
