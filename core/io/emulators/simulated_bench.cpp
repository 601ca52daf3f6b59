#include "core/io/emulators/simulated_bench.h"
#include "core/io/codecs/decode.h"
#include "core/io/emulators/gyro_emulators.h"
#include "core/io/emulators/xsens_emulator.h"
#include "core/math/noise/imu_model.h"

#include <QDir>
#include <QFile>
#include <QMetaObject>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

namespace northseek::emulators {

namespace {

constexpr int highWater = 64 * 1024;  // bytes queued for a port before the clock waits for the reader
constexpr double absentReaderS = 2.0; // wall seconds without a byte read before a host counts as absent

struct Pty {
    int master = -1;
    QString path;
    QByteArray out;
    bool connected = false; // a host has the slave open
    bool isOpen() const { return master >= 0; }

    bool open(QString* error) {
        char name[256] = {};
        int slave = -1;
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) {
            if (error)
                *error = QStringLiteral("cannot open a pseudo-terminal: %1")
                             .arg(QString::fromLocal8Bit(std::strerror(errno)));
            master = -1;
            return false;
        }
        termios tio{};
        if (::tcgetattr(slave, &tio) == 0) {
            ::cfmakeraw(&tio); // no echo, no line discipline; the settings stay with the pty for later hosts
            ::tcsetattr(slave, TCSANOW, &tio);
        }
        // The slave is closed again so that POLLHUP on the master tells whether a host has it open.
        ::close(slave);
        ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
        ::fcntl(master, F_SETFD, FD_CLOEXEC);
        path = QString::fromLocal8Bit(name);
        out.clear();
        connected = false;
        return true;
    }
    void close() {
        if (master >= 0)
            ::close(master);
        master = -1;
        out.clear();
        connected = false;
    }
    // Updates `connected`; true when a host has just opened the port.
    bool checkConnected() {
        if (master < 0)
            return false;
        pollfd p{master, POLLOUT, 0};
        ::poll(&p, 1, 0);
        const bool now = !(p.revents & POLLHUP);
        const bool opened = now && !connected;
        connected = now;
        return opened;
    }
    QByteArray readAll() {
        QByteArray in;
        char buf[4096];
        for (;;) {
            const ssize_t n = ::read(master, buf, sizeof buf);
            if (n > 0)
                in.append(buf, static_cast<int>(n));
            else
                break;
        }
        return in;
    }
    void flush() {
        if (!connected) {
            out.clear(); // nobody listening: what the device sends is lost, as on an unplugged line
            return;
        }
        while (!out.isEmpty() && master >= 0) {
            const ssize_t n = ::write(master, out.constData(), static_cast<size_t>(out.size()));
            if (n <= 0)
                break;
            out.remove(0, static_cast<int>(n));
        }
    }
};

bool pointLink(const QString& dir, const QString& name, const QString& target, QString* error) {
    if (dir.isEmpty())
        return true;
    if (!QDir().mkpath(dir)) {
        if (error)
            *error = QStringLiteral("cannot create link directory %1").arg(dir);
        return false;
    }
    // Atomic re-point: a new link under a temporary name, renamed over the old one.
    const QByteArray link = QFile::encodeName(dir + QLatin1Char('/') + name);
    const QByteArray tmp = link + ".tmp";
    ::unlink(tmp.constData());
    if (::symlink(QFile::encodeName(target).constData(), tmp.constData()) != 0 ||
        ::rename(tmp.constData(), link.constData()) != 0) {
        if (error)
            *error =
                QStringLiteral("cannot link %1 -> %2: %3")
                    .arg(QString::fromLocal8Bit(link), target, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    return true;
}

} // namespace

struct SimulatedBench::Impl {
    SimulatedBench* q = nullptr;
    Options o;
    FaultPlan faults;
    std::unique_ptr<noise::TurntableModel> table;
    std::unique_ptr<noise::ImuModel> gyro; // every protocol's readings: x alone is the single-axis model
    std::unique_ptr<TurntableEmulator> tableEmu;
    std::unique_ptr<GyroEmulator> gyroEmu;
    noise::Random faultRng{1}, axisRng{2}, latencyRng{3};
    // Turntable bytes in flight inside the device: what the host sent, to be read at `at`, and replies to
    // reach the port at `at` (both in simulated time, in order).
    struct Timed {
        double at;
        QByteArray bytes;
    };
    std::deque<Timed> tableIn, tableOut;
    Pty tablePty, gyroPty;
    mutable std::mutex mutex; // guards the paths
    std::thread thread;
    std::atomic<bool> running{false};
    std::atomic<double> simTime{0.0};

    double t = 0.0;          // simulated time
    double rateEpochT = 0.0; // sample k is at rateEpochT + k / rate
    std::int64_t rateK = 0;
    double currentRate = 0.0;
    double lastSampleT = 0.0;
    bool gyroDown = false, tableDown = false, gyroDone = false, tableDone = false, stallDone = false;
    int nextRateChange = 0;

    void logLine(const char* role, const QString& line) const {
        if (o.verbose)
            std::fprintf(stderr, "[sim %s s] %s <- %s\n", codecs::formatFixed(t, 3).c_str(), role,
                         line.toLocal8Bit().constData());
    }
    void logEvent(const QString& what) const {
        if (o.verbose)
            std::fprintf(stderr, "[sim %s s] %s\n", codecs::formatFixed(t, 3).c_str(),
                         what.toLocal8Bit().constData());
    }

    double nextSampleTime() const {
        const double r = gyroEmu->outputRateHz();
        if (!(r > 0.0))
            return INFINITY;
        return rateEpochT + static_cast<double>(rateK) / r;
    }

    void rateMaybeChanged() {
        const double r = gyroEmu->outputRateHz();
        if (r != currentRate) {
            // Re-anchor the sample grid at the last sample so the new rate starts one interval after it.
            rateEpochT = lastSampleT;
            rateK = 1;
            if (currentRate == 0.0 && t > lastSampleT)
                rateEpochT = t, rateK = 0;
            currentRate = r;
        }
    }

    double nextFaultTime() const {
        double n = INFINITY;
        auto consider = [&](double v) {
            if (v >= 0.0 && v < n)
                n = v;
        };
        if (!gyroDone && faults.gyroHangup.at_s >= 0.0)
            consider(gyroDown ? faults.gyroHangup.at_s + faults.gyroHangup.for_s : faults.gyroHangup.at_s);
        if (!tableDone && faults.turntableHangup.at_s >= 0.0)
            consider(tableDown ? faults.turntableHangup.at_s + faults.turntableHangup.for_s
                               : faults.turntableHangup.at_s);
        if (!stallDone)
            consider(faults.turntableStallAt_s);
        if (nextRateChange < faults.gyroRateChanges.size())
            consider(faults.gyroRateChanges[nextRateChange].at_s);
        consider(nextTableTime());
        return n;
    }

    double nextTableTime() const {
        double n = INFINITY;
        if (!tableIn.empty())
            n = tableIn.front().at;
        if (!tableOut.empty())
            n = std::min(n, tableOut.front().at);
        return n;
    }

    double uniform(double lo, double hi) { return lo + (hi - lo) * latencyRng.uniform(); }

    // Host bytes for the turntable: read by the device a read delay from now (at once without latency).
    void tableReceived(const QByteArray& in) {
        if (o.tableReadDelayMaxS <= 0.0 && o.tableReplyDelayMaxS <= 0.0) {
            tablePty.out += tableEmu->receive(in);
            return;
        }
        const double at = std::max(t + uniform(o.tableReadDelayMinS, o.tableReadDelayMaxS),
                                   tableIn.empty() ? t : tableIn.back().at);
        tableIn.push_back({at, in});
    }

    // The device reads what is due and its replies reach the port a reply delay later, in order.
    void runTable() {
        while (!tableIn.empty() && tableIn.front().at <= t) {
            const QByteArray reply = tableEmu->receive(tableIn.front().bytes);
            tableIn.pop_front();
            if (!reply.isEmpty()) {
                const double at = std::max(t + uniform(o.tableReplyDelayMinS, o.tableReplyDelayMaxS),
                                           tableOut.empty() ? t : tableOut.back().at);
                tableOut.push_back({at, reply});
            }
        }
        while (!tableOut.empty() && tableOut.front().at <= t) {
            if (tablePty.isOpen())
                tablePty.out += tableOut.front().bytes;
            tableOut.pop_front();
        }
        if (!tablePty.isOpen())
            tableIn.clear(), tableOut.clear(); // an unplugged device's bytes are lost with it
    }

    void hangup(Pty& pty, bool& down, bool& done, const FaultPlan::Hangup& h, const char* role) {
        if (!down && t >= h.at_s) {
            pty.close();
            // The port is gone, as /dev/ttyUSB0 and its udev links vanish with an unplugged adapter. A link
            // left pointing at the closed pty would lead a reconnecting driver to whatever pty the kernel
            // hands out next under that number (another program's: in parallel tests, another bench).
            if (!o.linkDir.isEmpty())
                QFile::remove(o.linkDir + QLatin1Char('/') + QLatin1String(role));
            down = true;
            logEvent(QStringLiteral("%1 port hung up").arg(QLatin1String(role)));
            QMetaObject::invokeMethod(q, "portClosed", Qt::QueuedConnection,
                                      Q_ARG(QString, QLatin1String(role)));
        }
        if (down && t >= h.at_s + h.for_s) {
            QString err;
            if (!pty.open(&err)) {
                logEvent(err);
                done = true;
                return;
            }
            pointLink(o.linkDir, QLatin1String(role), pty.path, &err);
            down = false;
            done = true;
            logEvent(QStringLiteral("%1 port re-created at %2").arg(QLatin1String(role), pty.path));
            QMetaObject::invokeMethod(q, "portRecreated", Qt::QueuedConnection,
                                      Q_ARG(QString, QLatin1String(role)), Q_ARG(QString, pty.path));
        }
    }

    void applyFaults() {
        if (faults.gyroHangup.at_s >= 0.0 && !gyroDone) {
            std::lock_guard<std::mutex> lock(mutex);
            hangup(gyroPty, gyroDown, gyroDone, faults.gyroHangup, "gyro");
        }
        if (faults.turntableHangup.at_s >= 0.0 && !tableDone) {
            std::lock_guard<std::mutex> lock(mutex);
            hangup(tablePty, tableDown, tableDone, faults.turntableHangup, "turntable");
        }
        if (!stallDone && faults.turntableStallAt_s >= 0.0 && t >= faults.turntableStallAt_s) {
            table->stall();
            stallDone = true;
            logEvent(QStringLiteral("turntable stalled"));
        }
        while (nextRateChange < faults.gyroRateChanges.size() &&
               t >= faults.gyroRateChanges[nextRateChange].at_s) {
            gyroEmu->setOutputRateHz(faults.gyroRateChanges[nextRateChange].hz);
            logEvent(
                QStringLiteral("gyro output rate now %1 Hz").arg(faults.gyroRateChanges[nextRateChange].hz));
            ++nextRateChange;
            rateMaybeChanged();
        }
    }

    QByteArray applyLineFaults(QByteArray line, bool* dropped) {
        *dropped = false;
        if (faults.gyroDropFraction > 0.0 && faultRng.uniform() < faults.gyroDropFraction) {
            *dropped = true;
            return {};
        }
        if (faults.gyroCorruptFraction > 0.0 && faultRng.uniform() < faults.gyroCorruptFraction &&
            line.size() > 2) {
            // Flip one bit of one byte before the line end, never turning it into a line end.
            const int i = static_cast<int>(faultRng.uniform() * (line.size() - 2));
            char c = static_cast<char>(line[i] ^ (1 << static_cast<int>(faultRng.uniform() * 7)));
            if (c == '\n' || c == '\r')
                c = '#';
            line[i] = c;
        }
        if (faults.gyroGarbageFraction > 0.0 && faultRng.uniform() < faults.gyroGarbageFraction) {
            QByteArray junk;
            const int n = 1 + static_cast<int>(faultRng.uniform() * 24);
            for (int i = 0; i < n; ++i)
                junk += static_cast<char>(faultRng.next() & 0xFF);
            line.prepend(junk);
        }
        return line;
    }

    void emitSample() {
        const double tableDeg = table->true_position_deg();
        const double tableRate = table->velocity_dps();
        const noise::ImuReading imu = gyro->at(t, tableDeg, tableRate);
        const noise::GyroTruth& truth = gyro->lastTruth();
        GyroSampleContext c;
        c.t_s = t;
        c.rate_x_dps = imu.rate_dps[0];
        c.rate_y_dps = imu.rate_dps[1];
        c.rate_z_dps = imu.rate_dps[2];
        for (int i = 0; i < 3; ++i)
            c.acc_g[i] = imu.specific_force_g[static_cast<std::size_t>(i)];
        c.temperature_c = truth.temperature_c;
        c.azimuth_deg = o.heading_deg + tableDeg;
        c.table_rate_dps = tableRate;
        c.latitude_deg = o.latitude_deg;
        lastSampleT = t;
        bool dropped = false;
        const QByteArray line = applyLineFaults(gyroEmu->sampleLine(c), &dropped);
        const bool sent = !dropped && gyroPty.isOpen();
        if (sent)
            gyroPty.out += line;
        if (o.onSample) {
            BenchSample s;
            s.t_s = t;
            s.rate_dps = c.rate_x_dps;
            s.temperature_c = truth.temperature_c;
            s.table_true_deg = tableDeg;
            s.table_rate_dps = tableRate;
            s.table_encoder_deg = table->position_deg();
            s.earth_dps = truth.earth_dps;
            s.bias_dps = truth.bias_dps;
            s.sent = sent;
            o.onSample(s);
        }
    }

    // Runs the simulation up to `target`; false when it had to stop early because the gyro's reader lags.
    bool advanceTo(double target) {
        for (;;) {
            const double ns = nextSampleTime();
            const double nf = nextFaultTime();
            const double tn = std::min({ns, nf, target});
            if (tn > t) {
                table->advance(tn - t);
                t = tn;
            }
            // A sample due now goes out before faults due now act (a rate change starts after it).
            if (ns <= t) {
                emitSample();
                ++rateK;
            }
            applyFaults();
            runTable();
            if (tableEmu && tablePty.isOpen())
                tablePty.out += tableEmu->poll();
            else if (tableEmu)
                tableEmu->poll();
            if (t >= target && nextSampleTime() > t)
                return true;
            if (gyroPty.out.size() > highWater)
                return false;
        }
    }

    void run() {
        using clock = std::chrono::steady_clock;
        auto anchorWall = clock::now();
        double anchorSim = 0.0;
        clock::time_point blockedSince{};
        bool blocked = false;
        while (running.load()) {
            // Host bytes are handled at the simulated time of their arrival: the clock is brought up to now
            // first (a reading taken at the time of the last advance would be up to one wait old, which at
            // --accel 200 is a fifth of a simulated second).
            if (gyroPty.out.size() <= highWater && !blocked) {
                double upTo =
                    anchorSim + o.accel * std::chrono::duration<double>(clock::now() - anchorWall).count();
                if (o.durationS > 0.0)
                    upTo = std::min(upTo, o.durationS);
                advanceTo(upTo);
            }
            if (tablePty.isOpen()) {
                const QByteArray in = tablePty.readAll();
                if (!in.isEmpty()) {
                    tableReceived(in);
                    if (tablePty.out.size() > 4 * highWater)
                        tablePty.out.clear();
                }
            }
            if (gyroPty.isOpen()) {
                const QByteArray in = gyroPty.readAll();
                if (!in.isEmpty()) {
                    gyroPty.out += gyroEmu->receive(in);
                    rateMaybeChanged();
                }
            }
            const auto now = clock::now();
            double target = anchorSim + o.accel * std::chrono::duration<double>(now - anchorWall).count();
            if (o.durationS > 0.0)
                target = std::min(target, o.durationS);
            bool caughtUp = true;
            if (gyroPty.out.size() > highWater) {
                caughtUp = false;
            } else {
                caughtUp = advanceTo(target);
            }
            if (!caughtUp) {
                // A host that reads, however slowly, makes the clock wait (an accelerated run stays the same
                // run); one that has the port open but reads nothing for absentReaderS loses the backlog, as
                // an unread UART would, and the clock goes on.
                if (!blocked) {
                    blocked = true;
                    blockedSince = now;
                } else if (std::chrono::duration<double>(now - blockedSince).count() > absentReaderS) {
                    gyroPty.out.clear();
                    blocked = false;
                }
                anchorWall = now;
                anchorSim = t;
            } else {
                blocked = false;
            }
            // Checked after the reads, so a host that sent something is known to be there. A host opening the
            // turntable port sees the power-up text first (GRBL resets on open through DTR).
            if (tablePty.checkConnected())
                tablePty.out.prepend(tableEmu->powerUp());
            gyroPty.checkConnected();
            tablePty.flush();
            gyroPty.flush();
            simTime.store(t);
            if (o.durationS > 0.0 && t >= o.durationS) {
                tablePty.flush();
                gyroPty.flush();
                running.store(false);
                QMetaObject::invokeMethod(q, "finished", Qt::QueuedConnection);
                break;
            }
            // Sleep until the next sample is due in wall time (at most 5 ms), or a host writes.
            double waitS = 0.005;
            const double ns = nextSampleTime();
            if (std::isfinite(ns))
                waitS = std::clamp((ns - t) / o.accel, 0.0, 0.005);
            if (!caughtUp)
                waitS = 0.001;
            // A turntable reply in flight is delivered on time, to the microsecond: at --accel 200 a
            // millisecond late is 0.2 s of simulated time, and the host's midpoint of the round trip would
            // move with it.
            const double tableWaitS = (nextTableTime() - t) / o.accel;
            const bool fine = std::isfinite(tableWaitS);
            if (fine)
                waitS = std::clamp(tableWaitS, 0.0, waitS);
            pollfd fds[2];
            int n = 0;
            for (Pty* p : {&tablePty, &gyroPty})
                if (p->isOpen()) {
                    fds[n].fd = p->master;
                    fds[n].events = static_cast<short>(POLLIN | (p->out.isEmpty() ? 0 : POLLOUT));
                    fds[n].revents = 0;
                    ++n;
                }
            if (fine) {
                timespec ts{0, static_cast<long>(waitS * 1e9)};
                ::ppoll(fds, static_cast<nfds_t>(n), &ts, nullptr);
            } else {
                ::poll(fds, static_cast<nfds_t>(n), static_cast<int>(std::ceil(waitS * 1000.0)));
            }
        }
    }
};

SimulatedBench::SimulatedBench(Options options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {}

SimulatedBench::~SimulatedBench() {
    stop();
}

bool SimulatedBench::start(QString* error) {
    auto fail = [&](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (d_)
        return fail(QStringLiteral("simulated bench already started"));
    const Options& o = options_;
    if (o.turntableProtocol != QLatin1String("zaber") && o.turntableProtocol != QLatin1String("grbl") &&
        o.turntableProtocol != QLatin1String("smc100") && o.turntableProtocol != QLatin1String("apt"))
        return fail(QStringLiteral("unknown turntable protocol '%1' (zaber, grbl, smc100 or apt)")
                        .arg(o.turntableProtocol));
    if (o.turntableProtocol == QLatin1String("apt") && !codecs::apt::stageByName(o.apt.stage.toStdString()))
        return fail(QStringLiteral("unknown APT stage '%1' (%2)")
                        .arg(o.apt.stage, QLatin1String(codecs::apt::stageNames())));
    if (o.gyroProtocol != QLatin1String("gyr") && o.gyroProtocol != QLatin1String("vectornav") &&
        o.gyroProtocol != QLatin1String("xsens"))
        return fail(
            QStringLiteral("unknown gyro protocol '%1' (gyr, vectornav or xsens)").arg(o.gyroProtocol));
    if (o.gyrAxes != 1 && !(o.gyrAxes == 3 && o.gyroProtocol == QLatin1String("gyr")))
        return fail(QStringLiteral("gyro-axes must be 1, or 3 with gyr (the $GYR three-axis line)"));
    if (!std::isfinite(o.heading_deg))
        return fail(QStringLiteral("heading must be a finite number of degrees"));
    if (!std::isfinite(o.latitude_deg) || std::fabs(o.latitude_deg) > 90.0)
        return fail(QStringLiteral("latitude must be within -90..90 degrees"));
    if (!(o.accel > 0.0) || !std::isfinite(o.accel) || o.accel > 1e6)
        return fail(QStringLiteral("accel must be in (0, 1e6]"));
    if (!std::isfinite(o.rateHz) || o.rateHz < 0.0 || o.rateHz > 10000.0)
        return fail(QStringLiteral("rate-hz must be in (0, 10000]"));
    if (!std::isfinite(o.durationS) || o.durationS < 0.0)
        return fail(QStringLiteral("duration must be >= 0 s"));
    for (const auto& [lo, hi] : {std::pair{o.tableReadDelayMinS, o.tableReadDelayMaxS},
                                 std::pair{o.tableReplyDelayMinS, o.tableReplyDelayMaxS}})
        if (!(lo >= 0.0) || !(hi >= lo) || hi > 1.0)
            return fail(QStringLiteral("turntable latency must be 0 <= min <= max <= 1 s"));
    const std::string bad = validateSensorSpec(o.sensor);
    if (!bad.empty())
        return fail(QStringLiteral("sensor: %1").arg(QString::fromStdString(bad)));
    QString ferr;
    const auto plan = parseFaults(o.faults, &ferr);
    if (!plan)
        return fail(ferr);

    auto d = std::make_unique<Impl>();
    d->q = this;
    d->o = o;
    d->faults = *plan;
    std::uint64_t s = o.seed;
    noise::TurntableParams tp = o.table;
    tp.seed = noise::splitMix64(s);
    d->table = std::make_unique<noise::TurntableModel>(tp);
    SensorSpec spec = o.sensor;
    if (o.gyroProtocol == QLatin1String("gyr") && o.rateHz > 0.0)
        spec.rate_hz = o.rateHz;
    if (o.gyroProtocol == QLatin1String("vectornav"))
        spec.rate_hz = 40.0;
    if (o.gyroProtocol == QLatin1String("xsens"))
        spec.rate_hz = 100.0; // the MTi's factory output rate until a host configures another
    d->gyro = std::make_unique<noise::ImuModel>(spec, o.heading_deg, o.latitude_deg, o.seed);
    d->faultRng = noise::Random(noise::splitMix64(s));
    d->axisRng = noise::Random(noise::splitMix64(s));
    const std::uint64_t rejectSeed = noise::splitMix64(s);
    d->latencyRng = noise::Random(noise::splitMix64(s));
    if (o.turntableProtocol == QLatin1String("zaber"))
        d->tableEmu = std::make_unique<ZaberEmulator>(d->table.get(), o.zaber);
    else if (o.turntableProtocol == QLatin1String("grbl"))
        d->tableEmu = std::make_unique<GrblEmulator>(d->table.get(), o.grbl);
    else if (o.turntableProtocol == QLatin1String("smc100"))
        d->tableEmu = std::make_unique<Smc100Emulator>(d->table.get(), o.smc100);
    else
        d->tableEmu = std::make_unique<AptEmulator>(d->table.get(), o.apt);
    d->tableEmu->setRejectMoves(plan->turntableRejectFraction, rejectSeed);
    if (o.gyroProtocol == QLatin1String("gyr"))
        d->gyroEmu = std::make_unique<GyrEmulator>(spec.rate_hz, o.gyrAxes);
    else if (o.gyroProtocol == QLatin1String("xsens"))
        d->gyroEmu = std::make_unique<XsensEmulator>();
    else
        d->gyroEmu = std::make_unique<VectorNavEmulator>();
    Impl* raw = d.get();
    d->tableEmu->log = [raw](const QString& l) { raw->logLine("turntable", l); };
    d->gyroEmu->log = [raw](const QString& l) { raw->logLine("gyro", l); };
    d->currentRate = d->gyroEmu->outputRateHz();

    QString err;
    if (!d->tablePty.open(&err) || !d->gyroPty.open(&err)) {
        d->tablePty.close();
        return fail(err);
    }
    if (!pointLink(o.linkDir, QStringLiteral("turntable"), d->tablePty.path, &err) ||
        !pointLink(o.linkDir, QStringLiteral("gyro"), d->gyroPty.path, &err)) {
        d->tablePty.close();
        d->gyroPty.close();
        return fail(err);
    }
    d->running.store(true);
    d_ = std::move(d);
    d_->thread = std::thread([raw] { raw->run(); });
    return true;
}

void SimulatedBench::stop() {
    if (!d_)
        return;
    d_->running.store(false);
    if (d_->thread.joinable())
        d_->thread.join();
    d_->tablePty.close();
    d_->gyroPty.close();
    if (!d_->o.linkDir.isEmpty()) {
        QFile::remove(d_->o.linkDir + QStringLiteral("/turntable"));
        QFile::remove(d_->o.linkDir + QStringLiteral("/gyro"));
    }
    d_.reset();
}

bool SimulatedBench::isRunning() const {
    return d_ && d_->running.load();
}

QString SimulatedBench::turntablePath() const {
    if (!d_)
        return {};
    std::lock_guard<std::mutex> lock(d_->mutex);
    return d_->tablePty.path;
}

QString SimulatedBench::gyroPath() const {
    if (!d_)
        return {};
    std::lock_guard<std::mutex> lock(d_->mutex);
    return d_->gyroPty.path;
}

double SimulatedBench::simulatedTimeS() const {
    return d_ ? d_->simTime.load() : 0.0;
}

} // namespace northseek::emulators
