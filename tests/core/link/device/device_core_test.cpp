// The device core's state machine and session rules (device_core.h, /work design): every
// transition, a refusal of every command a state does not allow (Ack{kWrongState}, nothing
// changed), the handshake, a second peer refused with Error{kBusy}, wrong session ids, replayed
// sequence numbers and corrupt or random bytes ignored and counted, and the session's expiry.

#include <QTest>

#include <random>

#include "core/link/device/device_test_harness.h"

namespace bps::link {
namespace {

using testing::kHostPeer;
using testing::kOtherPeer;
using testing::Received;
using testing::Rig;

// The device's observable state, from a Status reply (no tick in between, so torque flags are
// stable).
struct Snapshot {
  DeviceState state;
  FaultCause fault;
  std::uint16_t flags;
  std::uint32_t episode_id;
  bool operator==(const Snapshot&) const = default;
};

Snapshot Observe(Rig& rig) {
  rig.host.Drain();
  rig.host.SendEmpty(MessageType::kStatusRequest);
  for (const Received& r : rig.host.Drain()) {
    Status status;
    if (r.As(&status)) return {status.state, status.fault, status.flags, status.episode_id};
  }
  return {DeviceState::kIdle, FaultCause::kNone, 0xFFFF, 0xFFFFFFFF};  // no reply: fails
}

// A well-formed frame of every command type, with arguments that would be accepted in the
// right state (a fresh episode id each time).
std::optional<Ack> SendCommand(Rig& rig, MessageType type, std::uint32_t running_episode = 1) {
  static std::uint32_t next_episode = 100;
  switch (type) {
    case MessageType::kSetGains:
      return rig.host.Command(testing::ModerateGains());
    case MessageType::kStartEpisode:
      return rig.host.Command(testing::EpisodeOf(++next_episode, 500));
    case MessageType::kStopEpisode: {
      StopEpisode stop;
      stop.episode_id = running_episode;
      return rig.host.Command(stop);
    }
    default:
      return rig.host.CommandEmpty(type);
  }
}

const char* Name(MessageType type) { return MessageTypeName(type); }

// Each refused command gets Ack{kWrongState} and leaves the observable state as it was.
void ExpectRefused(Rig& rig, std::initializer_list<MessageType> types,
                   std::uint32_t running_episode = 1) {
  for (MessageType type : types) {
    const Snapshot before = Observe(rig);
    const std::optional<Ack> ack = SendCommand(rig, type, running_episode);
    QVERIFY2(ack.has_value(), Name(type));
    QVERIFY2(ack->result == AckResult::kWrongState, Name(type));
    QVERIFY2(ack->state == before.state, Name(type));
    QVERIFY2(Observe(rig) == before, Name(type));
  }
}

// Each command is answered ok and changes nothing: a resend of one already carried out.
void ExpectNoChange(Rig& rig, std::initializer_list<MessageType> types) {
  for (MessageType type : types) {
    const Snapshot before = Observe(rig);
    const std::optional<Ack> ack = SendCommand(rig, type);
    QVERIFY2(ack.has_value(), Name(type));
    QVERIFY2(ack->result == AckResult::kOk, Name(type));
    QVERIFY2(Observe(rig) == before, Name(type));
  }
}

void ExpectOk(Rig& rig, MessageType type, DeviceState after) {
  const std::optional<Ack> ack = SendCommand(rig, type);
  QVERIFY2(ack.has_value(), Name(type));
  QVERIFY2(ack->result == AckResult::kOk, Name(type));
  QCOMPARE(ack->state, after);
  QCOMPARE(rig.core.state(), after);
}

// Faults the device through its workspace check: one tick with the end effector outside.
void ForceWorkspaceFault(Rig& rig) {
  EncoderReading outside;
  outside.q1 = 3.0;  // both arms swung far left: the end effector leaves the box
  outside.q2 = 1.2;
  rig.hal.encoder_override = outside;
  rig.Run(1);
  rig.hal.encoder_override.reset();
}

}  // namespace

class DeviceCoreTest : public QObject {
  Q_OBJECT

 private slots:
  void handshakeOpensSessionWithLimits();
  void repeatedHelloKeepsSessionNewNonceOpensAnother();
  void everyTransitionOfTheStateMachine();
  void refusalsInEveryState();
  void episodeNeedsHomeAndGains();
  void secondPeerIsBusyAndChangesNothing();
  void wrongSessionAndReplaysAreIgnoredAndCounted();
  void corruptAndRandomBytesAreIgnoredAndCounted();
  void malformedPayloadIsNotActedOn();
  void sessionExpiresAfterSilenceThenNewHelloIsAccepted();
  void newHelloFromTheHostEndsItsOldSessionAsExpiry();
  void errorRepliesAreRateLimited();
};

void DeviceCoreTest::handshakeOpensSessionWithLimits() {
  Rig rig;
  QCOMPARE(rig.core.session_id(), 0u);
  const std::optional<HelloReply> reply = rig.host.Handshake(0xBEEF);
  QVERIFY(reply.has_value());
  QVERIFY(reply->session_id != 0);
  QCOMPARE(reply->client_nonce, 0xBEEFu);
  QCOMPARE(reply->session_id, rig.core.session_id());
  QCOMPARE(rig.core.session_peer(), kHostPeer);
  QCOMPARE(reply->limits.torque_limit, testing::RigConfig().limits.torque_limit);
  QCOMPARE(reply->limits.watchdog_ms, testing::RigConfig().limits.watchdog_ms);
  QVERIFY((reply->capabilities & kCapPlainPd) && (reply->capabilities & kCapComputedTorque) &&
          (reply->capabilities & kCapHoming) && (reply->capabilities & kCapTelemetryResend));
  QCOMPARE(QByteArray(reply->device_name), QByteArray("bps-pantograph"));
  // The reply is outside the session (frame.h: 0 for the reply to a frame without session);
  // every later device frame carries the session id.
  QCOMPARE(rig.host.history.back().header.session_id, 0u);
  QCOMPARE(rig.host.history.back().header.sequence, 0u);
  rig.Run(60);
  const std::vector<Received> later = rig.host.Drain();
  QVERIFY(!later.empty());
  std::uint32_t previous = 0;
  for (const Received& r : later) {
    QCOMPARE(r.header.session_id, reply->session_id);
    QVERIFY(r.header.sequence > previous);  // numbered from 1, increasing
    previous = r.header.sequence;
  }
  // A device heartbeat within the first 50 ms, echoing the host's time.
  const auto heartbeats = testing::MessagesIn<Heartbeat>(later);
  QVERIFY(!heartbeats.empty());
  QCOMPARE(heartbeats.front().state, DeviceState::kIdle);
  QVERIFY(heartbeats.back().echo_time_us != 0);
}

void DeviceCoreTest::repeatedHelloKeepsSessionNewNonceOpensAnother() {
  Rig rig;
  const auto first = rig.host.Handshake(1);
  QVERIFY(first.has_value());
  // The same Hello again (a duplicated datagram): the same reply, the session unchanged.
  const auto again = rig.host.Handshake(1);
  QVERIFY(again.has_value());
  QCOMPARE(again->session_id, first->session_id);
  QCOMPARE(rig.core.session_id(), first->session_id);
  // A new nonce from the same peer: a new session; the old id is refused from then on.
  const auto second = rig.host.Handshake(2);
  QVERIFY(second.has_value());
  QVERIFY(second->session_id != first->session_id);
  QCOMPARE(rig.core.counters().sessions_opened, 2u);
}

void DeviceCoreTest::everyTransitionOfTheStateMachine() {
  Rig rig;
  QVERIFY(rig.host.Handshake(3));
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  // idle --Enable--> ready --Disable--> idle.
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ExpectOk(rig, MessageType::kDisable, DeviceState::kIdle);
  // idle --Enable--> ready --Home--> homing --Disable--> idle.
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  rig.Run(10);
  ExpectOk(rig, MessageType::kDisable, DeviceState::kIdle);
  // homing --(at home, at rest)--> ready + homed.
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  QVERIFY(rig.RunUntil(DeviceState::kReady, 3000));
  QVERIFY(rig.Flags() & kFlagHomed);
  // ready + homed + gains --StartEpisode--> running --(ticks done)--> ready, homed cleared.
  ExpectOk(rig, MessageType::kSetGains, DeviceState::kReady);
  QVERIFY(rig.Flags() & kFlagGainsSet);
  {
    const auto ack = rig.host.Command(testing::EpisodeOf(11, 200));
    QVERIFY(ack && ack->result == AckResult::kOk);
    QCOMPARE(rig.core.state(), DeviceState::kRunning);
    rig.Run(199);
    QCOMPARE(rig.core.state(), DeviceState::kRunning);
    rig.Run(1);
    QCOMPARE(rig.core.state(), DeviceState::kReady);
    QVERIFY(!(rig.Flags() & kFlagHomed));
    const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.history);
    QCOMPARE(ends.size(), std::size_t{1});
    QCOMPARE(ends[0].result, EpisodeResult::kCompleted);
    QCOMPARE(ends[0].ticks_run, 200u);
  }
  // running --StopEpisode--> ready (stopped, kHostStop).
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  QVERIFY(rig.RunUntil(DeviceState::kReady, 3000));
  QVERIFY(rig.host.Command(testing::EpisodeOf(12, 1000))->result == AckResult::kOk);
  rig.Run(30);
  {
    StopEpisode stop;
    stop.episode_id = 12;
    const auto ack = rig.host.Command(stop);
    QVERIFY(ack && ack->result == AckResult::kOk);
    QCOMPARE(ack->state, DeviceState::kReady);
    const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.others);
    QCOMPARE(ends.size(), std::size_t{1});
    QCOMPARE(ends[0].result, EpisodeResult::kStopped);
    QCOMPARE(ends[0].cause, FaultCause::kHostStop);
    QCOMPARE(ends[0].ticks_run, 30u);
  }
  // running --Disable--> idle (stopped, kDisabled).
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  QVERIFY(rig.RunUntil(DeviceState::kReady, 3000));
  QVERIFY(rig.host.Command(testing::EpisodeOf(13, 1000))->result == AckResult::kOk);
  rig.Run(5);
  {
    const auto ack = rig.host.CommandEmpty(MessageType::kDisable);
    QVERIFY(ack && ack->result == AckResult::kOk);
    QCOMPARE(ack->state, DeviceState::kIdle);
    const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.others);
    QCOMPARE(ends.size(), std::size_t{1});
    QCOMPARE(ends[0].result, EpisodeResult::kStopped);
    QCOMPARE(ends[0].cause, FaultCause::kDisabled);
  }
  // ready --workspace--> faulted --ClearFault--> idle.
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ForceWorkspaceFault(rig);
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWorkspace);
  ExpectOk(rig, MessageType::kClearFault, DeviceState::kIdle);
  QCOMPARE(rig.core.fault(), FaultCause::kNone);
  // EmergencyStop from every state, ClearFault back to idle.
  const auto estop_then_clear = [&](DeviceState from) {
    QCOMPARE(rig.core.state(), from);
    ExpectOk(rig, MessageType::kEmergencyStop, DeviceState::kEStopped);
    QCOMPARE(rig.core.fault(), FaultCause::kEmergencyStop);
    ExpectOk(rig, MessageType::kClearFault, DeviceState::kIdle);
  };
  estop_then_clear(DeviceState::kIdle);
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  estop_then_clear(DeviceState::kReady);
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  estop_then_clear(DeviceState::kHoming);
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  QVERIFY(rig.RunUntil(DeviceState::kReady, 3000));
  QVERIFY(rig.host.Command(testing::EpisodeOf(14, 1000))->result == AckResult::kOk);
  rig.Run(3);
  estop_then_clear(DeviceState::kRunning);
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
  ForceWorkspaceFault(rig);
  estop_then_clear(DeviceState::kFaulted);
  ExpectOk(rig, MessageType::kEmergencyStop, DeviceState::kEStopped);
  // EmergencyStop again while latched: acknowledged again (the host re-sends until it sees one).
  ExpectOk(rig, MessageType::kEmergencyStop, DeviceState::kEStopped);
  ExpectOk(rig, MessageType::kClearFault, DeviceState::kIdle);
}

void DeviceCoreTest::refusalsInEveryState() {
  // PROTOCOL.md 9's table, with the device's stricter e-stop latch (device_core.h).
  using T = MessageType;
  {
    Rig rig;
    QVERIFY(rig.host.Handshake(4));
    ExpectRefused(rig, {T::kHome, T::kStartEpisode, T::kStopEpisode});
    ExpectNoChange(rig, {T::kClearFault, T::kDisable, T::kStatusRequest});
  }
  {
    Rig rig;
    QVERIFY(rig.ToReady(false));  // ready, not homed
    ExpectRefused(rig, {T::kClearFault, T::kStartEpisode, T::kStopEpisode});
    ExpectNoChange(rig, {T::kEnable});
  }
  {
    Rig rig;
    QVERIFY(rig.ToReady(false));
    ExpectOk(rig, T::kHome, DeviceState::kHoming);
    ExpectRefused(rig, {T::kEnable, T::kStartEpisode, T::kStopEpisode, T::kClearFault});
    ExpectNoChange(rig, {T::kHome});
  }
  {
    Rig rig;
    QVERIFY(rig.ToReady());
    ExpectOk(rig, T::kSetGains, DeviceState::kReady);
    QVERIFY(rig.host.Command(testing::EpisodeOf(1, 1000))->result == AckResult::kOk);
    rig.Run(10);
    ExpectRefused(rig, {T::kEnable, T::kHome, T::kSetGains, T::kStartEpisode, T::kClearFault});
    StopEpisode other;
    other.episode_id = 2;
    QVERIFY(rig.host.Command(other)->result == AckResult::kWrongState);
    // The running episode's StartEpisode again (a resend): ok, nothing restarts.
    QVERIFY(rig.host.Command(testing::EpisodeOf(1, 1000))->result == AckResult::kOk);
    // The episode went on: its ticks are all there at the end.
    rig.Run(990);
    rig.host.Drain();
    const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.history);
    QCOMPARE(ends.size(), std::size_t{1});
    QCOMPARE(ends[0].result, EpisodeResult::kCompleted);
    QCOMPARE(ends[0].ticks_run, 1000u);
    // Afterwards its StartEpisode and StopEpisode again are resends: ok, no change.
    const Snapshot before = Observe(rig);
    QVERIFY(rig.host.Command(testing::EpisodeOf(1, 1000))->result == AckResult::kOk);
    StopEpisode stop;
    stop.episode_id = 1;
    QVERIFY(rig.host.Command(stop)->result == AckResult::kOk);
    QVERIFY(Observe(rig) == before);
  }
  {
    Rig rig;
    QVERIFY(rig.ToReady(false));
    ForceWorkspaceFault(rig);
    QCOMPARE(rig.core.state(), DeviceState::kFaulted);
    ExpectRefused(rig, {T::kEnable, T::kHome, T::kStartEpisode, T::kStopEpisode, T::kDisable});
    ExpectOk(rig, T::kSetGains, DeviceState::kFaulted);  // stored, nothing moves
  }
  {
    Rig rig;
    QVERIFY(rig.ToReady(false));
    ExpectOk(rig, T::kEmergencyStop, DeviceState::kEStopped);
    ExpectRefused(rig, {T::kEnable, T::kHome, T::kSetGains, T::kStartEpisode, T::kStopEpisode,
                        T::kDisable});
    ExpectNoChange(rig, {T::kEmergencyStop, T::kStatusRequest});
  }
}

void DeviceCoreTest::episodeNeedsHomeAndGains() {
  Rig rig;
  QVERIFY(rig.ToReady());
  // Homed but no gains: refused.
  auto ack = rig.host.Command(testing::EpisodeOf(1, 100));
  QVERIFY(ack && ack->result == AckResult::kWrongState);
  ExpectOk(rig, MessageType::kSetGains, DeviceState::kReady);
  // Out-of-range arguments: kBadArgument, nothing changes.
  ack = rig.host.Command(testing::EpisodeOf(0, 100));  // id 0
  QVERIFY(ack && ack->result == AckResult::kBadArgument);
  ack = rig.host.Command(testing::EpisodeOf(1, 0));  // no ticks
  QVERIFY(ack && ack->result == AckResult::kBadArgument);
  ack = rig.host.Command(testing::EpisodeOf(1, 10001));  // above 10 s at 1 kHz
  QVERIFY(ack && ack->result == AckResult::kBadArgument);
  StartEpisode outside = testing::EpisodeOf(1, 100);
  outside.reference.radius = 0.2;  // leaves the workspace box
  ack = rig.host.Command(outside);
  QVERIFY(ack && ack->result == AckResult::kBadArgument);
  SetGains bad = testing::ModerateGains();
  bad.noise_sd = -1.0;
  ack = rig.host.Command(bad);
  QVERIFY(ack && ack->result == AckResult::kBadArgument);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
  ack = rig.host.Command(testing::EpisodeOf(1, 100));
  QVERIFY(ack && ack->result == AckResult::kOk);
  rig.Run(100);
  // Not homed any more: the next episode needs a Home first.
  ack = rig.host.Command(testing::EpisodeOf(2, 100));
  QVERIFY(ack && ack->result == AckResult::kWrongState);
  ExpectOk(rig, MessageType::kHome, DeviceState::kHoming);
  QVERIFY(rig.RunUntil(DeviceState::kReady, 3000));
  // The id of the episode that just ended: a resend, ok and no change.
  ack = rig.host.Command(testing::EpisodeOf(1, 100));
  QVERIFY(ack && ack->result == AckResult::kOk);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
  QCOMPARE(rig.core.counters().commands_refused, 7u);
}

void DeviceCoreTest::secondPeerIsBusyAndChangesNothing() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  testing::TestHost intruder(rig.core, rig.hal, kOtherPeer);
  const Snapshot before = Observe(rig);
  const std::uint64_t accepted = rig.core.counters().frames_accepted;
  // Its Hello: Error{kBusy}, no session for it.
  QVERIFY(!intruder.Handshake(77).has_value());
  auto errors = testing::MessagesIn<Error>(intruder.history);
  QCOMPARE(errors.size(), std::size_t{1});
  QCOMPARE(errors[0].code, ErrorCode::kBusy);
  // Commands with the real session id and fresh sequence numbers (a spoofed header): refused.
  intruder.session = rig.host.session;
  intruder.sequence = rig.host.sequence + 100;
  intruder.SendEmpty(MessageType::kEmergencyStop);
  intruder.SendEmpty(MessageType::kDisable);
  intruder.Send(testing::ModerateGains());
  intruder.SendEmpty(MessageType::kHome);
  // Answered with Error{kBusy}, at most one per 100 ms.
  errors = testing::MessagesIn<Error>(intruder.Drain());
  QCOMPARE(errors.size(), std::size_t{1});
  QCOMPARE(errors[0].code, ErrorCode::kBusy);
  QCOMPARE(rig.core.counters().errors_suppressed, 3u);
  QVERIFY(testing::MessagesIn<Ack>(intruder.history).empty());
  QCOMPARE(rig.core.counters().frames_accepted, accepted);
  QCOMPARE(rig.core.counters().frames_wrong_session, 5u);
  QVERIFY(Observe(rig) == before);
  QCOMPARE(rig.core.session_peer(), kHostPeer);
  // The intruder's frames do not feed the watchdog: the host's silence still faults.
  for (int i = 0; i < 150; ++i) {
    intruder.SendEmpty(MessageType::kStatusRequest);
    rig.Run(1, false);
  }
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWatchdog);
}

void DeviceCoreTest::wrongSessionAndReplaysAreIgnoredAndCounted() {
  Rig rig;
  QVERIFY(rig.host.Handshake(5));
  // A wrong session id from the session's peer: Error{kNoSession}, not acted on.
  const std::uint32_t good = rig.host.session;
  rig.host.session = good ^ 0x1234;
  rig.host.SendEmpty(MessageType::kEnable);
  rig.host.session = good;
  const auto errors = testing::MessagesIn<Error>(rig.host.Drain());
  QCOMPARE(errors.size(), std::size_t{1});
  QCOMPARE(errors[0].code, ErrorCode::kNoSession);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QCOMPARE(rig.core.counters().frames_wrong_session, 1u);
  // A replayed Enable (its exact bytes again, after a Disable) is dropped.
  const testing::Bytes enable = rig.host.EncodeEmpty(MessageType::kEnable);
  rig.host.Feed(enable);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
  QVERIFY(rig.host.CommandEmpty(MessageType::kDisable)->result == AckResult::kOk);
  rig.host.Drain();
  rig.host.Feed(enable);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QVERIFY(testing::MessagesIn<Ack>(rig.host.Drain()).empty());
  // An older sequence number, re-encoded (not the same bytes): also a replay.
  rig.host.sequence -= 2;
  rig.host.SendEmpty(MessageType::kEnable);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QCOMPARE(rig.core.counters().frames_replayed, 2u);
  // Frames of the previous session after a new handshake: ignored.
  rig.host.sequence += 10;
  const testing::Bytes old_session_enable = rig.host.EncodeEmpty(MessageType::kEnable);
  QVERIFY(rig.host.Handshake(6));
  rig.host.Feed(old_session_enable);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QCOMPARE(rig.core.counters().frames_wrong_session, 2u);
}

void DeviceCoreTest::corruptAndRandomBytesAreIgnoredAndCounted() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  const Snapshot before = Observe(rig);
  const std::uint64_t accepted = rig.core.counters().frames_accepted;
  std::mt19937_64 rng(2024);
  // Every command frame with one byte changed, 2000 times: CRC-32 catches every single-byte
  // change, so none may be acted on.
  const MessageType types[] = {MessageType::kEmergencyStop, MessageType::kDisable,
                               MessageType::kHome, MessageType::kClearFault,
                               MessageType::kEnable};
  for (int i = 0; i < 2000; ++i) {
    testing::Bytes frame = rig.host.EncodeEmpty(types[i % 5]);
    const std::size_t at = rng() % frame.size();
    frame[at] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    rig.host.Feed(frame);
  }
  // 100,000 random bytes, in random splits, some ending a datagram.
  testing::Bytes noise(100000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
  for (std::size_t pos = 0; pos < noise.size();) {
    const std::size_t n = std::min<std::size_t>(1 + rng() % 300, noise.size() - pos);
    rig.core.OnBytes(kHostPeer, noise.data() + pos, n);
    if (rng() % 2) rig.core.OnDatagramEnd(kHostPeer);
    pos += n;
  }
  rig.core.OnDatagramEnd(kHostPeer);
  // A truncated Enable, then the datagram ends.
  testing::Bytes truncated = rig.host.EncodeEmpty(MessageType::kEnable);
  truncated.resize(truncated.size() - 2);
  rig.host.Feed(truncated);
  QCOMPARE(rig.core.counters().frames_accepted, accepted);
  QVERIFY(testing::MessagesIn<Ack>(rig.host.Drain()).empty());
  const DecoderCounters& d = rig.core.decoder_counters();
  QVERIFY(d.crc_errors + d.bad_version + d.oversized + d.truncated + d.unknown_type > 0);
  QVERIFY(d.truncated >= 1);
  QVERIFY(d.garbage_bytes > 0);
  QVERIFY(Observe(rig) == before);
  // The link still works after all that.
  QVERIFY(rig.host.CommandEmpty(MessageType::kHome)->result == AckResult::kOk);
}

void DeviceCoreTest::malformedPayloadIsNotActedOn() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  // An EmergencyStop with a payload byte (a valid CRC, a payload of the wrong size).
  FrameHeader header;
  header.type = MessageType::kEmergencyStop;
  header.payload_size = 1;
  header.session_id = rig.host.session;
  header.sequence = ++rig.host.sequence;
  const std::uint8_t payload[1] = {0};
  testing::Bytes frame(kMaxFrameSize);
  frame.resize(EncodeFrame(header, payload, 1, frame.data(), frame.size()));
  rig.host.Feed(frame);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
  QCOMPARE(rig.core.counters().frames_malformed, 1u);
  const auto errors = testing::MessagesIn<Error>(rig.host.Drain());
  QCOMPARE(errors.size(), std::size_t{1});
  QCOMPARE(errors[0].code, ErrorCode::kMalformed);
  // A device -> host type sent to the device: not a command.
  rig.host.Send(Ack{});
  QCOMPARE(rig.core.counters().frames_malformed, 2u);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
}

void DeviceCoreTest::sessionExpiresAfterSilenceThenNewHelloIsAccepted() {
  Rig rig;
  QVERIFY(rig.host.Handshake(8));
  testing::TestHost other(rig.core, rig.hal, kOtherPeer);
  rig.Run(99, false);
  QVERIFY(rig.core.session_id() != 0);
  QVERIFY(!other.Handshake(1).has_value());  // still the first host's
  rig.Run(2, false);
  // Idle with motors off: the session ends, no fault.
  QCOMPARE(rig.core.session_id(), 0u);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QCOMPARE(rig.core.counters().sessions_expired, 1u);
  QCOMPARE(rig.core.counters().watchdog_trips, 0u);
  // Without a session, commands are refused with kNoSession.
  rig.host.SendEmpty(MessageType::kEnable);
  const auto errors = testing::MessagesIn<Error>(rig.host.Drain());
  QCOMPARE(errors.size(), std::size_t{1});
  QCOMPARE(errors[0].code, ErrorCode::kNoSession);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  // Another host may now connect; the old host's gains went with its session.
  QVERIFY(!(rig.Flags() & kFlagGainsSet));
  const auto reply = other.Handshake(2);
  QVERIFY(reply.has_value());
  QCOMPARE(rig.core.session_peer(), kOtherPeer);
  QVERIFY(other.CommandEmpty(MessageType::kEnable)->result == AckResult::kOk);
}

void DeviceCoreTest::newHelloFromTheHostEndsItsOldSessionAsExpiry() {
  // The host restarted mid-episode (same peer, new nonce): the old session ends as on silence,
  // so the motors fault (watchdog) and the episode ends aborted, before the new session opens.
  Rig rig;
  QVERIFY(rig.ToReady());
  QVERIFY(rig.host.Command(testing::ModerateGains())->result == AckResult::kOk);
  QVERIFY(rig.host.Command(testing::EpisodeOf(5, 1000))->result == AckResult::kOk);
  rig.Run(50);
  const std::uint32_t old_session = rig.host.session;
  const auto reply = rig.host.Handshake(4321);
  QVERIFY(reply.has_value());
  QVERIFY(reply->session_id != old_session);
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWatchdog);
  QCOMPARE(rig.core.last_tau1(), 0.0);
  QCOMPARE(rig.core.last_tau2(), 0.0);
  std::vector<EpisodeEnd> ends;
  for (const Received& r : rig.host.history) {
    EpisodeEnd end;
    if (r.As(&end)) {
      QCOMPARE(r.header.session_id, old_session);  // told in the session it belonged to
      ends.push_back(end);
    }
  }
  QCOMPARE(ends.size(), std::size_t{1});
  QCOMPARE(ends[0].result, EpisodeResult::kAborted);
  QCOMPARE(ends[0].cause, FaultCause::kWatchdog);
  QCOMPARE(ends[0].ticks_run, 50u);
  // The new session starts from the fault: ClearFault, Enable.
  QVERIFY(!(rig.Flags() & kFlagGainsSet));
  ExpectOk(rig, MessageType::kClearFault, DeviceState::kIdle);
  ExpectOk(rig, MessageType::kEnable, DeviceState::kReady);
}

void DeviceCoreTest::errorRepliesAreRateLimited() {
  Rig rig;
  // No session: every frame gets Error{kNoSession}, at most one per 100 ms.
  for (int i = 0; i < 250; ++i) {
    rig.host.SendEmpty(MessageType::kEnable);
    rig.Run(1, false);
  }
  const auto errors = testing::MessagesIn<Error>(rig.host.Drain());
  // 250 ms: answers at 0, 100 and 200 ms.
  QCOMPARE(errors.size(), std::size_t{3});
  for (const Error& e : errors) QCOMPARE(e.code, ErrorCode::kNoSession);
  QCOMPARE(rig.core.counters().errors_suppressed, 247u);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
}

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::DeviceCoreTest)
#include "device_core_test.moc"
