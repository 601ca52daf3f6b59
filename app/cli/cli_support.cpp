#include "app/cli/cli_support.h"
#include "app/cli/commands.h"

#include <QRegularExpression>

#include <cstdio>

namespace northseek::cli {

int fail(const QString& command, const QString& message, int code) {
    const QByteArray line = QStringLiteral("northseek-cli %1: %2\n").arg(command, message).toUtf8();
    std::fwrite(line.constData(), 1, static_cast<size_t>(line.size()), stderr);
    std::fflush(stderr);
    return code;
}

int parseOrExit(QCommandLineParser& parser, const QString& command, const QString& description,
                const QStringList& args) {
    parser.setApplicationDescription(description);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    QStringList full = args;
    full.prepend(QStringLiteral("northseek-cli ") + command);
    if (!parser.parse(full))
        return fail(command, parser.errorText() + QStringLiteral(" (see --help)"), UsageError);
    if (parser.isSet(help)) {
        // helpText() names the program from argv[0]; show the subcommand instead.
        QString text = parser.helpText();
        text.replace(QRegularExpression(QStringLiteral("^Usage: \\S+")),
                     QStringLiteral("Usage: northseek-cli ") + command);
        printOut(text);
        return Ok;
    }
    return -1;
}

void printOut(const QString& text) {
    const QByteArray bytes = text.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

} // namespace northseek::cli
