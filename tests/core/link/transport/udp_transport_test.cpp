// The UDP transport over real sockets on 127.0.0.1: frames go out whole and in order as one
// datagram each, datagrams come back whole, only the device's endpoint is heard, Close means
// silence, and Open's failures say what failed.

#include <QTest>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "link/transport/byte_transport.h"

namespace bps::link {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using Bytes = std::vector<std::uint8_t>;

// Runs `io` on this thread until `done` or a safety bound of 5 s (a loopback datagram takes
// microseconds; the bound only keeps a broken transport from hanging the suite).
bool RunUntil(asio::io_context& io, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(2));
  }
  return true;
}

Bytes Pattern(std::size_t size, std::uint8_t seed) {
  Bytes bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(seed + i * 7);
  return bytes;
}

// A stand-in for the device: a socket on 127.0.0.1 with an ephemeral port.
struct Peer {
  explicit Peer(asio::io_context& io) : socket(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {}
  int port() const { return socket.local_endpoint().port(); }
  // The next datagram, blocking (it has been sent when the transport's queue is empty).
  Bytes Receive(udp::endpoint* from) {
    Bytes buffer(65536);
    const std::size_t size = socket.receive_from(asio::buffer(buffer), *from);
    buffer.resize(size);
    return buffer;
  }
  udp::socket socket;
};

struct Received {
  std::vector<Bytes> datagrams;
  bool all_flagged_datagram = true;
  std::vector<std::string> closed;
};

std::unique_ptr<ByteTransport> Make(asio::io_context& io, const std::string& text,
                                    Received* received) {
  std::string error;
  const auto address = ParseLinkAddress(text, &error);
  if (!address) qFatal("%s", error.c_str());
  return MakeTransport(
      io, *address,
      [received](const std::uint8_t* data, std::size_t size, bool datagram) {
        received->datagrams.emplace_back(data, data + size);
        received->all_flagged_datagram = received->all_flagged_datagram && datagram;
      },
      [received](const std::string& reason) { received->closed.push_back(reason); });
}

}  // namespace

class UdpTransportTest : public QObject {
  Q_OBJECT

 private slots:
  void framesGoOutWholeAndInOrder() {
    asio::io_context io;
    Peer peer(io);
    Received received;
    auto transport = Make(io, "udp://127.0.0.1:" + std::to_string(peer.port()), &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    QVERIFY(transport->is_open());
    // The largest frame the protocol has (14 + 1024 + 4 bytes), a heartbeat-sized one, one byte.
    const std::vector<Bytes> sent = {Pattern(1042, 1), Pattern(40, 2), Pattern(1, 3)};
    for (const Bytes& frame : sent) transport->Send(frame);
    QVERIFY(transport->queued_bytes() > 0);
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    udp::endpoint from, first_from;
    for (std::size_t i = 0; i < sent.size(); ++i) {
      QCOMPARE(peer.Receive(&from), sent[i]);
      if (i == 0) first_from = from;
      QCOMPARE(from, first_from);  // one socket for all of them
    }
  }

  void datagramsComeBackWhole() {
    asio::io_context io;
    Peer peer(io);
    Received received;
    auto transport = Make(io, "udp://127.0.0.1:" + std::to_string(peer.port()), &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(8, 9));  // so that the peer learns our endpoint
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    udp::endpoint ours;
    peer.Receive(&ours);
    const std::vector<Bytes> replies = {Pattern(1042, 4), Pattern(14, 5), Pattern(300, 6)};
    for (const Bytes& reply : replies) peer.socket.send_to(asio::buffer(reply), ours);
    QVERIFY(RunUntil(io, [&] { return received.datagrams.size() == replies.size(); }));
    QCOMPARE(received.datagrams, replies);
    QVERIFY(received.all_flagged_datagram);
    QVERIFY(received.closed.empty());
  }

  void onlyTheDeviceIsHeard() {
    asio::io_context io;
    Peer peer(io), stranger(io);
    Received received;
    auto transport = Make(io, "udp://127.0.0.1:" + std::to_string(peer.port()), &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(8, 9));
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    udp::endpoint ours;
    peer.Receive(&ours);
    stranger.socket.send_to(asio::buffer(Pattern(20, 1)), ours);
    peer.socket.send_to(asio::buffer(Pattern(21, 2)), ours);
    // Datagrams on loopback arrive in order, so once the device's is in, the stranger's was
    // seen and dropped.
    QVERIFY(RunUntil(io, [&] { return !received.datagrams.empty(); }));
    io.restart();
    io.poll();
    QCOMPARE(received.datagrams.size(), std::size_t{1});
    QCOMPARE(received.datagrams[0], Pattern(21, 2));
  }

  void bindOptionChoosesOurEndpoint() {
    asio::io_context io;
    Peer peer(io);
    // A free port: bind a probe socket, note its port, release it.
    int free_port = 0;
    {
      udp::socket probe(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
      free_port = probe.local_endpoint().port();
    }
    Received received;
    auto transport = Make(io,
                          "udp://127.0.0.1:" + std::to_string(peer.port()) +
                              "?bind=127.0.0.1:" + std::to_string(free_port),
                          &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(8, 9));
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    udp::endpoint from;
    peer.Receive(&from);
    QCOMPARE(static_cast<int>(from.port()), free_port);

    // A second transport on the same bind fails, naming the address and the reason.
    Received other;
    auto second = Make(io,
                       "udp://127.0.0.1:" + std::to_string(peer.port()) + "?bind=127.0.0.1:" +
                           std::to_string(free_port),
                       &other);
    QVERIFY(!second->Open(&error));
    QVERIFY2(error.find("cannot bind 127.0.0.1:" + std::to_string(free_port)) != std::string::npos,
             error.c_str());
    QVERIFY(!second->is_open());
  }

  void closeMeansSilence() {
    asio::io_context io;
    Peer peer(io);
    Received received;
    auto transport = Make(io, "udp://127.0.0.1:" + std::to_string(peer.port()), &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(8, 9));
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    udp::endpoint ours;
    peer.Receive(&ours);
    peer.socket.send_to(asio::buffer(Pattern(30, 1)), ours);
    transport->Close();  // before the io ran: the datagram must not be delivered
    transport->Close();  // twice is fine
    QVERIFY(!transport->is_open());
    transport->Send(Pattern(5, 5));  // dropped, not queued
    QCOMPARE(transport->queued_bytes(), std::size_t{0});
    io.restart();
    io.run_for(std::chrono::milliseconds(50));
    QVERIFY(received.datagrams.empty());
    QVERIFY(received.closed.empty());  // Close is not a failure

    // Reopening works and hears the device again.
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(8, 9));
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    peer.Receive(&ours);
    peer.socket.send_to(asio::buffer(Pattern(31, 1)), ours);
    QVERIFY(RunUntil(io, [&] { return received.datagrams.size() == 1; }));
    QCOMPARE(received.datagrams[0], Pattern(31, 1));
  }

  void destroyedWithWorkPendingIsSafe() {
    // A transport destroyed while its receive is pending (the io_context runs on): the pending
    // handler must neither crash nor call the dead owner's handlers.
    asio::io_context io;
    Peer peer(io);
    Received received;
    auto transport = Make(io, "udp://127.0.0.1:" + std::to_string(peer.port()), &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    transport->Send(Pattern(1000, 1));
    transport.reset();
    io.restart();
    io.run_for(std::chrono::milliseconds(20));
    QVERIFY(received.datagrams.empty());
  }

  void unresolvableHostIsNamed() {
    asio::io_context io;
    Received received;
    // .invalid never resolves (RFC 6761).
    auto transport = Make(io, "udp://no-such-device.invalid:5800", &received);
    std::string error;
    QVERIFY(!transport->Open(&error));
    QVERIFY2(error.find("udp://no-such-device.invalid:5800: cannot resolve "
                        "'no-such-device.invalid'") == 0,
             error.c_str());
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::UdpTransportTest)
#include "udp_transport_test.moc"
