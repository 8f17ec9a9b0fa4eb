// LinkClient over a real pseudo-terminal (the serial transport on the slave, the real
// DeviceCore on the master, link_client_fake_device.h): the handshake and commands on a byte
// stream, the e-stop re-sent until acknowledged, and the master's closing seen as a closed
// port at once (not after the 300 ms silence), with the path in the message.

#include <QTest>

#include <chrono>
#include <functional>
#include <thread>

#include "link/host/link_client.h"
#include "link_client_fake_device.h"

namespace bps::link {
namespace {

using testing::FakeDevice;
using namespace std::chrono_literals;

// Safety bound only (see link_client_test.cpp).
bool WaitFor(const std::function<bool()>& done, std::chrono::milliseconds bound = 5s) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

}  // namespace

class LinkClientPtyTest : public QObject {
  Q_OBJECT

 private slots:
  void handshakeAndCommandsOverAPty() {
    FakeDevice device(FakeDevice::Wire::kPty);
    LinkClient client;
    client.Connect(device.address());
    std::string error;
    QVERIFY2(client.WaitConnected(5s, &error), error.c_str());
    QCOMPARE(client.health().session_id,
             device.With([](const DeviceCore& c) { return c.session_id(); }));
    QVERIFY(client.health().address.find("serial:/dev/pts/") == 0);
    device.DropOutgoingAck(MessageType::kEnable, 1);
    const CommandResult enabled = client.EnableSync();
    QVERIFY2(enabled.ok(), enabled.error.c_str());
    QCOMPARE(device.arrived(MessageType::kEnable), 2);
    // Telemetry streams in (25 frames/s while ready) and is delivered whole.
    std::atomic<int> frames{0};
    const int id = client.AddTelemetryHandler([&](const Telemetry& t) {
      if (t.count >= 1 && t.state == DeviceState::kReady) ++frames;
    });
    QVERIFY(WaitFor([&] { return frames >= 5; }));
    client.RemoveHandler(id);
    QCOMPARE(client.health().crc_errors, std::uint64_t{0});
    QCOMPARE(client.health().truncated, std::uint64_t{0});
  }

  void theEStopIsResentOverAPty() {
    FakeDevice device(FakeDevice::Wire::kPty);
    LinkClient client;
    client.Connect(device.address());
    std::string error;
    QVERIFY2(client.WaitConnected(5s, &error), error.c_str());
    QVERIFY(client.EnableSync().ok());
    device.DropIncoming(MessageType::kEmergencyStop, 2);
    client.EmergencyStop();
    QVERIFY(WaitFor([&] { return !client.health().estop_pending; }));
    QCOMPARE(device.state(), DeviceState::kEStopped);
    QVERIFY(device.arrived(MessageType::kEmergencyStop) >= 3);
    QCOMPARE(device.torque_ticks_after_estop(), 0);
  }

  void aClosedPortIsALostLink() {
    FakeDevice device(FakeDevice::Wire::kPty);
    LinkClient::Options options;
    options.link_loss_ms = 10000;  // so that only the closed port can explain a loss
    LinkClient client(options);
    client.Connect(device.address());
    std::string error;
    QVERIFY2(client.WaitConnected(5s, &error), error.c_str());
    const std::string path = device.address().device;
    device.ClosePty();  // the emulator exits
    QVERIFY(WaitFor([&] { return client.health().link == LinkState::kLost; }));
    const std::string reason = client.health().last_error;
    QVERIFY2(reason.find("link lost: serial:" + path + ": ") == 0, reason.c_str());
    // The pty is gone for good: the reconnection attempts say so, and keep trying.
    QVERIFY(WaitFor([&] {
      return client.health().last_error.find("serial:" + path + ": cannot open") == 0;
    }));
    QCOMPARE(client.health().link, LinkState::kLost);
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::LinkClientPtyTest)
#include "link_client_pty_test.moc"
