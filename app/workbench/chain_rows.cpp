#include "chain_rows.h"

#include <algorithm>
#include <limits>

namespace bps::workbench {

int ChainColumns::longest() const {
  return rows.empty() ? 0 : *std::max_element(rows.begin(), rows.end());
}

int ChainCount(const RunRows& rows) {
  if (rows.size() == 0) return 0;
  if (rows.chain.empty()) return 1;
  return 1 + *std::max_element(rows.chain.begin(), rows.chain.end());
}

ChainColumns SplitChains(const RunRows& rows) {
  ChainColumns out;
  out.chains = ChainCount(rows);
  const auto chains = static_cast<std::size_t>(out.chains);
  const bool has_chain = static_cast<int>(rows.chain.size()) == rows.size();
  out.first_iteration.assign(chains, 0);
  out.rows.assign(chains, 0);
  std::vector<bool> seen(chains, false);
  for (int r = 0; r < rows.size(); ++r) {
    const auto c = static_cast<std::size_t>(has_chain ? std::max(rows.chain[r], 0) : 0);
    if (!seen[c]) {
      seen[c] = true;
      out.first_iteration[c] = rows.iteration[r];
    }
    out.rows[c] += 1;
  }
  out.theta.resize(rows.theta.size());
  for (std::size_t k = 0; k < rows.theta.size(); ++k) {
    out.theta[k].resize(chains);
    for (std::size_t c = 0; c < chains; ++c) {
      out.theta[k][c].reserve(static_cast<std::size_t>(out.rows[c]));
    }
    const std::vector<double>& column = rows.theta[k];
    const int count = std::min(rows.size(), static_cast<int>(column.size()));
    for (int r = 0; r < count; ++r) {
      const auto c = static_cast<std::size_t>(has_chain ? std::max(rows.chain[r], 0) : 0);
      out.theta[k][c].push_back(column[static_cast<std::size_t>(r)]);
    }
  }
  return out;
}

int BurnInIteration(const ChainColumns& chains, int burn_in_percent) {
  if (chains.chains == 0) return 0;
  const int first = *std::min_element(chains.first_iteration.begin(), chains.first_iteration.end());
  return first + chains.longest() * std::clamp(burn_in_percent, 0, 100) / 100;
}

int BurnInIteration(const RunRows& rows, int burn_in_percent) {
  RunRows index;  // the rows without their columns: SplitChains then only counts
  index.iteration = rows.iteration;
  index.chain = rows.chain;
  return BurnInIteration(SplitChains(index), burn_in_percent);
}

std::vector<std::vector<double>> PostBurnInDraws(const ChainColumns& chains, int parameter,
                                                 int burn_in) {
  std::vector<std::vector<double>> draws;
  if (parameter < 0 || parameter >= static_cast<int>(chains.theta.size())) return draws;
  int shortest = std::numeric_limits<int>::max();
  std::vector<int> skip;
  for (int c = 0; c < chains.chains; ++c) {
    const auto& column = chains.theta[parameter][c];
    const int s = std::clamp(burn_in - chains.first_iteration[c], 0,
                             static_cast<int>(column.size()));
    const int left = static_cast<int>(column.size()) - s;
    if (left <= 0) continue;
    skip.push_back(c);
    skip.push_back(s);
    shortest = std::min(shortest, left);
  }
  for (std::size_t j = 0; j < skip.size(); j += 2) {
    const auto& column = chains.theta[parameter][skip[j]];
    const auto begin = column.begin() + skip[j + 1];
    draws.emplace_back(begin, begin + shortest);
  }
  return draws;
}

}  // namespace bps::workbench
