#include "faulty_line.h"

#include <algorithm>
#include <utility>

namespace bps::emulator {

FaultyLine::FaultyLine(Endpoint& endpoint, const FaultOptions& options, std::uint64_t seed)
    // Two generators from one seed, so that inbound traffic does not shift outbound faults.
    : endpoint_(endpoint), in_(options, seed * 2 + 1), out_(options, seed * 2 + 2) {}

void FaultyLine::Enqueue(std::deque<Unit>& queue, FaultInjector& injector,
                         std::uint64_t now_us, Unit unit) {
  unit.release_us = now_us + injector.LatencyMicroseconds();
  if (!queue.empty()) unit.release_us = std::max(unit.release_us, queue.back().release_us);
  queue.push_back(std::move(unit));
}

void FaultyLine::Poll(std::uint64_t now_us, const Endpoint::Receive& deliver) {
  endpoint_.Poll([&](link::PeerId peer, const std::uint8_t* data, std::size_t size,
                     bool datagram) {
    Unit unit{0, peer, datagram, std::vector<std::uint8_t>(data, data + size)};
    if (!in_.Apply(now_us, unit.bytes)) return;
    if (!in_.delays()) {
      deliver(peer, unit.bytes.data(), unit.bytes.size(), datagram);
      return;
    }
    Enqueue(inbound_, in_, now_us, std::move(unit));
  });
  while (!inbound_.empty() && inbound_.front().release_us <= now_us) {
    const Unit& unit = inbound_.front();
    deliver(unit.peer, unit.bytes.data(), unit.bytes.size(), unit.datagram);
    inbound_.pop_front();
  }
}

bool FaultyLine::Send(std::uint64_t now_us, link::PeerId peer, const std::uint8_t* data,
                      std::size_t size) {
  Unit unit{0, peer, true, std::vector<std::uint8_t>(data, data + size)};
  if (!out_.Apply(now_us, unit.bytes)) return true;
  if (!out_.delays() && outbound_.empty())
    return endpoint_.Send(peer, unit.bytes.data(), unit.bytes.size());
  // Bounded: a second's worth of 1 kHz traffic at most (the frames are then lost).
  if (outbound_.size() >= 2000) return false;
  Enqueue(outbound_, out_, now_us, std::move(unit));
  return true;
}

void FaultyLine::Flush(std::uint64_t now_us) {
  while (!outbound_.empty() && outbound_.front().release_us <= now_us) {
    const Unit& unit = outbound_.front();
    endpoint_.Send(unit.peer, unit.bytes.data(), unit.bytes.size());
    outbound_.pop_front();
  }
}

}  // namespace bps::emulator
