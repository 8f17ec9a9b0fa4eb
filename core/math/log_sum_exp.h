#pragma once
/// log sum_i exp(v_i) without overflow: the largest value taken out first.

#include <vector>

namespace bps {

/// log sum_i exp(values_i); -inf for no values or when every value is -inf.
double LogSumExp(const std::vector<double>& values);

}  // namespace bps
