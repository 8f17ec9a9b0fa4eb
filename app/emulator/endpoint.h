#pragma once
/// The emulator's end of the line: a UDP socket or a serial line (a real one or a
/// pseudo-terminal), non-blocking, polled from the real-time loop.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "link/device/device_hal.h"

namespace bps::emulator {

class Endpoint {
 public:
  /// One received unit: a whole datagram (UDP, `datagram` true) or what one read() returned.
  using Receive = std::function<void(link::PeerId peer, const std::uint8_t* data,
                                     std::size_t size, bool datagram)>;
  virtual ~Endpoint() = default;
  /// Reads everything waiting (at most a bounded amount per call, so a flood cannot starve
  /// the control loop), without blocking.
  virtual void Poll(const Receive& receive) = 0;
  /// Sends one frame to `peer` without blocking; false when it could not be sent or queued.
  virtual bool Send(link::PeerId peer, const std::uint8_t* data, std::size_t size) = 0;
  /// Where it listens, e.g. "udp: 127.0.0.1:40123" or "pty: /dev/pts/7".
  virtual std::string Describe() const = 0;
};

}  // namespace bps::emulator
