#include "link/transport/udp_transport.h"

#include <array>
#include <atomic>
#include <deque>
#include <utility>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

namespace bps::link {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

// The socket and its queues live in a shared state that every pending completion handler
// holds, so a handler that runs after the transport object is gone (or after Close and a new
// Open) touches live memory; `generation` tells it that its Open is over.
struct UdpState : std::enable_shared_from_this<UdpState> {
  UdpState(asio::io_context& io, LinkAddress address, ByteTransport::ReceiveHandler on_receive,
           ByteTransport::ClosedHandler on_closed)
      : io(io), socket(io), address(std::move(address)), on_receive(std::move(on_receive)),
        on_closed(std::move(on_closed)) {}

  asio::io_context& io;
  udp::socket socket;
  LinkAddress address;
  ByteTransport::ReceiveHandler on_receive;
  ByteTransport::ClosedHandler on_closed;
  udp::endpoint remote, sender;
  std::array<std::uint8_t, 65536> rx{};
  std::deque<std::vector<std::uint8_t>> queue;
  std::atomic<std::size_t> queued{0};
  bool writing = false;
  bool open = false;
  unsigned generation = 0;
  std::uint64_t foreign_datagrams = 0;  // from another sender than the device

  std::string Name() const { return address.ToString(); }

  void Close() {
    ++generation;
    open = false;
    writing = false;
    queue.clear();
    queued = 0;
    boost::system::error_code ignored;
    socket.cancel(ignored);
    socket.close(ignored);
  }

  // Closes and tells the owner, for an error the socket does not recover from.
  void Fail(const std::string& reason) {
    Close();
    if (on_closed) on_closed(Name() + ": " + reason);
  }

  bool Resolve(const std::string& host, int port, bool passive, udp::endpoint* out,
               std::string* error) {
    udp::resolver resolver(io);
    boost::system::error_code ec;
    const auto flags = passive ? udp::resolver::passive : udp::resolver::flags();
    const auto results = resolver.resolve(host, std::to_string(port), flags, ec);
    if (ec || results.empty()) {
      if (error)
        *error = Name() + ": cannot resolve '" + host + "': " +
                 (ec ? ec.message() : std::string("no address"));
      return false;
    }
    // IPv4 first: "localhost" gives ::1 before 127.0.0.1 on some systems, and a device
    // listening on 0.0.0.0 would not see us.
    *out = results.begin()->endpoint();
    for (const auto& entry : results)
      if (entry.endpoint().address().is_v4()) {
        *out = entry.endpoint();
        break;
      }
    return true;
  }

  bool Open(std::string* error) {
    if (open) return true;
    if (!Resolve(address.host, address.port, false, &remote, error)) return false;
    udp::endpoint local(remote.protocol(), static_cast<unsigned short>(address.bind_port));
    if (!address.bind_host.empty() &&
        !Resolve(address.bind_host, address.bind_port, true, &local, error))
      return false;
    boost::system::error_code ec;
    socket.open(remote.protocol(), ec);
    if (!ec) socket.bind(local, ec);
    if (ec) {
      if (error)
        *error = Name() + ": cannot bind " + local.address().to_string() + ":" +
                 std::to_string(local.port()) + ": " + ec.message();
      boost::system::error_code ignored;
      socket.close(ignored);
      return false;
    }
    ++generation;
    open = true;
    StartReceive();
    return true;
  }

  void StartReceive() {
    socket.async_receive_from(
        asio::buffer(rx), sender,
        [self = shared_from_this(), gen = generation](const boost::system::error_code& ec,
                                                      std::size_t size) {
          if (gen != self->generation || !self->open) return;
          if (!ec) {
            if (self->sender == self->remote) {
              if (self->on_receive) self->on_receive(self->rx.data(), size, true);
            } else {
              ++self->foreign_datagrams;
            }
            if (gen == self->generation && self->open) self->StartReceive();
            return;
          }
          if (ec == asio::error::operation_aborted) return;
          // An ICMP "port unreachable" from an earlier send (the device not listening yet)
          // and the like are reported on the next receive; the socket is still good.
          if (ec == asio::error::connection_refused || ec == asio::error::connection_reset ||
              ec == asio::error::host_unreachable || ec == asio::error::network_unreachable ||
              ec == asio::error::message_size) {
            self->StartReceive();
            return;
          }
          self->Fail("receive failed: " + ec.message());
        });
  }

  void Send(std::vector<std::uint8_t> bytes) {
    if (!open || bytes.empty()) return;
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
    socket.async_send_to(
        asio::buffer(queue.front()), remote,
        [self = shared_from_this(), gen = generation](const boost::system::error_code& ec,
                                                      std::size_t) {
          if (gen != self->generation || !self->open) return;
          if (ec == asio::error::operation_aborted) return;
          // A failed datagram is a lost frame, as on a bad line (ENOBUFS, an ICMP error of an
          // earlier datagram): the protocol's retries cover it, so keep going.
          self->queued -= self->queue.front().size();
          self->queue.pop_front();
          self->WriteNext();
        });
  }
};

class UdpTransport : public ByteTransport {
 public:
  explicit UdpTransport(std::shared_ptr<UdpState> state) : state_(std::move(state)) {}
  ~UdpTransport() override { state_->Close(); }
  bool Open(std::string* error) override { return state_->Open(error); }
  void Close() override { state_->Close(); }
  bool is_open() const override { return state_->open; }
  void Send(std::vector<std::uint8_t> bytes) override { state_->Send(std::move(bytes)); }
  std::size_t queued_bytes() const override { return state_->queued; }

 private:
  std::shared_ptr<UdpState> state_;
};

}  // namespace

std::unique_ptr<ByteTransport> MakeUdpTransport(boost::asio::io_context& io,
                                                const LinkAddress& address,
                                                ByteTransport::ReceiveHandler on_receive,
                                                ByteTransport::ClosedHandler on_closed) {
  return std::make_unique<UdpTransport>(std::make_shared<UdpState>(
      io, address, std::move(on_receive), std::move(on_closed)));
}

}  // namespace bps::link
