#pragma once
/// Progress of a long command on stderr.
///
/// On a terminal: one line rewritten in place with '\r' about five times a second
/// ("  1200/5000 it  480 it/s  acceptance 24.3%  elapsed 2.5 s  left 7.9 s"). Otherwise (a pipe,
/// a CI log): a plain line at every 10% of the work, so logs stay readable. The part after the
/// rate is the command's own: the acceptance rate, or any short text ("average return -52.1").

#include <chrono>
#include <cstdio>
#include <string>

namespace bps::cli {

class ProgressReporter {
 public:
  /// `label` prefixes each line ("bps run"); `total` is the number of work items, `unit` their
  /// short name in the rate ("it" for iterations: "480 it/s"); `enabled` false makes every
  /// call a no-op (--quiet).
  ProgressReporter(std::string label, int total, std::string unit, bool enabled = true);

  /// `done` items finished; `acceptance` in [0, 1], or a negative value to leave it out.
  /// Cheap enough to call after every item: it prints only when due.
  void Update(int done, double acceptance = -1.0);
  /// The same with a free-form `detail` after the rate ("" for none).
  void Update(int done, const std::string& detail);
  /// Prints the final state and ends the terminal line.
  void Finish(int done, double acceptance = -1.0);
  void Finish(int done, const std::string& detail);
  /// Prints `text` on its own line (a terminal's progress line is cleared first and redrawn
  /// at the next Update), e.g. "run 2 of 5 done". No-op when disabled.
  void Note(const std::string& text);

  /// "0.4 s", "12.3 s", "4m 05s", "1h 02m".
  static std::string FormatDuration(double seconds);

 private:
  // Whether an Update(done) prints now; advances the terminal timer and the 10% marks.
  bool Due(int done);
  void Print(int done, const std::string& detail);
  void PrintFinal(int done, const std::string& detail);
  static std::string AcceptanceText(double acceptance);
  std::string Line(int done, const std::string& detail, double elapsed) const;

  using Clock = std::chrono::steady_clock;
  std::string label_;
  int total_;
  std::string unit_;
  bool enabled_;
  bool terminal_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  int next_decile_ = 1;  // the next 10% mark for plain output
  bool printed_ = false;
};

}  // namespace bps::cli
