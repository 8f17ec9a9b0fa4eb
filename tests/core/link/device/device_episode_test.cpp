// Episodes on the device core: a whole episode gives exactly `ticks` samples and a completed
// EpisodeEnd, telemetry at its rates (100 frames/s of 10 samples in an episode, 25 frames/s of
// one outside), ResendTelemetry returns the same samples, and the commanded torque is the
// simulator's PantographPlant::JointTorque for the same state and action (plain PD and
// computed torque), with the exploration noise drawn from the episode's seed.

#include <QTest>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "core/link/device/device_test_harness.h"
#include "rollout/random.h"

namespace bps::link {
namespace {

using testing::ReceivedSample;
using testing::Rig;
using testing::TickLog;

bool SameSample(const TelemetrySample& a, const TelemetrySample& b) {
  return a.q1 == b.q1 && a.q2 == b.q2 && a.q1_dot == b.q1_dot && a.q2_dot == b.q2_dot &&
         a.x == b.x && a.y == b.y && a.a_x == b.a_x && a.a_y == b.a_y &&
         a.tau_cmd1 == b.tau_cmd1 && a.tau_cmd2 == b.tau_cmd2 && a.tau1 == b.tau1 &&
         a.tau2 == b.tau2 && a.flags == b.flags;
}

// A reference other than the plant's default, so that the device must use the episode's.
ReferenceParameters OtherReference() {
  ReferenceParameters r;
  r.center_x = 0.005;
  r.center_y = 0.23;
  r.radius = 0.015;
  r.period = 2.0;
  r.ramp_time = 0.4;
  r.phase = 0.3;
  return r;
}

// Handshake, home, gains, then episode `start`; returns the ticks of the episode.
std::vector<TickLog> RunEpisode(Rig& rig, const SetGains& gains, const StartEpisode& start) {
  if (!rig.ToReady()) return {};
  if (rig.host.Command(gains)->result != AckResult::kOk) return {};
  if (rig.host.Command(start)->result != AckResult::kOk) return {};
  return rig.Run(static_cast<int>(start.ticks));
}

// The samples of episode `id` in the host's history, by tick (each tick at most once: a
// duplicate would be a bug, and makes the count differ).
std::map<std::uint32_t, TelemetrySample> EpisodeSamples(Rig& rig, std::uint32_t id,
                                                        int* duplicates) {
  rig.host.Drain();
  std::map<std::uint32_t, TelemetrySample> by_tick;
  *duplicates = 0;
  for (const ReceivedSample& s : testing::TelemetryIn(rig.host.history)) {
    if (s.episode_id != id) continue;
    if (!by_tick.emplace(s.tick, s.sample).second) ++*duplicates;
  }
  return by_tick;
}

// Float rounding of a double quantity: the telemetry's binary32 carries 24 bits.
bool FloatEqual(float sent, double exact) {
  return std::abs(static_cast<double>(sent) - exact) <= 0x1.0p-23 * std::max(1.0, std::abs(exact));
}

void CheckLawIsTheSimulators(ControlLaw law) {
  Rig rig;
  const SetGains gains = testing::ModerateGains(law);
  StartEpisode start = testing::EpisodeOf(21, 2500, 0xC0FFEE);
  start.reference = OtherReference();
  const std::vector<TickLog> ticks = RunEpisode(rig, gains, start);
  QCOMPARE(ticks.size(), std::size_t{2500});

  // The simulator's plant, built here by hand: the device's model, the episode's reference and
  // law, and a torque limit that never saturates.
  PantographParameters p = testing::RigPlant();
  p.control_law = law == ControlLaw::kPlainPd ? PantographControlLaw::kPlainPd
                                              : PantographControlLaw::kComputedTorque;
  p.reference_center_x = start.reference.center_x;
  p.reference_center_y = start.reference.center_y;
  p.reference_radius = start.reference.radius;
  p.reference_period = start.reference.period;
  p.reference_ramp_time = start.reference.ramp_time;
  p.reference_phase = start.reference.phase;
  p.torque_limit = std::numeric_limits<double>::max();
  const PantographPlant simulator(p);
  Rng noise(start.noise_seed);
  const double limit = testing::RigConfig().limits.torque_limit;

  int duplicates = 0;
  const auto samples = EpisodeSamples(rig, start.episode_id, &duplicates);
  QCOMPARE(samples.size(), std::size_t{2500});
  int unsaturated = 0;
  for (std::uint32_t k = 1; k <= 2500; ++k) {
    const TickLog& log = ticks[k - 1];
    double s[PantographPlant::kStateDim];
    simulator.MakeState(log.reading.q1, log.reading.q2, log.reading.q1_dot, log.reading.q2_dot,
                        (k - 1) * p.dt, s);
    double a[2] = {gains.kp_x * s[0] + gains.kd_x * s[2], gains.kp_y * s[1] + gains.kd_y * s[3]};
    a[0] += gains.noise_sd * StandardNormal(noise);
    a[1] += gains.noise_sd * StandardNormal(noise);
    const Eigen::Vector2d tau = simulator.JointTorque(s, a);
    const Eigen::Vector2d applied(std::clamp(tau.x(), -limit, limit),
                                  std::clamp(tau.y(), -limit, limit));
    // The same operations on the same doubles: equal up to a few roundings (1e-12 relative is
    // far below any modelling effect and far above the last bit).
    const double tolerance = 1e-12 * std::max(1.0, tau.norm());
    QVERIFY2(std::abs(log.tau1 - applied.x()) <= tolerance, qPrintable(QString::number(k)));
    QVERIFY2(std::abs(log.tau2 - applied.y()) <= tolerance, qPrintable(QString::number(k)));
    if (applied == tau) ++unsaturated;
    // The telemetry carries the same action and commanded torque, to float precision.
    const TelemetrySample& sample = samples.at(k);
    QVERIFY(FloatEqual(sample.a_x, a[0]) && FloatEqual(sample.a_y, a[1]));
    QVERIFY(FloatEqual(sample.tau_cmd1, tau.x()) && FloatEqual(sample.tau_cmd2, tau.y()));
    QVERIFY(FloatEqual(sample.tau1, applied.x()) && FloatEqual(sample.tau2, applied.y()));
    QVERIFY(FloatEqual(sample.q1, log.reading.q1) && FloatEqual(sample.q2_dot, log.reading.q2_dot));
  }
  // Moderate gains: the comparison is mostly of the law itself, not of the clamp.
  QVERIFY(unsaturated > 2400);
}

}  // namespace

class DeviceEpisodeTest : public QObject {
  Q_OBJECT

 private slots:
  void wholeEpisodeGivesExactlyItsTicks();
  void telemetryRates();
  void resendReturnsTheSameSamples();
  void plainPdIsTheSimulatorsLaw() { CheckLawIsTheSimulators(ControlLaw::kPlainPd); }
  void computedTorqueIsTheSimulatorsLaw() {
    CheckLawIsTheSimulators(ControlLaw::kComputedTorque);
  }
  void noiseFollowsTheSeed();
  void episodeTracksTheCircle();
};

void DeviceEpisodeTest::wholeEpisodeGivesExactlyItsTicks() {
  Rig rig;
  // 1234 ticks: not a multiple of the 10 samples per frame, so the last frame is partial.
  const std::vector<TickLog> ticks =
      RunEpisode(rig, testing::ModerateGains(), testing::EpisodeOf(31, 1234));
  QCOMPARE(ticks.size(), std::size_t{1234});
  for (int k = 0; k < 1233; ++k) QCOMPARE(ticks[k].state_after, DeviceState::kRunning);
  QCOMPARE(ticks.back().state_after, DeviceState::kReady);
  rig.host.Drain();
  int duplicates = 0;
  const auto samples = EpisodeSamples(rig, 31, &duplicates);
  QCOMPARE(duplicates, 0);
  QCOMPARE(samples.size(), std::size_t{1234});
  QCOMPARE(samples.begin()->first, 1u);
  QCOMPARE(samples.rbegin()->first, 1234u);
  // The EpisodeEnd comes after the last sample.
  int last_telemetry = -1, end_at = -1;
  for (std::size_t i = 0; i < rig.host.history.size(); ++i) {
    Telemetry t;
    EpisodeEnd e;
    if (rig.host.history[i].As(&t) && t.episode_id == 31) last_telemetry = static_cast<int>(i);
    if (rig.host.history[i].As(&e)) {
      QCOMPARE(end_at, -1);
      end_at = static_cast<int>(i);
      QCOMPARE(e.episode_id, 31u);
      QCOMPARE(e.result, EpisodeResult::kCompleted);
      QCOMPARE(e.cause, FaultCause::kNone);
      QCOMPARE(e.ticks_run, 1234u);
    }
  }
  QVERIFY(end_at > last_telemetry && last_telemetry >= 0);
}

void DeviceEpisodeTest::telemetryRates() {
  Rig rig;
  QVERIFY(rig.ToReady());
  QVERIFY(rig.host.Command(testing::ModerateGains())->result == AckResult::kOk);
  // One second in kReady: 25 frames of one sample.
  rig.host.Drain();
  rig.Run(1000);
  auto frames = testing::MessagesIn<Telemetry>(rig.host.Drain());
  QCOMPARE(frames.size(), std::size_t{25});
  for (const Telemetry& t : frames) {
    QCOMPARE(t.count, std::uint8_t{1});
    QCOMPARE(t.episode_id, 0u);
  }
  // One second of an episode: 100 frames of 10 samples, device times 10 ms apart.
  QVERIFY(rig.host.Command(testing::EpisodeOf(41, 1000))->result == AckResult::kOk);
  rig.Run(1000);
  frames = testing::MessagesIn<Telemetry>(rig.host.Drain());
  QCOMPARE(frames.size(), std::size_t{100});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    QCOMPARE(frames[i].count, std::uint8_t{10});
    QCOMPARE(frames[i].first_tick, static_cast<std::uint32_t>(1 + 10 * i));
    QCOMPARE(frames[i].state, DeviceState::kRunning);
    if (i > 0) QCOMPARE(frames[i].device_time_us - frames[i - 1].device_time_us, 10000ull);
  }
}

void DeviceEpisodeTest::resendReturnsTheSameSamples() {
  Rig rig;
  RunEpisode(rig, testing::ModerateGains(), testing::EpisodeOf(51, 1000));
  rig.host.Drain();
  int duplicates = 0;
  const auto streamed = EpisodeSamples(rig, 51, &duplicates);
  QCOMPARE(streamed.size(), std::size_t{1000});
  // A range across frame boundaries, the whole episode and the last sample.
  for (const auto& [first, count] : {std::pair<std::uint32_t, std::uint16_t>{37, 40},
                                     {1, 1000}, {1000, 1}}) {
    ResendTelemetry resend;
    resend.episode_id = 51;
    resend.first_tick = first;
    resend.count = count;
    const auto ack = rig.host.Command(resend);
    QVERIFY(ack && ack->result == AckResult::kOk);
    // One frame of 10 per tick besides the live stream (PROTOCOL.md 9).
    const std::size_t from = rig.host.history.size();
    rig.Run(count / 10 + 2);
    rig.host.Drain();
    const std::vector<testing::Received> after(rig.host.history.begin() + from,
                                               rig.host.history.end());
    std::uint32_t expected = first;
    for (const ReceivedSample& s : testing::TelemetryIn(after)) {
      if (s.episode_id != 51) continue;  // the ready state's own telemetry
      QCOMPARE(s.tick, expected);
      QVERIFY(SameSample(s.sample, streamed.at(s.tick)));
      ++expected;
    }
    QCOMPARE(expected, first + count);
  }
  // Ranges not recorded, too long, or another episode: kBadArgument, nothing sent.
  for (const auto& [id, first, count] :
       {std::tuple<std::uint32_t, std::uint32_t, std::uint16_t>{51, 0, 5},
        {51, 996, 6}, {51, 1, 0}, {51, 1, 1001}, {52, 1, 5}}) {
    ResendTelemetry resend;
    resend.episode_id = id;
    resend.first_tick = first;
    resend.count = count;
    const auto ack = rig.host.Command(resend);
    QVERIFY(ack && ack->result == AckResult::kBadArgument);
    rig.Run(3);
    for (const ReceivedSample& s : testing::TelemetryIn(rig.host.Drain())) {
      QCOMPARE(s.episode_id, 0u);
    }
  }
  // The samples belong to the session: after a new handshake they are gone.
  QVERIFY(rig.host.Handshake(1234));
  ResendTelemetry resend;
  resend.episode_id = 51;
  resend.first_tick = 1;
  resend.count = 10;
  QVERIFY(rig.host.Command(resend)->result == AckResult::kBadArgument);
}

void DeviceEpisodeTest::noiseFollowsTheSeed() {
  auto torques = [](std::uint64_t seed) {
    Rig rig;
    std::vector<double> out;
    for (const TickLog& log :
         RunEpisode(rig, testing::ModerateGains(), testing::EpisodeOf(61, 300, seed))) {
      out.push_back(log.tau1);
      out.push_back(log.tau2);
    }
    return out;
  };
  const std::vector<double> a = torques(1), b = torques(1), c = torques(2);
  QCOMPARE(a.size(), std::size_t{600});
  QVERIFY(a == b);  // deterministic rig, same seed: the same torques bit for bit
  QVERIFY(a != c);
}

void DeviceEpisodeTest::episodeTracksTheCircle() {
  // The device's controller does its job: computed torque with moderate gains (omega 30 rad/s)
  // and the exact model follows the 20 mm circle to within 2 mm over a 5 s episode. The bound
  // is loose on purpose: the exploration noise of 2 m/s^2 and the 1 kHz zero-order hold move
  // the arm by well under a millimetre; a wrong sign, time base or law misses by centimetres.
  Rig rig;
  SetGains gains = testing::ModerateGains(ControlLaw::kComputedTorque);
  const std::vector<TickLog> ticks = RunEpisode(rig, gains, testing::EpisodeOf(71, 5000));
  QCOMPARE(ticks.size(), std::size_t{5000});
  int duplicates = 0;
  const auto samples = EpisodeSamples(rig, 71, &duplicates);
  QCOMPARE(samples.size(), std::size_t{5000});
  const PantographPlant plant(testing::RigPlant());
  double worst = 0.0;
  for (const auto& [tick, s] : samples) {
    const Eigen::Vector2d reference = plant.Reference((tick - 1) * 0.001).position;
    worst = std::max(worst, std::hypot(reference.x() - s.x, reference.y() - s.y));
  }
  qInfo("worst tracking error over the episode: %.3f mm", 1e3 * worst);
  // The core's cost per tick, printed (not asserted: a shared machine; the budget is 1 ms).
  Rig timed;
  QVERIFY(timed.ToReady());
  QVERIFY(timed.host.Command(gains)->result == AckResult::kOk);
  QVERIFY(timed.host.Command(testing::EpisodeOf(73, 5000))->result == AckResult::kOk);
  double busy_us = 0.0;
  for (int k = 0; k < 5000; ++k) {
    if (k % 20 == 0) timed.Heartbeat();
    const auto t0 = std::chrono::steady_clock::now();
    timed.core.Tick();
    busy_us += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                   .count();
    timed.hal.StepPlant();
    timed.hal.now += 1000;
  }
  QCOMPARE(timed.core.state(), DeviceState::kReady);
  qInfo("DeviceCore::Tick in an episode: %.2f us per tick (mean of 5000)", busy_us / 5000);
  QVERIFY2(worst < 0.002, qPrintable(QString::number(worst)));
}

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::DeviceEpisodeTest)
#include "device_episode_test.moc"
