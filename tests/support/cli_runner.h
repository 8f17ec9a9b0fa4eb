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

/// The hidden ".NAME.tmp-PID" files of an atomic writer left anywhere under `directory`.
QStringList LeftoverTemporaryFiles(const QString& directory);

}  // namespace bps::testing
