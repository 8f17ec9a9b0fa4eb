#pragma once
/// The emulator's command line (EmulatorUsage() lists it). Every bad option is refused with a
/// message naming it and the allowed values; main then exits with status 2.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fault_injector.h"
#include "simulated_hal.h"

namespace bps::emulator {

struct EmulatorOptions {
  enum class Line { kUdp, kPty, kSerial };
  Line line = Line::kUdp;
  std::string udp_host;  ///< --udp HOST:PORT (port 0: any free port, printed)
  int udp_port = 0;
  std::string serial_path;  ///< --serial PATH
  int baud = 921600;        ///< --baud B
  std::string experiment_path;  ///< --experiment FILE: its plant section; empty: the default
  int watchdog_ms = 100;        ///< --watchdog-ms, 10..10000
  double torque_limit = 0.0;    ///< --torque-limit N m, > 0; 0: the plant's torque_limit
  FaultOptions faults;
  SensorOptions sensor;
  std::uint64_t seed = 1;  ///< --seed
  double run_for_s = 0.0;  ///< --run-for S; 0: until SIGINT or SIGTERM
  bool quiet = false;      ///< --quiet: only the line's address and the final report
  bool help = false;       ///< --help
};

/// nullopt with *error ("--drop: 1.5 is not a probability in [0, 1]").
std::optional<EmulatorOptions> ParseEmulatorOptions(const std::vector<std::string>& args,
                                                    std::string* error);
std::string EmulatorUsage();

}  // namespace bps::emulator
