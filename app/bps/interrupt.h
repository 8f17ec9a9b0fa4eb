#pragma once
/// Ctrl-C handling for long commands: the first SIGINT only sets a flag, which the command
/// checks between sampler steps (STYLE.md: "stopping is an atomic flag checked between steps");
/// the handler then restores the default action, so a second Ctrl-C ends the process at once.

namespace bps::cli {

/// Installs the SIGINT handler and clears the flag.
void InstallInterruptHandler();
/// True once SIGINT arrived after InstallInterruptHandler().
bool InterruptRequested();

}  // namespace bps::cli
