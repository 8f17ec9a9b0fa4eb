#include "progress_reporter.h"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace bps::cli {

namespace {

// Five updates a second reads as live without flooding a slow terminal.
constexpr std::chrono::milliseconds kTerminalInterval(200);

}  // namespace

ProgressReporter::ProgressReporter(std::string label, int total, std::string unit, bool enabled)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_print_(start_) {}

void ProgressReporter::Update(int done, double acceptance) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (terminal_) {
    if (now - last_print_ < kTerminalInterval) return;
    last_print_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    // "\x1b[K" clears what a longer previous line left at the end.
    std::fprintf(stderr, "\r%s\x1b[K", Line(done, acceptance, elapsed).c_str());
    std::fflush(stderr);
    printed_ = true;
    return;
  }
  // Plain output: one line each time `done` crosses a multiple of 10% of the total.
  auto reached = [&](int decile) {
    return static_cast<long long>(done) * 10 >= static_cast<long long>(decile) * total_;
  };
  if (total_ <= 0 || !reached(next_decile_)) return;
  while (reached(next_decile_)) ++next_decile_;
  if (done >= total_) return;  // Finish() prints the last line
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "%s\n", Line(done, acceptance, elapsed).c_str());
  std::fflush(stderr);
}

void ProgressReporter::Finish(int done, double acceptance) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (terminal_) {
    std::fprintf(stderr, "\r%s\x1b[K\n", Line(done, acceptance, elapsed).c_str());
  } else {
    std::fprintf(stderr, "%s\n", Line(done, acceptance, elapsed).c_str());
  }
  std::fflush(stderr);
}

std::string ProgressReporter::Line(int done, double acceptance, double elapsed) const {
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const int percent = total_ > 0 ? static_cast<int>(100.0 * done / total_) : 100;
  char buffer[256];
  int length = std::snprintf(buffer, sizeof buffer, "%s: %3d%% %d/%d  %.4g %s/s",
                             label_.c_str(), percent, done, total_, rate, unit_.c_str());
  if (acceptance >= 0.0 && length < static_cast<int>(sizeof buffer)) {
    length += std::snprintf(buffer + length, sizeof buffer - length, "  acceptance %.1f%%",
                            100.0 * acceptance);
  }
  std::string line(buffer);
  line += "  elapsed " + FormatDuration(elapsed);
  if (done < total_) {
    line += "  left " + (rate > 0.0 ? FormatDuration((total_ - done) / rate) : std::string("?"));
  }
  return line;
}

std::string ProgressReporter::FormatDuration(double seconds) {
  char buffer[64];
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  if (seconds < 90.0) {
    std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  } else if (seconds < 3600.0) {
    const long total = std::lround(seconds);
    std::snprintf(buffer, sizeof buffer, "%ldm %02lds", total / 60, total % 60);
  } else {
    const long minutes = std::lround(seconds / 60.0);
    std::snprintf(buffer, sizeof buffer, "%ldh %02ldm", minutes / 60, minutes % 60);
  }
  return buffer;
}

}  // namespace bps::cli
