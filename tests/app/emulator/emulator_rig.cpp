#include "emulator_rig.h"

namespace bps::test {

bool StartRig(EmulatorRig& rig, const QString& line, const QStringList& extra, QString* error) {
  rig.line = line;
  QStringList arguments;
  if (line == "udp")
    arguments << "--udp" << "127.0.0.1:0";
  else
    arguments << "--pty";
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
  if (!homed) *error = "not homed after 10 s: " + Describe(client);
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
