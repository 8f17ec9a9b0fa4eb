// bps hw estop-test: the e-stop's latency, measured as the lab would trust it: from the moment
// EmergencyStop() is called to the device's Ack reporting e-stopped with zero torque (the
// client's OnEmergencyStopAcknowledged times both on the steady clock). Each trial clears the
// previous latch, enables the motors, holds them on briefly, then presses the e-stop.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <optional>
#include <string>
#include <vector>

#include "cli_error.h"
#include "command_line_args.h"
#include "commands.h"
#include "hw_link.h"

namespace bps::cli {

const char kHwEstopTestUsage[] =
    "Usage: bps hw estop-test --link LINK --trials N [--quiet]\n"
    "\n"
    "Measures the emergency stop on the device at LINK N times: each trial clears the fault,\n"
    "enables the motors, waits 50 ms, and presses the e-stop; its latency is the time from the\n"
    "request to the device's acknowledgement of zero torque (the latched e-stopped state).\n"
    "Prints p50, p99 and max in ms. The device is left e-stopped (latched) at the end: that is\n"
    "what an e-stop test should leave; 'bps hw clear --link LINK' releases it.\n"
    "\n"
    "Options:\n"
    "  --link LINK   the device (required)\n"
    "  --trials N    trials (required, N >= 1)\n"
    "  --quiet       no per-trial lines on stderr\n"
    "  -h, --help    this text\n";

namespace {

// The nearest-rank percentile of sorted values.
double Percentile(const std::vector<double>& sorted, double p) {
  const std::size_t rank = static_cast<std::size_t>(std::ceil(p / 100.0 * sorted.size()));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

void Require(const link::CommandResult& result, const char* what) {
  if (!result.ok()) {
    throw std::runtime_error(std::string(what) + " failed: " +
                             (result.error.empty() ? link::AckResultName(result.result)
                                                   : result.error));
  }
}

}  // namespace

int HwEstopTestCommand(const Arguments& arguments) {
  const CommandLineArgs args(arguments, {{"--link", true}, {"--trials", true}, {"--quiet", false}},
                             0);
  if (args.help()) {
    std::fputs(kHwEstopTestUsage, stdout);
    return kExitSuccess;
  }
  const link::LinkAddress address = LinkOption(args);
  const std::optional<int> trials = args.PositiveInt("--trials");
  if (!trials) throw UsageError("--trials", "required");
  link::LinkClient client;
  std::mutex mutex;
  std::condition_variable acknowledged;
  int acks = 0;
  double latency_ms = 0.0;
  client.OnEmergencyStopAcknowledged([&](std::chrono::steady_clock::time_point requested,
                                         std::chrono::steady_clock::time_point acked) {
    std::lock_guard lock(mutex);
    latency_ms = std::chrono::duration<double, std::milli>(acked - requested).count();
    ++acks;
    acknowledged.notify_all();
  });
  ConnectOrThrow(client, address);
  std::vector<double> latencies;
  int setup_retries = 0;
  for (int trial = 1; trial <= *trials; ++trial) {
    // Readying the device between trials: a link lost meanwhile (the client re-handshakes on
    // its own, e.g. after this process was descheduled past the device's watchdog on a loaded
    // machine) is waited out and the step repeated, at most 3 times; a refusal is an error.
    for (int lost = 0, steps = 0;; ++steps) {
      if (steps > 10) throw std::runtime_error("the device did not become ready for an e-stop");
      link::CommandResult result;
      const char* what = "enable";
      const link::DeviceState state = client.health().device_state;
      if (state == link::DeviceState::kFaulted || state == link::DeviceState::kEStopped) {
        what = "clear fault";
        result = client.ClearFaultSync();
      } else if (state != link::DeviceState::kReady) {
        result = client.EnableSync();
      } else {
        break;
      }
      if (result.ok()) continue;  // the state changed: look again
      std::string error;
      if (result.acknowledged || ++lost > 3 ||
          !client.WaitConnected(std::chrono::seconds(5), &error)) {
        Require(result, what);
      }
      ++setup_retries;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // motors on, holding
    int before = 0;
    {
      std::lock_guard lock(mutex);
      before = acks;
    }
    client.EmergencyStop();
    std::unique_lock lock(mutex);
    if (!acknowledged.wait_for(lock, std::chrono::seconds(2), [&] { return acks > before; })) {
      throw std::runtime_error("trial " + std::to_string(trial) +
                               ": no acknowledged zero torque within 2 s of the e-stop");
    }
    latencies.push_back(latency_ms);
    if (!args.Has("--quiet")) {
      std::fprintf(stderr, "trial %d: %.3f ms\n", trial, latency_ms);
    }
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("e-stop latency over %d trials (%s): p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
              *trials, address.ToString().c_str(), Percentile(latencies, 50.0),
              Percentile(latencies, 99.0), latencies.back());
  if (setup_retries > 0) {
    std::printf("readying the device between trials was repeated %d time(s) after a lost link\n",
                setup_retries);
  }
  return kExitSuccess;
}

}  // namespace bps::cli
