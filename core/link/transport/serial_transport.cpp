#include "link/transport/serial_transport.h"

#include <sys/ioctl.h>
#include <termios.h>

#include <array>
#include <cerrno>
#include <atomic>
#include <deque>
#include <utility>

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/write.hpp>

namespace bps::link {
namespace {

namespace asio = boost::asio;

constexpr std::size_t kMaxQueuedBytes = 64 * 1024;

// As in udp_transport.cpp: pending handlers hold this state; `generation` ends an Open.
struct SerialState : std::enable_shared_from_this<SerialState> {
  SerialState(asio::io_context& io, LinkAddress address,
              ByteTransport::ReceiveHandler on_receive, ByteTransport::ClosedHandler on_closed)
      : port(io), address(std::move(address)), on_receive(std::move(on_receive)),
        on_closed(std::move(on_closed)) {}

  asio::serial_port port;
  LinkAddress address;
  ByteTransport::ReceiveHandler on_receive;
  ByteTransport::ClosedHandler on_closed;
  std::array<std::uint8_t, 4096> rx{};
  std::deque<std::vector<std::uint8_t>> queue;
  std::atomic<std::size_t> queued{0};
  bool writing = false;
  bool open = false;
  unsigned generation = 0;

  std::string Name() const { return "serial:" + address.device; }

  void Close() {
    ++generation;
    open = false;
    writing = false;
    queue.clear();
    queued = 0;
    boost::system::error_code ignored;
    port.cancel(ignored);
    port.close(ignored);
  }

  void Fail(const std::string& reason) {
    Close();
    if (on_closed) on_closed(Name() + ": " + reason);
  }

  bool Open(std::string* error) {
    if (open) return true;
    boost::system::error_code ec;
    // Boost opens with O_NOCTTY | O_NONBLOCK and puts the line in raw mode (cfmakeraw).
    port.open(address.device, ec);
    std::string step = "cannot open";
    if (!ec) {
      step = "cannot set baud=" + std::to_string(address.baud);
      port.set_option(asio::serial_port_base::baud_rate(static_cast<unsigned>(address.baud)), ec);
    }
    if (!ec) {
      step = "cannot set 8N1 without flow control";
      port.set_option(asio::serial_port_base::character_size(8), ec);
      if (!ec) port.set_option(asio::serial_port_base::parity(
                   asio::serial_port_base::parity::none), ec);
      if (!ec) port.set_option(asio::serial_port_base::stop_bits(
                   asio::serial_port_base::stop_bits::one), ec);
      if (!ec) port.set_option(asio::serial_port_base::flow_control(
                   asio::serial_port_base::flow_control::none), ec);
    }
    if (!ec) {
      step = "cannot get exclusive use";
      if (::ioctl(port.native_handle(), TIOCEXCL) != 0)
        ec.assign(errno, boost::system::system_category());
    }
    if (ec) {
      if (error) *error = Name() + ": " + step + ": " + ec.message();
      boost::system::error_code ignored;
      port.close(ignored);
      return false;
    }
    // Bytes that waited in the driver from before us belong to nobody's session.
    ::tcflush(port.native_handle(), TCIOFLUSH);
    ++generation;
    open = true;
    StartReceive();
    return true;
  }

  void StartReceive() {
    port.async_read_some(
        asio::buffer(rx), [self = shared_from_this(), gen = generation](
                              const boost::system::error_code& ec, std::size_t size) {
          if (gen != self->generation || !self->open) return;
          if (ec == asio::error::operation_aborted) return;
          if (ec) {
            // EIO: the adapter was unplugged, or the pty's master side closed; EOF likewise.
            self->Fail(ec == asio::error::eof ? std::string("end of file")
                                              : "read failed: " + ec.message());
            return;
          }
          if (self->on_receive) self->on_receive(self->rx.data(), size, false);
          if (gen == self->generation && self->open) self->StartReceive();
        });
  }

  void Send(std::vector<std::uint8_t> bytes) {
    if (!open || bytes.empty()) return;
    // A line nobody reads (a stalled adapter, a pty whose master stopped reading) must not
    // grow the queue without bound: past this the frame is lost, as on a bad line, and the
    // protocol's resends and the link-loss timer take over. 64 KiB is 0.7 s at 921600 baud.
    if (queued + bytes.size() > kMaxQueuedBytes) return;
    queued += bytes.size();
    queue.push_back(std::move(bytes));
    if (!writing) WriteNext();
  }

  void WriteNext() {
    if (queue.empty()) {
      writing = false;
      return;
    }
    writing = true;
    asio::async_write(port, asio::buffer(queue.front()),
                      [self = shared_from_this(), gen = generation](
                          const boost::system::error_code& ec, std::size_t) {
                        if (gen != self->generation || !self->open) return;
                        if (ec == asio::error::operation_aborted) return;
                        if (ec) {
                          self->Fail("write failed: " + ec.message());
                          return;
                        }
                        self->queued -= self->queue.front().size();
                        self->queue.pop_front();
                        self->WriteNext();
                      });
  }
};

class SerialTransport : public ByteTransport {
 public:
  explicit SerialTransport(std::shared_ptr<SerialState> state) : state_(std::move(state)) {}
  ~SerialTransport() override { state_->Close(); }
  bool Open(std::string* error) override { return state_->Open(error); }
  void Close() override { state_->Close(); }
  bool is_open() const override { return state_->open; }
  void Send(std::vector<std::uint8_t> bytes) override { state_->Send(std::move(bytes)); }
  std::size_t queued_bytes() const override { return state_->queued; }

 private:
  std::shared_ptr<SerialState> state_;
};

}  // namespace

std::unique_ptr<ByteTransport> MakeSerialTransport(boost::asio::io_context& io,
                                                   const LinkAddress& address,
                                                   ByteTransport::ReceiveHandler on_receive,
                                                   ByteTransport::ClosedHandler on_closed) {
  return std::make_unique<SerialTransport>(std::make_shared<SerialState>(
      io, address, std::move(on_receive), std::move(on_closed)));
}

}  // namespace bps::link
