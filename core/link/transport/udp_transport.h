#pragma once
/// ByteTransport over a UDP socket (boost::asio::ip::udp): datagrams to the device's HOST:PORT,
/// from a local bind (any:ephemeral unless the address says ?bind=H:P). Only datagrams whose
/// sender is the device's endpoint are delivered; others are dropped and counted.
/// A UDP socket does not "close" when the device goes away: link loss is the client's silence
/// timer; on_closed is called only for a socket error that makes the socket unusable.

#include <memory>

#include "link/transport/byte_transport.h"

namespace bps::link {

std::unique_ptr<ByteTransport> MakeUdpTransport(boost::asio::io_context& io,
                                                const LinkAddress& address,
                                                ByteTransport::ReceiveHandler on_receive,
                                                ByteTransport::ClosedHandler on_closed);

}  // namespace bps::link
