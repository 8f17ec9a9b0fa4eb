#include "support/cli_runner.h"

#include <QDebug>
#include <QDir>
#include <QDirIterator>
#include <QProcess>

namespace bps::testing {

CliResult RunCli(const QString& program, const QString& directory, const QStringList& arguments,
                 int timeout_ms) {
  QProcess process;
  process.setWorkingDirectory(directory);
  process.start(program, arguments);
  CliResult result;
  if (!process.waitForStarted(10000)) {
    qWarning() << "could not start" << program;
    return result;
  }
  if (!process.waitForFinished(timeout_ms)) {
    process.kill();
    process.waitForFinished();
    qWarning() << "timed out:" << program << arguments;
    return result;
  }
  result.out = QString::fromUtf8(process.readAllStandardOutput());
  result.err = QString::fromUtf8(process.readAllStandardError());
  // A crash (a signal) is never acceptable: report it as -1.
  result.exit_code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  return result;
}

QStringList LeftoverTemporaryFiles(const QString& directory) {
  QStringList found;
  QDirIterator it(directory, {"*.tmp-*"}, QDir::Files | QDir::Hidden,
                  QDirIterator::Subdirectories);
  while (it.hasNext()) found << it.next();
  return found;
}

}  // namespace bps::testing
