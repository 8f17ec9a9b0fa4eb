// LinkClient against the real DeviceCore over real UDP on 127.0.0.1 (link_client_fake_device.h):
// the handshake, heartbeats that keep the device's watchdog quiet, link loss and reconnection,
// commands resent after a lost frame or Ack, the e-stop re-sent until acknowledged, a second
// host refused, forged frames dropped, loss counted from sequence gaps, and the GUI's use:
// EmergencyStop() returns at once even with the I/O thread busy or the link down.
//
// Waits are for events, with safety bounds of seconds that only keep a broken client from
// hanging the suite (the events themselves take milliseconds); nothing asserts a duration.

#include <QTest>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "link/host/link_client.h"
#include "link_client_fake_device.h"

namespace bps::link {
namespace {

using testing::FakeDevice;
using namespace std::chrono_literals;

bool WaitFor(const std::function<bool()>& done, std::chrono::milliseconds bound = 5s) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

bool Connect(LinkClient& client, FakeDevice& device) {
  client.Connect(device.address());
  std::string error;
  const bool ok = client.WaitConnected(5s, &error);
  if (!ok) qWarning("%s", error.c_str());
  return ok;
}

}  // namespace

class LinkClientTest : public QObject {
  Q_OBJECT

 private slots:
  void handshakeGivesSessionAndLimits() {
    DeviceConfig config;
    config.device_name = "test-pantograph";
    config.limits.torque_limit = 0.75;
    FakeDevice device(FakeDevice::Wire::kUdp, config);
    LinkClient client;
    QCOMPARE(client.health().link, LinkState::kDisconnected);
    QVERIFY(Connect(client, device));
    const LinkHealth health = client.health();
    QCOMPARE(health.link, LinkState::kConnected);
    QVERIFY(health.session_id != 0);
    QCOMPARE(health.session_id, device.With([](const DeviceCore& c) { return c.session_id(); }));
    QCOMPARE(health.device_name, std::string("test-pantograph"));
    QCOMPARE(health.limits.torque_limit, 0.75);
    QCOMPARE(health.limits.watchdog_ms, config.limits.watchdog_ms);
    QVERIFY(health.capabilities & kCapPlainPd);
    QCOMPARE(health.address, device.address().ToString());
    QVERIFY(health.last_error.empty());
    // Heartbeats both ways within a few periods: the round trip is measured.
    QVERIFY(WaitFor([&] { return client.health().rtt_ms > 0.0; }));
    QVERIFY(WaitFor([&] { return client.health().frames_per_second_in > 0.0; }));
    QVERIFY(client.health().frames_per_second_out > 0.0);
    qInfo("rtt %.3f ms (upper bound), in %.0f frames/s, out %.0f frames/s",
          client.health().rtt_ms, client.health().frames_per_second_in,
          client.health().frames_per_second_out);
  }

  void heartbeatsKeepTheWatchdogQuiet() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    // 3 s of motors on with the default 100 ms watchdog: 30 watchdog periods.
    std::this_thread::sleep_for(3s);
    QCOMPARE(device.state(), DeviceState::kReady);
    QCOMPARE(device.With([](const DeviceCore& c) { return c.counters().watchdog_trips; }),
             std::uint64_t{0});
    QCOMPARE(device.With([](const DeviceCore& c) { return c.counters().sessions_expired; }),
             std::uint64_t{0});
    QCOMPARE(client.health().device_state, DeviceState::kReady);
    // The watchdog is live: without our heartbeats it trips.
    client.Disconnect();
    QVERIFY(WaitFor([&] { return device.state() == DeviceState::kFaulted; }));
    QCOMPARE(device.With([](const DeviceCore& c) { return c.fault(); }), FaultCause::kWatchdog);
  }

  void linkLossIsDetectedAndTheClientReconnects() {
    FakeDevice device;
    std::vector<LinkState> seen;  // before the client: its handler may run until it is gone
    std::mutex seen_mutex;
    LinkClient client;
    QVERIFY(Connect(client, device));
    const std::uint32_t first_session = client.health().session_id;
    client.AddHealthHandler([&](const LinkHealth& h) {
      std::lock_guard lock(seen_mutex);
      if (seen.empty() || seen.back() != h.link) seen.push_back(h.link);
    });
    device.SetSilent(true);  // the cable is pulled
    QVERIFY(WaitFor([&] { return client.health().link == LinkState::kLost; }));
    QVERIFY2(client.health().last_error.find("link lost: no frame from the device for 300 ms") == 0,
             client.health().last_error.c_str());
    QCOMPARE(client.health().session_id, std::uint32_t{0});
    // A command meanwhile fails at once, saying why.
    const CommandResult refused = client.EnableSync();
    QVERIFY(!refused.acknowledged);
    QVERIFY2(refused.error.find("not connected (lost)") == 0, refused.error.c_str());

    device.SetSilent(false);  // plugged back in
    QVERIFY(WaitFor([&] { return client.health().link == LinkState::kConnected; }));
    const LinkHealth health = client.health();
    QCOMPARE(health.reconnects, std::uint64_t{1});
    QVERIFY(health.session_id != 0 && health.session_id != first_session);
    QCOMPARE(health.session_id, device.With([](const DeviceCore& c) { return c.session_id(); }));
    QVERIFY(client.EnableSync().ok());  // and it commands the device again
    std::lock_guard lock(seen_mutex);
    QCOMPARE(seen, (std::vector<LinkState>{LinkState::kLost, LinkState::kConnected}));
  }

  void aCommandIsResentAfterItsAckIsLost() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    device.DropOutgoingAck(MessageType::kEnable, 1);
    const CommandResult result = client.EnableSync();
    // The resent Enable finds the device ready (the first one did it): that is success.
    QVERIFY2(result.ok(), result.error.c_str());
    QCOMPARE(result.state, DeviceState::kReady);
    QCOMPARE(device.arrived(MessageType::kEnable), 2);
    QCOMPARE(device.state(), DeviceState::kReady);
  }

  void aCommandIsResentAfterItIsLost() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    device.DropIncoming(MessageType::kSetGains, 2);
    SetGains gains;
    gains.kp_x = gains.kp_y = 100.0;
    gains.kd_x = gains.kd_y = 5.0;
    const CommandResult result = client.SetGainsSync(gains);
    QVERIFY2(result.ok(), result.error.c_str());
    QVERIFY(result.flags & kFlagGainsSet);
    QCOMPARE(device.arrived(MessageType::kSetGains), 3);
  }

  void aCommandGivesUpAfterItsAttempts() {
    FakeDevice device;
    LinkClient::Options options;
    options.command_attempts = 3;
    LinkClient client(options);
    QVERIFY(Connect(client, device));
    device.DropIncoming(MessageType::kSetGains, 3);
    const CommandResult result = client.SetGainsSync(SetGains());
    QVERIFY(!result.acknowledged);
    QCOMPARE(result.error, std::string("no answer to set_gains after 3 attempts"));
    QCOMPARE(device.arrived(MessageType::kSetGains), 3);
    // The queue moves on: the next command goes through.
    QVERIFY(client.SetGainsSync(SetGains()).ok());
  }

  void aRefusalIsReportedNotRetried() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    const CommandResult result = client.HomeSync();  // idle: Home needs the motors on
    QVERIFY(result.acknowledged);
    QCOMPARE(result.result, AckResult::kWrongState);
    QVERIFY(!result.ok());
    QCOMPARE(result.error, std::string("home refused: wrong_state (device idle)"));
    QCOMPARE(device.arrived(MessageType::kHome), 1);
  }

  void aStartEpisodeWhoseAckIsLostStillStarts() {
    FakeDevice device;
    std::atomic<int> episode_telemetry{0};
    LinkClient client;
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    QVERIFY(client.HomeSync().ok());
    QVERIFY(WaitFor([&] { return (client.health().flags & kFlagHomed) != 0; }));
    QVERIFY(client.SetGainsSync(SetGains()).ok());
    client.AddTelemetryHandler([&](const Telemetry& t) {
      if (t.episode_id == 7) ++episode_telemetry;
    });
    device.DropOutgoingAck(MessageType::kStartEpisode, 1);
    StartEpisode start;
    start.episode_id = 7;
    start.ticks = 2000;
    const CommandResult result = client.StartEpisodeSync(start);
    // The resend is refused (the device is running), but running episode 7: started.
    QVERIFY2(result.ok(), result.error.c_str());
    QCOMPARE(device.arrived(MessageType::kStartEpisode), 2);
    QVERIFY(episode_telemetry > 0);
    QVERIFY(client.StopEpisodeSync(7).ok());
  }

  void anEpisodeStreamsItsTelemetryAndEnds() {
    FakeDevice device;
    std::mutex mutex;
    std::vector<std::uint32_t> ticks;  // every episode sample's tick, in arrival order
    std::vector<EpisodeEnd> ends;
    LinkClient client;
    QVERIFY(Connect(client, device));
    client.AddTelemetryHandler([&](const Telemetry& t) {
      std::lock_guard lock(mutex);
      if (t.episode_id == 3)
        for (int k = 0; k < t.count; ++k) ticks.push_back(t.first_tick + k);
    });
    client.AddEpisodeEndHandler([&](const EpisodeEnd& end) {
      std::lock_guard lock(mutex);
      ends.push_back(end);
    });
    QVERIFY(client.EnableSync().ok());
    QVERIFY(client.HomeSync().ok());
    QVERIFY(WaitFor([&] { return (client.health().flags & kFlagHomed) != 0; }));
    QVERIFY(client.SetGainsSync(SetGains()).ok());
    StartEpisode start;
    start.episode_id = 3;
    start.ticks = 250;
    QVERIFY(client.StartEpisodeSync(start).ok());
    QVERIFY(WaitFor([&] {
      std::lock_guard lock(mutex);
      return !ends.empty();
    }));
    std::lock_guard lock(mutex);
    QCOMPARE(ends.size(), std::size_t{1});
    QCOMPARE(ends[0].episode_id, std::uint32_t{3});
    QCOMPARE(ends[0].result, EpisodeResult::kCompleted);
    QCOMPARE(ends[0].ticks_run, std::uint32_t{250});
    // Every tick once, in order, on a lossless loopback.
    QCOMPARE(ticks.size(), std::size_t{250});
    for (std::size_t i = 0; i < ticks.size(); ++i) QCOMPARE(ticks[i], std::uint32_t(i + 1));
  }

  void theStatusRequestIsAnsweredByStatus() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    device.DropIncoming(MessageType::kStatusRequest, 1);
    std::promise<CommandResult> answered;
    client.RequestStatus([&](const CommandResult& r) { answered.set_value(r); });
    auto future = answered.get_future();
    QVERIFY(future.wait_for(5s) == std::future_status::ready);
    const CommandResult result = future.get();
    QVERIFY2(result.ok(), result.error.c_str());
    QCOMPARE(result.state, DeviceState::kReady);
    QVERIFY(result.flags & kFlagMotorsEnabled);
    QCOMPARE(device.arrived(MessageType::kStatusRequest), 2);
  }

  void theHeartbeatKeepsUpWithAShortWatchdog() {
    // A device with a 40 ms watchdog: 20 ms heartbeats would leave one loss of margin, so the
    // client heartbeats every 10 ms (a quarter of it) once the handshake has told it.
    DeviceConfig config;
    config.limits.watchdog_ms = 40;
    FakeDevice device(FakeDevice::Wire::kUdp, config);
    LinkClient client;
    QVERIFY(Connect(client, device));
    const int before = device.arrived(MessageType::kHeartbeat);
    const auto start = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(1s);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int heartbeats = device.arrived(MessageType::kHeartbeat) - before;
    qInfo("%d heartbeats in %.2f s", heartbeats, seconds);
    // At 20 ms the client could not send more than 1 + seconds / 0.020 of them; at 10 ms it
    // sends about twice that. The margin between allows for timer slips on a loaded machine.
    QVERIFY2(heartbeats > 1.3 * (1.0 + seconds / 0.020), std::to_string(heartbeats).c_str());
  }

  void theEStopIsResentUntilAcknowledged() {
    FakeDevice device;
    std::mutex mutex;
    int acknowledgements = 0;
    double latency_ms = 0.0;
    LinkClient client;
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    client.OnEmergencyStopAcknowledged([&](auto requested, auto acknowledged) {
      std::lock_guard lock(mutex);
      ++acknowledgements;
      latency_ms = std::chrono::duration<double, std::milli>(acknowledged - requested).count();
    });
    device.DropIncoming(MessageType::kEmergencyStop, 3);
    device.DropOutgoingAck(MessageType::kEmergencyStop, 2);
    client.EmergencyStop();
    QVERIFY(client.health().estop_pending);  // at once, before any answer
    QVERIFY(WaitFor([&] { return !client.health().estop_pending; }));
    QCOMPARE(device.state(), DeviceState::kEStopped);
    QCOMPARE(client.health().device_state, DeviceState::kEStopped);
    // Three frames lost on the way in, two Acks on the way out: at least six sent.
    QVERIFY(device.arrived(MessageType::kEmergencyStop) >= 6);
    std::this_thread::sleep_for(50ms);  // resends would still be arriving
    const int arrived = device.arrived(MessageType::kEmergencyStop);
    std::this_thread::sleep_for(50ms);
    QCOMPARE(device.arrived(MessageType::kEmergencyStop), arrived);  // it stopped resending
    QCOMPARE(device.torque_ticks_after_estop(), 0);
    std::lock_guard lock(mutex);
    QCOMPARE(acknowledgements, 1);
    // Five frames lost before the one that counted, one per 5 ms resend: >= 25 ms is logic,
    // not timing.
    QVERIFY(latency_ms >= 5 * 5.0);
    qInfo("e-stop latency with 5 frames lost: %.1f ms", latency_ms);
  }

  void theEStopNeverWaitsForTheIoThread() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    // A handler that holds the I/O thread until released (a GUI slot gone astray, say).
    std::mutex mutex;
    std::condition_variable changed;
    bool blocked = false, release = false;
    const int id = client.AddTelemetryHandler([&](const Telemetry&) {
      std::unique_lock lock(mutex);
      if (release) return;
      blocked = true;
      changed.notify_all();
      changed.wait(lock, [&] { return release; });
    });
    {
      std::unique_lock lock(mutex);
      QVERIFY(changed.wait_for(lock, 5s, [&] { return blocked; }));
    }
    // The I/O thread is stuck in the handler now. EmergencyStop() and health() must return.
    auto call = std::async(std::launch::async, [&] {
      client.EmergencyStop();
      return client.health().estop_pending;
    });
    QVERIFY(call.wait_for(5s) == std::future_status::ready);
    QVERIFY(call.get());
    {
      std::lock_guard lock(mutex);
      release = true;
    }
    changed.notify_all();
    client.RemoveHandler(id);
    QVERIFY(WaitFor([&] { return !client.health().estop_pending; }));
    QCOMPARE(device.state(), DeviceState::kEStopped);
  }

  void theEStopWaitsForTheLinkAndGoesOutWhenItIsBack() {
    FakeDevice device;
    device.SetSilent(true);  // nothing answers yet
    LinkClient client;
    client.Connect(device.address());
    auto call = std::async(std::launch::async, [&] { client.EmergencyStop(); });
    QVERIFY(call.wait_for(5s) == std::future_status::ready);  // returned with the link down
    QVERIFY(client.health().estop_pending);
    QVERIFY(client.health().link != LinkState::kConnected);
    device.SetSilent(false);
    QVERIFY(WaitFor([&] { return client.health().link == LinkState::kConnected; }));
    QVERIFY(WaitFor([&] { return !client.health().estop_pending; }));
    QCOMPARE(device.state(), DeviceState::kEStopped);
  }

  void aSecondHostIsRefused() {
    FakeDevice device;
    LinkClient first, second;
    QVERIFY(Connect(first, device));
    QVERIFY(first.EnableSync().ok());
    second.Connect(device.address());
    std::string error;
    QVERIFY(!second.WaitConnected(1s, &error));
    QCOMPARE(second.health().link, LinkState::kRefused);
    QVERIFY2(error.find("the device is busy: another host holds it") != std::string::npos,
             error.c_str());
    // Its commands go nowhere; the first host's session is untouched.
    QVERIFY(!second.DisableSync().acknowledged);
    QCOMPARE(device.state(), DeviceState::kReady);
    QCOMPARE(first.health().link, LinkState::kConnected);
    QCOMPARE(first.health().session_id,
             device.With([](const DeviceCore& c) { return c.session_id(); }));
  }

  void forgedAndReplayedFramesAreDropped() {
    FakeDevice device;
    LinkClient client;
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    const std::uint32_t session = client.health().session_id;
    const std::uint64_t drops_before = client.health().other_drops;
    // Heartbeats that claim an e-stopped device: one with another session id, one replaying
    // sequence number 1 of ours.
    Heartbeat forged;
    forged.state = DeviceState::kEStopped;
    std::uint8_t frame[kMaxFrameSize];
    std::size_t size = EncodeMessage(forged, session + 1, 1000000, frame, sizeof frame);
    device.InjectToHost(frame, size);
    size = EncodeMessage(forged, session, 1, frame, sizeof frame);
    device.InjectToHost(frame, size);
    // Garbage and a frame with a broken CRC.
    const std::uint8_t noise[] = {0x00, 0xA5, 0x13, 0x37, 0xFF};
    device.InjectToHost(noise, sizeof noise);
    size = EncodeMessage(forged, session, 1000001, frame, sizeof frame);
    frame[size - 1] ^= 0xFF;
    device.InjectToHost(frame, size);
    QVERIFY(WaitFor([&] { return client.health().other_drops >= drops_before + 2; }));
    QVERIFY(WaitFor([&] { return client.health().crc_errors >= 1; }));
    std::this_thread::sleep_for(100ms);  // a few real heartbeats later
    QCOMPARE(client.health().other_drops, drops_before + 2);
    QCOMPARE(client.health().device_state, DeviceState::kReady);
    QCOMPARE(client.health().link, LinkState::kConnected);
  }

  void lossIsCountedFromSequenceGaps() {
    FakeDevice device;
    LinkClient::Options options;
    options.link_loss_ms = 1000;  // every 4th frame lost must not look like a dead link
    LinkClient client(options);
    QVERIFY(Connect(client, device));
    QVERIFY(client.EnableSync().ok());
    device.DropEveryNthOutgoing(4);
    // The loss window is 5 s; after 6 s it holds only the lossy stream (45 frames/s: ~270).
    std::this_thread::sleep_for(6s);
    const double loss = client.health().loss_percent;
    qInfo("loss with every 4th device frame dropped: %.2f %%", loss);
    // 25 % exactly but for the window's two edges, at most one 4-frame cycle each, out of
    // well over 100 frames even on a loaded machine: +-3 points.
    QVERIFY2(std::abs(loss - 25.0) < 3.0, std::to_string(loss).c_str());
    device.DropEveryNthOutgoing(0);
  }

  void blockingCallsRefuseTheIoThreadAndTheDisconnected() {
    std::promise<CommandResult> from_handler;
    std::atomic<bool> once{false};
    LinkClient client;
    const CommandResult result = client.EnableSync();
    QVERIFY(!result.acknowledged);
    QCOMPARE(result.error, std::string("not connected (disconnected)"));
    std::string error;
    QVERIFY(!client.WaitConnected(10ms, &error));
    QVERIFY2(error.find("no answer from the device (not connecting)") == 0, error.c_str());

    FakeDevice device;
    QVERIFY(Connect(client, device));
    client.AddTelemetryHandler([&](const Telemetry&) {
      if (!once.exchange(true)) from_handler.set_value(client.EnableSync());
    });
    auto future = from_handler.get_future();
    QVERIFY(future.wait_for(5s) == std::future_status::ready);
    QCOMPARE(future.get().error,
             std::string("a blocking command was called on the link's own I/O thread"));
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::LinkClientTest)
#include "link_client_test.moc"
