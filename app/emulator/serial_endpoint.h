#pragma once
/// A byte-stream line: a pseudo-terminal the emulator creates (posix_openpt, raw mode; the host
/// opens the slave, e.g. serial:/dev/pts/7) or a real serial port (8N1, raw, no flow control).
/// It has one peer, kSerialPeer. Writes that the line cannot take at once wait in a bounded
/// queue (a frame is never cut in the middle); a frame that does not fit is refused.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "endpoint.h"

namespace bps::emulator {

inline constexpr link::PeerId kSerialPeer = 1;

class SerialEndpoint final : public Endpoint {
 public:
  /// nullptr with *error.
  static std::unique_ptr<SerialEndpoint> OpenPty(std::string* error);
  /// `baud`: a standard rate (9600 ... 921600); nullptr with *error otherwise.
  static std::unique_ptr<SerialEndpoint> OpenSerial(const std::string& path, int baud,
                                                    std::string* error);
  ~SerialEndpoint() override;
  void Poll(const Receive& receive) override;
  bool Send(link::PeerId peer, const std::uint8_t* data, std::size_t size) override;
  std::string Describe() const override;

 private:
  static constexpr std::size_t kMaxQueued = 64 * 1024;
  SerialEndpoint(int fd, int slave_fd, std::string description)
      : fd_(fd), slave_fd_(slave_fd), description_(std::move(description)) {}
  void FlushQueue();

  int fd_ = -1;
  // The emulator keeps the pty's slave open itself, so that the master does not read EIO
  // while no host has it open. It never reads from it.
  int slave_fd_ = -1;
  std::string description_;
  std::vector<std::uint8_t> queue_;
};

/// True for the rates serial_endpoint accepts.
bool IsStandardBaud(int baud);

}  // namespace bps::emulator
