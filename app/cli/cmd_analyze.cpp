#include "app/cli/cli_support.h"
#include "app/cli/commands.h"

namespace northseek::cli {

// Placeholder until issue #4 lands: answers --help and says plainly that the command is not there yet.
int runAnalyze(const QStringList& args) {
    QCommandLineParser parser;
    if (const int rc = parseOrExit(parser, QStringLiteral("analyze"), QStringLiteral("(arrives with issue #4)"), args); rc >= 0)
        return rc;
    return fail(QStringLiteral("analyze"), QStringLiteral("this command is not in this build yet (issue #4)"), UsageError);
}

} // namespace northseek::cli
