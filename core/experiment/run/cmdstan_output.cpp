#include "experiment/run/cmdstan_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/algorithms/smc_tempered_type.h"

namespace bps {

namespace {

// The shortest of %.15g and %.17g that reads back as `value` (0.01, not 0.01000000000000000021).
std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.15g", value);
  if (std::strtod(text, nullptr) != value) std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

const PmmhSpec& PmmhOf(const Experiment& experiment) {
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw ExperimentError("algorithm.type",
                          "CmdStan output is for MCMC (pmmh) and tempered SMC (smc_tempered) "
                          "runs; this one is '" + experiment.algorithm.type() + "'");
  }
  return experiment.algorithm.As<PmmhSpec>();
}

int ColumnIndex(const std::vector<std::string>& columns, const std::string& name) {
  const auto found = std::find(columns.begin(), columns.end(), name);
  return found == columns.end() ? -1 : static_cast<int>(found - columns.begin());
}

}  // namespace

CmdStanConfig PmmhCmdStanConfig(const Experiment& experiment, double seconds) {
  CmdStanConfig config;
  config.model = experiment.name.empty() ? "bps" : CmdStanName(experiment.name);
  config.seed = experiment.seed;
  config.seconds = seconds;
  if (experiment.algorithm.Holds<SmcTemperedSpec>()) {
    const SmcTemperedSpec& spec = experiment.algorithm.As<SmcTemperedSpec>();
    config.algorithm = "smc_tempered";
    config.settings = {{"population", std::to_string(spec.smc.particles)},
                       {"particles", std::to_string(spec.filter.particles)},
                       {"moves", std::to_string(spec.smc.moves_per_stage)},
                       {"stages", std::to_string(spec.max_stages)},
                       {"kappa", Number(experiment.kappa)},
                       {"final_beta", Number(spec.smc.final_beta)},
                       {"metric", "dense_e"}};  // the moves' covariance is a full matrix
    return config;
  }
  const PmmhSpec& spec = PmmhOf(experiment);
  config.algorithm = "pmmh";
  config.settings = {{"iterations", std::to_string(spec.mh.iterations)},
                     {"particles", std::to_string(spec.filter.particles)},
                     {"kappa", Number(experiment.kappa)},
                     {"adaptive", spec.adaptive ? "1" : "0"}};
  if (spec.adaptive) {
    config.settings.emplace_back("pre_run", std::to_string(spec.adaptive->pre_run));
    config.settings.emplace_back("target_acceptance", Number(spec.adaptive->target_acceptance));
  }
  // A full proposal covariance, CmdStan's dense_e; CmdStanPy reads no sample file without a
  // metric (it then finds no adaptation block and reads the file as fixed_param's).
  config.settings.emplace_back("metric", "dense_e");
  return config;
}

CmdStanChain PmmhCmdStanChain(int id, const std::vector<std::string>& parameter_names,
                              bool has_scale) {
  CmdStanChain chain;
  chain.id = id;
  chain.sampler_columns = {"accept_stat__", "log_J_hat__"};
  if (has_scale) chain.sampler_columns.push_back("scale__");
  chain.parameters = CmdStanNames(parameter_names);
  return chain;
}

void AppendPmmhDraw(CmdStanChain& chain, const Eigen::VectorXd& theta, double log_j_hat,
                    double log_prior, bool accepted, double scale) {
  if (theta.size() != static_cast<Eigen::Index>(chain.parameters.size())) {
    throw std::invalid_argument("CmdStan chain " + std::to_string(chain.id) + ": a theta of " +
                                std::to_string(theta.size()) + " values for " +
                                std::to_string(chain.parameters.size()) + " parameters");
  }
  chain.values.push_back(log_j_hat + log_prior);
  chain.values.push_back(accepted ? 1.0 : 0.0);
  chain.values.push_back(log_j_hat);
  if (chain.sampler_columns.size() > 2) chain.values.push_back(scale);
  chain.values.insert(chain.values.end(), theta.data(), theta.data() + theta.size());
}

std::vector<CmdStanChain> PmmhCmdStanChains(const ExperimentRunner& runner) {
  const std::vector<std::string> columns = runner.value_columns();
  const int log_j_hat = ColumnIndex(columns, "log_J_hat");
  const int log_prior = ColumnIndex(columns, "log_prior");
  const int weight = ColumnIndex(columns, "weight");
  const int beta = ColumnIndex(columns, "beta");
  if (log_j_hat >= 0 && log_prior >= 0 && weight >= 0 && beta >= 0) {
    // Tempered SMC: one chain, the final population (table_first_record on).
    CmdStanChain chain;
    chain.id = 1;
    chain.sampler_columns = {"accept_stat__", "log_J_hat__", "weight__"};
    chain.parameters = CmdStanNames(runner.parameter_names());
    const std::vector<IterationRecord>& records = runner.records();
    for (std::size_t r = runner.table_first_record(); r < records.size(); ++r) {
      const IterationRecord& record = records[r];
      const std::vector<double>& values = record.values;
      if (record.theta.size() != static_cast<Eigen::Index>(chain.parameters.size())) {
        throw std::invalid_argument("CmdStan output: a theta of " +
                                    std::to_string(record.theta.size()) + " values for " +
                                    std::to_string(chain.parameters.size()) + " parameters");
      }
      // The stage's target log mu + beta log J_hat (-inf log J_hat at beta 0 counts as 0).
      const double tempered = values[beta] == 0.0 ? 0.0 : values[beta] * values[log_j_hat];
      chain.values.push_back(values[log_prior] + tempered);
      chain.values.push_back(record.accepted ? 1.0 : 0.0);
      chain.values.push_back(values[log_j_hat]);
      chain.values.push_back(values[weight]);
      chain.values.insert(chain.values.end(), record.theta.data(),
                          record.theta.data() + record.theta.size());
    }
    return {std::move(chain)};
  }
  const int accepted = ColumnIndex(columns, "accepted");
  const int scale = ColumnIndex(columns, "scale");
  if (log_j_hat < 0 || log_prior < 0 || accepted < 0) {
    throw std::invalid_argument(
        "CmdStan output needs an MCMC run's log_J_hat, log_prior and accepted columns (or a "
        "tempered SMC run's log_J_hat, log_prior, weight and beta)");
  }
  std::map<int, CmdStanChain> chains;  // by IterationRecord::chain, in order
  for (const IterationRecord& record : runner.records()) {
    if (record.iteration == 0) continue;  // the initial state, not a draw
    auto found = chains.find(record.chain);
    if (found == chains.end()) {
      found = chains
                  .emplace(record.chain, PmmhCmdStanChain(record.chain + 1,
                                                          runner.parameter_names(), scale >= 0))
                  .first;
    }
    const std::vector<double>& values = record.values;
    AppendPmmhDraw(found->second, record.theta, values[log_j_hat], values[log_prior],
                   values[accepted] != 0.0, scale >= 0 ? values[scale] : 0.0);
  }
  std::vector<CmdStanChain> result;
  for (auto& [index, chain] : chains) result.push_back(std::move(chain));
  return result;
}

double PmmhLogPrior(const Experiment& experiment, const Eigen::VectorXd& theta) {
  const MetropolisHastingsOptions& mh = PmmhOf(experiment).mh;
  // The sampler's formula (MetropolisHastings::LogPrior): -d/2 log(2 pi) - 1/2 log det Sigma
  // - 1/2 (theta - m)^T Sigma^-1 (theta - m), log det from the Cholesky factor.
  const Eigen::LLT<Eigen::MatrixXd> llt(mh.prior_cov);
  const Eigen::VectorXd centred = theta - mh.prior_mean;
  const Eigen::MatrixXd factor = llt.matrixL();
  return -0.5 * static_cast<double>(theta.size()) * std::log(2.0 * std::numbers::pi) -
         factor.diagonal().array().log().sum() - 0.5 * centred.dot(llt.solve(centred));
}

}  // namespace bps
