// northseek-cli-report: the `report` command in its own executable. `northseek-cli report ...` execs it, so
// the other commands load only QtCore: the report alone needs Widgets, PrintSupport, Svg and QCustomPlot, and
// loading them cost every command ~20 ms of start-up (of ~0.2 s for `allan` on a 7-hour log).
#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/numeric_locale.h"
#include "core/version.h"

#include <QApplication>
#include <QDir>

#include <cerrno>
#include <sys/stat.h>
#include <unistd.h>

int main(int argc, char** argv) {
    // The report draws the same plot widgets as the GUI, so it needs a QApplication; headless by default.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // Without XDG_RUNTIME_DIR (cron, CI, ssh -T) QStandardPaths prints a warning that would make the one-line
    // error contract two lines; give it a private directory instead.
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        const QByteArray dir =
            QDir::tempPath().toLocal8Bit() + "/northseek-runtime-" + QByteArray::number(getuid());
        if (::mkdir(dir.constData(), 0700) == 0 || errno == EEXIST)
            qputenv("XDG_RUNTIME_DIR", dir);
    }
    QApplication app(argc, argv);
    northseek::useCNumericLocale();
    QCoreApplication::setApplicationName(QStringLiteral("northseek-cli"));
    QCoreApplication::setOrganizationName(QStringLiteral("NorthSeek"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(northseek::versionString()));
    QStringList args;
    for (int i = 1; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    return northseek::cli::runReport(args);
}
