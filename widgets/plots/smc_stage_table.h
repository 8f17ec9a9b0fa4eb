#pragma once
/// The per-stage figures of a tempered SMC run (issue 13), read back from its records' value
/// columns: the runner (experiment/run/smc_runner.h) repeats each stage's temperature, ESS
/// fraction, move acceptance and log evidence on every record of the stage, M records per
/// stage in stage-then-particle order, so that a view needs nothing but the rows.

#include <array>
#include <string_view>
#include <vector>

namespace bps::widgets {

/// The runner's value columns, in its order (SmcRunner::value_columns(), fixed by
/// smc_runner.h; a test checks the two agree).
enum SmcValueColumn : int {
  kSmcStage = 0,
  kSmcParticle,
  kSmcWeight,
  kSmcLogJHat,
  kSmcLogPrior,
  kSmcBeta,
  kSmcEss,
  kSmcAcceptance,
  kSmcLogEvidence,
  kSmcValueColumnCount
};
inline constexpr std::array<std::string_view, kSmcValueColumnCount> kSmcValueColumnNames = {
    "stage", "particle", "weight", "log_J_hat", "log_prior", "beta", "ess", "acceptance",
    "log_evidence"};

/// One entry per stage seen, in stage order.
struct SmcStageTable {
  std::vector<int> stage;            ///< 0 is the initial population (drawn from the prior)
  std::vector<double> beta;          ///< the stage's temperature in [0, final_beta]
  std::vector<double> ess;           ///< conditional ESS fraction of its reweighting, (0, 1]
  std::vector<double> acceptance;    ///< its moves' acceptance rate in [0, 1] (0 at stage 0)
  std::vector<double> log_evidence;  ///< log Z_hat up to and including the stage
  std::vector<int> first_row;        ///< the row of its first record
  std::vector<int> rows;             ///< its records present (M once complete)

  int size() const { return static_cast<int>(stage.size()); }
  /// The newest stage with `population` records present (-1 for none): its index here.
  int NewestComplete(int population) const;
};

/// The table of rows whose values[c][i] is value column c of row i (c as SmcValueColumn).
/// Rows must come in stage order (a stage's rows together); fewer columns than
/// kSmcValueColumnCount give an empty table.
SmcStageTable ReadSmcStages(const std::vector<std::vector<double>>& values);

/// Up to `count` stages to overlay, as indices into `table`'s complete stages (those with
/// `population` rows): the first, the newest and evenly spaced ones between, increasing.
std::vector<int> PickSmcStages(const SmcStageTable& table, int population, int count);

}  // namespace bps::widgets
