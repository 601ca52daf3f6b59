#include "app/cli/cli_support.h"
#include "app/cli/commands.h"

namespace northseek::cli {

// Placeholder until issue #3 lands: answers --help and says plainly that the command is not there yet.
int runAllan(const QStringList& args) {
    QCommandLineParser parser;
    if (const int rc = parseOrExit(parser, QStringLiteral("allan"), QStringLiteral("(arrives with issue #3)"), args); rc >= 0)
        return rc;
    return fail(QStringLiteral("allan"), QStringLiteral("this command is not in this build yet (issue #3)"), UsageError);
}

} // namespace northseek::cli
