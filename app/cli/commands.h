#pragma once
// The subcommands of northseek-cli. Each takes its own arguments (without the program and command names) and
// returns the process exit code (see ExitCode).
#include <QStringList>

namespace northseek::cli {

enum ExitCode : int { Ok = 0, Failure = 1, UsageError = 2, BadInput = 3, DeviceError = 4 };

int runAllan(const QStringList& args);
int runAnalyze(const QStringList& args);
int runPlan(const QStringList& args);
int runRun(const QStringList& args);
int runSimulate(const QStringList& args);
int runReport(const QStringList& args);

} // namespace northseek::cli
