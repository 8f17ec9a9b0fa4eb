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
  if (!Due(done)) return;
  Print(done, AcceptanceText(acceptance));
}

void ProgressReporter::Update(int done, const std::string& detail) {
  if (!Due(done)) return;
  Print(done, detail);
}

void ProgressReporter::Finish(int done, double acceptance) {
  PrintFinal(done, AcceptanceText(acceptance));
}

void ProgressReporter::Finish(int done, const std::string& detail) { PrintFinal(done, detail); }

void ProgressReporter::Note(const std::string& text) {
  if (!enabled_) return;
  if (terminal_ && printed_) {
    std::fprintf(stderr, "\r\x1b[K%s\n", text.c_str());
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

bool ProgressReporter::Due(int done) {
  if (!enabled_) return false;
  if (terminal_) {
    const Clock::time_point now = Clock::now();
    if (now - last_print_ < kTerminalInterval) return false;
    last_print_ = now;
    return true;
  }
  // Plain output: one line each time `done` crosses a multiple of 10% of the total.
  auto reached = [&](int decile) {
    return static_cast<long long>(done) * 10 >= static_cast<long long>(decile) * total_;
  };
  if (total_ <= 0 || !reached(next_decile_)) return false;
  while (reached(next_decile_)) ++next_decile_;
  return done < total_;  // Finish() prints the last line
}

void ProgressReporter::Print(int done, const std::string& detail) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (terminal_) {
    // "\x1b[K" clears what a longer previous line left at the end.
    std::fprintf(stderr, "\r%s\x1b[K", Line(done, detail, elapsed).c_str());
    printed_ = true;
  } else {
    std::fprintf(stderr, "%s\n", Line(done, detail, elapsed).c_str());
  }
  std::fflush(stderr);
}

void ProgressReporter::PrintFinal(int done, const std::string& detail) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (terminal_) {
    std::fprintf(stderr, "\r%s\x1b[K\n", Line(done, detail, elapsed).c_str());
  } else {
    std::fprintf(stderr, "%s\n", Line(done, detail, elapsed).c_str());
  }
  std::fflush(stderr);
}

std::string ProgressReporter::AcceptanceText(double acceptance) {
  if (!(acceptance >= 0.0)) return {};
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "acceptance %.1f%%", 100.0 * acceptance);
  return buffer;
}

std::string ProgressReporter::Line(int done, const std::string& detail, double elapsed) const {
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const int percent = total_ > 0 ? static_cast<int>(100.0 * done / total_) : 100;
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s: %3d%% %d/%d  %.4g %s/s", label_.c_str(), percent,
                done, total_, rate, unit_.c_str());
  std::string line(buffer);
  if (!detail.empty()) line += "  " + detail;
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
