#include "link/transport/byte_transport.h"

#include <utility>

#include "link/transport/serial_transport.h"
#include "link/transport/udp_transport.h"

namespace bps::link {

std::unique_ptr<ByteTransport> MakeTransport(boost::asio::io_context& io,
                                             const LinkAddress& address,
                                             ByteTransport::ReceiveHandler on_receive,
                                             ByteTransport::ClosedHandler on_closed) {
  switch (address.kind) {
    case LinkAddress::Kind::kUdp:
      return MakeUdpTransport(io, address, std::move(on_receive), std::move(on_closed));
    case LinkAddress::Kind::kSerial:
      return MakeSerialTransport(io, address, std::move(on_receive), std::move(on_closed));
  }
  return nullptr;
}

}  // namespace bps::link
