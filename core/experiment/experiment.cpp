#include "core/experiment/experiment.h"

#include "core/experiment/experiment_impl.h"
#include "core/experiment/plan_analysis.h"
#include "core/experiment/session_manifest.h"
#include "core/io/devices.h"
#include "core/math/northfinding/estimators.h"
#include "core/recording/estimate_json.h"
#include "core/recording/session_reader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QTimer>

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <sys/statvfs.h>

namespace northseek::experiment {

using stream::EventKind;

namespace {

// The simulated bench's settings as session.json "devices.simulated_bench" records them.
QJsonObject simulatedBenchJson(const SimulatedBenchSettings& sim, const SensorSpec& sensor) {
    QJsonArray faults;
    for (const QString& f : sim.faults)
        faults.append(f);
    return QJsonObject{{"heading_deg", sim.heading_deg},
                       {"sensor", QString::fromStdString(sensor.name)},
                       {"seed", QString::number(sim.seed)},
                       {"accel", sim.accel},
                       {"rate_hz", sim.rateHz > 0 ? sim.rateHz : sensor.rate_hz},
                       {"faults", faults}};
}

// samples.csv's rows are ~40 bytes ("812.41,0.0036213,90,25.31,dwell,4" and a newline, with the shortest
// round-trip numbers a little longer); events.csv and session.json add a few kB, given 64 kB here.
constexpr double kBytesPerRow = 40.0;
constexpr double kOtherFilesBytes = 64.0 * 1024.0;

// The run's expected size against the free space of the folder it records into (its nearest existing
// ancestor, as the folder may not exist yet). Empty when it fits or cannot be checked; otherwise the line
// to refuse the start with. A disk that fills anyway is still caught by the writer's checked writes.
QString freeSpaceProblem(const ExperimentConfig& c) {
    double rateHz = 100.0; // a real gyro without a sensor preset: the usual 100 Hz
    const QString spec = c.simulated ? c.sim.sensor : c.sensor;
    if (!spec.isEmpty()) {
        QString ignored; // a bad sensor is reported below, where it is resolved for the run
        if (const auto sensor = emulators::resolveSensor(spec, &ignored))
            rateHz = sensor->rate_hz;
    }
    if (c.simulated && c.sim.rateHz > 0.0)
        rateHz = c.sim.rateHz;
    const double needed = planGyroTimeS(c.plan) * rateHz * kBytesPerRow + kOtherFilesBytes;
    QString dir = !c.sessionDir.isEmpty() ? c.sessionDir
                  : c.outDir.isEmpty()    ? QStringLiteral(".")
                                          : c.outDir;
    dir = QDir::cleanPath(QDir(dir).absolutePath());
    QString probe = dir;
    while (!QFileInfo::exists(probe) && probe != QDir::rootPath())
        probe = QFileInfo(probe).absolutePath();
    struct statvfs fs {};
    if (::statvfs(QFile::encodeName(probe).constData(), &fs) != 0)
        return {}; // cannot tell: the writer's own checks decide
    const double freeBytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
    if (!(needed > freeBytes))
        return {};
    auto mb = [](double bytes) { return QString::number(bytes / 1e6, 'f', bytes < 1e7 ? 1 : 0); };
    return QStringLiteral("needs about %1 MB in %2, %3 MB free").arg(mb(needed), dir, mb(freeBytes));
}

} // namespace

Experiment::Experiment(const ExperimentConfig& config, QObject* parent)
    : StreamSource(parent), config_(config), d(std::make_unique<Impl>()) {}

Experiment::~Experiment() {
    if (seq_ && seq_->isRunning())
        seq_->abort(QStringLiteral("the experiment was closed"));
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
    return seq_ ? seq_->state() : Sequencer::State::Idle;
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
Experiment::StartFailure Experiment::startFailure() const {
    return d->startFailure;
}
QString Experiment::storageError() const {
    return d->storageError;
}

QJsonObject Experiment::resultJson() const {
    QJsonObject o = recording::headingEstimateToJson(d->result);
    o.insert(QStringLiteral("session_dir"), sessionDir());
    o.insert(QStringLiteral("state"), Sequencer::stateName(state()));
    if (seq_ && !seq_->finishMessage().isEmpty())
        o.insert(QStringLiteral("message"), seq_->finishMessage());
    return o;
}

void Experiment::pause() {
    if (seq_)
        seq_->pause();
}
void Experiment::resume() {
    if (seq_)
        seq_->resume();
}
void Experiment::abort(const QString& reason) {
    if (seq_)
        seq_->abort(reason);
}

bool Experiment::start(QString* error) {
    auto failWith = [this, error](StartFailure kind, const QString& m) {
        d->startFailure = kind;
        if (error)
            *error = m;
        if (d->bench)
            d->bench->stop();
        d->writer.close();
        return false;
    };
    if (seq_)
        return failWith(StartFailure::Internal, QStringLiteral("this experiment was already started"));
    const ExperimentConfig& c = config_;
    if (const std::string bad = northfinding::validateLatitude(c.latitude_deg); !bad.empty())
        return failWith(StartFailure::Input, QString::fromStdString(bad));
    // Before anything starts: a run that cannot fit on the disk is refused, not cut short an hour in.
    if (const QString full = freeSpaceProblem(c); !full.isEmpty()) {
        d->storageError = full;
        return failWith(StartFailure::Storage, full);
    }

    // Devices: the simulated bench on ptys (followed through stable links, which survive a hang-up), or
    // ports.
    DeviceSettings dev = c.devices;
    QJsonObject devicesJson;
    if (c.simulated) {
        QString e;
        const std::optional<SensorSpec> sensor = emulators::resolveSensor(c.sim.sensor, &e);
        if (!sensor)
            return failWith(StartFailure::Input, e);
        d->linkDir = std::make_unique<QTemporaryDir>();
        if (!d->linkDir->isValid())
            return failWith(StartFailure::Internal,
                            QStringLiteral("cannot create a folder for the simulated bench's port links"));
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
            return failWith(StartFailure::Internal, QStringLiteral("simulated bench: %1").arg(e));
        dev.turntableProtocol = c.sim.turntableProtocol;
        dev.gyroProtocol = c.sim.gyroProtocol;
        // Position polling while rotating at 20 readings per simulated second: the speed-up shortens every
        // interval of gyro time in host time, so the polling runs that much faster (replies permitting).
        dev.turntable.rotationPollHz = std::max(dev.turntable.rotationPollHz, 20.0 * c.sim.accel);
        dev.turntablePort = QDir(d->linkDir->path()).filePath(QStringLiteral("turntable"));
        dev.gyroPort = QDir(d->linkDir->path()).filePath(QStringLiteral("gyro"));
        devicesJson.insert(QStringLiteral("simulated_bench"), simulatedBenchJson(c.sim, *sensor));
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
            return failWith(StartFailure::Input, QStringLiteral("sensor: %1").arg(e));
        sensorJson = recording::sensorJson(QString::fromStdString(sensor->name), spec, sensor->noise);
    }
    // A real port that is not there fails now, naming it and the reason (not after the connect timeout).
    if (!c.simulated)
        for (const auto& [name, port] :
             {std::pair<QString, QString>{QStringLiteral("turntable"), dev.turntablePort},
              {QStringLiteral("gyro"), dev.gyroPort}}) {
            struct stat st {};
            if (::stat(QFile::encodeName(port).constData(), &st) != 0)
                return failWith(StartFailure::Device,
                                QStringLiteral("%1: port %2: %3")
                                    .arg(name, port, QString::fromLocal8Bit(std::strerror(errno))));
            if (!S_ISCHR(st.st_mode))
                return failWith(StartFailure::Device,
                                QStringLiteral("%1: port %2 is not a serial device (%3)")
                                    .arg(name, port,
                                         S_ISDIR(st.st_mode) ? QStringLiteral("a folder")
                                                             : QStringLiteral("not a character device")));
        }
    QString e;
    d->table = io::makeTurntable(dev.turntableProtocol, dev.turntablePort, dev.turntable, &e);
    if (!d->table)
        return failWith(StartFailure::Device, QStringLiteral("turntable: %1").arg(e));
    d->gyro = io::makeGyroSource(dev.gyroProtocol, dev.gyroPort, dev.gyro, &e);
    if (!d->gyro)
        return failWith(StartFailure::Device, QStringLiteral("gyro: %1").arg(e));
    devicesJson.insert(QStringLiteral("turntable"),
                       QJsonObject{{"protocol", dev.turntableProtocol}, {"port", dev.turntablePort}});
    devicesJson.insert(QStringLiteral("gyro"),
                       QJsonObject{{"protocol", dev.gyroProtocol}, {"port", dev.gyroPort}});

    // The session folder, before any device moves, so nothing that happens is unrecorded.
    d->session = initialManifest(c, devicesJson, sensorJson);
    if (const auto recorded = recording::recordedSensor(d->session)) // the model as analyze will read it
        d->sensorNoise = recorded->noise;
    const QString dir =
        !c.sessionDir.isEmpty()
            ? c.sessionDir
            : recording::newSessionDirName(c.outDir.isEmpty() ? QStringLiteral(".") : c.outDir);
    // A three-axis IMU's samples.csv records every axis (issue 17); a $GYR bridge may send one axis or three,
    // so its first samples decide; the single-axis form otherwise.
    const recording::SampleAxes axes = io::gyroProtocolIsImu(dev.gyroProtocol) ? recording::SampleAxes::Imu
                                       : dev.gyroProtocol == QLatin1String("gyr")
                                           ? recording::SampleAxes::Auto
                                           : recording::SampleAxes::Single;
    if (!d->writer.open(dir, d->session, samplesMetadata(c, d->session), &e, axes) ||
        !d->positions.open(d->writer.dir(), &e)) {
        d->storageError = e;
        return failWith(StartFailure::Storage, e);
    }

    Sequencer::Options so;
    so.reconnectTimeoutS = c.reconnectTimeoutS;
    so.connectTimeoutS = c.connectTimeoutS;
    // A rotating sample waits for a table reading after it; a speed-up shortens every host delay in gyro
    // time, so the wait is at least 0.2 host seconds (a loaded host's scheduling) of gyro time.
    if (c.simulated) {
        // The simulated bench's clock is not a crystal: it waits whenever the host falls behind reading (an
        // accelerated run stays the same run), so host -> gyro time is a line only piecewise. The clock model
        // then fits over the same gyro time as at 1x (20 s host there), not the same host time.
        clock::ClockModel::Options co;
        co.windowS = std::clamp(100.0 / c.sim.accel, 0.25, 20.0);
        co.localS = std::clamp(4.0 / c.sim.accel, 0.02, 2.0);
        co.refitEveryS = co.windowS / 80.0;
        co.minSpanS = std::min(co.minSpanS, co.windowS / 10.0);
        d->clockModel = clock::ClockModel(co);
        d->replyTimer = clock::ReplyTimer(256, clock::ReplyTimer::Split::Midpoint); // ptys: alike both ways
        so.angleHoldS = std::max(so.angleHoldS, 0.2 * c.sim.accel);
        // A host stall of 50 ms (a loaded machine) is 10 s of gyro time at 200x: readings that far apart are
        // still interpolated (the plateau's rate is steady), and as far extrapolated.
        so.angleMaxGapS = so.angleExtrapolateS = std::max(so.angleMaxGapS, 0.05 * c.sim.accel);
        so.angleFitMaxHalfWindowS = std::max(so.angleFitMaxHalfWindowS, so.angleMaxGapS);
    }
    so.estimator = [options = planAnalysisOptions(c.plan, c.latitude_deg, d->sensorNoise)](
                       const std::vector<Sample>& data, bool) {
        return analysis::analyze(data, options).first();
    };
    seq_ = std::make_unique<Sequencer>(c.plan, so);
    Sequencer* seq = seq_.get();

    // Sequencer -> recorder and out: this object is the run's StreamSource.
    connect(seq, &Sequencer::samplesReady, this, [this](const QVector<Sample>& s) {
        d->writer.append(s);
        emit samplesReady(s);
        // The writer thread reports a failed write (full disk, EIO) within its 250 ms: stop the run then,
        // from the event loop (not inside the sequencer's emit).
        if (d->storageError.isEmpty()) {
            if (const QString werr = d->writer.error(); !werr.isEmpty()) {
                d->storageError = werr;
                QTimer::singleShot(0, seq_.get(), [this] {
                    if (seq_ && !seq_->isFinished())
                        seq_->fail(QStringLiteral("cannot record: %1").arg(d->storageError));
                });
            }
        }
    });
    connect(seq, &Sequencer::eventRaised, this, [this](const stream::Event& ev) {
        d->writer.append(ev);
        emit eventRaised(ev);
    });
    connect(seq, &Sequencer::stateChanged, this, &Experiment::stateChanged);
    connect(seq, &Sequencer::progress, this, &Experiment::progress);
    connect(seq, &Sequencer::estimateUpdated, this, &Experiment::estimateUpdated);
    connect(seq, &Sequencer::finished, this, &Experiment::finish);
    wireBench();

    seq->start();
    d->table->open();
    d->gyro->start();
    return true;
}

// session.json "table_angle" of a rotation: where its samples' table_deg came from and the clock model that
// placed the table's readings on the gyro clock (docs/FILES.md).
static QJsonObject tableAngleJson(const Sequencer& seq, const clock::ClockModel& m) {
    const Sequencer::AngleStats& a = seq.angleStats();
    auto num = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    return QJsonObject{
        {"source", seq.tableAngleSource()},
        {"readings", a.readings},
        {"measured_samples", a.measured},
        {"extrapolated_samples", a.extrapolated},
        {"commanded_samples", a.commanded},
        // Of the measured: fitted through the readings around them, how far a reading typically
        // sat off the fitted curve, and the share of readings the fits gave no weight.
        {"fitted_samples", a.fitted},
        {"fit_scatter_deg", num(a.fitted > 0 ? a.fitScaleSumDeg / double(a.fitted) : NAN)},
        {"fit_rejected_share",
         num(a.fitUsedSum + a.fitRejectedSum > 0.0 ? a.fitRejectedSum / (a.fitUsedSum + a.fitRejectedSum)
                                                   : NAN)},
        {"clock", QJsonObject{{"gyro_s_per_host_s", num(m.rate())},
                              {"latency_s", num(m.latencyS())},
                              {"latency95_s", num(m.latency95S())},
                              {"steps", static_cast<qint64>(m.steps())}}}};
}

Experiment::TableAngleStatus Experiment::tableAngleStatus() const {
    TableAngleStatus st;
    if (!seq_ || seq_->plan().scheme != Scheme::Continuous)
        return st;
    const Sequencer::AngleStats& a = seq_->angleStats();
    const double all = static_cast<double>(a.measured + a.extrapolated + a.commanded);
    st.rotation = true;
    st.source = seq_->tableAngleSource();
    st.measuredShare = all > 0.0 ? static_cast<double>(a.measured) / all : 0.0;
    st.fittedShare = all > 0.0 ? static_cast<double>(a.fitted) / all : 0.0;
    st.readings = a.readings;
    st.latencyS = d->clockModel.ready() ? d->clockModel.latencyS() : std::nan("");
    return st;
}

// The run is over: results into session.json, the files closed, the devices released; then finished().
void Experiment::finish(Sequencer::State st, const QString& message) {
    d->result = seq_->lastEstimate();
    if (st == Sequencer::State::Done && seq_->plan().scheme != Scheme::Static)
        d->session.insert(
            QStringLiteral("results"),
            resultsPerMethod(seq_->recordedSamples(),
                             planAnalysisOptions(seq_->plan(), config_.latitude_deg, d->sensorNoise)));
    if (d->placeReplies)
        d->placeReplies(true); // into positions.csv (the run is over: the sequencer takes no more)
    if (seq_->plan().scheme == Scheme::Continuous)
        d->session.insert(QStringLiteral("table_angle"), tableAngleJson(*seq_, d->clockModel));
    const Sequencer::GapStats& g = seq_->gapStats();
    recordGaps(&d->session, g.gaps, g.missedSamples, g.missingS, g.longestS, g.repeats, g.repeatLostS);
    // "samples" is set again by the writer as it replaces session.json: the rows it wrote by then.
    recordEnd(&d->session, st, message, d->writer.stats().samples);
    d->writer.updateSession(d->session);
    d->gyro->stop();
    d->table->stop();
    QString werr;
    if (!d->positions.close(&werr) || !d->writer.close(&werr)) {
        if (d->storageError.isEmpty())
            d->storageError = werr;
        werr = QStringLiteral("cannot record: %1").arg(werr);
    }
    d->gyro->close();
    d->table->close();
    if (d->bench)
        d->bench->stop();
    d->finished = true;
    emit finished(st, message.isEmpty() ? werr : message);
}

} // namespace northseek::experiment
