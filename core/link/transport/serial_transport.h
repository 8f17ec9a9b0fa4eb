#pragma once
/// ByteTransport over a serial line (boost::asio::serial_port): 8 data bits, no parity, one
/// stop bit, no flow control, raw mode, at the address's standard baud rate. The port is
/// opened for exclusive use (TIOCEXCL), so a second workbench cannot open it. A
/// pseudo-terminal's slave path works the same (the emulator's --pty). on_closed is called
/// when a read or write fails: a USB adapter unplugged (EIO), the pty's master closed (EIO).

#include <memory>

#include "link/transport/byte_transport.h"

namespace bps::link {

std::unique_ptr<ByteTransport> MakeSerialTransport(boost::asio::io_context& io,
                                                   const LinkAddress& address,
                                                   ByteTransport::ReceiveHandler on_receive,
                                                   ByteTransport::ClosedHandler on_closed);

}  // namespace bps::link
