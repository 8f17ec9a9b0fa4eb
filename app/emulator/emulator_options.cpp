#include "emulator_options.h"

#include <cmath>
#include <cstdlib>

#include "serial_endpoint.h"

namespace bps::emulator {

namespace {

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

bool ParseInteger(const std::string& text, long long* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtoll(text.c_str(), &end, 10);
  return end == text.c_str() + text.size();
}

}  // namespace

std::string EmulatorUsage() {
  return "usage: bps-pantograph-emulator (--udp HOST:PORT | --pty | --serial PATH [--baud B])\n"
         "           [--experiment FILE] [--watchdog-ms MS] [--torque-limit NM]\n"
         "           [--drop P] [--corrupt P] [--delay MS] [--jitter MS]\n"
         "           [--disconnect-after S [--disconnect-for S]]\n"
         "           [--sensor-noise RAD] [--encoder-counts N] [--seed N]\n"
         "           [--run-for S] [--quiet]\n"
         "The simulated chapter 6 pantograph behind the device core, at 1 kHz in real time.\n"
         "  --udp HOST:PORT      listen there (port 0: a free port); prints \"udp: HOST:PORT\"\n"
         "  --pty                create a pseudo-terminal; prints \"pty: /dev/pts/N\"\n"
         "  --serial PATH        a real serial line, 8N1 raw, at --baud (default 921600)\n"
         "  --experiment FILE    take the plant section of an experiment file (pantograph)\n"
         "  --watchdog-ms MS     host silence that faults the device (default 100)\n"
         "  --torque-limit NM    per-motor torque limit (default: the plant's, 1 N m)\n"
         "  --drop P, --corrupt P  per frame, datagram or read chunk, both directions\n"
         "  --delay MS --jitter MS  one-way latency delay +- jitter, both directions\n"
         "  --disconnect-after S [--disconnect-for S]  the line goes dead (default: for good)\n"
         "  --sensor-noise RAD   Gaussian noise on the measured angles\n"
         "  --encoder-counts N   quantise the angles to N counts per revolution\n"
         "  --seed N             seeds the faults and the sensor noise (default 1)\n"
         "  --run-for S          exit after S seconds (default: on SIGINT or SIGTERM)\n"
         "  --quiet              print only the line's address and the final report\n";
}

std::optional<EmulatorOptions> ParseEmulatorOptions(const std::vector<std::string>& args,
                                                    std::string* error) {
  EmulatorOptions options;
  int lines = 0;
  bool disconnect_for_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& name = args[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size()) {
        *error = name + ": a value is required";
        return false;
      }
      *out = args[++i];
      return true;
    };
    auto number = [&](double lo, double hi, const char* range, double* out) {
      std::string text;
      if (!value(&text)) return false;
      if (!ParseDouble(text, out) || *out < lo || *out > hi) {
        *error = name + ": '" + text + "' is not " + range;
        return false;
      }
      return true;
    };
    auto integer = [&](long long lo, long long hi, const char* range, long long* out) {
      std::string text;
      if (!value(&text)) return false;
      if (!ParseInteger(text, out) || *out < lo || *out > hi) {
        *error = name + ": '" + text + "' is not " + range;
        return false;
      }
      return true;
    };
    long long n = 0;
    if (name == "--help" || name == "-h") {
      options.help = true;
    } else if (name == "--udp") {
      std::string text;
      if (!value(&text)) return std::nullopt;
      const std::size_t colon = text.rfind(':');
      long long port = -1;
      if (colon == std::string::npos || colon == 0 ||
          !ParseInteger(text.substr(colon + 1), &port) || port < 0 || port > 65535) {
        *error = "--udp: '" + text + "' is not HOST:PORT with a port in 0..65535";
        return std::nullopt;
      }
      options.line = EmulatorOptions::Line::kUdp;
      options.udp_host = text.substr(0, colon);
      options.udp_port = static_cast<int>(port);
      ++lines;
    } else if (name == "--pty") {
      options.line = EmulatorOptions::Line::kPty;
      ++lines;
    } else if (name == "--serial") {
      if (!value(&options.serial_path)) return std::nullopt;
      options.line = EmulatorOptions::Line::kSerial;
      ++lines;
    } else if (name == "--baud") {
      if (!integer(1, 4000000, "a baud rate", &n)) return std::nullopt;
      if (!IsStandardBaud(static_cast<int>(n))) {
        *error = "--baud: " + std::to_string(n) +
                 " is not a standard rate (9600, 19200, 38400, 57600, 115200, 230400, "
                 "460800, 500000, 576000, 921600, 1000000)";
        return std::nullopt;
      }
      options.baud = static_cast<int>(n);
    } else if (name == "--experiment") {
      if (!value(&options.experiment_path)) return std::nullopt;
    } else if (name == "--watchdog-ms") {
      if (!integer(10, 10000, "an integer in 10..10000", &n)) return std::nullopt;
      options.watchdog_ms = static_cast<int>(n);
    } else if (name == "--torque-limit") {
      if (!number(1e-6, 1e3, "a torque in (0, 1000] N m", &options.torque_limit))
        return std::nullopt;
    } else if (name == "--drop") {
      if (!number(0, 1, "a probability in [0, 1]", &options.faults.drop)) return std::nullopt;
    } else if (name == "--corrupt") {
      if (!number(0, 1, "a probability in [0, 1]", &options.faults.corrupt))
        return std::nullopt;
    } else if (name == "--delay") {
      if (!number(0, 10000, "a delay in 0..10000 ms", &options.faults.delay_ms))
        return std::nullopt;
    } else if (name == "--jitter") {
      if (!number(0, 10000, "a jitter in 0..10000 ms", &options.faults.jitter_ms))
        return std::nullopt;
    } else if (name == "--disconnect-after") {
      if (!number(0, 1e6, "a time in seconds >= 0", &options.faults.disconnect_after_s))
        return std::nullopt;
    } else if (name == "--disconnect-for") {
      if (!number(0, 1e6, "a time in seconds >= 0", &options.faults.disconnect_for_s))
        return std::nullopt;
      disconnect_for_given = true;
    } else if (name == "--sensor-noise") {
      if (!number(0, 1, "an angle in [0, 1] rad", &options.sensor.noise_sd))
        return std::nullopt;
    } else if (name == "--encoder-counts") {
      if (!integer(0, 1LL << 30, "a count per revolution in 0..2^30", &n)) return std::nullopt;
      options.sensor.encoder_counts = static_cast<int>(n);
    } else if (name == "--seed") {
      if (!integer(0, (1LL << 62), "a seed >= 0", &n)) return std::nullopt;
      options.seed = static_cast<std::uint64_t>(n);
    } else if (name == "--run-for") {
      if (!number(0, 1e7, "a time in seconds >= 0", &options.run_for_s)) return std::nullopt;
    } else if (name == "--quiet") {
      options.quiet = true;
    } else {
      *error = "unknown option '" + name + "' (--help lists them)";
      return std::nullopt;
    }
  }
  if (options.help) return options;
  if (lines != 1) {
    *error = lines == 0 ? "one of --udp HOST:PORT, --pty or --serial PATH is required"
                        : "give only one of --udp, --pty and --serial";
    return std::nullopt;
  }
  if (disconnect_for_given && options.faults.disconnect_after_s < 0.0) {
    *error = "--disconnect-for needs --disconnect-after";
    return std::nullopt;
  }
  return options;
}

}  // namespace bps::emulator
