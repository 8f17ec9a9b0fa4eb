#include "emulator_process.h"

#include <time.h>

#include <QFile>
#include <QRegularExpression>

namespace bps::test {

std::uint64_t MonotonicMicroseconds() {
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(now.tv_nsec) / 1000u;
}

EmulatorProcess::~EmulatorProcess() {
  if (running()) Stop();
}

bool EmulatorProcess::Start(const QStringList& arguments, QString* error) {
  process_.setStandardErrorFile(directory_.filePath("stderr.txt"));
  process_.start(QStringLiteral(BPS_EMULATOR_PATH), arguments);
  if (!process_.waitForStarted(10000)) {
    *error = "cannot start " + QStringLiteral(BPS_EMULATOR_PATH) + ": " + process_.errorString();
    return false;
  }
  // 10 s: generous for a loaded machine; it prints its address before its first tick.
  while (!process_.canReadLine()) {
    if (!process_.waitForReadyRead(10000)) {
      *error = "the emulator printed no address line; stderr: " + StandardError();
      return false;
    }
  }
  const QString line = QString::fromUtf8(process_.readLine()).trimmed();
  out_ += line + "\n";
  if (line.startsWith("udp: ") || line.startsWith("pty: ")) {
    address_ = line.mid(5);
    return true;
  }
  *error = "unexpected first line from the emulator: " + line;
  return false;
}

int EmulatorProcess::udp_port() const {
  return address_.section(':', -1).toInt();
}

int EmulatorProcess::Stop() {
  if (process_.state() == QProcess::NotRunning) return process_.exitCode();
  process_.terminate();
  if (!process_.waitForFinished(10000)) {
    process_.kill();
    process_.waitForFinished(5000);
    return -1;
  }
  StandardOutput();
  StandardError();
  return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
}

QString EmulatorProcess::StandardOutput() {
  out_ += QString::fromUtf8(process_.readAllStandardOutput());
  return out_;
}

QString EmulatorProcess::StandardError() {
  QFile file(directory_.filePath("stderr.txt"));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

std::vector<std::uint64_t> EmulatorProcess::TransitionTimes(const QString& to_state) {
  std::vector<std::uint64_t> times;
  const QRegularExpression pattern("^t (\\d+) us: state \\S+ -> " + to_state + " ",
                                   QRegularExpression::MultilineOption);
  auto match = pattern.globalMatch(StandardError());
  while (match.hasNext()) times.push_back(match.next().captured(1).toULongLong());
  return times;
}

}  // namespace bps::test
