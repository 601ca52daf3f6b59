// northseek-sim: the simulated bench as two pseudo-terminals speaking the real protocols (issue #5).
// Prints one JSON line with the pty paths on stdout, then runs until SIGINT/SIGTERM or --duration.
#include "core/io/emulators/simulated_bench.h"
#include "core/numeric_locale.h"
#include "core/version.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

namespace {

std::atomic<int> g_signal{0};
extern "C" void onSignal(int sig) {
    g_signal.store(sig);
}

int usage(const QString& message) {
    std::fprintf(stderr, "northseek-sim: %s\n", message.toLocal8Bit().constData());
    return 2;
}

bool toDouble(const QString& text, double* out) {
    bool ok = false;
    *out = text.toDouble(&ok);
    return ok && std::isfinite(*out);
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    northseek::useCNumericLocale();
    QCoreApplication::setApplicationName(QStringLiteral("northseek-sim"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(northseek::versionString()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Simulated gyrocompass bench: a turntable and a gyro on "
                                                    "two pseudo-terminals, speaking the real protocols.\n"
                                                    "Prints {\"turntable\": PTY, \"gyro\": PTY, ...} on "
                                                    "stdout and runs until SIGINT/SIGTERM or --duration."));
    parser.addHelpOption();
    const QCommandLineOption versionOpt(QStringLiteral("version"),
                                        QStringLiteral("Show the version and git revision."));
    const QCommandLineOption tableOpt(QStringLiteral("turntable-protocol"),
                                      QStringLiteral("zaber (default), grbl, smc100 or apt."),
                                      QStringLiteral("P"), QStringLiteral("zaber"));
    const QCommandLineOption aptStageOpt(
        QStringLiteral("apt-stage"),
        QStringLiteral("APT turntable: K10CR1 (default) or PRM1-Z8 (on a KDC101)."), QStringLiteral("STAGE"),
        QStringLiteral("K10CR1"));
    const QCommandLineOption gyroOpt(QStringLiteral("gyro-protocol"),
                                     QStringLiteral("gyr (default), vectornav or xsens."),
                                     QStringLiteral("P"), QStringLiteral("gyr"));
    const QCommandLineOption gyroAxesOpt(
        QStringLiteral("gyro-axes"),
        QStringLiteral("$GYR: 1 (default, the one-axis line) or 3 (the three-axis line: x, y and z of the "
                       "sensor's three-axis model, its imu keys)."),
        QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption headingOpt(
        QStringLiteral("heading"),
        QStringLiteral("True heading of the sensitive axis at table 0 (deg, default 0)."),
        QStringLiteral("DEG"), QStringLiteral("0"));
    const QCommandLineOption latOpt(QStringLiteral("latitude"),
                                    QStringLiteral("Latitude (deg, north +; default 29.5)."),
                                    QStringLiteral("DEG"), QStringLiteral("29.5"));
    const QCommandLineOption sensorOpt(
        QStringLiteral("sensor"),
        QStringLiteral("Preset scc1300 (default), adis16495, fog, adis16465, adxrs453, or a JSON file."),
        QStringLiteral("PRESET|FILE.json"), QStringLiteral("scc1300"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."),
                                     QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption accelOpt(QStringLiteral("accel"),
                                      QStringLiteral("Simulated seconds per real second (default 1)."),
                                      QStringLiteral("X"), QStringLiteral("1"));
    const QCommandLineOption rateOpt(
        QStringLiteral("rate-hz"),
        QStringLiteral("$GYR output rate in Hz (default 100; VectorNav uses 40 Hz, Xsens 100 Hz until a host "
                       "configures another)."),
        QStringLiteral("F"));
    const QCommandLineOption linkOpt(QStringLiteral("link"),
                                     QStringLiteral("Keep symlinks DIR/turntable and DIR/gyro to the ptys."),
                                     QStringLiteral("DIR"));
    const QCommandLineOption faultOpt(
        QStringLiteral("fault"),
        QStringLiteral("Fault injection (repeatable): gyro-corrupt-lines=F, "
                       "gyro-drop-lines=F, gyro-garbage=F, gyro-hangup-at=T,for=D, "
                       "turntable-hangup-at=T,for=D, turntable-stall-at=T, "
                       "turntable-reject-moves=F, gyro-rate-hz-at=T,hz=R."),
        QStringLiteral("SPEC"));
    const QCommandLineOption durationOpt(
        QStringLiteral("duration"),
        QStringLiteral("Stop after S simulated seconds (default: run until a signal)."), QStringLiteral("S"));
    const QCommandLineOption verboseOpt({QStringLiteral("v"), QStringLiteral("verbose")},
                                        QStringLiteral("Log received commands and port events to stderr."));
    for (const auto* opt :
         {&versionOpt, &tableOpt, &aptStageOpt, &gyroOpt, &gyroAxesOpt, &headingOpt, &latOpt, &sensorOpt,
          &seedOpt, &accelOpt, &rateOpt, &linkOpt, &faultOpt, &durationOpt, &verboseOpt})
        parser.addOption(*opt);
    if (!parser.parse(QCoreApplication::arguments()))
        return usage(parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        std::printf("%s", parser.helpText().toLocal8Bit().constData());
        return 0;
    }
    if (parser.isSet(versionOpt)) {
        std::printf("%s\n", northseek::versionLine("northseek-sim").c_str());
        return 0;
    }
    if (!parser.positionalArguments().isEmpty())
        return usage(QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));

    northseek::emulators::SimulatedBench::Options o;
    o.turntableProtocol = parser.value(tableOpt);
    o.apt.stage = parser.value(aptStageOpt);
    o.gyroProtocol = parser.value(gyroOpt);
    {
        bool axesOk = false;
        o.gyrAxes = parser.value(gyroAxesOpt).toInt(&axesOk);
        if (!axesOk || (o.gyrAxes != 1 && o.gyrAxes != 3))
            return usage(QStringLiteral("--gyro-axes needs 1 or 3"));
    }
    if (!toDouble(parser.value(headingOpt), &o.heading_deg))
        return usage(QStringLiteral("--heading needs a number of degrees"));
    if (!toDouble(parser.value(latOpt), &o.latitude_deg))
        return usage(QStringLiteral("--latitude needs a number of degrees"));
    if (!toDouble(parser.value(accelOpt), &o.accel))
        return usage(QStringLiteral("--accel needs a number"));
    if (parser.isSet(rateOpt) && (!toDouble(parser.value(rateOpt), &o.rateHz) || !(o.rateHz > 0.0)))
        return usage(QStringLiteral("--rate-hz needs a positive number"));
    if (parser.isSet(durationOpt) &&
        (!toDouble(parser.value(durationOpt), &o.durationS) || !(o.durationS > 0.0)))
        return usage(QStringLiteral("--duration needs a positive number of seconds"));
    bool ok = false;
    o.seed = parser.value(seedOpt).toULongLong(&ok);
    if (!ok)
        return usage(QStringLiteral("--seed needs a non-negative integer"));
    o.linkDir = parser.value(linkOpt);
    o.faults = parser.values(faultOpt);
    o.verbose = parser.isSet(verboseOpt);
    QString error;
    const auto sensor = northseek::emulators::resolveSensor(parser.value(sensorOpt), &error);
    if (!sensor) {
        std::fprintf(stderr, "northseek-sim: %s\n", error.toLocal8Bit().constData());
        return 3;
    }
    o.sensor = *sensor;

    // Before the paths are printed: whoever reads them may signal us at once.
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    northseek::emulators::SimulatedBench bench(o);
    if (!bench.start(&error)) {
        std::fprintf(stderr, "northseek-sim: %s\n", error.toLocal8Bit().constData());
        const bool badOption = !error.startsWith(QLatin1String("cannot"));
        return badOption ? 2 : 4;
    }
    QJsonObject info{{QStringLiteral("turntable"), bench.turntablePath()},
                     {QStringLiteral("gyro"), bench.gyroPath()},
                     {QStringLiteral("turntable_protocol"), o.turntableProtocol},
                     {QStringLiteral("gyro_protocol"), o.gyroProtocol},
                     {QStringLiteral("gyro_axes"), o.gyroProtocol == QLatin1String("gyr") ? o.gyrAxes : 3},
                     {QStringLiteral("heading_deg"), o.heading_deg},
                     {QStringLiteral("latitude_deg"), o.latitude_deg},
                     {QStringLiteral("sensor"), QString::fromStdString(o.sensor.name)},
                     {QStringLiteral("seed"), QString::number(o.seed)},
                     {QStringLiteral("accel"), o.accel},
                     {QStringLiteral("rate_hz"), o.gyroProtocol == QLatin1String("vectornav") ? 40.0
                                                 : o.gyroProtocol == QLatin1String("xsens")
                                                     ? 100.0
                                                     : (o.rateHz > 0.0 ? o.rateHz : o.sensor.rate_hz)},
                     {QStringLiteral("pid"), static_cast<qint64>(QCoreApplication::applicationPid())}};
    if (!o.linkDir.isEmpty()) {
        info.insert(QStringLiteral("turntable_link"), o.linkDir + QStringLiteral("/turntable"));
        info.insert(QStringLiteral("gyro_link"), o.linkDir + QStringLiteral("/gyro"));
    }
    std::printf("%s\n", QJsonDocument(info).toJson(QJsonDocument::Compact).constData());
    std::fflush(stdout);

    QObject::connect(&bench, &northseek::emulators::SimulatedBench::finished, &app, &QCoreApplication::quit);
    QTimer signalPoll;
    QObject::connect(&signalPoll, &QTimer::timeout, &app, [&] {
        if (g_signal.load() != 0)
            app.quit();
    });
    signalPoll.start(50);
    const int rc = app.exec();
    const double simulated = bench.simulatedTimeS();
    bench.stop();
    if (o.verbose)
        std::fprintf(stderr, "northseek-sim: stopped at %.3f s simulated\n", simulated);
    return rc;
}
