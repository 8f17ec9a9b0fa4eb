#pragma once
/// The endpoint seen through the fault injector: what the device core receives and sends.
/// Inbound units (datagrams, serial read chunks) and outbound frames pass Apply (drop,
/// corrupt, dead line) and, with --delay/--jitter, wait in a FIFO until their release time
/// (order is kept, as on a line: a late unit holds back those behind it).

#include <cstdint>
#include <deque>
#include <vector>

#include "endpoint.h"
#include "fault_injector.h"

namespace bps::emulator {

class FaultyLine {
 public:
  FaultyLine(Endpoint& endpoint, const FaultOptions& options, std::uint64_t seed);
  /// Reads the endpoint and hands what survives, once due, to `deliver`. `now_us`: uptime.
  void Poll(std::uint64_t now_us, const Endpoint::Receive& deliver);
  /// One outbound frame. True when it was sent or is waiting (a frame the injector drops
  /// counts as sent: the core cannot tell, as on a real line).
  bool Send(std::uint64_t now_us, link::PeerId peer, const std::uint8_t* data,
            std::size_t size);
  /// Sends the delayed frames that are due.
  void Flush(std::uint64_t now_us);
  const FaultCounters& in_counters() const { return in_.counters(); }
  const FaultCounters& out_counters() const { return out_.counters(); }

 private:
  struct Unit {
    std::uint64_t release_us;
    link::PeerId peer;
    bool datagram;
    std::vector<std::uint8_t> bytes;
  };
  void Enqueue(std::deque<Unit>& queue, FaultInjector& injector, std::uint64_t now_us,
               Unit unit);

  Endpoint& endpoint_;
  FaultInjector in_, out_;
  std::deque<Unit> inbound_, outbound_;
};

}  // namespace bps::emulator
