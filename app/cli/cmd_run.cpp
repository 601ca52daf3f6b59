#include "app/cli/cli_support.h"
#include "app/cli/commands.h"

namespace northseek::cli {

// Placeholder until issue #7 lands: answers --help and says plainly that the command is not there yet.
int runRun(const QStringList& args) {
    QCommandLineParser parser;
    if (const int rc = parseOrExit(parser, QStringLiteral("run"), QStringLiteral("(arrives with issue #7)"), args); rc >= 0)
        return rc;
    return fail(QStringLiteral("run"), QStringLiteral("this command is not in this build yet (issue #7)"), UsageError);
}

} // namespace northseek::cli
