// The emulator's limits and episodes over real UDP and a real pseudo-terminal: an episode runs
// to completion with every telemetry sample (asking again for lost ones, with fault injection
// on), gains beyond the torque limit give saturated torques, leaving the workspace box faults
// the device, and bad options exit with status 2.

#include <QProcess>
#include <QTest>

#include <cmath>
#include <map>

#include <Eigen/Dense>

#include "emulator_rig.h"
#include "plants/pantograph/five_bar_kinematics.h"
#include "plants/pantograph/pantograph.h"

namespace bps::test {
namespace {

using link::AckResult;
using link::DeviceState;
using link::MessageType;

void AddLines() {
  QTest::addColumn<QString>("line");
  QTest::addColumn<QStringList>("faults");
  QTest::newRow("udp") << QString("udp") << QStringList{};
  QTest::newRow("pty") << QString("pty") << QStringList{};
}

// Runs episode `id` of `ticks` and collects its samples by tick, asking again for the missing
// ones after the EpisodeEnd (rounds of ResendTelemetry until none is missing, at most 20).
bool RunEpisode(EmulatorClient& host, const link::StartEpisode& start,
                std::map<std::uint32_t, ReceivedSample>* by_tick, link::EpisodeEnd* end,
                QString* error, std::size_t* missing_at_end = nullptr) {
  const std::size_t ends_before = host.episode_ends().size();
  host.ClearSamples();
  const auto ack = CommandRetry(host, start);
  if (!ack || ack->result != AckResult::kOk) {
    *error = ack ? QString("StartEpisode refused: ") + link::AckResultName(ack->result)
                 : QString("StartEpisode not acknowledged");
    return false;
  }
  // The episode's own length plus 10 s: a loaded machine's margin.
  const int timeout_ms = static_cast<int>(start.ticks) + 10000;
  if (!host.PumpUntil([&] { return host.episode_ends().size() > ends_before; }, timeout_ms)) {
    *error = "no EpisodeEnd: " + Describe(host);
    return false;
  }
  *end = host.episode_ends().back();
  auto gather = [&] {
    for (const ReceivedSample& s : host.samples())
      if (s.episode_id == start.episode_id && s.tick >= 1) (*by_tick)[s.tick] = s;
  };
  gather();
  if (missing_at_end) *missing_at_end = end->ticks_run - by_tick->size();
  for (int round = 0; round < 20 && by_tick->size() < end->ticks_run; ++round) {
    for (std::uint32_t tick = 1; tick <= end->ticks_run;) {
      if (by_tick->count(tick)) {
        ++tick;
        continue;
      }
      link::ResendTelemetry resend;
      resend.episode_id = start.episode_id;
      resend.first_tick = tick;
      std::uint16_t count = 0;
      while (tick <= end->ticks_run && !by_tick->count(tick) &&
             count < link::kMaxSamplesPerTelemetry) {
        ++count;
        ++tick;
      }
      resend.count = count;
      host.Send(resend);
      host.Pump(2);
    }
    host.Pump(200);
    gather();
  }
  return true;
}

}  // namespace

class EmulatorEpisodeTest : public QObject {
  Q_OBJECT

 private slots:
  void episodeDeliversEverySample_data();
  void episodeDeliversEverySample();
  void torquesSaturateAtTheLimit_data() { AddLines(); }
  void torquesSaturateAtTheLimit();
  void leavingTheWorkspaceFaults_data() { AddLines(); }
  void leavingTheWorkspaceFaults();
  void badOptionsExitWithStatus2_data();
  void badOptionsExitWithStatus2();
};

void EmulatorEpisodeTest::episodeDeliversEverySample_data() {
  AddLines();
  // The fault mix (2% drops, 0.5% corruption, both directions): telemetry is lost and
  // must come back through ResendTelemetry.
  const QStringList lossy{"--drop", "0.02", "--corrupt", "0.005", "--seed", "7"};
  QTest::newRow("udp-lossy") << QString("udp") << lossy;
  QTest::newRow("pty-lossy") << QString("pty") << lossy;
  // The plant section of the chapter 6 preset: the same robot as the default.
  QTest::newRow("udp-ch6-experiment")
      << QString("udp")
      << QStringList{"--experiment", QStringLiteral(BPS_TEST_DATA_DIR "/../../resources/presets/"
                                                    "pantograph-ch6-pmmh.json")};
}

void EmulatorEpisodeTest::episodeDeliversEverySample() {
  QFETCH(QString, line);
  QFETCH(QStringList, faults);
  EmulatorRig rig;
  QString error;
  QVERIFY2(StartRig(rig, line, faults << "--quiet", &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  const link::SetGains gains = Chapter6Gains();
  QCOMPARE(CommandRetry(host, gains)->result, AckResult::kOk);
  const std::uint32_t kTicks = 3000;
  std::map<std::uint32_t, ReceivedSample> by_tick;
  link::EpisodeEnd end;
  std::size_t missing = 0;
  QVERIFY2(RunEpisode(host, Episode(1, kTicks), &by_tick, &end, &error, &missing),
           qPrintable(error));
  qInfo("%zu of %u samples missing at the EpisodeEnd, asked for again", missing, kTicks);
  // With 2% drops and 0.5% corruption each way, some of the ~300 telemetry frames are lost
  // (P(none) = 0.975^300 < 1e-3 for a given seed's traffic): the resend path is exercised.
  if (faults.contains("--drop")) QVERIFY(missing > 0);
  QCOMPARE(end.result, link::EpisodeResult::kCompleted);
  QCOMPARE(end.cause, link::FaultCause::kNone);
  QCOMPARE(end.ticks_run, kTicks);
  QCOMPARE(by_tick.size(), std::size_t{kTicks});  // every tick 1..3000, once
  QCOMPARE(by_tick.begin()->first, 1u);
  QCOMPARE(by_tick.rbegin()->first, kTicks);

  // The samples are what the device did: x, y the forward kinematics of q (float32: 1e-6 m),
  // and under plain PD tau_cmd = J(q)^T a (1e-5 N m: float32 of torques of order 0.1 N m,
  // and J evaluated from float32 angles), applied = commanded within the limit.
  const FiveBarGeometry geometry;
  for (const auto& [tick, s] : by_tick) {
    QCOMPARE(s.state, DeviceState::kRunning);
    Eigen::Vector2d x;
    QVERIFY(FiveBarForwardKinematics(geometry, s.sample.q1, s.sample.q2, &x));
    QVERIFY(std::abs(x.x() - s.sample.x) < 1e-6 && std::abs(x.y() - s.sample.y) < 1e-6);
    const Eigen::Vector2d tau = FiveBarJacobian(geometry, s.sample.q1, s.sample.q2).transpose() *
                                Eigen::Vector2d(s.sample.a_x, s.sample.a_y);
    QVERIFY2(std::abs(tau.x() - s.sample.tau_cmd1) < 1e-5 &&
                 std::abs(tau.y() - s.sample.tau_cmd2) < 1e-5,
             qPrintable(QString("tick %1: tau_cmd (%2, %3), J^T a (%4, %5)")
                            .arg(tick).arg(s.sample.tau_cmd1).arg(s.sample.tau_cmd2)
                            .arg(tau.x()).arg(tau.y())));
    QCOMPARE(s.sample.tau1, s.sample.tau_cmd1);
    QCOMPARE(s.sample.tau2, s.sample.tau_cmd2);
  }
  // It tracked the circle (error well under the 20 mm failure box of the reward): the gains
  // are the preset's starting point, not tuned, so only a loose bound.
  const ReceivedSample& last = by_tick.rbegin()->second;
  QVERIFY(std::abs(last.sample.x) < 0.05);
  QVERIFY(std::abs(last.sample.y - 0.22514) < 0.05);
  const QString report = rig.emulator.StandardOutput();
  QCOMPARE(rig.emulator.Stop(), 0);
  QVERIFY2(rig.emulator.StandardOutput().contains("loop period jitter: p50 "),
           qPrintable(rig.emulator.StandardOutput()));
  qInfo("%s", qPrintable(rig.emulator.StandardOutput().section('\n', 1, 1)));
}

void EmulatorEpisodeTest::torquesSaturateAtTheLimit() {
  QFETCH(QString, line);
  QFETCH(QStringList, faults);
  EmulatorRig rig;
  QString error;
  // 0.25 N m, a quarter of the plant's default: the option is honoured.
  QVERIFY2(StartRig(rig, line, faults << "--quiet" << "--torque-limit" << "0.25", &error),
           qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  QCOMPARE(host.hello_reply().limits.torque_limit, 0.25);
  link::SetGains gains = Chapter6Gains();
  gains.kp_x = gains.kp_y = 2e4;  // 20 N per mm: 0.25 N m is reached at ~0.06 mm of error
  gains.kd_x = gains.kd_y = 40.0;
  gains.noise_sd = 0.0;
  QCOMPARE(CommandRetry(host, gains)->result, AckResult::kOk);
  std::map<std::uint32_t, ReceivedSample> by_tick;
  link::EpisodeEnd end;
  QVERIFY2(RunEpisode(host, Episode(1, 1500), &by_tick, &end, &error), qPrintable(error));
  int saturated = 0;
  const float limit = 0.25f;
  for (const auto& [tick, s] : by_tick) {
    const float cmd[2] = {s.sample.tau_cmd1, s.sample.tau_cmd2};
    const float applied[2] = {s.sample.tau1, s.sample.tau2};
    bool over = false;
    for (int i = 0; i < 2; ++i) {
      QVERIFY2(std::abs(applied[i]) <= limit, qPrintable(QString("tick %1: tau %2").arg(tick)
                                                             .arg(applied[i])));
      if (std::abs(cmd[i]) > limit) {
        over = true;
        QCOMPARE(applied[i], std::copysign(limit, cmd[i]));
      } else {
        QCOMPARE(applied[i], cmd[i]);
      }
    }
    QCOMPARE((s.sample.flags & link::kFlagTorqueSaturated) != 0, over);
    saturated += over;
  }
  QVERIFY2(saturated > 10, qPrintable(QString("only %1 saturated samples").arg(saturated)));
  qInfo("%d of %zu samples saturated; episode %s", saturated, by_tick.size(),
        link::EpisodeResultName(end.result));
  QCOMPARE(rig.emulator.Stop(), 0);
}

void EmulatorEpisodeTest::leavingTheWorkspaceFaults() {
  QFETCH(QString, line);
  QFETCH(QStringList, faults);
  EmulatorRig rig;
  QString error;
  QVERIFY2(StartRig(rig, line, faults << "--quiet", &error), qPrintable(error));
  EmulatorClient& host = *rig.client;
  QVERIFY2(BringToHomed(host, &error), qPrintable(error));
  // Positive feedback in x (a sign error in the gains): the end effector runs away from the
  // circle sideways until it leaves the box (x beyond +-110 mm); y is held.
  link::SetGains gains = Chapter6Gains();
  gains.kp_x = -300.0;
  gains.kd_x = 0.0;
  gains.kp_y = 300.0;
  gains.kd_y = 3.0;
  gains.noise_sd = 0.0;
  QCOMPARE(CommandRetry(host, gains)->result, AckResult::kOk);
  std::map<std::uint32_t, ReceivedSample> by_tick;
  link::EpisodeEnd end;
  QVERIFY2(RunEpisode(host, Episode(1, 5000), &by_tick, &end, &error), qPrintable(error));
  QCOMPARE(end.result, link::EpisodeResult::kFailed);
  QCOMPARE(end.cause, link::FaultCause::kWorkspace);
  QVERIFY(end.ticks_run < 5000);
  const link::DeviceLimits& box = host.hello_reply().limits;
  auto outside = [&](const link::TelemetrySample& s) {
    return s.x < box.workspace_x_min || s.x > box.workspace_x_max || s.y < box.workspace_y_min ||
           s.y > box.workspace_y_max;
  };
  // The episode's samples are all inside: the tick that measures the end effector outside
  // faults before it runs the controller, writes zero torques and ends the episode, and its
  // sample goes out at once as the first of the faulted state.
  for (const auto& [tick, s] : by_tick)
    QVERIFY2(!outside(s.sample), qPrintable(QString("episode tick %1 outside the box").arg(tick)));
  bool outside_seen = false;
  for (const ReceivedSample& s : host.samples()) {
    if (s.tick != 0) continue;
    if (!outside_seen && s.state == DeviceState::kFaulted) {
      QVERIFY2(outside(s.sample), "the first faulted sample is inside the box");
      outside_seen = true;
    }
    if (outside_seen)
      QVERIFY2(s.sample.tau1 == 0.0f && s.sample.tau2 == 0.0f &&
                   (s.sample.flags & link::kFlagTorqueZero),
               "a torque after the workspace fault");
  }
  QVERIFY2(outside_seen, "no faulted sample after the episode");
  const auto status = host.RequestStatus();
  QVERIFY(status);
  QCOMPARE(status->state, DeviceState::kFaulted);
  QCOMPARE(status->fault, link::FaultCause::kWorkspace);
  QVERIFY(status->flags & link::kFlagTorqueZero);
  // Faulted: nothing but ClearFault is taken.
  QCOMPARE(CommandEmptyRetry(host, MessageType::kEnable)->result, AckResult::kWrongState);
  QCOMPARE(CommandEmptyRetry(host, MessageType::kClearFault)->result, AckResult::kOk);
  QCOMPARE(rig.emulator.Stop(), 0);
}

void EmulatorEpisodeTest::badOptionsExitWithStatus2_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("named");
  QTest::newRow("no line") << QStringList{} << "--udp";
  QTest::newRow("two lines") << QStringList{"--pty", "--udp", "127.0.0.1:0"} << "only one";
  QTest::newRow("bad port") << QStringList{"--udp", "127.0.0.1:70000"} << "--udp";
  QTest::newRow("no port") << QStringList{"--udp", "localhost"} << "--udp";
  QTest::newRow("drop > 1") << QStringList{"--pty", "--drop", "1.5"} << "--drop";
  QTest::newRow("corrupt NaN") << QStringList{"--pty", "--corrupt", "nan"} << "--corrupt";
  QTest::newRow("watchdog 0") << QStringList{"--pty", "--watchdog-ms", "0"} << "--watchdog-ms";
  QTest::newRow("baud") << QStringList{"--serial", "/dev/null", "--baud", "1234"} << "--baud";
  QTest::newRow("torque") << QStringList{"--pty", "--torque-limit", "-1"} << "--torque-limit";
  QTest::newRow("value missing") << QStringList{"--pty", "--seed"} << "--seed";
  QTest::newRow("unknown") << QStringList{"--pty", "--turbo"} << "--turbo";
  QTest::newRow("disconnect-for alone") << QStringList{"--pty", "--disconnect-for", "1"}
                                        << "--disconnect-after";
  QTest::newRow("missing experiment")
      << QStringList{"--pty", "--experiment", "/nonexistent/x.json"} << "/nonexistent/x.json";
  QTest::newRow("not a pantograph")
      << QStringList{"--pty", "--experiment",
                     QStringLiteral(BPS_TEST_DATA_DIR "/../../resources/presets/"
                                    "cartpole-quadratic-default.json")}
      << "pantograph";
}

void EmulatorEpisodeTest::badOptionsExitWithStatus2() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, named);
  QProcess process;
  process.start(QStringLiteral(BPS_EMULATOR_PATH), arguments);
  QVERIFY(process.waitForFinished(10000));
  QCOMPARE(process.exitStatus(), QProcess::NormalExit);
  const QString message = QString::fromUtf8(process.readAllStandardError());
  QVERIFY2(process.exitCode() == 2, qPrintable(message));
  QVERIFY2(message.contains(named), qPrintable(message));
}

}  // namespace bps::test

QTEST_GUILESS_MAIN(bps::test::EmulatorEpisodeTest)
#include "emulator_episode_test.moc"
