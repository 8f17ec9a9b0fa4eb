// bps-pantograph-emulator: the device core (core/link/device) with a simulated chapter 6
// pantograph, in real time at 1 kHz, over UDP, a pseudo-terminal or a serial line, with fault
// injection. Options: emulator_options.h (or --help). On exit (SIGINT, SIGTERM, --run-for) it
// prints the loop's period jitter and the device's counters.

#include <sched.h>
#include <signal.h>
#include <sys/mman.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "device_setup.h"
#include "emulator_options.h"
#include "faulty_line.h"
#include "realtime_loop.h"
#include "serial_endpoint.h"
#include "simulated_hal.h"
#include "udp_endpoint.h"

namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void HandleStop(int) { stop_requested.store(true, std::memory_order_relaxed); }

void InstallStopHandlers() {
  struct sigaction action = {};
  action.sa_handler = HandleStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

using namespace bps;
using namespace bps::emulator;

std::unique_ptr<Endpoint> OpenLine(const EmulatorOptions& options, std::string* error) {
  switch (options.line) {
    case EmulatorOptions::Line::kUdp:
      return UdpEndpoint::Open(options.udp_host, options.udp_port, error);
    case EmulatorOptions::Line::kPty:
      return SerialEndpoint::OpenPty(error);
    case EmulatorOptions::Line::kSerial:
      return SerialEndpoint::OpenSerial(options.serial_path, options.baud, error);
  }
  return nullptr;
}

void PrintCounters(const link::DeviceCore& core, const FaultyLine& line,
                   const SimulatedHal& hal, std::uint64_t resyncs) {
  const link::DeviceCounters& c = core.counters();
  const link::DecoderCounters& d = core.decoder_counters();
  std::printf(
      "device: state %s, fault %s; frames accepted %llu, wrong session %llu, replayed %llu, "
      "malformed %llu, commands refused %llu, watchdog trips %llu, sessions opened %llu, "
      "expired %llu, ticks %llu, frames sent %llu, send failures %llu\n",
      link::DeviceStateName(core.state()), link::FaultCauseName(core.fault()),
      static_cast<unsigned long long>(c.frames_accepted),
      static_cast<unsigned long long>(c.frames_wrong_session),
      static_cast<unsigned long long>(c.frames_replayed),
      static_cast<unsigned long long>(c.frames_malformed),
      static_cast<unsigned long long>(c.commands_refused),
      static_cast<unsigned long long>(c.watchdog_trips),
      static_cast<unsigned long long>(c.sessions_opened),
      static_cast<unsigned long long>(c.sessions_expired),
      static_cast<unsigned long long>(c.ticks), static_cast<unsigned long long>(c.frames_sent),
      static_cast<unsigned long long>(c.send_failures));
  std::printf(
      "decoder: frames %llu, bytes %llu, garbage bytes %llu, crc errors %llu, truncated %llu, "
      "oversized %llu, bad version %llu, unknown type %llu\n",
      static_cast<unsigned long long>(d.frames), static_cast<unsigned long long>(d.bytes),
      static_cast<unsigned long long>(d.garbage_bytes),
      static_cast<unsigned long long>(d.crc_errors),
      static_cast<unsigned long long>(d.truncated),
      static_cast<unsigned long long>(d.oversized),
      static_cast<unsigned long long>(d.bad_version),
      static_cast<unsigned long long>(d.unknown_type));
  const FaultCounters& in = line.in_counters();
  const FaultCounters& out = line.out_counters();
  std::printf(
      "faults: in dropped %llu, corrupted %llu, lost while dead %llu; out dropped %llu, "
      "corrupted %llu, lost while dead %llu; loop resyncs %llu; plant failure steps %llu\n",
      static_cast<unsigned long long>(in.dropped),
      static_cast<unsigned long long>(in.corrupted),
      static_cast<unsigned long long>(in.lost_while_dead),
      static_cast<unsigned long long>(out.dropped),
      static_cast<unsigned long long>(out.corrupted),
      static_cast<unsigned long long>(out.lost_while_dead),
      static_cast<unsigned long long>(resyncs),
      static_cast<unsigned long long>(hal.plant_failures()));
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  const auto options = ParseEmulatorOptions(std::vector<std::string>(argv + 1, argv + argc),
                                            &error);
  if (!options) {
    std::fprintf(stderr, "bps-pantograph-emulator: %s\n%s", error.c_str(),
                 EmulatorUsage().c_str());
    return 2;
  }
  if (options->help) {
    std::fputs(EmulatorUsage().c_str(), stdout);
    return 0;
  }
  const auto setup = MakeDeviceSetup(*options, &error);
  if (!setup) {
    std::fprintf(stderr, "bps-pantograph-emulator: %s\n", error.c_str());
    return 2;
  }
  const std::unique_ptr<Endpoint> endpoint = OpenLine(*options, &error);
  if (!endpoint) {
    std::fprintf(stderr, "bps-pantograph-emulator: %s\n", error.c_str());
    return 1;
  }
  InstallStopHandlers();
  if (options->realtime) {
    sched_param priority = {};
    priority.sched_priority = 80;
    if (sched_setscheduler(0, SCHED_FIFO, &priority) != 0 ||
        mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
      std::fprintf(stderr, "bps-pantograph-emulator: --realtime: %s; running at normal "
                   "priority\n", std::strerror(errno));
  }

  const std::uint64_t start_us = MonotonicMicroseconds();
  FaultyLine line(*endpoint, options->faults, options->seed);
  SimulatedHal hal(setup->plant, options->sensor, options->seed + 1000003, line, start_us);
  // The core is large (fixed buffers, the episode's telemetry ring): on the heap, once.
  auto core = std::make_unique<link::DeviceCore>(setup->device, hal);

  std::printf("%s\n", endpoint->Describe().c_str());
  std::fflush(stdout);
  if (!options->quiet) {
    std::fprintf(stderr,
                 "bps-pantograph-emulator: %s, watchdog %d ms, torque limit %g N m, workspace "
                 "x %g..%g m, y %g..%g m\n",
                 endpoint->Describe().c_str(), options->watchdog_ms,
                 setup->device.limits.torque_limit, setup->device.limits.workspace_x_min,
                 setup->device.limits.workspace_x_max, setup->device.limits.workspace_y_min,
                 setup->device.limits.workspace_y_max);
  }

  const auto period_ns = static_cast<std::uint64_t>(std::llround(setup->plant.dt * 1e9));
  const std::uint64_t run_for_us = static_cast<std::uint64_t>(options->run_for_s * 1e6);
  RealtimeLoop loop(period_ns);
  link::DeviceState last_state = core->state();
  loop.Run([&]() {
    if (stop_requested.load(std::memory_order_relaxed)) return false;
    const std::uint64_t now_us = MonotonicMicroseconds();
    if (run_for_us > 0 && now_us - start_us >= run_for_us) return false;
    line.Poll(now_us - start_us,
              [&](link::PeerId peer, const std::uint8_t* data, std::size_t size,
                  bool datagram) {
                core->OnBytes(peer, data, size);
                if (datagram) core->OnDatagramEnd(peer);
              });
    const std::uint64_t tick_us = MonotonicMicroseconds();
    core->Tick();
    hal.StepPlant();
    line.Flush(MonotonicMicroseconds() - start_us);
    if (core->state() != last_state) {
      // The transition log: the test of the watchdog reads the time torques went to zero.
      if (!options->quiet)
        std::fprintf(stderr, "t %llu us: state %s -> %s (fault %s), tau (%g, %g) N m\n",
                     static_cast<unsigned long long>(tick_us),
                     link::DeviceStateName(last_state), link::DeviceStateName(core->state()),
                     link::FaultCauseName(core->fault()), hal.tau1(), hal.tau2());
      // A fault cleared (a limit, the watchdog, an e-stop) with the arm where the motors cannot
      // bring it back (outside the box or at a singularity: it coasted there with the torques
      // zero; the device refuses to move from there): the lab's operator has put it back by
      // hand first.
      const bool cleared = (last_state == link::DeviceState::kFaulted ||
                            last_state == link::DeviceState::kEStopped) &&
                           core->state() == link::DeviceState::kIdle;
      if (cleared && !options->leave_arm && !hal.ArmWhereTheDeviceWorks(setup->device)) {
        hal.PutBackAtHome();
        if (!options->quiet)
          std::fprintf(stderr, "t %llu us: the operator put the arm back at home\n",
                       static_cast<unsigned long long>(tick_us));
      }
      last_state = core->state();
    }
    return true;
  });

  std::printf("%s\n", loop.Report().c_str());
  PrintCounters(*core, line, hal, loop.resyncs());
  std::fflush(stdout);
  return 0;
}
