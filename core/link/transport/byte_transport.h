#pragma once
/// A byte pipe to the device over Boost.Asio: a serial line or a UDP socket. The transport
/// runs on the io_context of its owner (LinkClient's one I/O thread); all its callbacks are
/// called on that thread. Writes are queued and sent one at a time in order.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "link/transport/link_address.h"

namespace boost::asio {
class io_context;
}

namespace bps::link {

class ByteTransport {
 public:
  /// Bytes received; `datagram` is true for UDP (one whole datagram per call).
  using ReceiveHandler = std::function<void(const std::uint8_t* data, std::size_t size,
                                            bool datagram)>;
  /// The port closed or failed (serial unplugged, socket error); with the reason.
  using ClosedHandler = std::function<void(const std::string& reason)>;

  virtual ~ByteTransport() = default;
  /// Opens the port; false with *error on failure ("serial:/dev/ttyUSB0: No such file or
  /// directory"). Starts receiving into the handlers.
  virtual bool Open(std::string* error) = 0;
  /// Closes; no handler is called after Close returns. Safe to call twice.
  virtual void Close() = 0;
  virtual bool is_open() const = 0;
  /// Queues one frame; must be called on the I/O thread.
  virtual void Send(std::vector<std::uint8_t> bytes) = 0;
  /// Bytes queued but not yet written (for link health).
  virtual std::size_t queued_bytes() const = 0;
};

/// A transport for `address`, bound to `io` and the handlers (set before Open).
std::unique_ptr<ByteTransport> MakeTransport(boost::asio::io_context& io,
                                             const LinkAddress& address,
                                             ByteTransport::ReceiveHandler on_receive,
                                             ByteTransport::ClosedHandler on_closed);

/// Serial device paths found on this machine (/dev/ttyUSB*, /dev/ttyACM*, /dev/ttyS* that
/// answer, /dev/serial/by-id/*), for the workbench's port list.
std::vector<std::string> ListSerialPorts();

}  // namespace bps::link
