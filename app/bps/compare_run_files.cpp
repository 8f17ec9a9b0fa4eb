#include "compare_run_files.h"

#include <stdexcept>

#include "adaptive_pd_run_outputs.h"
#include "experiment/adaptive_pd_runner.h"
#include "experiment/gradient_runner.h"
#include "experiment/pmmh_runner.h"
#include "gradient_run_outputs.h"
#include "run_outputs.h"

namespace bps::cli {

// One of the three, by the algorithm's family (the same choice as experiment_run.cpp's).
struct CompareRunFiles::Outputs {
  std::unique_ptr<RunOutputs> pmmh;
  std::unique_ptr<GradientRunOutputs> gradient;
  std::unique_ptr<AdaptivePdRunOutputs> adaptive_pd;
};

CompareRunFiles::CompareRunFiles(const std::string& directory, const Experiment& experiment)
    : outputs_(std::make_unique<Outputs>()) {
  if (experiment.algorithm.is_gradient()) {
    outputs_->gradient = std::make_unique<GradientRunOutputs>(directory);
  } else if (experiment.algorithm.is_adaptive_pd()) {
    outputs_->adaptive_pd = std::make_unique<AdaptivePdRunOutputs>(directory);
  } else {
    outputs_->pmmh = std::make_unique<RunOutputs>(directory);
  }
}

CompareRunFiles::~CompareRunFiles() = default;

void CompareRunFiles::Write(const ExperimentRunner& runner, const Experiment& experiment,
                            const std::string& source, double seconds) {
  if (const auto* pmmh = dynamic_cast<const PmmhRunner*>(&runner); pmmh && outputs_->pmmh) {
    RunRecord record;
    record.experiment = &experiment;
    record.source = source;
    record.parameter_names = runner.parameter_names();
    record.sampler = &pmmh->sampler();
    record.summary = pmmh->sampler().Summarize(seconds);
    outputs_->pmmh->Write(record);
    return;
  }
  if (const auto* gradient = dynamic_cast<const GradientRunner*>(&runner);
      gradient && outputs_->gradient) {
    GradientRunRecord record;
    record.experiment = &experiment;
    record.source = source;
    record.parameter_names = runner.parameter_names();
    record.learner = &gradient->learner();
    record.seconds = seconds;
    outputs_->gradient->Write(record);
    return;
  }
  if (const auto* adaptive = dynamic_cast<const AdaptivePdRunner*>(&runner);
      adaptive && outputs_->adaptive_pd) {
    AdaptivePdRunRecord record;
    record.experiment = &experiment;
    record.source = source;
    record.parameter_names = runner.parameter_names();
    record.algorithm = &adaptive->algorithm();
    record.seconds = seconds;
    outputs_->adaptive_pd->Write(record);
    return;
  }
  throw std::logic_error("compare: the run's files do not match its algorithm '" +
                         experiment.algorithm.type + "'");
}

}  // namespace bps::cli
