#include "support/cli_runner.h"

#include <QDebug>
#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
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

QStringList ReplaceOutputPlaceholders(QStringList* arguments, const QString& out_base) {
  QStringList outputs;
  for (QString& argument : *arguments) {
    if (argument.startsWith(QStringLiteral("@OUT"))) {
      argument.replace(QStringLiteral("@OUT"), out_base);
      outputs << argument;
    }
  }
  return outputs;
}

QString CleanRefusalProblem(const CliResult& result, int exit_code, const QString& field,
                            const QStringList& outputs, const QString& directory) {
  if (result.exit_code != exit_code) {
    return QStringLiteral("exit code %1, expected %2").arg(result.exit_code).arg(exit_code);
  }
  const QStringList lines = result.err.split('\n', Qt::SkipEmptyParts);
  if (lines.size() != 1) return QStringLiteral("%1 stderr lines: %2").arg(lines.size()).arg(result.err);
  if (!lines[0].startsWith(QStringLiteral("bps: error: "))) return lines[0];
  if (!lines[0].contains(field, Qt::CaseInsensitive)) {
    return QStringLiteral("'%1' does not name %2").arg(lines[0], field);
  }
  const QDir dir(directory);
  for (const QString& output : outputs) {
    if (QFileInfo::exists(dir.filePath(output))) return QStringLiteral("wrote ") + output;
  }
  const QStringList leftovers = LeftoverTemporaryFiles(directory);
  if (!leftovers.isEmpty()) return QStringLiteral("left ") + leftovers.join(QStringLiteral(", "));
  return QString();
}

QStringList LeftoverTemporaryFiles(const QString& directory) {
  QStringList found;
  QDirIterator it(directory, {"*.tmp-*"}, QDir::Files | QDir::Hidden,
                  QDirIterator::Subdirectories);
  while (it.hasNext()) found << it.next();
  return found;
}

}  // namespace bps::testing
