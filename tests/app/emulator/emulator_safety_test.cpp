// "What must never happen", against the real emulator process over real UDP on loopback and a
// real pseudo-terminal: a second client commands the device; torques stay on past the
// watchdog; anything moves after an e-stop before ClearFault and Enable; a corrupt, truncated,
// replayed or random frame is acted on or crashes the device.

#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "emulator_rig.h"
#include "link/protocol/payload_codec.h"
#include "plants/pantograph/pantograph.h"
#include "rollout/random.h"

namespace bps::test {
namespace {

using link::AckResult;
using link::DeviceState;
using link::MessageType;

bool TorqueZero(const link::TelemetrySample& s) {
  return s.tau1 == 0.0f && s.tau2 == 0.0f && (s.flags & link::kFlagTorqueZero) != 0;
}

void AddLines() {
  QTest::addColumn<QString>("line");
  QTest::newRow("udp") << QString("udp");
  QTest::newRow("pty") << QString("pty");
}

}  // namespace

class EmulatorSafetyTest : public QObject {
  Q_OBJECT

 private slots:
  void secondClientCannotCommand_data() { AddLines(); }
  void secondClientCannotCommand();
  void watchdogZeroesTorques_data() { AddLines(); }
  void watchdogZeroesTorques();
  void emergencyStopLatches_data() { AddLines(); }
  void emergencyStopLatches();
  void badFramesAreNeverActedOn_data() { AddLines(); }
  void badFramesAreNeverActedOn();
};

void EmulatorSafetyTest::secondClientCannotCommand() {
  QFETCH(QString, line);
  EmulatorRig rig;
  QString error;
  QVERIFY2(StartRig(rig, line, {"--quiet"}, &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  QCOMPARE(CommandRetry(host, Chapter6Gains())->result, AckResult::kOk);
  const std::uint32_t session = host.session_id();

  // The intruder: over UDP another socket (another peer); over the pty, whoever else writes on
  // the line, which the device cannot tell from its host by address, so it is recognised by
  // the session id alone: frames without it, or with a wrong one.
  std::unique_ptr<EmulatorClient> other;
  if (line == "udp") {
    other = ConnectAnother(rig, &error);
    QVERIFY2(other, qPrintable(error));
    QVERIFY(!other->Handshake(1000));
    QVERIFY(!other->errors().empty());
    QCOMPARE(other->errors().back().code, link::ErrorCode::kBusy);
    QCOMPARE(other->session_id(), 0u);
  }
  // Every command, with no session, a wrong one, and (UDP) the host's own session id and
  // sequence numbers far ahead of the host's, as a spoofer that sniffed them would.
  const std::vector<std::uint32_t> sessions =
      line == "udp" ? std::vector<std::uint32_t>{0u, session + 1, session}
                    : std::vector<std::uint32_t>{0u, session + 1, session ^ 0x80000000u};
  const MessageType commands[] = {MessageType::kDisable, MessageType::kEmergencyStop,
                                  MessageType::kHome, MessageType::kClearFault,
                                  MessageType::kEnable};
  std::vector<std::uint32_t> intruder_sequences;
  EmulatorClient& sender = other ? *other : host;
  const std::uint32_t host_next = host.next_sequence();
  for (const std::uint32_t id : sessions) {
    sender.set_session_id(id);
    sender.set_sequence(host_next + 1000);
    sender.set_heartbeats(false);
    for (const MessageType type : commands) intruder_sequences.push_back(sender.SendEmpty(type));
    intruder_sequences.push_back(sender.Send(Episode(7, 1000)));
    link::SetGains wild = Chapter6Gains();
    wild.kp_x = -1e6;
    intruder_sequences.push_back(sender.Send(wild));
  }
  if (!other) {  // the pty: the host carries on with its own session and sequence numbers
    host.set_session_id(session);
    host.set_sequence(host_next);
    host.set_heartbeats(true);
  }
  // The host keeps its heartbeats going meanwhile (a pause of 100 ms would be the watchdog).
  host.PumpUntil(
      [&] {
        if (other) other->Poll();
        return false;
      },
      300);
  // Nothing the intruder sent was acknowledged, to anyone, and the device is as it was.
  for (const link::Ack& ack : host.acks())
    QVERIFY2(std::find(intruder_sequences.begin(), intruder_sequences.end(),
                       ack.acked_sequence) == intruder_sequences.end() ||
                 ack.acked_sequence < host_next,
             "an intruder's frame was acknowledged");
  if (other) QVERIFY(other->acks().empty());
  const auto status = host.RequestStatus();
  QVERIFY(status);
  QCOMPARE(status->state, DeviceState::kReady);
  QCOMPARE(status->fault, link::FaultCause::kNone);
  QVERIFY(status->flags & link::kFlagHomed);
  QVERIFY(status->flags & link::kFlagGainsSet);
  QVERIFY(status->flags & link::kFlagMotorsEnabled);
  // And the host still commands it.
  QCOMPARE(CommandRetry(host, Episode(1, 200))->result, AckResult::kOk);
  QVERIFY(host.PumpUntil([&] { return !host.episode_ends().empty(); }, 5000));
  QCOMPARE(host.episode_ends().back().result, link::EpisodeResult::kCompleted);
  QCOMPARE(rig.emulator.Stop(), 0);
}

void EmulatorSafetyTest::watchdogZeroesTorques() {
  QFETCH(QString, line);
  EmulatorRig rig;
  QString error;
  // Not --quiet: the test reads the emulator's state-transition log for the fault's time.
  QVERIFY2(StartRig(rig, line, {}, &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  QCOMPARE(CommandRetry(host, Chapter6Gains())->result, AckResult::kOk);
  QCOMPARE(CommandRetry(host, Episode(1, 10000))->result, AckResult::kOk);
  host.ClearSamples();
  host.Pump(300);
  // The host falls silent while the motors are on.
  host.set_heartbeats(false);
  const std::uint64_t silent_from = host.last_send_us();
  host.Pump(600);

  const std::uint64_t watchdog_us = 100000;
  // The device faults at the first tick at least watchdog_ms after the last valid frame it
  // received (which arrived after we sent it). Upper margin 50 ms: the emulator's loop and
  // this process share two loaded cores; the device checks every tick, so on an idle machine
  // the trip comes within 1-2 ms.
  const std::uint64_t margin_us = 50000;
  const auto faulted_at = rig.emulator.TransitionTimes("faulted");
  QVERIFY2(faulted_at.size() == 1, qPrintable(rig.emulator.StandardError()));
  const std::uint64_t trip = faulted_at.front();
  QVERIFY2(trip >= silent_from + watchdog_us - 1000,  // 1 ms: the tick's granularity
           qPrintable(QString("tripped %1 us after the last frame").arg(trip - silent_from)));
  QVERIFY2(trip <= silent_from + watchdog_us + margin_us,
           qPrintable(QString("tripped %1 us after the last frame").arg(trip - silent_from)));
  qInfo("watchdog (100 ms) tripped %.1f ms after the host's last frame",
        static_cast<double>(trip - silent_from) / 1000.0);
  // Not before: while the host was silent but within the watchdog time the episode ran on
  // with torques on (telemetry flows to the session's host until the session expires with
  // the trip). The last episode sample we get is within 20 ms of the watchdog time: samples
  // go 10 to a frame and the partial frame at the trip is never sent, and a sample's time is
  // its frame's plus 1 ms per sample (loop jitter).
  std::uint64_t last_running_us = 0;
  for (const ReceivedSample& s : host.samples()) {
    if (s.tick == 0) {
      QVERIFY2(TorqueZero(s.sample), "a torque on outside the episode after the silence");
      continue;
    }
    QCOMPARE(s.state, DeviceState::kRunning);
    QVERIFY2(!TorqueZero(s.sample), qPrintable(QString("tick %1: torques zero").arg(s.tick)));
    last_running_us = std::max(last_running_us, s.device_time_us);
  }
  QVERIFY2(last_running_us + 20000 >= silent_from + watchdog_us,
           qPrintable(QString("the last episode sample came %1 us into the silence")
                          .arg(static_cast<long long>(last_running_us - silent_from))));

  // A new session (the old one expired with the watchdog) finds the device faulted, torques
  // zero, and it stays so without a ClearFault.
  host.set_heartbeats(true);
  QVERIFY(host.Handshake(1000) || host.Handshake(1000));
  const auto status = host.RequestStatus();
  QVERIFY(status);
  QCOMPARE(status->state, DeviceState::kFaulted);
  QCOMPARE(status->fault, link::FaultCause::kWatchdog);
  QVERIFY(status->flags & link::kFlagTorqueZero);
  QVERIFY(status->watchdog_trips >= 1);
  host.ClearSamples();
  host.Pump(300);
  QVERIFY(!host.samples().empty());
  for (const ReceivedSample& s : host.samples()) QVERIFY(TorqueZero(s.sample));
  QCOMPARE(rig.emulator.Stop(), 0);
}

void EmulatorSafetyTest::emergencyStopLatches() {
  QFETCH(QString, line);
  EmulatorRig rig;
  QString error;
  QVERIFY2(StartRig(rig, line, {"--quiet"}, &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  QCOMPARE(CommandRetry(host, Chapter6Gains())->result, AckResult::kOk);
  QCOMPARE(CommandRetry(host, Episode(1, 10000))->result, AckResult::kOk);
  host.Pump(700);  // mid-circle: the robot moves at about 50 mm/s
  const auto estop = CommandEmptyRetry(host, MessageType::kEmergencyStop);
  QVERIFY(estop);
  QCOMPARE(estop->result, AckResult::kOk);
  QCOMPARE(estop->state, DeviceState::kEStopped);
  QVERIFY(estop->flags & link::kFlagTorqueZero);
  QVERIFY(host.PumpUntil([&] { return !host.episode_ends().empty(); }, 1000));
  QCOMPARE(host.episode_ends().back().result, link::EpisodeResult::kAborted);
  QCOMPARE(host.episode_ends().back().cause, link::FaultCause::kEmergencyStop);

  // While latched, every command but ClearFault is refused and changes nothing.
  host.ClearSamples();
  const MessageType refused[] = {MessageType::kEnable, MessageType::kHome,
                                 MessageType::kDisable};
  for (const MessageType type : refused) {
    const auto ack = CommandEmptyRetry(host, type);
    QVERIFY(ack);
    QCOMPARE(ack->result, AckResult::kWrongState);
    QCOMPARE(ack->state, DeviceState::kEStopped);
  }
  for (const auto& ack : {CommandRetry(host, Chapter6Gains()), CommandRetry(host, Episode(2, 100)),
                          CommandRetry(host, link::StopEpisode{1})}) {
    QVERIFY(ack);
    QVERIFY(ack->result != AckResult::kOk);
    QCOMPARE(ack->state, DeviceState::kEStopped);
  }
  host.Pump(1000);

  // Nothing moves it: torques zero in every sample, and the measured motion is the plant's
  // own unactuated coasting (friction only) from the first latched sample, to the noise-free
  // simulation's precision. Tolerance 2e-5 rad: the telemetry's float32 state (1e-7 rad, 1e-7
  // relative in the rates) integrated over a second; a torque of 1e-3 N m for 0.1 s would
  // move the robot by ~2e-3 rad.
  const auto& samples = host.samples();
  QVERIFY(samples.size() >= 10);  // 25 Hz for over a second
  PantographParameters p;  // the emulator's default plant, as MakeDeviceSetup builds it
  p.control_law = PantographControlLaw::kPlainPd;
  p.workspace_x_min = -0.11;
  p.workspace_x_max = 0.11;
  p.workspace_y_min = -0.17;
  p.workspace_y_max = 0.33;
  const PantographPlant plant(p);
  const ReceivedSample& first = samples.front();
  // Still coasting from the circle (the check below is not of a robot at rest).
  QVERIFY(std::max(std::abs(first.sample.q1_dot), std::abs(first.sample.q2_dot)) > 0.01f);
  double state[PantographPlant::kStateDim];
  plant.MakeState(first.sample.q1, first.sample.q2, first.sample.q1_dot, first.sample.q2_dot,
                  0.0, state);
  std::vector<std::array<double, 4>> coast;  // (q, q_dot) at each tick after the first sample
  Rng rng(1);
  const double zero[2] = {0.0, 0.0};
  const std::uint64_t span = samples.back().device_time_us - first.device_time_us;
  for (std::uint64_t k = 0; k <= span / 1000 + 5; ++k) {
    coast.push_back({state[PantographPlant::kQ1], state[PantographPlant::kQ2],
                     state[PantographPlant::kQ1Dot], state[PantographPlant::kQ2Dot]});
    double next[PantographPlant::kStateDim];
    plant.Step(state, zero, next, rng);
    std::copy(next, next + PantographPlant::kStateDim, state);
  }
  double worst = 0.0;
  for (const ReceivedSample& s : samples) {
    QCOMPARE(s.state, DeviceState::kEStopped);
    QVERIFY2(TorqueZero(s.sample), "a torque while e-stopped");
    // Which tick a sample is: about its time since the first one in ms, but the loop drops
    // ticks when the machine stalls it for over 10 ms (RealtimeLoop's resync), so up to 150
    // ticks fewer; the tick whose whole state (q and q_dot, the rates scaled by 0.1 s) fits
    // best counts. A torque would leave the unactuated orbit, not slide along it.
    const auto ticks = static_cast<long>((s.device_time_us - first.device_time_us + 500) / 1000);
    double best = 1e9;
    for (long k = std::max(0L, ticks - 150); k <= ticks + 3 && k < static_cast<long>(coast.size());
         ++k)
      best = std::min(best, std::max({std::abs(coast[k][0] - s.sample.q1),
                                      std::abs(coast[k][1] - s.sample.q2),
                                      0.1 * std::abs(coast[k][2] - s.sample.q1_dot),
                                      0.1 * std::abs(coast[k][3] - s.sample.q2_dot)}));
    worst = std::max(worst, best);
  }
  qInfo("after the e-stop: %zu samples over %.2f s, at most %.2g rad off the unactuated plant",
        samples.size(), static_cast<double>(span) * 1e-6, worst);
  QVERIFY2(worst < 2e-5, qPrintable(QString("moved %1 rad off the unactuated plant").arg(worst)));

  // ClearFault: idle, torques still zero; only Enable turns the motors on again.
  const auto clear = CommandEmptyRetry(host, MessageType::kClearFault);
  QVERIFY(clear);
  QCOMPARE(clear->result, AckResult::kOk);
  QCOMPARE(clear->state, DeviceState::kIdle);
  host.ClearSamples();
  host.Pump(300);
  QVERIFY(!host.samples().empty());
  for (const ReceivedSample& s : host.samples()) {
    QCOMPARE(s.state, DeviceState::kIdle);
    QVERIFY(TorqueZero(s.sample));
  }
  const auto enable = CommandEmptyRetry(host, MessageType::kEnable);
  QVERIFY(enable);
  QCOMPARE(enable->result, AckResult::kOk);
  QCOMPARE(enable->state, DeviceState::kReady);
  QCOMPARE(rig.emulator.Stop(), 0);
}

void EmulatorSafetyTest::badFramesAreNeverActedOn() {
  QFETCH(QString, line);
  EmulatorRig rig;
  QString error;
  QVERIFY2(StartRig(rig, line, {"--quiet"}, &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY(host.Handshake(1000) || host.Handshake(1000));
  // Frames to replay later: an Enable, then a Disable, both accepted.
  const std::vector<std::uint8_t> old_enable = host.EmptyFrame(MessageType::kEnable);
  host.SendRaw(old_enable);
  QVERIFY(host.AwaitAck(host.next_sequence() - 1, 1000));
  const std::vector<std::uint8_t> old_disable = host.EmptyFrame(MessageType::kDisable);
  host.SendRaw(old_disable);
  QVERIFY(host.AwaitAck(host.next_sequence() - 1, 1000));
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  QCOMPARE(CommandRetry(host, Chapter6Gains())->result, AckResult::kOk);
  const auto before = host.RequestStatus();
  QVERIFY(before);
  QCOMPARE(before->state, DeviceState::kReady);
  const std::size_t acks_before = host.acks().size();

  // Valid command frames to mutate: each would change the state if it were acted on.
  std::vector<std::vector<std::uint8_t>> templates;
  for (const MessageType type : {MessageType::kEmergencyStop, MessageType::kDisable,
                                 MessageType::kHome})
    templates.push_back(host.EmptyFrame(type));
  templates.push_back(host.Frame(Episode(9, 3000)));
  link::SetGains wild = Chapter6Gains();
  wild.kp_x = -5000.0;
  templates.push_back(host.Frame(wild));
  // Payload sizes that are the right ones for each command type (a malformed frame must
  // differ from them).
  const std::uint8_t payload_types[] = {0x10, 0x11, 0x12, 0x13, 0x14, 0x15, 0x16, 0x19};
  auto right_size = [&](std::uint8_t type) -> std::size_t {
    std::uint8_t out[link::kMaxPayload];
    switch (type) {
      case 0x10: return link::EncodePayload(link::SetGains{}, out, sizeof out);
      case 0x11: return link::EncodePayload(link::StartEpisode{}, out, sizeof out);
      case 0x12: return link::EncodePayload(link::StopEpisode{}, out, sizeof out);
      default: return 0;
    }
  };

  std::mt19937_64 rng(20261216);
  const int kFrames = 6000;  // of each of the six kinds below, 36,000 in all
  int sent = 0;
  std::uint8_t buffer[link::kMaxFrameSize];
  for (int i = 0; i < kFrames; ++i) {
    for (int kind = 0; kind < 6; ++kind) {
      std::vector<std::uint8_t> frame;
      switch (kind) {
        case 0: {  // one byte changed
          frame = templates[rng() % templates.size()];
          frame[rng() % frame.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
          break;
        }
        case 1: {  // truncated
          frame = templates[rng() % templates.size()];
          frame.resize(1 + rng() % (frame.size() - 1));
          break;
        }
        case 2:  // replayed: older sequence numbers than the device has seen
          frame = (rng() % 2) ? old_enable : old_disable;
          break;
        case 3: {  // random bytes, sometimes behind a start marker and version
          frame.resize(1 + rng() % 120);
          for (auto& b : frame) b = static_cast<std::uint8_t>(rng());
          if (rng() % 2 && frame.size() > 3) {
            frame[0] = link::kStartMarker0;
            frame[1] = link::kStartMarker1;
            frame[2] = link::kProtocolVersion;
          }
          break;
        }
        case 4: {  // a valid frame of a random type and payload in a session that is not live
          link::FrameHeader header;
          header.type = static_cast<MessageType>(rng() % 256);
          header.session_id = host.session_id() + 1 + static_cast<std::uint32_t>(rng() % 1000);
          header.sequence = static_cast<std::uint32_t>(rng());
          std::uint8_t payload[64];
          const std::size_t size = rng() % sizeof payload;
          for (std::size_t b = 0; b < size; ++b) payload[b] = static_cast<std::uint8_t>(rng());
          header.payload_size = static_cast<std::uint16_t>(size);
          frame.assign(buffer, buffer + link::EncodeFrame(header, payload, size, buffer,
                                                          sizeof buffer));
          break;
        }
        case 5: {  // the live session and a fresh sequence number, but a malformed payload
          link::FrameHeader header;
          const std::uint8_t type = payload_types[rng() % sizeof payload_types];
          header.type = static_cast<MessageType>(type);
          header.session_id = host.session_id();
          header.sequence = host.next_sequence();
          host.set_sequence(host.next_sequence() + 1);
          std::size_t size = rng() % 80;
          if (size == right_size(type)) ++size;
          std::uint8_t payload[96];
          for (std::size_t b = 0; b < size; ++b) payload[b] = static_cast<std::uint8_t>(rng());
          header.payload_size = static_cast<std::uint16_t>(size);
          frame.assign(buffer, buffer + link::EncodeFrame(header, payload, size, buffer,
                                                          sizeof buffer));
          break;
        }
      }
      host.SendRaw(frame);
      ++sent;
    }
    // Paced at ~60 frames per ms (the emulator reads up to 256 datagrams a tick): a faster
    // flood would overflow the socket's buffer and lose the host's heartbeats with it, which
    // tests the watchdog, not the decoder.
    if (i % 10 == 0) host.Pump(1);
  }
  host.Pump(500);
  QVERIFY(rig.emulator.running());
  // Only real commands were acknowledged: the malformed ones with the live session may be
  // refused with an Error, never with an Ack of kOk that changed anything.
  for (std::size_t i = acks_before; i < host.acks().size(); ++i)
    QVERIFY2(host.acks()[i].result != AckResult::kOk,
             qPrintable(QString("a fuzzed %1 was accepted")
                            .arg(link::MessageTypeName(host.acks()[i].acked_type))));
  QVERIFY(host.episode_ends().empty());
  const auto after = host.RequestStatus();
  QVERIFY2(after, "the device no longer answers");
  QCOMPARE(after->state, before->state);
  QCOMPARE(after->fault, link::FaultCause::kNone);
  QCOMPARE(after->flags & ~link::kFlagTorqueZero & ~link::kFlagTorqueSaturated,
           before->flags & ~link::kFlagTorqueZero & ~link::kFlagTorqueSaturated);
  QVERIFY2(after->crc_errors > before->crc_errors,
           "the device counted no CRC errors: the corrupt frames did not reach it");
  // It still obeys its host.
  const auto disable = CommandEmptyRetry(host, MessageType::kDisable);
  QVERIFY(disable);
  QCOMPARE(disable->result, AckResult::kOk);
  QCOMPARE(disable->state, DeviceState::kIdle);
  qInfo("%d fuzzed frames sent over %s", sent, qPrintable(line));
  QCOMPARE(rig.emulator.Stop(), 0);
}

}  // namespace bps::test

QTEST_GUILESS_MAIN(bps::test::EmulatorSafetyTest)
#include "emulator_safety_test.moc"
