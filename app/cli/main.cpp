// northseek-cli: headless NorthSeek. `northseek-cli <command> [options]`; exit codes in commands.h.
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/numeric_locale.h"
#include "core/version.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QMap>
#include <functional>
#include <memory>

#include <cerrno>
#include <sys/stat.h>
#include <unistd.h>

namespace {

struct Command {
    const char* summary;
    std::function<int(const QStringList&)> run;
    bool needsGui; // report renders plots with widgets, offscreen
};

const QMap<QString, Command>& commands() {
    using namespace northseek::cli;
    static const QMap<QString, Command> table{
        {QStringLiteral("allan"),
         {"Allan deviation and noise model of a gyro log or session", runAllan, false}},
        {QStringLiteral("analyze"), {"heading from a gyro log or session", runAnalyze, false}},
        {QStringLiteral("plan"), {"predicted accuracy versus time for each scheme", runPlan, false}},
        {QStringLiteral("run"),
         {"carry out a plan on the bench (or the simulated bench) and record it", runRun, false}},
        {QStringLiteral("simulate"),
         {"write what a run would record, without serial or real time", runSimulate, false}},
        {QStringLiteral("report"), {"PDF or HTML report of a session", runReport, true}},
    };
    return table;
}

QString usage() {
    QString text =
        QStringLiteral("Usage: northseek-cli <command> [options]\n\n"
                       "North finding with a MEMS gyroscope on a turntable, headless.\n\nCommands:\n");
    for (auto it = commands().cbegin(); it != commands().cend(); ++it)
        text += QStringLiteral("  %1 %2\n").arg(it.key(), -10).arg(QString::fromUtf8(it->summary));
    text +=
        QStringLiteral("\nOptions:\n  -h, --help     Show this help (or `northseek-cli <command> --help`).\n"
                       "  -v, --version  Show the version.\n\n"
                       "Exit codes: 0 ok, 2 usage error, 3 bad input, 4 device error.\n");
    return text;
}

} // namespace

int main(int argc, char** argv) {
    using namespace northseek::cli;
    QStringList args;
    for (int i = 1; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);

    if (args.isEmpty()) {
        printOut(usage());
        return UsageError;
    }
    const QString first = args.first();
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        printOut(QString::fromStdString(northseek::versionLine("northseek-cli")) + QLatin1Char('\n'));
        return Ok;
    }
    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("help")) {
        printOut(usage());
        return Ok;
    }
    const auto it = commands().constFind(first);
    if (it == commands().cend())
        return fail(first, QStringLiteral("unknown command (commands: %1)").arg(commands().keys().join(", ")),
                    UsageError);

    // The report draws the same plot widgets as the GUI, so it needs a QApplication; headless by default.
    std::unique_ptr<QCoreApplication> app;
    if (it->needsGui) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        // Without XDG_RUNTIME_DIR (cron, CI, ssh -T) QStandardPaths prints a warning that would make the
        // one-line error contract two lines; give it a private directory instead.
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            const QByteArray dir =
                QDir::tempPath().toLocal8Bit() + "/northseek-runtime-" + QByteArray::number(getuid());
            if (::mkdir(dir.constData(), 0700) == 0 || errno == EEXIST)
                qputenv("XDG_RUNTIME_DIR", dir);
        }
        app = std::make_unique<QApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    northseek::useCNumericLocale();
    QCoreApplication::setApplicationName(QStringLiteral("northseek-cli"));
    QCoreApplication::setOrganizationName(QStringLiteral("NorthSeek"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(northseek::versionString()));
    return it->run(args.mid(1));
}
