#pragma once
/// The command line's own error: a bad option or argument (exit status 2, "usage").
///
/// Like ExperimentError it names what was wrong: `field` is the option ("--iterations") and
/// what() is "--iterations: expected a positive integer, got '0'". main.cpp prints it as
/// "bps: error: <what()>" on one line.

#include <stdexcept>
#include <string>

namespace bps::cli {

class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& field, const std::string& problem)
      : std::runtime_error(field.empty() ? problem : field + ": " + problem), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Exit statuses of every command (documented in `bps --help`).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitRuntimeError = 1;  ///< bad experiment file, I/O failure, ...
inline constexpr int kExitUsage = 2;         ///< bad command line
inline constexpr int kExitInterrupted = 130; ///< SIGINT (128 + 2, the shell's convention)

}  // namespace bps::cli
