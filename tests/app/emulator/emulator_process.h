#pragma once
// bps-pantograph-emulator as a child process of a test: started with its line's options, its
// address read from the first line of its stdout ("udp: 127.0.0.1:40123", "pty: /dev/pts/7"),
// stopped with SIGTERM, its output (the final report, the state-transition log) kept.

#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <cstdint>
#include <vector>

namespace bps::test {

class EmulatorProcess {
 public:
  ~EmulatorProcess();
  /// Starts the emulator with `arguments` and waits (up to 10 s) for its address line. False
  /// with *error if it exits or prints something else.
  bool Start(const QStringList& arguments, QString* error);
  /// "127.0.0.1:40123" (udp) or "/dev/pts/7" (pty).
  const QString& address() const { return address_; }
  int udp_port() const;
  bool running() const { return process_.state() == QProcess::Running; }
  /// SIGTERM, waits up to 10 s; the exit code (-1 if it had to be killed or crashed).
  int Stop();
  /// Everything it printed so far (stdout, stderr).
  QString StandardOutput();
  QString StandardError();
  /// The times (CLOCK_MONOTONIC us) of the state transitions to `to_state` in the stderr log
  /// ("t 123 us: state running -> faulted (fault watchdog), ...").
  std::vector<std::uint64_t> TransitionTimes(const QString& to_state);

 private:
  QProcess process_;
  // stderr goes to a file: QProcess reads its pipes only in an event loop or a wait, and the
  // tests pump a socket instead.
  QTemporaryDir directory_;
  QString address_;
  QString out_;
};

/// CLOCK_MONOTONIC in microseconds, the emulator's device clock.
std::uint64_t MonotonicMicroseconds();

}  // namespace bps::test
