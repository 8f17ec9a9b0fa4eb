#include <charconv>
#include <cmath>
#include <vector>

#include "experiment/experiment.h"

namespace bps {

namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

Eigen::VectorXd ParseTheta(const std::string& text, int dimension) {
  const std::string field = "--theta";
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    items.push_back(Trim(text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (Trim(text).empty()) items.clear();
  if (static_cast<int>(items.size()) != dimension) {
    throw ExperimentError(field, "expected " + std::to_string(dimension) +
                                     " comma-separated numbers, got " +
                                     std::to_string(items.size()) + " in '" + text + "'");
  }
  Eigen::VectorXd theta(dimension);
  for (int i = 0; i < dimension; ++i) {
    const std::string& item = items[i];
    const std::string where = "number " + std::to_string(i + 1) + " ('" + item + "')";
    // from_chars: locale-independent, and the whole item must be consumed ("1.5x" is an error).
    // A leading '+' is accepted as people write it; from_chars itself does not.
    const char* begin = item.data();
    const char* end = item.data() + item.size();
    if (begin != end && *begin == '+' && begin + 1 != end && begin[1] != '-') ++begin;
    double value = 0.0;
    const auto [ptr, error] = std::from_chars(begin, end, value);
    if (item.empty()) throw ExperimentError(field, "number " + std::to_string(i + 1) + " is empty");
    if (error == std::errc::result_out_of_range) {
      throw ExperimentError(field, where + " is outside the range of a double");
    }
    if (error != std::errc() || ptr != end) {
      throw ExperimentError(field, where + " is not a number");
    }
    if (!std::isfinite(value)) throw ExperimentError(field, where + " is not finite");
    theta[i] = value;
  }
  return theta;
}

}  // namespace bps
