// The serial transport over a real pseudo-terminal (openpty here: the transport on the slave
// path, the test on the master): every byte value passes unchanged both ways (raw 8N1, no
// XON/XOFF, no CR/LF translation, no echo), the line is set as asked and held exclusively, and
// the master's closing is reported as a closed port that names the path.

#include <QTest>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "link/transport/byte_transport.h"

namespace bps::link {
namespace {

namespace asio = boost::asio;
using Bytes = std::vector<std::uint8_t>;

// As in udp_transport_test.cpp: 5 s only keeps a broken transport from hanging the suite.
bool RunUntil(asio::io_context& io, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Every byte value, twice, in a scrambled order: 0x11/0x13 (XON/XOFF), 0x0A/0x0D (LF/CR),
// 0x03/0x1A (INTR/SUSP), 0x04 (EOF) and 0x7F would be eaten or changed by a cooked line.
Bytes AllByteValues() {
  Bytes bytes;
  for (int round = 0; round < 2; ++round)
    for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<std::uint8_t>((i * 37 + round) & 0xFF));
  return bytes;
}

// Reads from the master until `size` bytes or `limit` (a safety bound by default).
Bytes ReadMaster(int master, std::size_t size,
                 std::chrono::milliseconds limit = std::chrono::seconds(5)) {
  Bytes bytes;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (bytes.size() < size && std::chrono::steady_clock::now() < deadline) {
    pollfd pfd{master, POLLIN, 0};
    if (::poll(&pfd, 1, 10) <= 0) continue;
    std::uint8_t buffer[4096];
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n > 0) bytes.insert(bytes.end(), buffer, buffer + n);
  }
  return bytes;
}

struct Pty {
  Pty() {
    char name[256] = {};
    int slave = -1;
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) qFatal("openpty failed");
    // The slave stays open here until the transport has it, so that the pty exists throughout.
    slave_keepalive = slave;
    path = name;
  }
  ~Pty() {
    if (master >= 0) ::close(master);
    if (slave_keepalive >= 0) ::close(slave_keepalive);
  }
  void CloseMaster() {
    ::close(master);
    master = -1;
  }
  int master = -1;
  int slave_keepalive = -1;
  std::string path;
};

struct Received {
  Bytes bytes;
  bool any_datagram = false;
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
        received->bytes.insert(received->bytes.end(), data, data + size);
        received->any_datagram = received->any_datagram || datagram;
      },
      [received](const std::string& reason) { received->closed.push_back(reason); });
}

}  // namespace

class SerialTransportTest : public QObject {
  Q_OBJECT

 private slots:
  void everyByteValuePassesBothWays() {
    Pty pty;
    asio::io_context io;
    Received received;
    auto transport = Make(io, "serial:" + pty.path, &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    ::close(pty.slave_keepalive);
    pty.slave_keepalive = -1;

    const Bytes sent = AllByteValues();
    // In three queued writes, to see that the queue keeps their order.
    transport->Send(Bytes(sent.begin(), sent.begin() + 100));
    transport->Send(Bytes(sent.begin() + 100, sent.begin() + 300));
    transport->Send(Bytes(sent.begin() + 300, sent.end()));
    QVERIFY(RunUntil(io, [&] { return transport->queued_bytes() == 0; }));
    QCOMPARE(ReadMaster(pty.master, sent.size()), sent);

    const Bytes reply = AllByteValues();
    QCOMPARE(::write(pty.master, reply.data(), reply.size()), static_cast<ssize_t>(reply.size()));
    QVERIFY(RunUntil(io, [&] { return received.bytes.size() >= reply.size(); }));
    QCOMPARE(received.bytes, reply);
    QVERIFY(!received.any_datagram);  // a stream: the decoder must not cut frames at reads
    // No echo came back to the master: the line is not cooked. (An echo would be there within
    // microseconds; 100 ms is ample even on this loaded machine.)
    QVERIFY(ReadMaster(pty.master, 1, std::chrono::milliseconds(100)).empty());
  }

  void lineIsRaw8N1AtTheRateAskedAndExclusive() {
    Pty pty;
    asio::io_context io;
    Received received;
    auto transport = Make(io, "serial:" + pty.path + "?baud=115200", &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());

    termios settings{};
    QCOMPARE(::tcgetattr(pty.slave_keepalive, &settings), 0);
    QCOMPARE(::cfgetospeed(&settings), static_cast<speed_t>(B115200));
    QCOMPARE(settings.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    QCOMPARE(settings.c_cflag & (PARENB | CSTOPB | CRTSCTS), tcflag_t{0});
    QCOMPARE(settings.c_iflag & (IXON | IXOFF | ICRNL | INLCR | ISTRIP), tcflag_t{0});
    QCOMPARE(settings.c_lflag & (ICANON | ECHO | ISIG), tcflag_t{0});
    QCOMPARE(settings.c_oflag & OPOST, tcflag_t{0});
    // TIOCEXCL: nobody else (but root) can open the line while we hold it.
    int exclusive = 0;
    QCOMPARE(::ioctl(pty.slave_keepalive, TIOCGEXCL, &exclusive), 0);
    QVERIFY(exclusive != 0);
  }

  void closedMasterIsAClosedPort() {
    Pty pty;
    asio::io_context io;
    Received received;
    auto transport = Make(io, "serial:" + pty.path, &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    ::close(pty.slave_keepalive);
    pty.slave_keepalive = -1;
    pty.CloseMaster();  // the emulator exits
    QVERIFY(RunUntil(io, [&] { return !received.closed.empty(); }));
    QCOMPARE(received.closed.size(), std::size_t{1});
    QVERIFY2(received.closed[0].find("serial:" + pty.path + ": ") == 0, received.closed[0].c_str());
    QVERIFY(!transport->is_open());
    // The pty is gone: reopening fails and says which path.
    QVERIFY(!transport->Open(&error));
    QVERIFY2(error.find("serial:" + pty.path + ": cannot open: ") == 0, error.c_str());
  }

  void missingDeviceIsNamed() {
    asio::io_context io;
    Received received;
    auto transport = Make(io, "serial:/dev/bps-no-such-port", &received);
    std::string error;
    QVERIFY(!transport->Open(&error));
    QCOMPARE(error,
             std::string("serial:/dev/bps-no-such-port: cannot open: No such file or directory"));
  }

  void closeMeansSilence() {
    Pty pty;
    asio::io_context io;
    Received received;
    auto transport = Make(io, "serial:" + pty.path, &received);
    std::string error;
    QVERIFY2(transport->Open(&error), error.c_str());
    const std::uint8_t byte = 0x42;
    QCOMPARE(::write(pty.master, &byte, 1), ssize_t{1});
    transport->Close();
    transport->Close();
    io.restart();
    io.run_for(std::chrono::milliseconds(50));
    QVERIFY(received.bytes.empty());
    QVERIFY(received.closed.empty());
  }

  void listedPortsAreCharacterDevices() {
    // On this machine the list may well be empty; whatever it lists must be a real tty node.
    for (const std::string& path : ListSerialPorts()) {
      struct stat info {};
      QVERIFY2(::stat(path.c_str(), &info) == 0, path.c_str());
      QVERIFY2(S_ISCHR(info.st_mode), path.c_str());
    }
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::SerialTransportTest)
#include "serial_transport_test.moc"
