// bps hw status: handshake with the device, then what it said of itself (name, limits,
// capabilities) and a second of link health (frames per second, loss, round trip, decoder
// drops). Commands nothing: the device's state is left as it was.

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "hw_link.h"

namespace bps::cli {

const char kHwStatusUsage[] =
    "Usage: bps hw status --link LINK [--seconds S]\n"
    "\n"
    "Connects to the device at LINK (udp://HOST:PORT or serial:PATH?baud=B), prints its name,\n"
    "session id, state, fault, flags, limits and capabilities, then watches the link for S\n"
    "seconds (default 1) and prints its health: frames/s in and out, loss %, round-trip time,\n"
    "CRC errors and other drops. Sends no command (the device's state is unchanged).\n"
    "\n"
    "Options:\n"
    "  --link LINK   the device (required)\n"
    "  --seconds S   how long to watch the link (S > 0, default 1)\n"
    "  -h, --help    this text\n";

int HwStatusCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments, {{"--link", true}, {"--seconds", true}}, 0);
  if (args.help()) {
    std::fputs(kHwStatusUsage, stdout);
    return kExitSuccess;
  }
  const link::LinkAddress address = LinkOption(args);
  const double seconds = args.PositiveDouble("--seconds").value_or(1.0);
  link::LinkClient client;
  ConnectOrThrow(client, address);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const link::LinkHealth h = client.health();
  const link::DeviceLimits& l = h.limits;
  std::printf("link          %s (%s)\n", h.address.c_str(), link::LinkStateName(h.link));
  std::printf("device        %s, session %u\n", h.device_name.c_str(), h.session_id);
  std::printf("state         %s, fault %s, flags 0x%04x%s%s%s%s\n",
              link::DeviceStateName(h.device_state), link::FaultCauseName(h.fault), h.flags,
              (h.flags & link::kFlagMotorsEnabled) != 0 ? " motors-on" : "",
              (h.flags & link::kFlagHomed) != 0 ? " homed" : "",
              (h.flags & link::kFlagGainsSet) != 0 ? " gains-set" : "",
              (h.flags & link::kFlagTorqueZero) != 0 ? " torque-zero" : "");
  std::printf("limits        torque %.3g N m, workspace x [%.4g, %.4g] m, y [%.4g, %.4g] m\n",
              l.torque_limit, l.workspace_x_min, l.workspace_x_max, l.workspace_y_min,
              l.workspace_y_max);
  std::printf("              episode <= %.3g s, watchdog %u ms, %u Hz, %u samples/frame\n",
              l.max_episode_duration, l.watchdog_ms, l.control_rate_hz,
              l.samples_per_telemetry_frame);
  std::printf("capabilities  %s%s%s%s\n",
              (h.capabilities & link::kCapPlainPd) != 0 ? "plain_pd " : "",
              (h.capabilities & link::kCapComputedTorque) != 0 ? "computed_torque " : "",
              (h.capabilities & link::kCapHoming) != 0 ? "homing " : "",
              (h.capabilities & link::kCapTelemetryResend) != 0 ? "telemetry_resend" : "");
  std::printf("health        %.1f frames/s in, %.1f out, loss %.2f%%, rtt %.2f ms (max %.2f)\n",
              h.frames_per_second_in, h.frames_per_second_out, h.loss_percent, h.rtt_ms,
              h.rtt_ms_max);
  std::printf("drops         %llu CRC, %llu truncated, %llu other; %llu reconnects\n",
              static_cast<unsigned long long>(h.crc_errors),
              static_cast<unsigned long long>(h.truncated),
              static_cast<unsigned long long>(h.other_drops),
              static_cast<unsigned long long>(h.reconnects));
  if (!h.last_error.empty()) std::printf("last error    %s\n", h.last_error.c_str());
  client.Disconnect();
  return h.link == link::LinkState::kConnected ? kExitSuccess : kExitRuntimeError;
}

}  // namespace bps::cli
