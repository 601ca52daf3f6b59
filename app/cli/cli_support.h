#pragma once
// Small helpers every subcommand uses: one-line errors on stderr, a parser set up the same way everywhere.
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

namespace northseek::cli {

// Prints "northseek-cli <command>: <message>" on stderr and returns `code`.
int fail(const QString& command, const QString& message, int code);

// Parses `args` (as given to the subcommand) with `parser`, which gets --help added. Returns -1 to go on,
// or an exit code to return at once (0 after --help, UsageError after a parse error, which it reports).
int parseOrExit(QCommandLineParser& parser, const QString& command, const QString& description,
                const QStringList& args);

// Writes text to stdout (UTF-8) and flushes.
void printOut(const QString& text);

} // namespace northseek::cli
