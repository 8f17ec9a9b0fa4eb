// SmcRunner's outputs: stages.csv and populations.csv, the summary fields and the report.
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/run/report_text.h"
#include "experiment/run/run_writer.h"
#include "experiment/run/smc_runner.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "io/csv_writer.h"

namespace bps {

namespace {

// The stages handed out so far (0 .. iterations_done()).
std::vector<SmcStageRecord> HandedOutStages(const TemperedSmc& smc, int stages_done) {
  return {smc.stages().begin(), smc.stages().begin() + stages_done + 1};
}

Eigen::VectorXd WeightedSd(const SmcPopulation& population) {
  return population.WeightedCovariance().diagonal().cwiseMax(0.0).cwiseSqrt();
}

// Kish's effective sample size 1 / sum W_i^2 of normalised weights.
double WeightEss(const Eigen::VectorXd& weights) { return 1.0 / weights.squaredNorm(); }

}  // namespace

std::vector<RunTable> SmcRunner::extra_tables() const {
  if (!done()) throw std::logic_error("SmcRunner::extra_tables before done()");
  // Each estimate is one particle filter run of N rollouts (N = 1 on a device).
  const long long rollouts_per_estimate =
      model_.experiment().algorithm.As<SmcTemperedSpec>().filter.particles;
  const std::vector<SmcStageRecord> stages = HandedOutStages(*smc_, iterations_done());
  std::string stage_table = TextWrittenBy([&](std::FILE* file) {
    CsvWriter csv(file);
    csv.Header({"stage", "beta", "ess", "capped", "moves", "accepted", "acceptance",
                "log_evidence", "estimates", "rollouts", "aborted", "nan"});
    for (const SmcStageRecord& stage : stages) {
      csv.Int(stage.stage).Double(stage.beta).Double(stage.ess_fraction).Int(stage.capped);
      csv.Int(stage.moves).Int(stage.accepted).Double(stage.acceptance_rate);
      csv.Double(stage.log_evidence).Int(stage.estimates);
      csv.Int(stage.estimates * rollouts_per_estimate).Int(stage.aborted).Int(stage.nan);
      csv.EndRow();
    }
  });
  return {{"stages.csv", std::move(stage_table)}, {"populations.csv", RunTableText(*this, 0)}};
}

std::string SmcRunner::SummaryFields(double seconds) const {
  const SmcTemperedSpec& spec = model_.experiment().algorithm.As<SmcTemperedSpec>();
  const int stages_done = iterations_done();
  const std::vector<SmcStageRecord> stages = HandedOutStages(*smc_, stages_done);
  const SmcPopulation& population = smc_->populations()[static_cast<std::size_t>(stages_done)];
  const SmcStageRecord& last = stages.back();
  long long accepted = 0;
  for (const SmcStageRecord& stage : stages) accepted += stage.accepted;
  nlohmann::json table = nlohmann::json::array();
  for (const SmcStageRecord& stage : stages) {
    table.push_back({{"stage", stage.stage},
                     {"beta", stage.beta},
                     {"ess", stage.ess_fraction},
                     {"capped", stage.capped},
                     {"moves", stage.moves},
                     {"accepted", stage.accepted},
                     {"acceptance", stage.acceptance_rate},
                     {"log_evidence", stage.log_evidence},
                     {"estimates", stage.estimates}});
  }
  nlohmann::json json = {
      {"stages", stages_done},
      {"max_stages", spec.max_stages},
      {"population", spec.smc.particles},
      {"particles", spec.filter.particles},
      {"moves", spec.smc.moves_per_stage},
      {"kappa", model_.experiment().kappa},
      {"final_beta", spec.smc.final_beta},
      {"beta", last.beta},
      {"final_beta_reached", last.beta == spec.smc.final_beta},
      {"stopped_at_stage_limit", stopped_at_stage_limit()},
      {"log_evidence", last.log_evidence},
      {"acceptance_rate", acceptance()},
      {"accepted", accepted},
      {"estimates", last.estimates},
      {"rollouts", last.estimates * static_cast<long long>(spec.filter.particles)},
      {"aborted", last.aborted},
      {"nan_count", last.nan},
      {"posterior_mean", internal::ToStdVector(population.WeightedMean())},
      {"posterior_sd", internal::ToStdVector(WeightedSd(population))},
      {"weight_ess", WeightEss(population.weights)},
      {"stage_table", table},
      {"rollouts_per_second",
       seconds > 0.0 ? static_cast<double>(last.estimates) * spec.filter.particles / seconds
                     : 0.0},
  };
  return json.dump();
}

std::string SmcRunner::Report(double seconds) const {
  using internal::Format;
  const SmcTemperedSpec& spec = model_.experiment().algorithm.As<SmcTemperedSpec>();
  const int stages_done = iterations_done();
  const std::vector<SmcStageRecord> stages = HandedOutStages(*smc_, stages_done);
  std::string report;
  for (const SmcStageRecord& stage : stages) report += stage.BriefReport() + "\n";
  const SmcStageRecord& last = stages.back();
  report += Format("tempered SMC: %d stages, M = %d, N = %d, K = %d; acceptance %.1f%%, "
                   "log Z %.4f, %lld rollouts in %.1f s\n",
                   stages_done, spec.smc.particles, spec.filter.particles,
                   spec.smc.moves_per_stage, 100.0 * acceptance(), last.log_evidence,
                   static_cast<long long>(last.estimates) * spec.filter.particles, seconds);
  if (stopped_at_stage_limit()) {
    report += Format("stopped at the stage limit (stages = %d) at beta %.6g, below final_beta "
                     "%.6g: the sample targets mu J^beta, not the posterior, and log Z is not "
                     "the evidence\n",
                     spec.max_stages, last.beta, spec.smc.final_beta);
  }
  if (last.nan > 0) report += Format("%d NaN estimates were taken as -inf\n", last.nan);
  if (last.aborted > 0) report += Format("%d estimates were aborted\n", last.aborted);
  const SmcPopulation& population = smc_->populations()[static_cast<std::size_t>(stages_done)];
  const Eigen::VectorXd mean = population.WeightedMean();
  const Eigen::VectorXd sd = WeightedSd(population);
  report += Format("posterior of the final population (%d weighted particles, weight ESS "
                   "%.1f, beta %.6g):\n",
                   spec.smc.particles, WeightEss(population.weights), last.beta);
  report += Format("  %-14s %14s %14s\n", "parameter", "mean", "sd");
  for (int k = 0; k < static_cast<int>(parameter_names_.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g\n", parameter_names_[k].c_str(), mean[k], sd[k]);
  }
  return report;
}

}  // namespace bps
