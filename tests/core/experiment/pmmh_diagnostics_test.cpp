// The convergence diagnostics a PMMH run reports (issue 12, point 3): summary.json's
// "diagnostics" are DiagnoseParameter's figures on each chain's reported window, the report
// prints them with the warnings, and the warnings follow R-hat > 1.01 and bulk ESS < 100 per
// chain: present for short unmixed chains, absent for long chains on an easy exact target.

#include <QTest>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/pmmh_diagnostics.h"
#include "experiment/run/pmmh_runner.h"
#include "samplers/metropolis_hastings.h"
#include "support/experiment_access.h"

namespace bps {

class PmmhDiagnosticsTest : public QObject {
  Q_OBJECT
 private slots:
  void SummaryHoldsTheDiagnosticsOfTheReportedWindow();
  void WarningsFollowTheThresholds();
};

void PmmhDiagnosticsTest::SummaryHoldsTheDiagnosticsOfTheReportedWindow() {
  Experiment experiment = ParseExperiment(*PresetJson("linear-gaussian-example"));
  testing::PmmhOf(experiment).chains = 2;
  testing::PmmhOf(experiment).mh.iterations = 400;
  const ExperimentModel model(experiment);
  PmmhRunner runner(model, std::nullopt);
  runner.Initialize();
  while (!runner.done()) runner.Step();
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
  std::vector<std::unique_ptr<MetropolisHastings>> samplers;
  for (int chain = 0; chain < 2; ++chain) {
    MetropolisHastingsOptions options;
    options.iterations = 20000;
    options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 2.4 * 2.4);
    options.prior_mean = Eigen::VectorXd::Zero(1);
    options.prior_cov = Eigen::MatrixXd::Constant(1, 1, 1e6);
    options.initial_theta = Eigen::VectorXd::Constant(1, chain == 0 ? -1.0 : 1.0);
    options.chain = chain;
    LogTarget target = [](const Eigen::VectorXd& theta, Rng&) {
      return -0.5 * theta[0] * theta[0];
    };
    samplers.push_back(std::make_unique<MetropolisHastings>(options, target, 11 + chain));
    samplers.back()->Initialize();
    while (!samplers.back()->done()) samplers.back()->Step();
  }
  const RunDiagnostics mixed = DiagnoseRun(samplers, 15001, {"x"});
  qInfo("mixed: R-hat %.4f, bulk ESS %.0f", mixed.parameters[0].rhat,
        mixed.parameters[0].ess_bulk);
  QVERIFY(mixed.parameters[0].rhat < kRhatWarning);
  QVERIFY(mixed.parameters[0].ess_bulk > 2 * kBulkEssPerChainWarning);
  QVERIFY(mixed.warnings.empty());
  // The first 60 iterations only (after 10), from starts at -1 and +1 with few moves: both
  // warnings, naming the parameter.
  std::vector<std::unique_ptr<MetropolisHastings>> short_chains;
  for (int chain = 0; chain < 2; ++chain) {
    MetropolisHastingsOptions options;
    options.iterations = 60;
    options.proposal_cov = Eigen::MatrixXd::Constant(1, 1, 1e-4);  // barely moves
    options.prior_mean = Eigen::VectorXd::Zero(1);
    options.prior_cov = Eigen::MatrixXd::Constant(1, 1, 1e6);
    options.initial_theta = Eigen::VectorXd::Constant(1, chain == 0 ? -1.0 : 1.0);
    options.chain = chain;
    LogTarget target = [](const Eigen::VectorXd& theta, Rng&) {
      return -0.5 * theta[0] * theta[0];
    };
    short_chains.push_back(std::make_unique<MetropolisHastings>(options, target, 3 + chain));
    short_chains.back()->Initialize();
    while (!short_chains.back()->done()) short_chains.back()->Step();
  }
  const RunDiagnostics stuck = DiagnoseRun(short_chains, 10, {"x"});
  QVERIFY(stuck.parameters[0].rhat > 1.5);
  QCOMPARE(static_cast<int>(stuck.warnings.size()), 2);
  QVERIFY(stuck.warnings[0].find("R-hat > 1.01") != std::string::npos);
  QVERIFY(stuck.warnings[0].find("x") != std::string::npos);
  QVERIFY(stuck.warnings[1].find("bulk ESS < 100 per chain") != std::string::npos);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhDiagnosticsTest)
#include "pmmh_diagnostics_test.moc"
