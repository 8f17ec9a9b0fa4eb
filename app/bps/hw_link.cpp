#include "hw_link.h"

#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "cli_error.h"

namespace bps::cli {

link::LinkAddress LinkOption(const CommandLineArgs& args) {
  const std::string text = args.RequiredValue("--link");
  std::string error;
  const std::optional<link::LinkAddress> address = link::ParseLinkAddress(text, &error);
  if (!address) throw UsageError("--link", error);
  return *address;
}

void ConnectOrThrow(link::LinkClient& client, const link::LinkAddress& address) {
  client.Connect(address);
  std::string error;
  if (!client.WaitConnected(std::chrono::seconds(5), &error)) {
    throw std::runtime_error(error.empty() ? "no answer from " + address.ToString() + " within 5 s"
                                           : error);
  }
}

std::string LinkSummary(const link::LinkHealth& health) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, "link %s, device %s%s%s, rtt %.1f ms, loss %.1f%%",
                link::LinkStateName(health.link), link::DeviceStateName(health.device_state),
                (health.flags & link::kFlagHomed) != 0 ? " (homed)" : "",
                health.fault != link::FaultCause::kNone
                    ? (std::string(" [") + link::FaultCauseName(health.fault) + "]").c_str()
                    : "",
                health.rtt_ms, health.loss_percent);
  return buffer;
}

}  // namespace bps::cli
