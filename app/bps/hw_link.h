#pragma once
/// What the `bps hw` subcommands share: the --link option and a connected LinkClient.

#include <memory>
#include <string>

#include "command_line_args.h"
#include "link/host/link_client.h"
#include "link/transport/link_address.h"

namespace bps::cli {

/// The required --link option, parsed; UsageError("--link", the parser's message) otherwise.
link::LinkAddress LinkOption(const CommandLineArgs& args);

/// Connects and waits for the handshake; std::runtime_error("no answer from LINK within
/// 5 s: ...") when the device does not answer.
void ConnectOrThrow(link::LinkClient& client, const link::LinkAddress& address);

/// One line on the link for progress and status: "connected, device ready (homed), rtt 0.4 ms,
/// loss 0.0%".
std::string LinkSummary(const link::LinkHealth& health);

}  // namespace bps::cli
