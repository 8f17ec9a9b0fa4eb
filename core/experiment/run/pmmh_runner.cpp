#include "experiment/run/pmmh_runner.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/run/pmmh_run.h"
#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/pmmh_type.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

PmmhRunner::PmmhRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override)
    : model_(model),
      seed_override_(seed_override),
      sampler_(MakePmmhSampler(model, seed_override)) {
  parameter_names_ = model.policy().parameter_names();
}

const AdaptiveMetropolis* PmmhRunner::adaptive_proposal() const {
  return dynamic_cast<const AdaptiveMetropolis*>(&sampler_->proposal());
}

IterationRecord PmmhRunner::ToRecord(const ChainSample& sample, double scale) const {
  IterationRecord record;
  record.iteration = sample.iteration;
  record.theta = sample.theta;
  record.objective = sample.log_j_hat;
  record.accepted = sample.accepted;
  record.values = {sample.log_j_hat, sample.log_prior, sample.accepted ? 1.0 : 0.0};
  if (adaptive_proposal() != nullptr) record.values.push_back(scale);
  return record;
}

std::optional<AdaptationSnapshot> PmmhRunner::adaptation() const {
  const AdaptiveMetropolis* proposal = adaptive_proposal();
  if (proposal == nullptr) return std::nullopt;
  return SnapshotAdaptation(*proposal, sampler_->samples());
}

RunObjective PmmhRunner::objective() const {
  return {"log_J_hat", "", true, QT_TRANSLATE_NOOP("RunObjective", "log Ĵ of the chain's state"),
          QT_TRANSLATE_NOOP("RunObjective", "log Ĵ"), QT_TRANSLATE_NOOP("RunObjective", "iteration")};
}

std::vector<std::string> PmmhRunner::value_columns() const {
  std::vector<std::string> columns = {"log_J_hat", "log_prior", "accepted"};
  if (adaptive_proposal() != nullptr) columns.push_back("scale");
  return columns;
}

std::string PmmhRunner::SummaryFields(double seconds) const {
  const ChainSummary summary = sampler_->Summarize(seconds);
  const Experiment& experiment = model_.experiment();
  nlohmann::json json = {
      {"iterations", summary.iterations},
      {"particles", rollouts_per_iteration()},
      {"kappa", experiment.kappa},
      {"acceptance_rate", summary.acceptance_rate},
      {"accepted", sampler_->accepted_count()},
      {"nan_count", sampler_->nan_count()},
      {"aborted", sampler_->aborted_count()},
      {"burn_in", summary.burn_in},
      {"posterior_mean", internal::ToStdVector(summary.posterior_mean)},
      {"posterior_sd", internal::ToStdVector(summary.posterior_sd)},
      {"ess", internal::ToStdVector(summary.ess)},
      {"brief_report", summary.BriefReport()},
  };
  // Other burn-in choices (SPEC.md 6): no burn-in and the last half, besides the thesis' last
  // quarter above. Rows include iteration 0.
  const std::vector<ChainSample>& samples = sampler_->samples();
  const int rows = static_cast<int>(samples.size());
  Eigen::MatrixXd draws(rows, sampler_->options().dimension());
  for (int i = 0; i < rows; ++i) draws.row(i) = samples[i].theta.transpose();
  json["other_windows"] = nlohmann::json::array();
  for (const int burn_in : {0, rows / 2}) {
    const ChainSummary window = SummarizeDraws(draws, burn_in);
    json["other_windows"].push_back(
        {{"burn_in", window.burn_in},
         {"samples", rows - window.burn_in},
         {"posterior_mean", internal::ToStdVector(window.posterior_mean)},
         {"posterior_sd", internal::ToStdVector(window.posterior_sd)},
         {"ess", internal::ToStdVector(window.ess)}});
  }
  if (const std::optional<AdaptationSnapshot> adaptation = this->adaptation()) {
    const AdaptiveMetropolisOptions& options = adaptation->options;
    const Eigen::MatrixXd& covariance = adaptation->proposal_covariance;
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < covariance.rows(); ++i) {
      rows.push_back(internal::ToStdVector(covariance.row(i).transpose()));
    }
    // NaN (a phase without iterations) becomes null in the dump.
    json["adaptation"] = {{"pre_run", options.pre_run},
                          {"target_acceptance", options.target_acceptance},
                          {"step_exponent", options.step_exponent},
                          {"initial_scale", options.initial_scale},
                          {"jitter", options.jitter},
                          {"freeze_after", options.freeze_after},
                          {"final_scale", adaptation->scale},
                          {"final_mean", internal::ToStdVector(adaptation->mean)},
                          {"final_covariance", rows},
                          {"acceptance_pre_run", adaptation->acceptance_pre_run},
                          {"acceptance_after_pre_run", adaptation->acceptance_after_pre_run}};
  }
  return json.dump();
}

std::string PmmhRunner::Report(double seconds) const {
  using internal::Format;
  const ChainSummary summary = sampler_->Summarize(seconds);
  std::string report = summary.BriefReport() + "\n";
  if (sampler_->nan_count() > 0) {
    report += Format("%d NaN estimates were treated as rejections\n", sampler_->nan_count());
  }
  report += Format("posterior over the last %d samples (burn-in %d):\n",
                   static_cast<int>(sampler_->samples().size()) - summary.burn_in,
                   summary.burn_in);
  report += Format("  %-14s %14s %14s %10s\n", "parameter", "mean", "sd", "ESS");
  for (int k = 0; k < static_cast<int>(parameter_names_.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g %10.1f\n", parameter_names_[k].c_str(),
                     summary.posterior_mean[k], summary.posterior_sd[k], summary.ess[k]);
  }
  if (const std::optional<AdaptationSnapshot> adaptation = this->adaptation()) {
    report += AdaptationReportLine(*adaptation);
  }
  return report;
}

void PmmhRunner::Initialize() {
  if (!sampler_is_fresh_) sampler_ = MakePmmhSampler(model_, seed_override_);
  sampler_is_fresh_ = false;
  sampler_->Initialize();
  records_.clear();
  records_.reserve(static_cast<std::size_t>(iterations_total()) + 1);
  const AdaptiveMetropolis* proposal = adaptive_proposal();
  records_.push_back(ToRecord(sampler_->samples().front(), proposal ? proposal->scale() : 0.0));
  initialized_ = true;
}

const IterationRecord& PmmhRunner::Step() {
  if (!initialized_) throw std::logic_error("PmmhRunner::Step before Initialize");
  // The scale this iteration's proposal is drawn with: read before Step() adapts it.
  const AdaptiveMetropolis* proposal = adaptive_proposal();
  const double scale = proposal ? proposal->scale() : 0.0;
  records_.push_back(ToRecord(sampler_->Step(), scale));  // the sampler checks !done()
  return records_.back();
}

bool PmmhRunner::done() const { return initialized_ && sampler_->done(); }

int PmmhRunner::iterations_done() const { return initialized_ ? sampler_->iterations_done() : 0; }

int PmmhRunner::iterations_total() const { return sampler_->options().iterations; }

double PmmhRunner::acceptance() const {
  const int done = iterations_done();
  return done > 0 ? static_cast<double>(sampler_->accepted_count()) / done : 0.0;
}

Eigen::VectorXd PmmhRunner::PointEstimate() const {
  if (records_.empty()) return sampler_->options().initial_theta;
  // Same window as MetropolisHastings::Summarize: the last max(1, K / 4) of rows 1..K, or the
  // initial state alone while K = 0.
  const int rows = static_cast<int>(records_.size());
  const int first = rows - std::max(1, (rows - 1) / 4);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(records_.front().theta.size());
  for (int i = first; i < rows; ++i) sum += records_[i].theta;
  return sum / static_cast<double>(rows - first);
}

int PmmhRunner::rollouts_per_iteration() const {
  return model_.experiment().algorithm.As<PmmhSpec>().filter.particles;
}

}  // namespace bps
