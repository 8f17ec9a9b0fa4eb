#include "command_line_args.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "cli_error.h"

namespace bps::cli {

namespace {

const OptionSpec* FindOption(const std::vector<OptionSpec>& options, const std::string& name) {
  for (const OptionSpec& option : options) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

// from_chars over the whole text: no leading spaces, no trailing garbage, no '+'.
template <typename T>
bool ParseWhole(const std::string& text, T& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, error] = std::from_chars(begin, end, value);
  return error == std::errc() && ptr == end && !text.empty();
}

}  // namespace

CommandLineArgs::CommandLineArgs(const std::vector<std::string>& arguments,
                                 const std::vector<OptionSpec>& options, int max_positional) {
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& word = arguments[i];
    if (word == "--help" || word == "-h") {
      help_ = true;
      continue;
    }
    if (word.size() < 2 || word[0] != '-') {
      positional_.push_back(word);
      continue;
    }
    std::string name = word;
    std::optional<std::string> inline_value;
    if (const std::size_t equals = word.find('='); equals != std::string::npos) {
      name = word.substr(0, equals);
      inline_value = word.substr(equals + 1);
    }
    const OptionSpec* option = FindOption(options, name);
    if (option == nullptr) throw UsageError(name, "unknown option (see --help)");
    if (values_.count(name) != 0) throw UsageError(name, "given more than once");
    if (!option->takes_value) {
      if (inline_value) throw UsageError(name, "takes no value");
      values_[name] = "";
    } else if (inline_value) {
      values_[name] = *inline_value;
    } else {
      // The next word is the value even if it starts with '-' (e.g. --theta -1,2).
      if (i + 1 >= arguments.size()) throw UsageError(name, "expected a value");
      values_[name] = arguments[++i];
    }
  }
  if (!help_ && static_cast<int>(positional_.size()) > max_positional) {
    throw UsageError(positional_[max_positional], max_positional == 0
                                                      ? "this command takes no file argument"
                                                      : "unexpected extra argument");
  }
}

bool CommandLineArgs::Has(const std::string& name) const { return values_.count(name) != 0; }

std::optional<std::string> CommandLineArgs::Value(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) return std::nullopt;
  return found->second;
}

std::string CommandLineArgs::RequiredValue(const std::string& name) const {
  const std::optional<std::string> value = Value(name);
  if (!value) throw UsageError(name, "required (see --help)");
  if (value->empty()) throw UsageError(name, "must not be empty");
  return *value;
}

std::optional<int> CommandLineArgs::PositiveInt(const std::string& name) const {
  const std::optional<std::string> value = Value(name);
  if (!value) return std::nullopt;
  return ParsePositiveInt(name, *value);
}

std::optional<std::uint64_t> CommandLineArgs::Seed(const std::string& name) const {
  const std::optional<std::string> value = Value(name);
  if (!value) return std::nullopt;
  return ParseSeed(name, *value);
}

std::optional<double> CommandLineArgs::PositiveDouble(const std::string& name) const {
  const std::optional<std::string> value = Value(name);
  if (!value) return std::nullopt;
  return ParsePositiveDouble(name, *value);
}

int ParsePositiveInt(const std::string& field, const std::string& text) {
  int value = 0;
  if (!ParseWhole(text, value) || value < 1) {
    throw UsageError(field, "expected an integer >= 1, got '" + text + "'");
  }
  return value;
}

std::uint64_t ParseSeed(const std::string& field, const std::string& text) {
  std::uint64_t value = 0;
  if (!ParseWhole(text, value)) {
    throw UsageError(field, "expected an integer in [0, 2^64), got '" + text + "'");
  }
  return value;
}

double ParsePositiveDouble(const std::string& field, const std::string& text) {
  double value = 0.0;
  if (!ParseWhole(text, value) || !std::isfinite(value) || !(value > 0.0)) {
    throw UsageError(field, "expected a finite number > 0, got '" + text + "'");
  }
  return value;
}

}  // namespace bps::cli
