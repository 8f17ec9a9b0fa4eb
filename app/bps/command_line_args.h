#pragma once
/// A small strict parser for one command's arguments: `--name value`, `--name=value`, flags and
/// positional arguments. Anything it does not know is a UsageError naming the offending option,
/// so a typo never silently falls back to a default.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bps::cli {

struct OptionSpec {
  std::string name;          ///< with the dashes, e.g. "--iterations"
  bool takes_value = false;  ///< false: a flag such as "--noise-free"
};

class CommandLineArgs {
 public:
  /// Parses `arguments` (the words after the command name). Throws UsageError for an unknown
  /// option, a missing value, an option given twice, a value given to a flag, or more than
  /// `max_positional` positional arguments. "--help" and "-h" are always accepted.
  CommandLineArgs(const std::vector<std::string>& arguments, const std::vector<OptionSpec>& options,
                  int max_positional);

  bool Has(const std::string& name) const;
  bool help() const { return help_; }
  std::optional<std::string> Value(const std::string& name) const;
  /// The value of an option that must be given; UsageError "--out: required" otherwise.
  std::string RequiredValue(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  /// The option as an integer >= 1; nullopt when absent. The accessors throw UsageError when
  /// the value is malformed or out of range.
  std::optional<int> PositiveInt(const std::string& name) const;
  /// The option as a seed (an unsigned 64-bit integer).
  std::optional<std::uint64_t> Seed(const std::string& name) const;
  /// The option as a finite number > 0.
  std::optional<double> PositiveDouble(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;  // flags map to ""
  std::vector<std::string> positional_;
  bool help_ = false;
};

/// Strict conversions used by the accessors above; `field` names the option in the error.
int ParsePositiveInt(const std::string& field, const std::string& text);
std::uint64_t ParseSeed(const std::string& field, const std::string& text);
double ParsePositiveDouble(const std::string& field, const std::string& text);

}  // namespace bps::cli
