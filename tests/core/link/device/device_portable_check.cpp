// The portable device core, run as a lab's target would run it: built with -fno-exceptions
// -fno-rtti from bps_device_portable only (no Qt, no bps_core), against a HAL that simulates
// the pantograph, with a minimal host that speaks the protocol. It goes through a handshake,
// Enable, homing, SetGains, a 2 s computed-torque episode (every sample received, a completed
// EpisodeEnd) and an emergency stop (zero torques, Ack with kFlagTorqueZero), and counts heap
// allocations after the core's constructor: there must be none. Exit code 0 when all holds.

#include <boost/throw_exception.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "link/device/device_core.h"
#include "link/protocol/frame.h"
#include "link/protocol/payload_codec.h"
#include "plants/pantograph/pantograph.h"

// Without exceptions Boost asks the program for these, as it would on a lab's target.
#if defined(BOOST_NO_EXCEPTIONS)
namespace boost {
void throw_exception(const std::exception&) { std::abort(); }
void throw_exception(const std::exception&, const boost::source_location&) { std::abort(); }
}  // namespace boost
#endif

// Every heap allocation of the program passes here; after `g_armed` is set, it is counted.
namespace {
bool g_armed = false;
unsigned long g_allocations_after_start = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_armed) ++g_allocations_after_start;
  void* p = std::malloc(size ? size : 1);
  if (!p) std::abort();
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace bps;
using namespace bps::link;

constexpr PeerId kHost = 1;

// The pantograph simulated under the torques the core writes; bytes to the host are kept in a
// fixed buffer.
class SimulatedHal final : public DeviceHal {
 public:
  explicit SimulatedHal(const PantographParameters& p) : plant_(p) {
    q1_ = plant_.HomeAngles().x() + 0.03;
    q2_ = plant_.HomeAngles().y() - 0.02;
  }
  EncoderReading ReadEncoders() override { return {q1_, q2_, w1_, w2_}; }
  void WriteTorques(double tau1, double tau2) override {
    tau_ = Eigen::Vector2d(tau1, tau2);
    if (!(std::abs(tau1) <= 1.0 && std::abs(tau2) <= 1.0)) ++torque_violations;
  }
  std::uint64_t NowMicroseconds() override { return now; }
  bool SendBytes(PeerId, const std::uint8_t* data, std::size_t size) override {
    if (out_size + size > sizeof out) return false;
    for (std::size_t i = 0; i < size; ++i) out[out_size + i] = data[i];
    out_size += size;
    return true;
  }
  // Semi-implicit Euler in 10 substeps of the 1 ms period: plenty for a check of the loop.
  void Step() {
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector2d a = plant_.JointAcceleration(q1_, q2_, w1_, w2_, tau_);
      w1_ += 1e-4 * a.x();
      w2_ += 1e-4 * a.y();
      q1_ += 1e-4 * w1_;
      q2_ += 1e-4 * w2_;
    }
    now += 1000;
  }
  const Eigen::Vector2d& tau() const { return tau_; }

  std::uint64_t now = 5'000'000;
  std::uint8_t out[256 * 1024];
  std::size_t out_size = 0;
  int torque_violations = 0;

 private:
  PantographPlant plant_;
  double q1_, q2_, w1_ = 0.0, w2_ = 0.0;
  Eigen::Vector2d tau_ = Eigen::Vector2d::Zero();
};

// What the minimal host saw.
struct HostView {
  std::uint32_t session = 0;
  std::uint32_t sequence = 0;
  Ack last_ack;
  bool got_ack = false;
  std::uint16_t flags = 0;  // from the last heartbeat or telemetry
  DeviceState state = DeviceState::kIdle;
  std::uint32_t episode_samples = 0;
  bool episode_ended = false;
  EpisodeEnd end;
};

StreamDecoder g_host_decoder;  // static: its buffer stays off the stack

void Receive(SimulatedHal& hal, HostView* view) {
  for (std::size_t pos = 0; pos < hal.out_size; pos += kMaxFrameSize) {
    const std::size_t n = hal.out_size - pos < kMaxFrameSize ? hal.out_size - pos : kMaxFrameSize;
    g_host_decoder.Feed(hal.out + pos, n);
    Frame frame;
    while (g_host_decoder.Next(&frame)) {
      HelloReply reply;
      Ack ack;
      Heartbeat heartbeat;
      Telemetry telemetry;
      EpisodeEnd end;
      if (DecodeMessage(frame, &reply)) {
        view->session = reply.session_id;
      } else if (DecodeMessage(frame, &ack)) {
        view->last_ack = ack;
        view->got_ack = true;
      } else if (DecodeMessage(frame, &heartbeat)) {
        view->flags = heartbeat.flags;
        view->state = heartbeat.state;
      } else if (DecodeMessage(frame, &telemetry)) {
        view->flags = telemetry.samples[telemetry.count - 1].flags;
        view->state = telemetry.state;
        if (telemetry.episode_id != 0) view->episode_samples += telemetry.count;
      } else if (DecodeMessage(frame, &end)) {
        view->end = end;
        view->episode_ended = true;
      }
    }
  }
  hal.out_size = 0;
}

std::uint8_t g_frame[kMaxFrameSize];

template <typename T>
void Send(DeviceCore& core, HostView* view, const T& message) {
  const std::size_t n = EncodeMessage(message, view->session, ++view->sequence, g_frame,
                                      sizeof g_frame);
  view->got_ack = false;
  core.OnBytes(kHost, g_frame, n);
  core.OnDatagramEnd(kHost);
}

void SendEmpty(DeviceCore& core, HostView* view, MessageType type) {
  const std::size_t n =
      EncodeEmptyMessage(type, view->session, ++view->sequence, g_frame, sizeof g_frame);
  view->got_ack = false;
  core.OnBytes(kHost, g_frame, n);
  core.OnDatagramEnd(kHost);
}

// One control period with a host heartbeat every 20 ticks.
void Tick(DeviceCore& core, SimulatedHal& hal, HostView* view, int* ticks) {
  if ((*ticks)++ % 20 == 0) {
    Heartbeat heartbeat;
    heartbeat.sender_time_us = hal.now;
    Send(core, view, heartbeat);
  }
  core.Tick();
  hal.Step();
  Receive(hal, view);
}

bool Check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what);
  return ok;
}

bool AckedOk(const HostView& view) { return view.got_ack && view.last_ack.result == AckResult::kOk; }

}  // namespace

int main() {
  DeviceConfig config;
  if (const char* error = CheckDeviceConfig(config)) {
    std::printf("FAIL: the default config: %s\n", error);
    return 1;
  }
  static SimulatedHal hal(config.plant);
  static DeviceCore core(config, hal);
  static HostView view;
  g_armed = true;  // from here on, nothing may allocate
  int ticks = 0;
  bool ok = true;
  {
    // The counter itself works: one allocation here is seen (volatile: not elided).
    int* volatile probe = new int(1);
    delete probe;
    ok &= Check(g_allocations_after_start == 1, "the allocation counter counts");
    g_allocations_after_start = 0;
  }

  // Hello travels outside any session: session id 0, sequence 0 (PROTOCOL.md 6).
  Hello hello;
  hello.client_nonce = 0x5EED;
  const std::size_t hello_size = EncodeMessage(hello, 0, 0, g_frame, sizeof g_frame);
  core.OnBytes(kHost, g_frame, hello_size);
  core.OnDatagramEnd(kHost);
  Receive(hal, &view);
  ok &= Check(view.session != 0 && view.session == core.session_id(), "handshake");

  SendEmpty(core, &view, MessageType::kEnable);
  Receive(hal, &view);
  ok &= Check(AckedOk(view) && core.state() == DeviceState::kReady, "enable");

  SendEmpty(core, &view, MessageType::kHome);
  Receive(hal, &view);
  ok &= Check(AckedOk(view) && core.state() == DeviceState::kHoming, "home");
  for (int i = 0; i < 5000 && core.state() == DeviceState::kHoming; ++i) {
    Tick(core, hal, &view, &ticks);
  }
  // A few more ticks so that a heartbeat reports the homed flag.
  for (int i = 0; i < 60; ++i) Tick(core, hal, &view, &ticks);
  ok &= Check(core.state() == DeviceState::kReady && (view.flags & kFlagHomed), "homed");

  SetGains gains;
  gains.law = ControlLaw::kComputedTorque;
  gains.kp_x = gains.kp_y = 900.0;
  gains.kd_x = gains.kd_y = 60.0;
  gains.noise_sd = 1.0;
  Send(core, &view, gains);
  Receive(hal, &view);
  ok &= Check(AckedOk(view), "set gains");

  StartEpisode start;
  start.episode_id = 1;
  start.ticks = 2000;
  start.noise_seed = 17;
  Send(core, &view, start);
  Receive(hal, &view);
  ok &= Check(AckedOk(view) && core.state() == DeviceState::kRunning, "start episode");
  for (int i = 0; i < 2100 && !view.episode_ended; ++i) Tick(core, hal, &view, &ticks);
  ok &= Check(view.episode_ended && view.end.result == EpisodeResult::kCompleted &&
                  view.end.ticks_run == 2000,
              "episode completed");
  ok &= Check(view.episode_samples == 2000, "2000 episode samples received");

  for (int i = 0; i < 100; ++i) Tick(core, hal, &view, &ticks);
  SendEmpty(core, &view, MessageType::kEmergencyStop);
  Receive(hal, &view);
  ok &= Check(AckedOk(view) && (view.last_ack.flags & kFlagTorqueZero) &&
                  hal.tau().x() == 0.0 && hal.tau().y() == 0.0 &&
                  core.state() == DeviceState::kEStopped,
              "emergency stop");
  for (int i = 0; i < 200; ++i) Tick(core, hal, &view, &ticks);
  ok &= Check(hal.tau().x() == 0.0 && hal.tau().y() == 0.0 &&
                  core.state() == DeviceState::kEStopped,
              "e-stop latched");

  ok &= Check(hal.torque_violations == 0, "every torque within the limit");
  g_armed = false;
  std::printf("ticks %d, frames sent %llu, allocations after construction %lu\n", ticks,
              static_cast<unsigned long long>(core.counters().frames_sent),
              g_allocations_after_start);
  ok &= Check(g_allocations_after_start == 0, "no heap allocation after construction");
  return ok ? 0 : 1;
}
