// The convergence diagnostics a PMMH run reports (issue 12, point 3): summary.json's
// "diagnostics" are DiagnoseParameter's figures on each chain's reported window, the report
// prints them with the warnings, and the warnings follow R-hat > 1.01 and bulk ESS < 100 per
// chain: present for short unmixed chains, absent for long chains on an easy exact target.
// Each chain's "acceptance_over_time" holds the windows' counts of its records, a stuck chain
// is warned of, and "estimator_noise" is the run's estimator at the pooled point estimate,
// measured in simulation and not on a device.

#include <QTest>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/rollout/fake_episode_source.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/acceptance_history.h"
#include "experiment/run/estimator_noise.h"
#include "experiment/run/pmmh_diagnostics.h"
#include "experiment/run/pmmh_runner.h"
#include "samplers/metropolis_hastings.h"
#include "support/experiment_access.h"
#include "support/posterior_check.h"

namespace bps {

namespace {

// The summary tests' run: the linear-Gaussian preset (N = 100), 2 chains of 400 iterations.
Experiment TwoChainExperiment() {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  testing::PmmhOf(experiment).chains = 2;
  testing::PmmhOf(experiment).mh.iterations = 400;
  ValidateExperiment(experiment);
  return experiment;
}

// Two random-walk chains of `iterations` on the exact target N(0, 1) (prior N(0, 1e6)), from
// -1 and +1, with step variance `step_variance` and seeds seed, seed + 1, run to the end.
std::vector<std::unique_ptr<MetropolisHastings>> NormalTargetChains(int iterations,
                                                                    double step_variance,
                                                                    std::uint64_t seed) {
  std::vector<std::unique_ptr<MetropolisHastings>> samplers;
  for (int chain = 0; chain < 2; ++chain) {
    MetropolisHastingsOptions options;
    options.iterations = iterations;
    options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, step_variance);
    options.prior_mean = Eigen::VectorXd::Zero(1);
    options.prior_cov = Eigen::MatrixXd::Constant(1, 1, 1e6);
    options.initial_theta = Eigen::VectorXd::Constant(1, chain == 0 ? -1.0 : 1.0);
    options.chain = chain;
    LogTarget target = [](const Eigen::VectorXd& theta, Rng&) {
      return -0.5 * theta[0] * theta[0];
    };
    samplers.push_back(std::make_unique<MetropolisHastings>(options, target, seed + chain));
    samplers.back()->Initialize();
    while (!samplers.back()->done()) samplers.back()->Step();
  }
  return samplers;
}

}  // namespace

class PmmhDiagnosticsTest : public QObject {
  Q_OBJECT
 private slots:
  void SummaryHoldsTheDiagnosticsOfTheReportedWindow();
  void WarningsFollowTheThresholds();
  void SummaryHoldsAcceptanceOverTimeAndTheEstimatorNoise();
  void AStuckChainIsWarnedOf();
  void OnADeviceTheNoiseIsNotMeasuredAndAbortsAreNoDecisions();
};

void PmmhDiagnosticsTest::SummaryHoldsTheDiagnosticsOfTheReportedWindow() {
  const ExperimentModel model(TwoChainExperiment());
  const std::unique_ptr<PmmhRunner> owned = testing::RunPmmhToEnd(model);
  const PmmhRunner& runner = *owned;
  const nlohmann::json summary = nlohmann::json::parse(runner.SummaryFields(1.0));
  const nlohmann::json& diagnostics = summary.at("diagnostics");
  QCOMPARE(diagnostics.at("chains").get<int>(), 2);
  const int burn_in = summary.at("burn_in").get<int>();
  // The same window, rebuilt from the records (iteration >= burn_in, by chain).
  const int d = 2;
  for (int k = 0; k < d; ++k) {
    ChainDraws draws(2);
    for (const IterationRecord& record : runner.records()) {
      if (record.iteration >= burn_in) draws[record.chain].push_back(record.theta[k]);
    }
    QCOMPARE(diagnostics.at("draws_per_chain").get<int>(), static_cast<int>(draws[0].size()));
    const ParameterDiagnostics expected = DiagnoseParameter(draws);
    const nlohmann::json& row = diagnostics.at("parameters").at(k);
    // The same arithmetic on the same numbers: equal to the last bit.
    QCOMPARE(row.at("rhat").get<double>(), expected.rhat);
    QCOMPARE(row.at("ess_bulk").get<double>(), expected.ess_bulk);
    QCOMPARE(row.at("ess_tail").get<double>(), expected.ess_tail);
    QCOMPARE(row.at("mcse_mean").get<double>(), expected.mcse_mean);
  }
  // 400 iterations of this slowly mixing preset give far fewer than 100 effective draws per
  // chain: the warning is there, in the summary and in the report.
  QVERIFY(!diagnostics.at("warnings").empty());
  const std::string report = runner.Report(1.0);
  QVERIFY(report.find("R-hat") != std::string::npos);
  QVERIFY(report.find("warning: bulk ESS < 100 per chain") != std::string::npos);
}

void PmmhDiagnosticsTest::WarningsFollowTheThresholds() {
  // Two chains of random-walk MH on N(0, 1) with the optimal 1-d step (sd 2.4), 20,000
  // iterations: the integrated autocorrelation time is about 3.5, so the two chains' last
  // quarters carry ~2800 effective draws and R-hat is 1 to within ~1/sqrt(ESS) ~ 0.002: no
  // warning (the 1.01 threshold is 5 of those away).
  const std::vector<std::unique_ptr<MetropolisHastings>> samplers =
      NormalTargetChains(20000, 2.4 * 2.4, 11);
  const RunDiagnostics mixed = DiagnoseRun(samplers, 15001, {"x"});
  qInfo("mixed: R-hat %.4f, bulk ESS %.0f", mixed.parameters[0].rhat,
        mixed.parameters[0].ess_bulk);
  QVERIFY(mixed.parameters[0].rhat < kRhatWarning);
  QVERIFY(mixed.parameters[0].ess_bulk > 2 * kBulkEssPerChainWarning);
  QVERIFY(mixed.warnings.empty());
  // The first 60 iterations only (after 10), from starts at -1 and +1 with few moves: both
  // warnings, naming the parameter.
  const std::vector<std::unique_ptr<MetropolisHastings>> short_chains =
      NormalTargetChains(60, 1e-4, 3);  // a step that barely moves
  const RunDiagnostics stuck = DiagnoseRun(short_chains, 10, {"x"});
  QVERIFY(stuck.parameters[0].rhat > 1.5);
  QCOMPARE(static_cast<int>(stuck.warnings.size()), 2);
  QVERIFY(stuck.warnings[0].find("R-hat > 1.01") != std::string::npos);
  QVERIFY(stuck.warnings[0].find("x") != std::string::npos);
  QVERIFY(stuck.warnings[1].find("bulk ESS < 100 per chain") != std::string::npos);
}

void PmmhDiagnosticsTest::SummaryHoldsAcceptanceOverTimeAndTheEstimatorNoise() {
  const ExperimentModel model(TwoChainExperiment());
  const std::unique_ptr<PmmhRunner> owned = testing::RunPmmhToEnd(model);
  const PmmhRunner& runner = *owned;
  const std::string fields = runner.SummaryFields(1.0);
  const nlohmann::json summary = nlohmann::json::parse(fields);
  // Acceptance over time: 400 iterations, windows of 50; the counts from the records.
  for (int k = 0; k < 2; ++k) {
    const nlohmann::json& history = summary.at("per_chain").at(k).at("acceptance_over_time");
    QCOMPARE(history.at("window_iterations").get<int>(), 50);
    const nlohmann::json& windows = history.at("windows");
    QCOMPARE(windows.size(), std::size_t{8});
    std::vector<int> accepted(8, 0), decided(8, 0);
    for (const IterationRecord& record : runner.records()) {
      if (record.chain != k || record.iteration == 0) continue;
      const int w = (record.iteration - 1) / 50;
      ++decided[w];  // no aborts in simulation
      accepted[w] += record.accepted;
    }
    for (int w = 0; w < 8; ++w) {
      QCOMPARE(windows[w].at("first").get<int>(), 50 * w + 1);
      QCOMPARE(windows[w].at("last").get<int>(), 50 * w + 50);
      QCOMPARE(windows[w].at("decided").get<int>(), decided[w]);
      QCOMPARE(windows[w].at("accepted").get<int>(), accepted[w]);
      QCOMPARE(windows[w].at("rate").get<double>(), static_cast<double>(accepted[w]) / 50.0);
    }
  }
  // The estimator's noise: the run's filter (N = 100) at the pooled point estimate, from the
  // experiment's seed (7), exactly as EstimatorNoiseOfRun gives it.
  const nlohmann::json& noise = summary.at("estimator_noise");
  QVERIFY(noise.at("at") == summary.at("pooled_point_estimate"));
  QCOMPARE(noise.at("measured").get<bool>(), true);
  QCOMPARE(noise.at("repeats").get<int>(), kEstimatorNoiseRepeats);
  QCOMPARE(noise.at("particles").get<int>(), 100);
  QCOMPARE(noise.at("kappa").get<double>(), 1.0);
  const EstimatorNoise expected = EstimatorNoiseOfRun(model, runner.PointEstimate(), 7);
  QCOMPARE(noise.at("finite").get<int>(), expected.finite);
  QCOMPARE(noise.at("log_j_hat_variance").get<double>(), expected.log_j_hat_variance);
  QCOMPARE(noise.at("suggested_particles").get<int>(), *expected.suggested_particles);
  QCOMPARE(noise.at("advice").get<std::string>(), expected.advice);
  qInfo("linear-gaussian-example, N = 100: Var(log J_hat) %.4f at the point estimate",
        expected.log_j_hat_variance);
  // The report: one acceptance line per chain, the noise line with the summary's figure.
  const std::string report = runner.Report(1.0);
  QVERIFY(report.find("acceptance over time, chain 0 (8 windows of 50 iterations):") !=
          std::string::npos);
  QVERIFY(report.find("acceptance over time, chain 1 (8 windows of 50 iterations):") !=
          std::string::npos);
  QVERIFY2(report.find(EstimatorNoiseReportLine(expected)) != std::string::npos, report.c_str());
  // Computed once and kept: the same text on a second call.
  QCOMPARE(runner.SummaryFields(1.0), fields);
  QCOMPARE(runner.Report(1.0), report);
}

void PmmhDiagnosticsTest::AStuckChainIsWarnedOf() {
  // Proposals with sd 300 on a posterior of sd ~1 land where J is ~0 after the chain has found
  // the mode: no window after the first quarter accepts anything.
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  testing::PmmhOf(experiment).mh.iterations = 400;
  testing::PmmhOf(experiment).mh.proposal_cov = Eigen::Matrix2d::Identity() * 9e4;
  const ExperimentModel model(experiment);
  PmmhRunner runner(model, std::nullopt);
  runner.Initialize();
  while (!runner.done()) runner.Step();
  int late_accepted = 0;
  for (const IterationRecord& record : runner.records()) {
    if (record.iteration > 100) late_accepted += record.accepted;
  }
  QCOMPARE(late_accepted, 0);  // the premise
  const nlohmann::json summary = nlohmann::json::parse(runner.SummaryFields(1.0));
  QCOMPARE(summary.at("per_chain")[0].at("acceptance_over_time").at("stuck_windows")
               .get<std::vector<int>>(),
           (std::vector<int>{2, 3, 4, 5, 6, 7}));
  bool warned = false;
  for (const nlohmann::json& warning : summary.at("diagnostics").at("warnings")) {
    warned |= warning.get<std::string>().find("chain 0 accepted no proposal in iterations "
                                              "101-150 and in 5 more windows") == 0;
  }
  QVERIFY(warned);
  const std::string report = runner.Report(1.0);
  QVERIFY2(report.find("warning: chain 0 accepted no proposal in iterations 101-150") !=
               std::string::npos,
           report.c_str());
}

void PmmhDiagnosticsTest::OnADeviceTheNoiseIsNotMeasuredAndAbortsAreNoDecisions() {
  // The default cart-pole over a short horizon, through a device-like source that aborts
  // calls 4, 5 and 60 (call 0 estimates the initial state, call i iteration i's proposal).
  Experiment experiment = ParseExperiment(*PresetJson("cartpole-quadratic-default"));
  testing::PmmhOf(experiment).mh.iterations = 120;
  experiment.horizon = 50;
  const ExperimentModel simulated(experiment);
  auto device =
      std::make_unique<testing::ScriptedDeviceSource>(simulated.episode(), std::set<int>{4, 5, 60});
  testing::ScriptedDeviceSource* source = device.get();
  const ExperimentModel model(experiment, std::move(device));
  PmmhRunner runner(model, std::nullopt);
  runner.Initialize();
  while (!runner.done()) runner.Step();
  const nlohmann::json summary = nlohmann::json::parse(runner.SummaryFields(1.0));
  const std::string report = runner.Report(1.0);
  QCOMPARE(source->calls(), 121);  // the run's episodes and not one more
  const nlohmann::json& noise = summary.at("estimator_noise");
  QCOMPARE(noise.at("measured").get<bool>(), false);
  QVERIFY(noise.at("advice").get<std::string>().find("not measured on hardware") == 0);
  QVERIFY(report.find("estimator noise at the point estimate: not measured on hardware") !=
          std::string::npos);
  // 120 iterations: windows 1-50, 51-100, 101-120; the aborted iterations are no decisions.
  const nlohmann::json& windows =
      summary.at("per_chain")[0].at("acceptance_over_time").at("windows");
  QCOMPARE(windows.size(), std::size_t{3});
  const std::vector<ChainSample>& samples = runner.sampler().samples();
  const int decided[] = {48, 49, 20};
  for (int w = 0; w < 3; ++w) {
    const int first = 50 * w + 1;
    const int last = std::min(120, 50 * w + 50);
    int accepted = 0;
    for (int i = first; i <= last; ++i) accepted += samples[i].accepted;
    QCOMPARE(windows[w].at("first").get<int>(), first);
    QCOMPARE(windows[w].at("last").get<int>(), last);
    QCOMPARE(windows[w].at("decided").get<int>(), decided[w]);
    QCOMPARE(windows[w].at("accepted").get<int>(), accepted);
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhDiagnosticsTest)
#include "pmmh_diagnostics_test.moc"
