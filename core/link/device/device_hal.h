#pragma once
/// What the device core needs from the hardware (or from the emulator's host harness): encoders,
/// motor torques, a monotonic clock and a byte stream to the host. Nothing else: no OS calls,
/// no allocation, no exceptions behind it are required of the core, so a lab can implement this
/// on its real-time target and run the same safety logic (core/link/PROTOCOL.md, "Device").

#include <cstddef>
#include <cstdint>

namespace bps::link {

/// The motor joints as measured (five_bar_kinematics.h for the angle convention).
struct EncoderReading {
  double q1 = 0.0, q2 = 0.0;          ///< rad
  double q1_dot = 0.0, q2_dot = 0.0;  ///< rad/s (the drive's estimate, or differenced)
};

/// Who sent bytes: the harness numbers its peers (a UDP endpoint, the one serial line). 0 is
/// never a peer.
using PeerId = std::uint64_t;

class DeviceHal {
 public:
  virtual ~DeviceHal() = default;
  virtual EncoderReading ReadEncoders() = 0;
  /// Motor torques for the coming tick, N m. The core has already limited them.
  virtual void WriteTorques(double tau1, double tau2) = 0;
  /// Monotonic time, microseconds.
  virtual std::uint64_t NowMicroseconds() = 0;
  /// Queues bytes for `peer`; false if they could not be queued (the frame is then lost, as on a
  /// bad line; the core does not retry).
  virtual bool SendBytes(PeerId peer, const std::uint8_t* data, std::size_t size) = 0;
};

}  // namespace bps::link
