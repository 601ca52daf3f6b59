// northseek-sim: the simulated bench as two pseudo-terminals speaking the real protocols (issue #5).
#include "core/version.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("northseek-sim"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(northseek::versionString()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulated gyrocompass bench: a turntable and a gyro on two pseudo-terminals, speaking the real protocols."));
    parser.addHelpOption();
    const QCommandLineOption versionOpt({QStringLiteral("v"), QStringLiteral("version")},
                                        QStringLiteral("Show the version and git revision."));
    parser.addOption(versionOpt);
    parser.process(app);
    if (parser.isSet(versionOpt)) {
        std::printf("%s\n", northseek::versionLine("northseek-sim").c_str());
        return 0;
    }
    std::fprintf(stderr, "northseek-sim: the device emulators are not in this build yet (issue #5)\n");
    return 2;
}
