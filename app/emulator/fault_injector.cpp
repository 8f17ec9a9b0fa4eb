#include "fault_injector.h"

#include <algorithm>
#include <cmath>

namespace bps::emulator {

FaultInjector::FaultInjector(const FaultOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed) {}

bool FaultInjector::LineDead(std::uint64_t since_start_us) const {
  if (options_.disconnect_after_s < 0.0) return false;
  const double t = static_cast<double>(since_start_us) * 1e-6;
  if (t < options_.disconnect_after_s) return false;
  return options_.disconnect_for_s < 0.0 ||
         t < options_.disconnect_after_s + options_.disconnect_for_s;
}

bool FaultInjector::Apply(std::uint64_t since_start_us, std::vector<std::uint8_t>& unit) {
  if (LineDead(since_start_us)) {
    ++counters_.lost_while_dead;
    return false;
  }
  if (options_.drop > 0.0 && Uniform01(rng_) < options_.drop) {
    ++counters_.dropped;
    return false;
  }
  if (options_.corrupt > 0.0 && !unit.empty() && Uniform01(rng_) < options_.corrupt) {
    const std::size_t at = static_cast<std::size_t>(rng_() % unit.size());
    // XOR with a nonzero byte: the byte always changes.
    unit[at] ^= static_cast<std::uint8_t>(1 + rng_() % 255);
    ++counters_.corrupted;
  }
  return true;
}

std::uint64_t FaultInjector::LatencyMicroseconds() {
  double ms = options_.delay_ms;
  if (options_.jitter_ms > 0.0) ms += options_.jitter_ms * (2.0 * Uniform01(rng_) - 1.0);
  return static_cast<std::uint64_t>(std::llround(std::max(0.0, ms) * 1000.0));
}

}  // namespace bps::emulator
