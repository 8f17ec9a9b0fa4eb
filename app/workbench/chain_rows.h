#pragma once
/// The run's rows split by chain (issue 12: a PMMH run of K chains appends the chains' records
/// interleaved in whatever order their threads deliver them). Each chain's rows keep their
/// order, so chain c's i-th value is its iteration first_iteration[c] + i. Rows without a chain
/// column (an older caller's hand-made RunRows) are all chain 0.

#include <vector>

#include "run_buffer.h"

namespace bps::workbench {

struct ChainColumns {
  int chains = 0;                    ///< 1 + the largest chain index seen; 0 without rows
  std::vector<int> first_iteration;  ///< per chain: the iteration of its first row
  std::vector<int> rows;             ///< per chain: how many rows it has
  /// theta[k][c][i]: parameter k of chain c's i-th row.
  std::vector<std::vector<std::vector<double>>> theta;
  int longest() const;  ///< the most rows of any chain (0 without rows)
};

/// Splits `rows` by RunRows::chain. O(rows x parameters).
ChainColumns SplitChains(const RunRows& rows);

/// The number of chains in `rows` (1 + the largest chain index; 0 without rows).
int ChainCount(const RunRows& rows);

/// The first iteration after burn-in: `burn_in_percent` of the longest chain's rows after its
/// first iteration (the traces' shading and the histograms' cut, per chain, not of all rows).
int BurnInIteration(const ChainColumns& chains, int burn_in_percent);

/// The same from the rows themselves (without splitting the columns): the chains' row counts
/// and first iterations read off RunRows::chain and iteration.
int BurnInIteration(const RunRows& rows, int burn_in_percent);

/// Chain c's draws of parameter k from iteration `burn_in` on, all chains cut to the shortest
/// such tail (DiagnoseParameter wants equal lengths). Chains with no draw left are dropped.
std::vector<std::vector<double>> PostBurnInDraws(const ChainColumns& chains, int parameter,
                                                 int burn_in);

}  // namespace bps::workbench
