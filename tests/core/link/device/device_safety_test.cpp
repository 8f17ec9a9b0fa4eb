// What the device guarantees whatever the host sends (device_core.h, "Safety"): the watchdog
// (torques zero and faulted at the first tick after watchdog_ms of silence, not before), the
// latched emergency stop (zero torques before the Ack, every command but ClearFault refused,
// zero torques every tick until ClearFault and Enable), torque saturation whatever the gains,
// and the workspace, singularity and sensor faults.

#include <QTest>

#include <cmath>
#include <random>

#include "core/link/device/device_test_harness.h"

namespace bps::link {
namespace {

using testing::Rig;
using testing::TickLog;

bool AllZero(const std::vector<TickLog>& logs) {
  for (const TickLog& log : logs) {
    if (log.tau1 != 0.0 || log.tau2 != 0.0 || log.writes != 1) return false;
  }
  return true;
}

// Rig in kRunning with `gains`, episode `id` of `ticks` ticks.
bool StartRunning(Rig& rig, const SetGains& gains, std::uint32_t id, std::uint32_t ticks) {
  if (!rig.ToReady()) return false;
  const auto g = rig.host.Command(gains);
  if (!g || g->result != AckResult::kOk) return false;
  const auto s = rig.host.Command(testing::EpisodeOf(id, ticks));
  return s && s->result == AckResult::kOk && rig.core.state() == DeviceState::kRunning;
}

}  // namespace

class DeviceSafetyTest : public QObject {
  Q_OBJECT

 private slots:
  void watchdogTripsAtTheFirstTickAfterSilenceNotBefore();
  void watchdogAbortsARunningEpisode();
  void framesThatAreNotValidDoNotFeedTheWatchdog();
  void emergencyStopZeroesTorquesBeforeItsAck();
  void emergencyStopLatchesUntilClearFaultThenEnable();
  void emergencyStopSurvivesTheSessionsExpiry();
  void torquesStayWithinTheLimitWhateverTheGains();
  void leavingTheWorkspaceFaults();
  void nonFiniteEncoderReadingFaults();
  void nearASingularityFaults();
  void randomFramesWithAValidCrcKeepTheInvariants();
};

void DeviceSafetyTest::watchdogTripsAtTheFirstTickAfterSilenceNotBefore() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  // Homing: the ramp makes the torques nonzero, so "zero" is a change.
  QVERIFY(rig.host.CommandEmpty(MessageType::kHome)->result == AckResult::kOk);
  const std::uint64_t last_frame_us = rig.hal.now;  // the Home was the last valid frame
  const std::uint64_t watchdog_us = testing::RigConfig().limits.watchdog_ms * 1000ull;
  // Ticks at last_frame_us + 0, 1000, ..., watchdog_us - 1000: still homing, torques on.
  const std::vector<TickLog> before = rig.Run(static_cast<int>(watchdog_us / 1000), false);
  QCOMPARE(before.back().time_us, last_frame_us + watchdog_us - 1000);
  for (const TickLog& log : before) QCOMPARE(log.state_after, DeviceState::kHoming);
  QVERIFY(before.back().tau1 != 0.0 || before.back().tau2 != 0.0);
  // The tick at exactly watchdog_ms: faulted, torques zero written in that tick.
  const TickLog trip = rig.Tick();
  QCOMPARE(trip.time_us, last_frame_us + watchdog_us);
  QCOMPARE(trip.state_after, DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWatchdog);
  QCOMPARE(trip.tau1, 0.0);
  QCOMPARE(trip.tau2, 0.0);
  QCOMPARE(rig.core.counters().watchdog_trips, 1u);
  QCOMPARE(rig.core.session_id(), 0u);  // the session expired with it
  // And zero from then on, whatever the host sends without a new handshake.
  rig.host.SendEmpty(MessageType::kClearFault);
  rig.host.SendEmpty(MessageType::kEnable);
  QVERIFY(AllZero(rig.Run(300)));
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
}

void DeviceSafetyTest::watchdogAbortsARunningEpisode() {
  Rig rig;
  QVERIFY(StartRunning(rig, testing::ModerateGains(), 3, 5000));
  rig.Run(200);
  rig.Run(200, false);  // silence: trips after 100 ms
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
  const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.Drain());
  QCOMPARE(ends.size(), std::size_t{1});
  QCOMPARE(ends[0].result, EpisodeResult::kAborted);
  QCOMPARE(ends[0].cause, FaultCause::kWatchdog);
  // The heartbeats of Run(200) end at tick 180 (every 20 ticks), plus the last Ack's frames:
  // the episode ran from its start to the trip, 100 ticks after the last frame.
  QVERIFY(ends[0].ticks_run >= 200 && ends[0].ticks_run <= 300);
}

void DeviceSafetyTest::framesThatAreNotValidDoNotFeedTheWatchdog() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  const std::uint32_t session = rig.host.session;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 150; ++i) {
    // A heartbeat with a wrong session id, a replayed one and a corrupt one every tick.
    Heartbeat hb;
    rig.host.session = session + 1;
    rig.host.Send(hb);
    rig.host.session = session;
    rig.host.sequence = 1;
    rig.host.Send(hb);
    rig.host.sequence = 1000 + i;
    testing::Bytes corrupt = rig.host.Encode(hb);
    corrupt[rng() % corrupt.size()] ^= 0x5A;
    rig.host.Feed(corrupt);
    rig.Run(1, false);
  }
  QCOMPARE(rig.core.state(), DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWatchdog);
}

void DeviceSafetyTest::emergencyStopZeroesTorquesBeforeItsAck() {
  Rig rig;
  QVERIFY(StartRunning(rig, testing::ModerateGains(), 4, 5000));
  const std::vector<TickLog> running = rig.Run(600);
  QVERIFY(running.back().tau1 != 0.0 || running.back().tau2 != 0.0);
  rig.hal.events.clear();
  const auto ack = rig.host.CommandEmpty(MessageType::kEmergencyStop);
  QVERIFY(ack && ack->result == AckResult::kOk);
  QCOMPARE(ack->state, DeviceState::kEStopped);
  QVERIFY(ack->flags & kFlagTorqueZero);
  QVERIFY(!(ack->flags & kFlagMotorsEnabled));
  // In the OnBytes call that decoded it: a zero write, then the first send (the Ack).
  QVERIFY(rig.hal.events.size() >= 2);
  QCOMPARE(rig.hal.events[0].kind, testing::HalEvent::kWrite);
  QCOMPARE(rig.hal.events[0].tau1, 0.0);
  QCOMPARE(rig.hal.events[0].tau2, 0.0);
  QCOMPARE(rig.hal.events[1].kind, testing::HalEvent::kSend);
  QCOMPARE(rig.core.last_tau1(), 0.0);
  QCOMPARE(rig.core.last_tau2(), 0.0);
  const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.others);
  QCOMPARE(ends.size(), std::size_t{1});
  QCOMPARE(ends[0].result, EpisodeResult::kAborted);
  QCOMPARE(ends[0].cause, FaultCause::kEmergencyStop);
  QCOMPARE(ends[0].ticks_run, 600u);
}

void DeviceSafetyTest::emergencyStopLatchesUntilClearFaultThenEnable() {
  Rig rig;
  QVERIFY(StartRunning(rig, testing::ModerateGains(), 5, 5000));
  rig.Run(300);
  QVERIFY(rig.host.CommandEmpty(MessageType::kEmergencyStop)->result == AckResult::kOk);
  std::vector<TickLog> latched = rig.Run(200);
  // Every command but ClearFault (and EmergencyStop itself) is refused while latched, and the
  // torques stay zero every tick in between.
  const MessageType empty_commands[] = {MessageType::kEnable, MessageType::kHome,
                                        MessageType::kDisable};
  for (int round = 0; round < 3; ++round) {
    for (MessageType type : empty_commands) {
      const auto ack = rig.host.CommandEmpty(type);
      QVERIFY(ack && ack->result == AckResult::kWrongState);
      QCOMPARE(ack->state, DeviceState::kEStopped);
      for (const TickLog& log : rig.Run(20)) latched.push_back(log);
    }
    auto ack = rig.host.Command(testing::ModerateGains());
    QVERIFY(ack && ack->result == AckResult::kWrongState);
    ack = rig.host.Command(testing::EpisodeOf(50 + round, 100));
    QVERIFY(ack && ack->result == AckResult::kWrongState);
    StopEpisode stop;
    stop.episode_id = 5;
    ack = rig.host.Command(stop);
    QVERIFY(ack && ack->result == AckResult::kWrongState);
    for (const TickLog& log : rig.Run(20)) latched.push_back(log);
  }
  QVERIFY(AllZero(latched));
  for (const TickLog& log : latched) QCOMPARE(log.state_after, DeviceState::kEStopped);
  // ClearFault: idle, still zero torques (motors off) until Enable.
  QVERIFY(rig.host.CommandEmpty(MessageType::kClearFault)->result == AckResult::kOk);
  QCOMPARE(rig.core.state(), DeviceState::kIdle);
  QVERIFY(AllZero(rig.Run(100)));
  QVERIFY(rig.host.CommandEmpty(MessageType::kEnable)->result == AckResult::kOk);
  QCOMPARE(rig.core.state(), DeviceState::kReady);
  // Holding again: the hold PD acts on the drifting arm.
  bool moved = false;
  for (const TickLog& log : rig.Run(100)) moved |= log.tau1 != 0.0 || log.tau2 != 0.0;
  QVERIFY(moved);
}

void DeviceSafetyTest::emergencyStopSurvivesTheSessionsExpiry() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  QVERIFY(rig.host.CommandEmpty(MessageType::kEmergencyStop)->result == AckResult::kOk);
  QVERIFY(AllZero(rig.Run(200, false)));  // the session expires
  QCOMPARE(rig.core.session_id(), 0u);
  QVERIFY(rig.host.Handshake(99));
  QCOMPARE(rig.core.state(), DeviceState::kEStopped);
  QVERIFY(rig.host.CommandEmpty(MessageType::kEnable)->result == AckResult::kWrongState);
  QVERIFY(AllZero(rig.Run(50)));
}

void DeviceSafetyTest::torquesStayWithinTheLimitWhateverTheGains() {
  const double limit = testing::RigConfig().limits.torque_limit;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_gain(-2.0, 7.0);
  int saturated_samples = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Rig rig;
    SetGains gains;
    gains.law = trial % 2 ? ControlLaw::kComputedTorque : ControlLaw::kPlainPd;
    // Gains from 1e-2 to 1e7 with either sign, noise up to 1e4: far beyond any sane tuning.
    auto gain = [&] { return (rng() % 2 ? 1.0 : -1.0) * std::pow(10.0, log_gain(rng)); };
    gains.kp_x = gain();
    gains.kp_y = gain();
    gains.kd_x = gain();
    gains.kd_y = gain();
    gains.noise_sd = std::pow(10.0, log_gain(rng) - 3.0);
    QVERIFY(StartRunning(rig, gains, 1, 2000));
    rig.hal.events.clear();
    for (const TickLog& log : rig.Run(2000)) QVERIFY(log.writes >= 1);  // every tick writes
    // Every write, including the zeros of a fault (wild gains may leave the box), is limited.
    for (const testing::HalEvent& e : rig.hal.events) {
      if (e.kind != testing::HalEvent::kWrite) continue;
      QVERIFY(std::abs(e.tau1) <= limit && std::abs(e.tau2) <= limit);
    }
    for (const auto& s : testing::TelemetryIn(rig.host.Drain())) {
      QVERIFY(std::abs(s.sample.tau1) <= limit && std::abs(s.sample.tau2) <= limit);
      const bool over = std::abs(s.sample.tau_cmd1) > limit || std::abs(s.sample.tau_cmd2) > limit;
      if (over) {
        // Saturation is flagged in the sample that had it.
        QVERIFY(s.sample.flags & kFlagTorqueSaturated);
        ++saturated_samples;
      }
    }
  }
  // The draw must actually have asked for more than the motors give.
  QVERIFY(saturated_samples > 100);
}

void DeviceSafetyTest::leavingTheWorkspaceFaults() {
  // The arm itself leaves the box: plain PD with negative stiffness pushes it away from the
  // reference; the device faults (kWorkspace) at the first tick outside, never exceeding the
  // torque limit on the way.
  Rig rig;
  SetGains unstable;
  unstable.kp_x = unstable.kp_y = -400.0;  // N/m
  QVERIFY(StartRunning(rig, unstable, 8, 10000));
  const DeviceLimits limits = testing::RigConfig().limits;
  const PantographPlant plant(testing::RigPlant());
  bool faulted = false;
  for (int i = 0; i < 10000 && !faulted; ++i) {
    const TickLog log = rig.Tick();
    double s[PantographPlant::kStateDim];
    plant.MakeState(log.reading.q1, log.reading.q2, 0, 0, 0, s);
    const Eigen::Vector2d x = plant.EndEffector(s);
    const bool inside = x.x() >= limits.workspace_x_min && x.x() <= limits.workspace_x_max &&
                        x.y() >= limits.workspace_y_min && x.y() <= limits.workspace_y_max;
    QCOMPARE(log.state_after == DeviceState::kFaulted, !inside);
    if (!inside) {
      QCOMPARE(log.tau1, 0.0);
      QCOMPARE(log.tau2, 0.0);
      faulted = true;
    }
    if (i % 20 == 0) rig.Heartbeat();
  }
  QVERIFY(faulted);
  QCOMPARE(rig.core.fault(), FaultCause::kWorkspace);
  const auto ends = testing::MessagesIn<EpisodeEnd>(rig.host.Drain());
  QCOMPARE(ends.size(), std::size_t{1});
  QCOMPARE(ends[0].result, EpisodeResult::kFailed);
  QCOMPARE(ends[0].cause, FaultCause::kWorkspace);
  // The faulting tick's sample is the episode's last, with zero torques (PROTOCOL.md 10).
  std::uint32_t last_tick = 0;
  TelemetrySample last;
  for (const auto& s : testing::TelemetryIn(rig.host.history)) {
    if (s.episode_id == 8 && s.tick > last_tick) {
      last_tick = s.tick;
      last = s.sample;
    }
  }
  QCOMPARE(last_tick, ends[0].ticks_run);
  QCOMPARE(last.tau1, 0.0f);
  QCOMPARE(last.tau2, 0.0f);
  QVERIFY(last.flags & kFlagTorqueZero);
  QVERIFY(AllZero(rig.Run(100)));
}

void DeviceSafetyTest::nonFiniteEncoderReadingFaults() {
  Rig rig;
  QVERIFY(rig.ToReady(false));
  rig.Run(10);
  EncoderReading broken = rig.hal.last_read;
  broken.q2_dot = std::nan("");
  rig.hal.encoder_override = broken;
  const TickLog log = rig.Tick();
  QCOMPARE(log.state_after, DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kSensor);
  QCOMPARE(log.tau1, 0.0);
  QCOMPARE(log.tau2, 0.0);
  // The broken reading keeps coming; the telemetry still goes out (the wire carries only
  // finite floats, PROTOCOL.md 1: the non-finite rate travels as 0), so the host sees the
  // fault instead of silence.
  rig.host.Drain();
  rig.Run(200);
  QCOMPARE(rig.core.counters().send_failures, std::uint64_t{0});
  const auto samples = testing::TelemetryIn(rig.host.Drain());
  QVERIFY(samples.size() >= 4);  // 25 frames/s outside episodes: 5 in 200 ms
  for (const auto& s : samples) QCOMPARE(s.sample.q2_dot, 0.0f);
}

void DeviceSafetyTest::nearASingularityFaults() {
  // A box big enough to reach the outer singularity (|Q| -> 2L, q1 - q2 -> 0), so that the
  // singularity check, not the box, is what stops the arm.
  DeviceConfig config = testing::RigConfig();
  config.limits.workspace_y_max = 0.5;
  Rig rig(config);
  QVERIFY(rig.ToReady(false));
  EncoderReading stretched;
  stretched.q1 = 1.62;  // sin(q1 - q2) = 0.0998 < singularity_margin 0.1; Q = (0.0004, 0.4497)
  stretched.q2 = 1.52;
  rig.hal.encoder_override = stretched;
  const TickLog log = rig.Tick();
  QCOMPARE(log.state_after, DeviceState::kFaulted);
  QCOMPARE(rig.core.fault(), FaultCause::kSingularity);
  QCOMPARE(log.tau1, 0.0);
  QCOMPARE(log.tau2, 0.0);
}

void DeviceSafetyTest::randomFramesWithAValidCrcKeepTheInvariants() {
  // 60,000 frames the decoder accepts (correct CRC, the session's id, fresh sequence numbers)
  // with a random command type and a random payload, between ticks: most are malformed and
  // dropped, the rest are commands the device may carry out. Whatever it does, every torque
  // is within the limit, exactly zero whenever the motors are off, and nothing crashes.
  Rig rig;
  QVERIFY(rig.ToReady());
  std::mt19937_64 rng(31337);
  const MessageType types[] = {
      MessageType::kHeartbeat,    MessageType::kSetGains,     MessageType::kStartEpisode,
      MessageType::kStopEpisode,  MessageType::kEmergencyStop, MessageType::kClearFault,
      MessageType::kEnable,       MessageType::kHome,         MessageType::kStatusRequest,
      MessageType::kResendTelemetry, MessageType::kDisable,   MessageType::kTelemetry};
  // The payload sizes of the types above, so that some random payloads are well formed.
  const std::size_t sizes[] = {20, 41, 64, 4, 0, 0, 0, 0, 0, 10, 0, 68};
  const double limit = testing::RigConfig().limits.torque_limit;
  std::uint8_t payload[kMaxPayload];
  int motors_off_ticks = 0;
  for (int i = 0; i < 60000; ++i) {
    const int k = static_cast<int>(rng() % 12);
    const std::size_t size = rng() % 4 == 0 ? rng() % 80 : sizes[k];
    for (std::size_t b = 0; b < size; ++b) payload[b] = static_cast<std::uint8_t>(rng());
    FrameHeader header;
    header.type = types[k];
    header.payload_size = static_cast<std::uint16_t>(size);
    header.session_id = rig.host.session;
    header.sequence = ++rig.host.sequence;
    testing::Bytes frame(kMaxFrameSize);
    frame.resize(EncodeFrame(header, payload, size, frame.data(), frame.size()));
    rig.host.Feed(frame);
    if (i % 10 == 0) {
      const TickLog log = rig.Tick();
      QVERIFY(std::abs(log.tau1) <= limit && std::abs(log.tau2) <= limit);
      const bool motors_on = log.state_after == DeviceState::kReady ||
                             log.state_after == DeviceState::kHoming ||
                             log.state_after == DeviceState::kRunning;
      if (!motors_on) {
        QVERIFY(log.tau1 == 0.0 && log.tau2 == 0.0);
        ++motors_off_ticks;
      }
      rig.host.Drain();
      rig.host.history.clear();
    }
  }
  for (const testing::HalEvent& e : rig.hal.events) {
    if (e.kind == testing::HalEvent::kWrite) {
      QVERIFY(std::abs(e.tau1) <= limit && std::abs(e.tau2) <= limit);
    }
  }
  qInfo("random frames: %llu acted on, %llu malformed, %llu commands refused",
        static_cast<unsigned long long>(rig.core.counters().frames_accepted),
        static_cast<unsigned long long>(rig.core.counters().frames_malformed),
        static_cast<unsigned long long>(rig.core.counters().commands_refused));
  // Random EmergencyStops and Disables did switch the motors off some of the time.
  QVERIFY(motors_off_ticks > 0);
  QVERIFY(rig.core.counters().frames_malformed > 10000);
}

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::DeviceSafetyTest)
#include "device_safety_test.moc"
