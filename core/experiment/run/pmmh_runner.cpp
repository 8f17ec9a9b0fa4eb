#include "experiment/run/pmmh_runner.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/run/pmmh_diagnostics.h"
#include "experiment/run/pmmh_run.h"
#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "samplers/correlated_noise_proposal.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using Samplers = std::vector<std::unique_ptr<MetropolisHastings>>;

int Total(const Samplers& samplers, int (MetropolisHastings::*count)() const) {
  int total = 0;
  for (const std::unique_ptr<MetropolisHastings>& sampler : samplers) total += (*sampler.*count)();
  return total;
}

Eigen::MatrixXd Draws(const MetropolisHastings& sampler) {
  const std::vector<ChainSample>& samples = sampler.samples();
  Eigen::MatrixXd draws(static_cast<Eigen::Index>(samples.size()),
                        sampler.options().dimension());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    draws.row(static_cast<Eigen::Index>(i)) = samples[i].theta.transpose();
  }
  return draws;
}

// Rows [first, end) of every chain (all have the same rows): one chain's SummarizeDraws, or for
// several the mean and sd over all the windows' rows together and the ESS summed over the
// chains (independent chains: their effective sizes add).
ChainSummary PoolWindows(const Samplers& samplers, int first) {
  if (samplers.size() == 1) return SummarizeDraws(Draws(*samplers.front()), first);
  const Eigen::Index d = samplers.front()->options().dimension();
  const Eigen::Index rows = static_cast<Eigen::Index>(samplers.front()->samples().size()) - first;
  Eigen::MatrixXd pooled(rows * static_cast<Eigen::Index>(samplers.size()), d);
  Eigen::VectorXd ess = Eigen::VectorXd::Zero(d);
  for (std::size_t k = 0; k < samplers.size(); ++k) {
    const Eigen::MatrixXd draws = Draws(*samplers[k]);
    pooled.middleRows(static_cast<Eigen::Index>(k) * rows, rows) = draws.bottomRows(rows);
    ess += SummarizeDraws(draws, first).ess;
  }
  ChainSummary summary = SummarizeDraws(pooled, 0);
  summary.burn_in = first;
  summary.ess = ess;
  return summary;
}

// MetropolisHastings::Summarize for one chain; for several the same window of each pooled as
// PoolWindows, the iterations per chain, the acceptance all accepted / all decided.
ChainSummary PooledSummary(const Samplers& samplers, double seconds) {
  if (samplers.size() == 1) return samplers.front()->Summarize(seconds);
  const int rows = static_cast<int>(samplers.front()->samples().size());
  ChainSummary summary = PoolWindows(samplers, rows - std::max(1, (rows - 1) / 4));
  summary.iterations = samplers.front()->iterations_done();
  summary.seconds = seconds;
  int decided = 0;
  for (const std::unique_ptr<MetropolisHastings>& sampler : samplers) {
    const ChainSummary chain = sampler->Summarize(seconds);
    summary.aborted += chain.aborted;
    decided += chain.iterations - chain.aborted;
  }
  summary.acceptance_rate =
      decided > 0 ? static_cast<double>(Total(samplers, &MetropolisHastings::accepted_count)) /
                        decided
                  : 0.0;
  return summary;
}

}  // namespace

PmmhRunner::PmmhRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override)
    : model_(model), seed_override_(seed_override) {
  parameter_names_ = model.policy().parameter_names();
  // MakePmmhSampler checks the algorithm's type before the spec is read.
  samplers_.push_back(MakePmmhSampler(model, seed_override));
  const int chains = model.experiment().algorithm.As<PmmhSpec>().chains;
  const std::uint64_t seed = seed_override.value_or(model.experiment().seed);
  for (int k = 1; k < chains; ++k) samplers_.push_back(MakePmmhChain(model, seed, k));
}

void PmmhRunner::Rebuild() {
  if (sampler_is_fresh_) {
    sampler_is_fresh_ = false;
    return;
  }
  const std::uint64_t seed = seed_override_.value_or(model_.experiment().seed);
  for (int k = 0; k < chains(); ++k) samplers_[k] = MakePmmhChain(model_, seed, k);
}

void PmmhRunner::set_threads(int threads) {
  if (threads < 0) throw std::invalid_argument("PmmhRunner::set_threads: threads must be >= 0");
  threads_ = threads;
}

int PmmhRunner::threads() const {
  // An episode source other than the simulator (a device) serves one thread at a time.
  if (chains() == 1 || model_.episode_source().simulated_model() == nullptr) return 1;
  int threads = threads_;
  if (threads == 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::min(threads, chains());
}

void PmmhRunner::ForEachChain(const std::function<void(int)>& task) {
  if (pool_ == nullptr) {
    for (int k = 0; k < chains(); ++k) task(k);
  } else {
    pool_->Run(chains(), task);
  }
}

const AdaptiveMetropolis* PmmhRunner::adaptive_proposal(int chain) const {
  const Proposal* proposal = &samplers_[chain]->proposal();
  // A correlated chain wraps its theta proposal, which may be the adaptive one.
  if (const auto* correlated = dynamic_cast<const CorrelatedNoiseProposal*>(proposal)) {
    proposal = &correlated->theta_proposal();
  }
  return dynamic_cast<const AdaptiveMetropolis*>(proposal);
}

IterationRecord PmmhRunner::ToRecord(const ChainSample& sample, double scale) const {
  IterationRecord record;
  record.iteration = sample.iteration;
  record.chain = sample.chain;
  record.theta = sample.theta;
  record.objective = sample.log_j_hat;
  record.accepted = sample.accepted;
  record.values = {sample.log_j_hat, sample.log_prior, sample.accepted ? 1.0 : 0.0};
  if (adaptive_proposal(sample.chain) != nullptr) record.values.push_back(scale);
  return record;
}

std::optional<AdaptationSnapshot> PmmhRunner::adaptation() const {
  const AdaptiveMetropolis* proposal = adaptive_proposal();
  if (proposal == nullptr) return std::nullopt;
  return SnapshotAdaptation(*proposal, samplers_[0]->samples());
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
  const ChainSummary summary = PooledSummary(samplers_, seconds);
  const Experiment& experiment = model_.experiment();
  nlohmann::json json = {
      {"iterations", summary.iterations},
      {"particles", rollouts_per_iteration()},
      {"kappa", experiment.kappa},
      {"acceptance_rate", summary.acceptance_rate},
      {"accepted", Total(samplers_, &MetropolisHastings::accepted_count)},
      {"nan_count", Total(samplers_, &MetropolisHastings::nan_count)},
      {"aborted", Total(samplers_, &MetropolisHastings::aborted_count)},
      {"burn_in", summary.burn_in},
      {"posterior_mean", internal::ToStdVector(summary.posterior_mean)},
      {"posterior_sd", internal::ToStdVector(summary.posterior_sd)},
      {"ess", internal::ToStdVector(summary.ess)},
      {"brief_report", summary.BriefReport()},
  };
  const PmmhDiagnostics& diagnostics = Diagnostics(summary.burn_in);
  json["diagnostics"] = DiagnosticsJson(diagnostics.convergence, parameter_names_);
  json["diagnostics"]["warnings"] = diagnostics.AllWarnings();
  json["estimator_noise"] = EstimatorNoiseJson(diagnostics.estimator_noise);
  // Other burn-in choices (SPEC.md 6): no burn-in and the last half, besides the thesis' last
  // quarter above. Rows include iteration 0; K > 1 pools the chains' windows.
  const int rows = static_cast<int>(samplers_[0]->samples().size());
  json["other_windows"] = nlohmann::json::array();
  for (const int burn_in : {0, rows / 2}) {
    const ChainSummary window = PoolWindows(samplers_, burn_in);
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
  json["chains"] = chains();
  json["pooled_point_estimate"] = internal::ToStdVector(PointEstimate());
  json["per_chain"] = nlohmann::json::array();
  for (std::size_t k = 0; k < samplers_.size(); ++k) {
    const MetropolisHastings* sampler = samplers_[k].get();
    const ChainSummary chain = sampler->Summarize(seconds);
    json["per_chain"].push_back(
        {{"chain", chain.chain},
         {"initial_theta", internal::ToStdVector(sampler->options().initial_theta)},
         {"acceptance_rate", chain.acceptance_rate},
         {"accepted", sampler->accepted_count()},
         {"nan_count", sampler->nan_count()},
         {"aborted", sampler->aborted_count()},
         {"posterior_mean", internal::ToStdVector(chain.posterior_mean)},
         {"posterior_sd", internal::ToStdVector(chain.posterior_sd)},
         {"ess", internal::ToStdVector(chain.ess)},
         {"acceptance_over_time", AcceptanceHistoryJson(diagnostics.acceptance[k])}});
  }
  return json.dump();
}

std::string PmmhRunner::Report(double seconds) const {
  using internal::Format;
  const ChainSummary summary = PooledSummary(samplers_, seconds);
  std::string report = summary.BriefReport() + "\n";
  const int nan_count = Total(samplers_, &MetropolisHastings::nan_count);
  if (nan_count > 0) {
    report += Format("%d NaN estimates were treated as rejections\n", nan_count);
  }
  const int window = static_cast<int>(samplers_[0]->samples().size()) - summary.burn_in;
  if (chains() == 1) {
    report += Format("posterior over the last %d samples (burn-in %d):\n", window,
                     summary.burn_in);
  } else {
    report += Format("%d chains on %d threads; acceptance per chain:", chains(), threads());
    for (const std::unique_ptr<MetropolisHastings>& sampler : samplers_) {
      report += Format(" %.1f%%", 100.0 * sampler->Summarize(seconds).acceptance_rate);
    }
    report += Format("\nposterior over the last %d samples of each of the %d chains, pooled "
                     "(burn-in %d each; ESS summed over the chains):\n",
                     window, chains(), summary.burn_in);
  }
  report += Format("  %-14s %14s %14s %10s\n", "parameter", "mean", "sd", "ESS");
  for (int k = 0; k < static_cast<int>(parameter_names_.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g %10.1f\n", parameter_names_[k].c_str(),
                     summary.posterior_mean[k], summary.posterior_sd[k], summary.ess[k]);
  }
  report += PmmhDiagnosticsReport(Diagnostics(summary.burn_in), parameter_names_);
  if (const std::optional<AdaptationSnapshot> adaptation = this->adaptation()) {
    report += AdaptationReportLine(*adaptation);
  }
  return report;
}

const PmmhDiagnostics& PmmhRunner::Diagnostics(int burn_in) const {
  if (diagnostics_ == nullptr) {
    const std::uint64_t seed = seed_override_.value_or(model_.experiment().seed);
    diagnostics_ = std::make_shared<const PmmhDiagnostics>(DiagnosePmmhRun(
        model_, samplers_, burn_in, parameter_names_, PointEstimate(), seed));
  }
  return *diagnostics_;
}

void PmmhRunner::Initialize() {
  Rebuild();
  diagnostics_.reset();
  const int k_chains = chains();
  pool_.reset();
  if (threads() > 1) pool_ = std::make_unique<ChainPool>(threads());
  ForEachChain([this](int k) { samplers_[k]->Initialize(); });
  records_.clear();
  records_.reserve(static_cast<std::size_t>(iterations_total() + 1) * k_chains);
  for (int k = 0; k < k_chains; ++k) {
    const AdaptiveMetropolis* proposal = adaptive_proposal(k);
    const double scale = proposal ? proposal->scale() : 0.0;
    records_.push_back(ToRecord(samplers_[k]->samples().front(), scale));
  }
  queued_.assign(static_cast<std::size_t>(k_chains), {});
  queue_next_ = 0;
  queue_size_ = 0;
  initialized_ = true;
}

void PmmhRunner::ComputeBlock(int iterations) {
  ForEachChain([this, iterations](int k) {
    MetropolisHastings& sampler = *samplers_[k];
    std::vector<IterationRecord>& queue = queued_[k];
    queue.clear();
    const AdaptiveMetropolis* proposal = adaptive_proposal(k);
    for (int i = 0; i < iterations; ++i) {
      // The scale this iteration's proposal is drawn with: read before Step() adapts it.
      const double scale = proposal ? proposal->scale() : 0.0;
      queue.push_back(ToRecord(sampler.Step(), scale));  // the sampler checks !done()
    }
  });
  queue_next_ = 0;
  queue_size_ = static_cast<std::size_t>(iterations) * queued_.size();
}

const IterationRecord& PmmhRunner::Step() {
  if (!initialized_) throw std::logic_error("PmmhRunner::Step before Initialize");
  diagnostics_.reset();
  if (queue_next_ == queue_size_) {
    // Every chain has done the same number of iterations; a block never runs past the end.
    const int left = iterations_total() - samplers_[0]->iterations_done();
    if (left <= 0) throw std::logic_error("PmmhRunner::Step after done()");
    ComputeBlock(chains() == 1 ? 1 : std::min(kBlock, left));
  }
  const std::size_t k_chains = queued_.size();
  const std::size_t index = queue_next_++;
  records_.push_back(std::move(queued_[index % k_chains][index / k_chains]));
  return records_.back();
}

bool PmmhRunner::done() const {
  return initialized_ && queue_next_ == queue_size_ && samplers_[0]->done();
}

int PmmhRunner::iterations_done() const {
  if (!initialized_) return 0;
  return static_cast<int>(records_.size() / samplers_.size()) - 1;
}

int PmmhRunner::iterations_total() const { return samplers_[0]->options().iterations; }

double PmmhRunner::acceptance() const {
  const int done = iterations_done();
  if (done <= 0) return 0.0;
  if (chains() == 1) return static_cast<double>(samplers_[0]->accepted_count()) / done;
  // The samplers run ahead of the records handed out: count the records.
  int accepted = 0;
  int decided = 0;
  for (const IterationRecord& record : records_) {
    if (record.iteration == 0) continue;
    accepted += record.accepted;
    ++decided;
  }
  return decided > 0 ? static_cast<double>(accepted) / decided : 0.0;
}

Eigen::VectorXd PmmhRunner::PointEstimate() const {
  if (records_.empty()) return samplers_[0]->options().initial_theta;
  // Same window as MetropolisHastings::Summarize: the last max(1, K / 4) of rows 1..K, or the
  // initial state alone while K = 0, of each chain; the rows of chain k are k, k + K, ...
  const int k_chains = chains();
  const int rows = static_cast<int>(records_.size()) / k_chains;
  const int first = rows - std::max(1, (rows - 1) / 4);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(records_.front().theta.size());
  for (int i = first * k_chains; i < rows * k_chains; ++i) sum += records_[i].theta;
  return sum / static_cast<double>((rows - first) * k_chains);
}

int PmmhRunner::rollouts_per_iteration() const {
  return model_.experiment().algorithm.As<PmmhSpec>().filter.particles;
}

}  // namespace bps
