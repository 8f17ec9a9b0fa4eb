#pragma once
/// Where the device is, written the way users write it:
///   udp://HOST:PORT            the device listens on HOST:PORT; we bind an ephemeral port
///   udp://HOST:PORT?bind=H:P   ... and bind H:P ourselves
///   serial:/dev/ttyUSB0?baud=921600   a serial line (8N1, no flow control); baud defaults to
///                                     921600 and must be a standard rate
/// A pseudo-terminal is a serial line: serial:/dev/pts/7.

#include <optional>
#include <string>

namespace bps::link {

struct LinkAddress {
  enum class Kind { kUdp, kSerial };
  Kind kind = Kind::kUdp;
  std::string host;        ///< UDP: the device's host name or address
  int port = 0;            ///< UDP: 1..65535
  std::string bind_host;   ///< UDP: empty = any
  int bind_port = 0;       ///< UDP: 0 = ephemeral
  std::string device;      ///< serial: the device path
  int baud = 921600;       ///< serial

  /// The address in the form Parse accepts.
  std::string ToString() const;
};

/// The address, or nullopt with a message in *error naming what is wrong ("udp://host:99999:
/// port must be 1..65535", "serial:/dev/ttyUSB0?baud=1234: 1234 is not a standard baud rate
/// (9600, 19200, ..., 921600)").
std::optional<LinkAddress> ParseLinkAddress(const std::string& text, std::string* error);

}  // namespace bps::link
