#pragma once
// The emulator with a connected test client, over UDP ("udp": --udp 127.0.0.1:0, a free port
// the emulator picks and prints) or the pseudo-terminal ("pty": --pty), and the steps every
// test repeats: handshake, enable, home, gains, an episode.

#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <string>

#include "emulator_client.h"
#include "emulator_process.h"

namespace bps::test {

struct EmulatorRig {
  EmulatorProcess emulator;
  std::unique_ptr<EmulatorClient> client;
  QString line;  ///< "udp" or "pty"
};

/// Starts the emulator on `line` with `extra` options and connects a client (no handshake).
bool StartRig(EmulatorRig& rig, const QString& line, const QStringList& extra, QString* error);
/// Another client on the same emulator (a second UDP socket, or a second opening of the pty).
std::unique_ptr<EmulatorClient> ConnectAnother(EmulatorRig& rig, QString* error);

/// Sends `type` (empty payload) until acknowledged, up to `attempts` times (lossy lines), each
/// with a fresh sequence number.
std::optional<link::Ack> CommandEmptyRetry(EmulatorClient& client, link::MessageType type,
                                           int attempts = 5);
template <typename T>
std::optional<link::Ack> CommandRetry(EmulatorClient& client, const T& message,
                                      int attempts = 5) {
  for (int i = 0; i < attempts; ++i)
    if (auto ack = client.Command(message, 500)) return ack;
  return std::nullopt;
}

/// Handshake, Enable, Home, and wait for ready + homed. False with *error saying which step.
bool BringToHomed(EmulatorClient& client, QString* error);

/// The chapter 6 preset's initial gains (100, 100, 1, 1) under plain PD, noise 0.05 N.
link::SetGains Chapter6Gains();
link::StartEpisode Episode(std::uint32_t id, std::uint32_t ticks);

/// "state faulted (fault watchdog), flags 0x..".
QString Describe(const EmulatorClient& client);

}  // namespace bps::test
