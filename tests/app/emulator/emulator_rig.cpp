#include "emulator_rig.h"

#include <QTest>

namespace bps::test {

EmulatorRig::~EmulatorRig() {
  if (!QTest::currentTestFailed()) return;
  if (client) {
    const link::DecoderCounters& d = client->decoder_counters();
    qWarning("client: %llu frames received; decoder bytes %llu, garbage %llu, crc errors %llu, "
             "truncated %llu; %s",
             static_cast<unsigned long long>(client->frames_received()),
             static_cast<unsigned long long>(d.bytes),
             static_cast<unsigned long long>(d.garbage_bytes),
             static_cast<unsigned long long>(d.crc_errors),
             static_cast<unsigned long long>(d.truncated), qPrintable(Describe(*client)));
  }
  emulator.Stop();
  qWarning("emulator stdout:\n%s\nstderr:\n%s", qPrintable(emulator.StandardOutput()),
           qPrintable(emulator.StandardError()));
}

bool StartRig(EmulatorRig& rig, const QString& line, const QStringList& extra, QString* error) {
  rig.line = line;
  QStringList arguments;
  if (line == "udp")
    arguments << "--udp" << "127.0.0.1:0";
  else
    arguments << "--pty";
  // A 100 ms watchdog trips whenever this machine (2 cores, builds alongside) starves the test
  // process for 100 ms, which has happened here; the tests of other properties must not fail
  // for it, so they run with 1 s unless they set the watchdog themselves.
  if (!extra.contains("--watchdog-ms")) arguments << "--watchdog-ms" << "1000";
  arguments << extra;
  if (!rig.emulator.Start(arguments, error)) return false;
  rig.client = ConnectAnother(rig, error);
  return rig.client != nullptr;
}

std::unique_ptr<EmulatorClient> ConnectAnother(EmulatorRig& rig, QString* error) {
  std::string problem;
  auto client = rig.line == "udp"
                    ? EmulatorClient::Udp(rig.emulator.udp_port(), &problem)
                    : EmulatorClient::Pty(rig.emulator.address().toStdString(), &problem);
  if (!client) *error = QString::fromStdString(problem);
  return client;
}

std::optional<link::Ack> CommandEmptyRetry(EmulatorClient& client, link::MessageType type,
                                           int attempts) {
  for (int i = 0; i < attempts; ++i)
    if (auto ack = client.CommandEmpty(type, 500)) return ack;
  return std::nullopt;
}

bool BringToHomed(EmulatorClient& client, QString* error) {
  bool greeted = false;
  for (int i = 0; i < 5 && !greeted; ++i) greeted = client.Handshake(1000);
  if (!greeted) {
    *error = "no HelloReply";
    return false;
  }
  const auto enable = CommandEmptyRetry(client, link::MessageType::kEnable);
  if (!enable || enable->result != link::AckResult::kOk) {
    *error = enable ? QString("Enable refused: ") + link::AckResultName(enable->result)
                    : QString("Enable not acknowledged");
    return false;
  }
  const auto home = CommandEmptyRetry(client, link::MessageType::kHome);
  if (!home || home->result != link::AckResult::kOk) {
    *error = home ? QString("Home refused: ") + link::AckResultName(home->result)
                  : QString("Home not acknowledged");
    return false;
  }
  // Homing moves ~0.05 rad at 0.5 rad/s and settles: well under a second; 10 s is the margin
  // of a loaded machine.
  const bool homed = client.PumpUntil(
      [&] {
        return client.device_state() == link::DeviceState::kReady &&
               (client.device_flags() & link::kFlagHomed) != 0;
      },
      10000);
  if (!homed) {
    *error = "not homed after 10 s: " + Describe(client);
    if (!client.samples().empty()) {
      const link::TelemetrySample& s = client.samples().back().sample;
      *error += QString("; last sample q (%1, %2) rad, q_dot (%3, %4) rad/s, tau (%5, %6) N m")
                    .arg(s.q1).arg(s.q2).arg(s.q1_dot).arg(s.q2_dot).arg(s.tau1).arg(s.tau2);
    }
  }
  return homed;
}

link::SetGains Chapter6Gains() {
  link::SetGains gains;
  gains.law = link::ControlLaw::kPlainPd;
  gains.kp_x = 100.0;
  gains.kp_y = 100.0;
  gains.kd_x = 1.0;
  gains.kd_y = 1.0;
  gains.noise_sd = 0.05;
  return gains;
}

link::StartEpisode Episode(std::uint32_t id, std::uint32_t ticks) {
  link::StartEpisode start;
  start.episode_id = id;
  start.ticks = ticks;
  start.noise_seed = 1234 + id;
  return start;
}

QString Describe(const EmulatorClient& client) {
  return QString("state %1 (fault %2), flags 0x%3")
      .arg(link::DeviceStateName(client.device_state()))
      .arg(link::FaultCauseName(client.device_fault()))
      .arg(client.device_flags(), 0, 16);
}

}  // namespace bps::test
