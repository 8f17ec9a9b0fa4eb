#pragma once
// Runs a command-line program for the end-to-end tests and finds what it left behind.

#include <QString>
#include <QStringList>

namespace bps::testing {

struct CliResult {
  int exit_code = -1;  ///< -1 when it did not start, timed out or crashed (a signal)
  QString out;
  QString err;
};

/// Runs `program` with `arguments` in `directory`; warns and returns exit_code -1 on a
/// failure to start, a timeout (the process is killed) or a crash.
CliResult RunCli(const QString& program, const QString& directory, const QStringList& arguments,
                 int timeout_ms);

/// Replaces "@OUT" in each argument by `out_base` and returns the arguments so changed: the
/// outputs a refused command must not have written.
QStringList ReplaceOutputPlaceholders(QStringList* arguments, const QString& out_base);

/// The command line's contract for bad input (DEVELOPERS.md: a clear message naming what is
/// wrong, nothing else touched): exit code `exit_code`, exactly one stderr line starting
/// "bps: error: " and naming `field` (case-insensitive), none of `outputs` (relative to
/// `directory`) created and no temporary file left. Returns "" when it holds, else what broke.
QString CleanRefusalProblem(const CliResult& result, int exit_code, const QString& field,
                            const QStringList& outputs, const QString& directory);

/// The hidden ".NAME.tmp-PID" files of an atomic writer left anywhere under `directory`.
QStringList LeftoverTemporaryFiles(const QString& directory);

}  // namespace bps::testing
