#pragma once
/// Internal to the runners: printf into a std::string for their reports, and the JSON helpers
/// of their summary fields.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace bps::internal {

/// printf into a std::string (at most 511 characters), format-checked by the compiler.
[[gnu::format(printf, 1, 2)]] std::string Format(const char* format, ...);

/// The elements of `vector`; a non-finite one is written as null in JSON, which is what a
/// reader should see for an undefined ESS or mean.
std::vector<double> ToStdVector(const Eigen::VectorXd& vector);

}  // namespace bps::internal
