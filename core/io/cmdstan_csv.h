#pragma once
/// One chain's draws as a CmdStan output CSV (the "Stan CSV File Format" of the CmdStan
/// guide), so that ArviZ's from_cmdstan, CmdStanPy's from_csv, CmdStanR's read_cmdstan_csv
/// (hence R's posterior) and ShinyStan read our chains without conversion. The file is:
///   # model = NAME                    initial comments: CmdStan's argument tree, one
///   # method = sample                 "key = value" a line, indented by depth
///   #   sample
///   #     num_samples = K             one data row per draw, K rows
///   #     num_warmup = 0              (our burn-in is a reporting window, not a warm-up:
///   #     save_warmup = 0              every draw is saved and none is marked warm-up)
///   #     thin = 1
///   #     algorithm = ALGORITHM       then the sampler's own settings, one level deeper
///   #       ALGORITHM
///   #         key = value ...
///   # id = ID                         the chain, from 1
///   # random
///   #   seed = SEED
///   # output
///   #   file = output_ID.csv
///   lp__,<sampler columns>,<parameters>     the header row
///   <draws>                                  numbers only: %.17g, "nan", "inf", "-inf"
///   #
///   #  Elapsed Time: 0 seconds (Warm-up)       the timing block CmdStan ends with
///   #                S seconds (Sampling)
///   #                S seconds (Total)
///   #
/// There is no "# Adaptation terminated" block: CmdStan writes it between warm-up and
/// sampling to give HMC's step size and metric, and a random-walk chain has neither (and
/// CmdStanPy's reader for samplers without them, fixed_param's, stops at a comment inside the
/// data). Readers take every column ending in "__" as a sampler statistic and split the
/// others' names at '.' into indices, so parameter names go through CmdStanName().

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace bps {

/// The comment lines of one file.
struct CmdStanConfig {
  std::string model = "bps";  ///< "# model", a CmdStanName (readers compare it across files)
  std::uint64_t seed = 0;     ///< "# seed": the run's seed (one for all chains, as CmdStan)
  std::string algorithm;      ///< "# algorithm = ...", e.g. "pmmh"
  /// The algorithm's settings, written under it in order: ("particles", "100"), ... Values
  /// must be one token without '=' (readers split the line there).
  std::vector<std::pair<std::string, std::string>> settings;
  double seconds = 0.0;       ///< the "(Sampling)" and "(Total)" elapsed time, wall seconds
};

/// One chain's table: column lp__, then the sampler columns, then the parameters.
struct CmdStanChain {
  int id = 1;  ///< CmdStan's chain id ("# id", output_ID.csv), from 1
  /// After lp__: each ends in "__" ("accept_stat__", ...).
  std::vector<std::string> sampler_columns;
  /// The parameters' column names, valid for readers (CmdStanName).
  std::vector<std::string> parameters;
  /// Row-major draws: per draw lp__, the sampler columns, the parameters (columns() values).
  std::vector<double> values;

  int columns() const {
    return 1 + static_cast<int>(sampler_columns.size() + parameters.size());
  }
  int draws() const { return static_cast<int>(values.size()) / columns(); }
};

/// `name` made a valid Stan identifier and a column readers take for one scalar parameter:
/// letters, digits and '_' (anything else, '.' included, becomes '_'), starting with a letter
/// ("p" is put before a leading digit or '_', "p" alone stands for an empty name), and not
/// ending in "__" (that suffix marks a sampler column: trailing '_' are cut to one).
/// "k1_phi_x" stays "k1_phi_x"; "cartpole-quadratic.n1" becomes "cartpole_quadratic_n1".
std::string CmdStanName(const std::string& name);

/// CmdStanName of each, with "_2", "_3", ... appended to a name already taken, so that
/// distinct parameters stay distinct columns.
std::vector<std::string> CmdStanNames(const std::vector<std::string>& names);

/// The file name of chain `id`: "output_ID.csv", as CmdStan's default output file.
std::string CmdStanFileName(int id);

/// Writes `chain` with `config`'s comments to `file` (which the caller owns). Throws
/// std::invalid_argument when the chain is inconsistent (values not a whole number of rows,
/// a sampler column not ending in "__", a parameter name that is not its own CmdStanName).
void WriteCmdStanCsv(std::FILE* file, const CmdStanConfig& config, const CmdStanChain& chain);

}  // namespace bps
