// bps hw clear: the operator's release of a latched e-stop or a fault (ClearFault; the device
// goes to idle, motors off). Deliberately a command of its own: a tuning session never clears an
// e-stop by itself (link/host/device_episode_source.h).

#include <cstdio>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "hw_link.h"

namespace bps::cli {

const char kHwClearUsage[] =
    "Usage: bps hw clear --link LINK\n"
    "\n"
    "Clears the latched e-stop or the fault of the device at LINK: it goes to idle with its\n"
    "motors off (only Enable, which a tuning session sends, turns them on again). Do this only\n"
    "once the robot is safe to move. Prints the state before and after.\n"
    "\n"
    "Options:\n"
    "  --link LINK   the device (required)\n"
    "  -h, --help    this text\n";

int HwClearCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments, {{"--link", true}}, 0);
  if (args.help()) {
    std::fputs(kHwClearUsage, stdout);
    return kExitSuccess;
  }
  const link::LinkAddress address = LinkOption(args);
  link::LinkClient client;
  ConnectOrThrow(client, address);
  const link::LinkHealth before = client.health();
  std::printf("before: %s\n", LinkSummary(before).c_str());
  if (before.device_state != link::DeviceState::kFaulted &&
      before.device_state != link::DeviceState::kEStopped) {
    std::printf("nothing to clear\n");
    return kExitSuccess;
  }
  const link::CommandResult result = client.ClearFaultSync();
  if (!result.ok()) {
    std::fprintf(stderr, "bps: error: clear fault: %s\n",
                 result.error.empty() ? link::AckResultName(result.result) : result.error.c_str());
    return kExitRuntimeError;
  }
  std::printf("after:  device %s\n", link::DeviceStateName(result.state));
  return kExitSuccess;
}

}  // namespace bps::cli
