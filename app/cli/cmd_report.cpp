#include "app/cli/cli_support.h"
#include "app/cli/commands.h"

namespace northseek::cli {

// Placeholder until issue #9 lands: answers --help and says plainly that the command is not there yet.
int runReport(const QStringList& args) {
    QCommandLineParser parser;
    if (const int rc = parseOrExit(parser, QStringLiteral("report"), QStringLiteral("(arrives with issue #9)"), args); rc >= 0)
        return rc;
    return fail(QStringLiteral("report"), QStringLiteral("this command is not in this build yet (issue #9)"), UsageError);
}

} // namespace northseek::cli
