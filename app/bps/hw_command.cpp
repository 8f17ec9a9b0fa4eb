// bps hw: the hardware link's subcommands (thesis chapter 6 on the robot, SPEC.md 8), one file
// each: hw_tune_command.cpp, hw_status_command.cpp, hw_estop_test_command.cpp,
// hw_clear_command.cpp.

#include <cstdio>
#include <string>

#include "cli_error.h"
#include "commands.h"

namespace bps::cli {

const char kHwUsage[] =
    "Usage: bps hw tune EXPERIMENT.json --link LINK --out DIR [--iterations N]\n"
    "       bps hw tune --resume DIR --link LINK [--iterations N]\n"
    "       bps hw status --link LINK\n"
    "       bps hw estop-test --link LINK --trials N\n"
    "       bps hw clear --link LINK\n"
    "\n"
    "The pantograph over a serial line or UDP (the robot's controller, or\n"
    "bps-pantograph-emulator). LINK is udp://HOST:PORT or serial:/dev/ttyUSB0?baud=921600.\n"
    "  tune        the experiment's PMMH tuning session, each episode run on the device;\n"
    "              checkpointed after every iteration, resumable with --resume\n"
    "  status      handshake, device state, limits and link health\n"
    "  estop-test  e-stop latency: request to the device's acknowledged zero torque\n"
    "  clear       release a latched e-stop or a fault (the operator's decision)\n"
    "\n"
    "Run 'bps hw SUBCOMMAND --help' for a subcommand's options.\n";

int HwCommand(const Arguments& arguments) {
  if (arguments.empty()) {
    std::fputs(kHwUsage, stderr);
    return kExitUsage;
  }
  const std::string& name = arguments.front();
  const Arguments rest(arguments.begin() + 1, arguments.end());
  if (name == "--help" || name == "-h") {
    std::fputs(kHwUsage, stdout);
    return kExitSuccess;
  }
  if (name == "tune") return HwTuneCommand(rest);
  if (name == "status") return HwStatusCommand(rest);
  if (name == "estop-test") return HwEstopTestCommand(rest);
  if (name == "clear") return HwClearCommand(rest);
  throw UsageError(name, "unknown hw subcommand (tune, status, estop-test, clear; see bps hw --help)");
}

}  // namespace bps::cli
