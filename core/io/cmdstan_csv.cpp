#include "io/cmdstan_csv.h"

#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

namespace bps {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// One number as CmdStan writes it: decimal, or nan / inf / -inf (a NaN's sign dropped: glibc
// would print "-nan", which not every reader takes).
void WriteNumber(std::FILE* file, double value) {
  if (std::isnan(value)) {
    std::fputs("nan", file);
  } else if (std::isinf(value)) {
    std::fputs(value > 0.0 ? "inf" : "-inf", file);
  } else {
    std::fprintf(file, "%.17g", value);
  }
}

void Comment(std::FILE* file, int depth, const std::string& text) {
  std::fputc('#', file);
  std::fputs(std::string(1 + 2 * depth, ' ').c_str(), file);
  std::fputs(text.c_str(), file);
  std::fputc('\n', file);
}

void Setting(std::FILE* file, int depth, const std::string& key, const std::string& value) {
  Comment(file, depth, key + " = " + value);
}

void CheckChain(const CmdStanChain& chain) {
  if (chain.values.size() % static_cast<std::size_t>(chain.columns()) != 0) {
    throw std::invalid_argument("CmdStan chain " + std::to_string(chain.id) + ": " +
                                std::to_string(chain.values.size()) +
                                " values are not whole rows of " +
                                std::to_string(chain.columns()) + " columns");
  }
  for (const std::string& column : chain.sampler_columns) {
    if (!EndsWith(column, "__") || CmdStanName(column.substr(0, column.size() - 2)) + "__" != column) {
      throw std::invalid_argument("CmdStan sampler column '" + column +
                                  "': expected a name ending in \"__\"");
    }
  }
  for (const std::string& name : chain.parameters) {
    if (CmdStanName(name) != name) {
      throw std::invalid_argument("CmdStan parameter column '" + name +
                                  "': not a valid name (CmdStanName gives '" + CmdStanName(name) +
                                  "')");
    }
  }
}

}  // namespace

std::string CmdStanName(const std::string& name) {
  std::string result;
  for (const char c : name) {
    const bool valid = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
    // Only ASCII letters and digits: isalnum is locale-independent in the "C" locale the
    // program runs in, and a byte >= 0x80 (UTF-8) is replaced.
    result += valid && static_cast<unsigned char>(c) < 0x80 ? c : '_';
  }
  if (result.empty() || std::isalpha(static_cast<unsigned char>(result.front())) == 0) {
    result = "p" + result;
  }
  while (EndsWith(result, "__")) result.pop_back();
  return result;
}

std::vector<std::string> CmdStanNames(const std::vector<std::string>& names) {
  std::vector<std::string> result;
  std::set<std::string> taken;
  for (const std::string& name : names) {
    const std::string base = CmdStanName(name);
    std::string unique = base;
    for (int k = 2; taken.count(unique) != 0; ++k) unique = base + "_" + std::to_string(k);
    taken.insert(unique);
    result.push_back(unique);
  }
  return result;
}

std::string CmdStanFileName(int id) { return "output_" + std::to_string(id) + ".csv"; }

void WriteCmdStanCsv(std::FILE* file, const CmdStanConfig& config, const CmdStanChain& chain) {
  CheckChain(chain);
  // The argument tree in CmdStan's order and indentation (model, method and its sample
  // arguments, id, random, output).
  Setting(file, 0, "model", config.model);
  Setting(file, 0, "method", "sample");
  Comment(file, 1, "sample");
  Setting(file, 2, "num_samples", std::to_string(chain.draws()));
  Setting(file, 2, "num_warmup", "0");
  Setting(file, 2, "save_warmup", "0");
  Setting(file, 2, "thin", "1");
  Setting(file, 2, "algorithm", config.algorithm);
  Comment(file, 3, config.algorithm);
  for (const auto& [key, value] : config.settings) Setting(file, 4, key, value);
  Setting(file, 0, "id", std::to_string(chain.id));
  Comment(file, 0, "random");
  Setting(file, 1, "seed", std::to_string(config.seed));
  Comment(file, 0, "output");
  Setting(file, 1, "file", CmdStanFileName(chain.id));

  std::fputs("lp__", file);
  for (const std::string& column : chain.sampler_columns) std::fprintf(file, ",%s", column.c_str());
  for (const std::string& column : chain.parameters) std::fprintf(file, ",%s", column.c_str());
  std::fputc('\n', file);
  const std::size_t columns = static_cast<std::size_t>(chain.columns());
  for (std::size_t i = 0; i < chain.values.size(); ++i) {
    if (i % columns != 0) std::fputc(',', file);
    WriteNumber(file, chain.values[i]);
    if (i % columns == columns - 1) std::fputc('\n', file);
  }

  // CmdStan's closing block, its spacing included ("Elapsed Time: " then aligned numbers).
  std::fputs("#\n", file);
  std::fprintf(file, "#  Elapsed Time: %.3f seconds (Warm-up)\n", 0.0);
  std::fprintf(file, "#                %.3f seconds (Sampling)\n", config.seconds);
  std::fprintf(file, "#                %.3f seconds (Total)\n", config.seconds);
  std::fputs("#\n", file);
}

}  // namespace bps
