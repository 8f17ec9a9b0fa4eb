#pragma once
/// Fault injection on the emulator's line, in both directions: frames (or datagrams, or serial
/// read chunks) dropped or corrupted at random, delayed with jitter, and the whole line dead
/// for a while. Seeded: the same --seed gives the same faults for the same traffic.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rollout/random.h"

namespace bps::emulator {

struct FaultOptions {
  double drop = 0.0;     ///< probability that a unit is lost, [0, 1]
  double corrupt = 0.0;  ///< probability that one random byte of a unit is flipped, [0, 1]
  double delay_ms = 0.0;   ///< added one-way latency, ms, >= 0
  double jitter_ms = 0.0;  ///< latency spread: delay + U(-jitter, +jitter), clamped at 0, ms
  /// The line goes dead (nothing in or out) this many seconds after start; < 0: never.
  double disconnect_after_s = -1.0;
  /// ... for this long, s; < 0: for good.
  double disconnect_for_s = -1.0;
};

struct FaultCounters {
  std::uint64_t dropped = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t lost_while_dead = 0;  ///< units discarded because the line was dead
};

class FaultInjector {
 public:
  FaultInjector(const FaultOptions& options, std::uint64_t seed);
  /// True while the line is dead; `since_start_us` is the emulator's uptime.
  bool LineDead(std::uint64_t since_start_us) const;
  /// Drops or corrupts one unit in place; false when it is dropped (or the line is dead).
  bool Apply(std::uint64_t since_start_us, std::vector<std::uint8_t>& unit);
  /// The extra latency for one unit, microseconds.
  std::uint64_t LatencyMicroseconds();
  bool delays() const { return options_.delay_ms > 0.0 || options_.jitter_ms > 0.0; }
  const FaultCounters& counters() const { return counters_; }

 private:
  FaultOptions options_;
  Rng rng_;
  FaultCounters counters_;
};

}  // namespace bps::emulator
