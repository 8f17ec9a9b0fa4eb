// Adaptive MCMC as an option of the experiment file's "pmmh" section (thesis Alg. 8;
// types/algorithms/pmmh_adaptive_fields.h) and of its runner: the keys read, write and read
// back; every invalid value is refused with its JSON path and range; adaptive keys without
// "adaptive": true are refused; a plain section is written as before. The runner is the same
// sampler (an adaptive run still in its pre-run is the plain chain bit for bit), on every
// preset's plant; an adaptive run's records carry the scale each proposal was drawn with, its
// summary the adaptation, its report a line; aborted device episodes are outside the pre-run
// count as they are for the proposal; its checkpoint continues bit for bit.
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/rollout/fake_episode_source.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_runner.h"
#include "samplers/adaptive_metropolis.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {
namespace {

// The linear-Gaussian preset (d = 2, 100 particles, horizon 50) cut short for speed.
std::string ShortDocument(const std::string& extra_algorithm_keys, int iterations = 60,
                          int particles = 5) {
  nlohmann::json document = nlohmann::json::parse(*PresetJson("linear-gaussian-example"));
  document["horizon"] = 20;
  nlohmann::json& algorithm = document["algorithm"];
  algorithm["iterations"] = iterations;
  algorithm["particles"] = particles;
  if (!extra_algorithm_keys.empty()) {
    const nlohmann::json extra = nlohmann::json::parse("{" + extra_algorithm_keys + "}");
    for (auto it = extra.begin(); it != extra.end(); ++it) algorithm[it.key()] = it.value();
  }
  return document.dump();
}

// The ExperimentError of parsing `text`, or "" when it parses.
ExperimentError ErrorOf(const std::string& text) {
  try {
    ParseExperiment(text);
  } catch (const ExperimentError& error) {
    return error;
  }
  return ExperimentError("", "");
}

std::unique_ptr<PmmhRunner> MakeRunner(const ExperimentModel& model) {
  return std::make_unique<PmmhRunner>(model, std::nullopt);
}

void RunAll(ExperimentRunner& runner) {
  runner.Initialize();
  while (!runner.done()) runner.Step();
}

// Exact equality (same seed, same arithmetic).
void CompareRecords(const std::vector<IterationRecord>& a, const std::vector<IterationRecord>& b) {
  QCOMPARE(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    QVERIFY(a[i].theta == b[i].theta);
    QCOMPARE(a[i].objective, b[i].objective);
    QCOMPARE(a[i].accepted, b[i].accepted);
    QVERIFY(a[i].values == b[i].values);
  }
}

const std::vector<std::string> kAdaptiveOptionKeys = {"pre_run", "target_acceptance",
                                                      "step_exponent", "initial_scale",
                                                      "jitter", "freeze_after"};

}  // namespace

class PmmhAdaptiveTest : public QObject {
  Q_OBJECT

 private slots:
  void DefaultsAndRoundTrip() {
    // Only "adaptive": true: the defaults, initial_scale resolved to 2.38^2 / d (d = 2).
    const Experiment defaults = ParseExperiment(ShortDocument(R"("adaptive": true)"));
    const std::optional<AdaptiveMetropolisOptions>& a = PmmhOf(defaults).adaptive;
    QVERIFY(a.has_value());
    QCOMPARE(a->pre_run, 5000);
    QCOMPARE(a->target_acceptance, 0.234);
    QCOMPARE(a->step_exponent, 0.6);
    QCOMPARE(a->initial_scale, 2.38 * 2.38 / 2);
    QCOMPARE(a->jitter, 1e-9);
    QCOMPARE(a->freeze_after, 0);
    const nlohmann::json written = nlohmann::json::parse(ExperimentToJson(defaults));
    QCOMPARE(written["algorithm"]["adaptive"].get<bool>(), true);
    QCOMPARE(written["algorithm"]["initial_scale"].get<double>(), 2.38 * 2.38 / 2);
    for (const std::string& key : kAdaptiveOptionKeys) {
      QVERIFY2(written["algorithm"].contains(key), key.c_str());
    }

    // Every key set to something else reads, writes and reads back the same.
    const Experiment custom = ParseExperiment(ShortDocument(
        R"("adaptive": true, "pre_run": 7, "target_acceptance": 0.3, "step_exponent": 0.75,
           "initial_scale": 1.5, "jitter": 1e-6, "freeze_after": 40)"));
    const AdaptiveMetropolisOptions& c = *PmmhOf(custom).adaptive;
    QCOMPARE(c.pre_run, 7);
    QCOMPARE(c.target_acceptance, 0.3);
    QCOMPARE(c.step_exponent, 0.75);
    QCOMPARE(c.initial_scale, 1.5);
    QCOMPARE(c.jitter, 1e-6);
    QCOMPARE(c.freeze_after, 40);
    const std::string text = ExperimentToJson(custom);
    const Experiment again = ParseExperiment(text);
    QCOMPARE(ExperimentToJson(again), text);
    const AdaptiveMetropolisOptions& r = *PmmhOf(again).adaptive;
    QCOMPARE(r.pre_run, 7);
    QCOMPARE(r.target_acceptance, 0.3);
    QCOMPARE(r.step_exponent, 0.75);
    QCOMPARE(r.initial_scale, 1.5);
    QCOMPARE(r.jitter, 1e-6);
    QCOMPARE(r.freeze_after, 40);
    // Sigma_q stays the pre-run's covariance, read and written as before.
    QVERIFY(PmmhOf(again).mh.proposal_cov == PmmhOf(custom).mh.proposal_cov);
  }

  void PlainSectionsAreUnchanged() {
    // A plain preset writes "adaptive": false (so that a form offers the switch) and none of
    // the adaptive options; the ballbot's adaptive presets write them all.
    int plain = 0, adaptive = 0;
    for (const PresetInfo& preset : ListPresets()) {
      const Experiment experiment = ParseExperiment(*PresetJson(preset.name));
      if (!experiment.algorithm.Holds<PmmhSpec>()) continue;
      const nlohmann::json written = nlohmann::json::parse(ExperimentToJson(experiment));
      QVERIFY2(written["algorithm"].contains("adaptive"), preset.name.c_str());
      const bool is_adaptive = PmmhOf(experiment).adaptive.has_value();
      QCOMPARE(written["algorithm"]["adaptive"].get<bool>(), is_adaptive);
      (is_adaptive ? adaptive : plain)++;
      for (const std::string& key : kAdaptiveOptionKeys) {
        QVERIFY2(written["algorithm"].contains(key) == is_adaptive,
                 (preset.name + ": " + key).c_str());
      }
    }
    QVERIFY(plain > 0);
    QVERIFY(adaptive > 0);
    // "adaptive": false is the plain run, written exactly as a file without the key.
    const Experiment absent = ParseExperiment(ShortDocument(""));
    const Experiment off = ParseExperiment(ShortDocument(R"("adaptive": false)"));
    QVERIFY(!PmmhOf(off).adaptive.has_value());
    QCOMPARE(ExperimentToJson(off), ExperimentToJson(absent));
  }

  void InvalidValuesNameTheirPathAndRange_data() {
    QTest::addColumn<QString>("keys");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("fragment");
    const auto row = [](const char* name, const char* keys, const char* field,
                        const char* fragment) {
      QTest::newRow(name) << QString(keys) << QString(field) << QString(fragment);
    };
    row("pre_run negative", R"("pre_run": -1)", "algorithm.pre_run", "must be an integer >= 0");
    row("pre_run fractional", R"("pre_run": 2.5)", "algorithm.pre_run",
        "must be an integer, got 2.5");
    row("target 0", R"("target_acceptance": 0)", "algorithm.target_acceptance",
        "must be in (0, 1), got 0");
    row("target 1", R"("target_acceptance": 1)", "algorithm.target_acceptance",
        "must be in (0, 1), got 1");
    row("exponent 0.5", R"("step_exponent": 0.5)", "algorithm.step_exponent",
        "must be in (0.5, 1], got 0.5");
    row("exponent 1.1", R"("step_exponent": 1.1)", "algorithm.step_exponent",
        "must be in (0.5, 1], got 1.1");
    row("scale 0", R"("initial_scale": 0)", "algorithm.initial_scale",
        "must be a finite number > 0, got 0");
    row("scale negative", R"("initial_scale": -2)", "algorithm.initial_scale",
        "must be a finite number > 0, got -2");
    row("jitter 0", R"("jitter": 0)", "algorithm.jitter", "must be in (0, 1), got 0");
    row("jitter 1", R"("jitter": 1)", "algorithm.jitter", "must be in (0, 1), got 1");
    row("freeze negative", R"("freeze_after": -3)", "algorithm.freeze_after",
        "must be an integer >= 0");
    row("freeze in the pre-run", R"("pre_run": 100, "freeze_after": 100)",
        "algorithm.freeze_after", "after the pre-run (> pre_run = 100), got 100");
    row("adaptive not a flag", R"("adaptive": "yes")", "algorithm.adaptive",
        "expected true or false");
    row("adaptive as a number", R"("adaptive": 1)", "algorithm.adaptive",
        "expected true or false");
    row("target a string", R"("target_acceptance": "high")", "algorithm.target_acceptance",
        "expected a finite number");
  }

  void InvalidValuesNameTheirPathAndRange() {
    QFETCH(QString, keys);
    QFETCH(QString, field);
    QFETCH(QString, fragment);
    // "adaptive": true first unless the row sets "adaptive" itself.
    const std::string extra = keys.contains("\"adaptive\"")
                                  ? keys.toStdString()
                                  : R"("adaptive": true, )" + keys.toStdString();
    const ExperimentError error = ErrorOf(ShortDocument(extra));
    QCOMPARE(QString::fromStdString(error.field()), field);
    QVERIFY2(QString(error.what()).contains(fragment), error.what());
  }

  void AdaptiveKeysNeedAdaptiveTrue() {
    for (const std::string& key : kAdaptiveOptionKeys) {
      for (const std::string flag : {"", R"("adaptive": false, )"}) {
        const std::string value = key == "pre_run" || key == "freeze_after" ? "10" : "0.5";
        const ExperimentError error = ErrorOf(ShortDocument(flag + "\"" + key + "\": " + value));
        QCOMPARE(error.field(), "algorithm." + key);
        QVERIFY2(std::string(error.what()).find("set \"adaptive\": true") != std::string::npos,
                 error.what());
      }
    }
    // And an unknown key is still unknown.
    const ExperimentError error = ErrorOf(ShortDocument(R"("adaptive": true, "pre_runs": 5)"));
    QVERIFY(std::string(error.what()).find("unknown key 'pre_runs'") != std::string::npos);
  }

  void ValidateChecksSpecsMadeInCode() {
    Experiment experiment = ParseExperiment(ShortDocument(""));
    PmmhOf(experiment).adaptive = DefaultAdaptiveOptions(2);
    ValidateExperiment(experiment);  // the defaults are valid
    PmmhOf(experiment).adaptive->step_exponent = 0.4;
    QVERIFY_THROWS_EXCEPTION(ExperimentError, ValidateExperiment(experiment));
  }

  void APreRunLongerThanTheRunIsThePlainChain() {
    // Only the proposal differs: during the pre-run adaptive MCMC draws exactly as the fixed
    // random walk does (the same normals, the same Cholesky factor of Sigma_q), so a run that
    // never leaves its pre-run is the plain run bit for bit (the scale column aside).
    const Experiment plain = ParseExperiment(ShortDocument(""));
    const Experiment adaptive =
        ParseExperiment(ShortDocument(R"("adaptive": true, "pre_run": 60)"));
    const ExperimentModel plain_model(plain);
    const ExperimentModel adaptive_model(adaptive);
    const auto a = ExperimentRunner::Make(plain_model);
    const auto b = ExperimentRunner::Make(adaptive_model);
    RunAll(*a);
    RunAll(*b);
    QCOMPARE(a->records().size(), b->records().size());
    int accepted = 0;
    for (std::size_t i = 0; i < a->records().size(); ++i) {
      QVERIFY(a->records()[i].theta == b->records()[i].theta);
      QCOMPARE(a->records()[i].objective, b->records()[i].objective);
      accepted += a->records()[i].accepted;
    }
    QVERIFY(accepted > 5);  // the chains moved: the comparison covered accepts and rejects
  }

  void EveryPresetPlantRunsAdaptively() {
    // The same proposal on each plant a PMMH preset uses (cart-pole, linear-Gaussian,
    // pantograph), with its own estimator (N = 1 or N particles): it adapts and writes its
    // scale column.
    int runs = 0;
    for (const PresetInfo& preset : ListPresets()) {
      Experiment experiment = ParseExperiment(*PresetJson(preset.name));
      if (!experiment.algorithm.Holds<PmmhSpec>()) continue;
      PmmhSpec& spec = PmmhOf(experiment);
      spec.mh.iterations = 30;
      spec.filter.particles = std::min(spec.filter.particles, 10);
      experiment.horizon = std::min(experiment.horizon, 300);
      AdaptiveMetropolisOptions options = DefaultAdaptiveOptions(ParameterDim(experiment));
      options.pre_run = 10;
      spec.adaptive = options;
      ValidateExperiment(experiment);
      const ExperimentModel model(experiment);
      const auto runner = MakeRunner(model);
      RunAll(*runner);
      QCOMPARE(runner->value_columns().back(), std::string("scale"));
      const AdaptationSnapshot snapshot = *runner->adaptation();
      QVERIFY2(!snapshot.in_pre_run, preset.name.c_str());
      QCOMPARE(snapshot.decided_pre_run, 10);
      QCOMPARE(snapshot.decided_after_pre_run, 20);
      // 20 Robbins-Monro steps moved the scale off its start (a rate exactly at the target
      // for 20 steps would leave it, and does not happen with 20 accept/reject ratios).
      QVERIFY2(snapshot.scale != options.initial_scale, preset.name.c_str());
      QVERIFY(snapshot.proposal_covariance.allFinite());
      ++runs;
    }
    QVERIFY(runs >= 10);
  }

  void RecordsCarryTheScaleOfTheirProposal() {
    const Experiment experiment =
        ParseExperiment(ShortDocument(R"("adaptive": true, "pre_run": 20)"));
    const ExperimentModel model(experiment);
    const auto runner = MakeRunner(model);
    const std::vector<std::string> columns = {"log_J_hat", "log_prior", "accepted", "scale"};
    QVERIFY(runner->value_columns() == columns);
    runner->Initialize();
    const double start = 2.38 * 2.38 / 2;
    QCOMPARE(runner->records().front().values.back(), start);
    while (!runner->done()) {
      const double before = runner->adaptation()->scale;  // what the next proposal uses
      const IterationRecord& record = runner->Step();
      QCOMPARE(record.values.size(), columns.size());
      QCOMPARE(record.values.back(), before);
      // The pre-run's rows keep the starting value; the adaptation starts after row 20.
      if (record.iteration <= 21) QCOMPARE(record.values.back(), start);
    }
    QVERIFY(runner->records().back().values.back() != start);

    // A plain run: the columns and the summary are as they were.
    const Experiment plain = ParseExperiment(ShortDocument(""));
    const ExperimentModel plain_model(plain);
    const auto plain_runner = MakeRunner(plain_model);
    QVERIFY(!plain_runner->adaptation().has_value());
    const std::vector<std::string> plain_columns = {"log_J_hat", "log_prior", "accepted"};
    QVERIFY(plain_runner->value_columns() == plain_columns);
    RunAll(*plain_runner);
    QCOMPARE(plain_runner->records().back().values.size(), std::size_t{3});
    QVERIFY(!nlohmann::json::parse(plain_runner->SummaryFields(0.0)).contains("adaptation"));
    QVERIFY(plain_runner->Report(0.0).find("adaptive") == std::string::npos);
  }

  void SummaryAndReportShowTheAdaptation() {
    const Experiment experiment = ParseExperiment(ShortDocument(
        R"("adaptive": true, "pre_run": 20, "target_acceptance": 0.3, "freeze_after": 50)"));
    const ExperimentModel model(experiment);
    const auto runner = MakeRunner(model);
    RunAll(*runner);
    const AdaptationSnapshot snapshot = *runner->adaptation();
    const nlohmann::json summary = nlohmann::json::parse(runner->SummaryFields(1.0));
    QVERIFY(summary.contains("adaptation"));
    const nlohmann::json& a = summary["adaptation"];
    QCOMPARE(a["pre_run"].get<int>(), 20);
    QCOMPARE(a["target_acceptance"].get<double>(), 0.3);
    QCOMPARE(a["step_exponent"].get<double>(), 0.6);
    QCOMPARE(a["jitter"].get<double>(), 1e-9);
    QCOMPARE(a["freeze_after"].get<int>(), 50);
    QCOMPARE(a["initial_scale"].get<double>(), 2.38 * 2.38 / 2);
    QCOMPARE(a["final_scale"].get<double>(), snapshot.scale);
    QCOMPARE(a["final_mean"].size(), std::size_t{2});
    QCOMPARE(a["final_covariance"].size(), std::size_t{2});
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(a["final_mean"][i].get<double>(), snapshot.mean[i]);
      for (int j = 0; j < 2; ++j) {
        QCOMPARE(a["final_covariance"][i][j].get<double>(), snapshot.proposal_covariance(i, j));
      }
    }
    // final_covariance is s Sigma, what the proposals are drawn with after the pre-run.
    QVERIFY(snapshot.proposal_covariance != PmmhOf(experiment).mh.proposal_cov);
    // The acceptance of each phase, counted from the chain itself.
    int pre = 0, after = 0;
    for (int i = 1; i <= 60; ++i) (i <= 20 ? pre : after) += runner->records()[i].accepted;
    QCOMPARE(a["acceptance_pre_run"].get<double>(), pre / 20.0);
    QCOMPARE(a["acceptance_after_pre_run"].get<double>(), after / 40.0);
    // Frozen after iteration 50: not adapting, and the last ten rows share one scale.
    QVERIFY(!snapshot.adapting);
    for (int i = 52; i <= 60; ++i) {
      QCOMPARE(runner->records()[i].values.back(), runner->records()[51].values.back());
    }
    const std::string report = runner->Report(1.0);
    QVERIFY2(report.find("adaptive MCMC: final scale") != std::string::npos, report.c_str());
    QVERIFY2(report.find("20-iteration pre-run") != std::string::npos, report.c_str());
    QVERIFY2(report.find("target 30.0%") != std::string::npos, report.c_str());

    // Ended inside the pre-run: the after-phase acceptance is null, the report says so.
    const Experiment early = ParseExperiment(ShortDocument(R"("adaptive": true, "pre_run": 100)"));
    const ExperimentModel early_model(early);
    const auto early_runner = MakeRunner(early_model);
    RunAll(*early_runner);
    const nlohmann::json early_summary = nlohmann::json::parse(early_runner->SummaryFields(1.0));
    QVERIFY(early_summary["adaptation"]["acceptance_after_pre_run"].is_null());
    QVERIFY(early_runner->Report(1.0).find("ended in the pre-run") != std::string::npos);
  }

  void AbortedIterationsAreNotPartOfThePreRun() {
    // A device-like source (N = 1) aborts calls 3 and 5, i.e. iterations 3 and 5 (call 0 is the
    // initial state): they teach the proposal nothing, so the 5-iteration pre-run is made of
    // the decided iterations 1, 2, 4, 6, 7; iteration 8 is the first drawn from s Sigma.
    const Experiment experiment =
        ParseExperiment(ShortDocument(R"("adaptive": true, "pre_run": 5)", 30, 1));
    const ExperimentModel simulated(experiment);
    const ExperimentModel model(experiment, std::make_unique<ScriptedDeviceSource>(
                                                simulated.episode(), std::set<int>{3, 5}));
    const auto runner = MakeRunner(model);
    RunAll(*runner);
    const AdaptationSnapshot snapshot = *runner->adaptation();
    QCOMPARE(snapshot.decided_pre_run, 5);
    QCOMPARE(snapshot.decided_after_pre_run, 30 - 2 - 5);
    const std::vector<IterationRecord>& records = runner->records();
    const double start = records.front().values.back();
    // Rows 1..8 were drawn before any Robbins-Monro step; the first one, after iteration 8,
    // changes the scale of row 9's proposal.
    for (int i = 1; i <= 8; ++i) QCOMPARE(records[i].values.back(), start);
    QVERIFY(records[9].values.back() != start);
    int accepted_pre = 0;
    for (const int i : {1, 2, 4, 6, 7}) accepted_pre += records[i].accepted;
    QCOMPARE(snapshot.acceptance_pre_run, accepted_pre / 5.0);
  }

  void CheckpointsContinueBitForBit() {
    // Particles (N = 5) and the adaptation both draw from the chain's generator; cut in the
    // pre-run, at its last iteration, just after it and well into the adaptation.
    const std::string text = ShortDocument(R"("adaptive": true, "pre_run": 30)", 90, 5);
    const Experiment experiment = ParseExperiment(text);
    const ExperimentModel whole_model(experiment);
    const auto whole = MakeRunner(whole_model);
    RunAll(*whole);
    for (const int cut : {10, 30, 31, 70}) {
      const ExperimentModel first_model(experiment);
      const auto first = MakeRunner(first_model);
      first->Initialize();
      while (first->iterations_done() < cut) first->Step();
      const std::string checkpoint = first->SaveCheckpoint();
      // A fresh model and runner, as a resumed session has.
      const ExperimentModel second_model(ParseExperiment(text));
      const auto second = MakeRunner(second_model);
      second->RestoreCheckpoint(checkpoint);
      QCOMPARE(second->iterations_done(), cut);
      QVERIFY(second->records().size() == static_cast<std::size_t>(cut) + 1);
      while (!second->done()) second->Step();
      CompareRecords(second->records(), whole->records());
      QCOMPARE(second->SaveCheckpoint(), whole->SaveCheckpoint());
      QCOMPARE(second->SummaryFields(0.0), whole->SummaryFields(0.0));
    }
  }

  void CheckpointsOfTheOtherKindAreRefused() {
    const Experiment adaptive = ParseExperiment(ShortDocument(R"("adaptive": true, "pre_run": 5)"));
    const Experiment plain = ParseExperiment(ShortDocument(""));
    const ExperimentModel adaptive_model(adaptive);
    const ExperimentModel plain_model(plain);
    const auto a = MakeRunner(adaptive_model);
    const auto p = MakeRunner(plain_model);
    a->Initialize();
    p->Initialize();
    for (int i = 0; i < 10; ++i) {
      a->Step();
      p->Step();
    }
    // A plain checkpoint has no scales (and its proposal state is not the adaptive one's).
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MakeRunner(adaptive_model)->RestoreCheckpoint(
                                                        p->SaveCheckpoint()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MakeRunner(plain_model)->RestoreCheckpoint(a->SaveCheckpoint()));
    // Scales cut short.
    nlohmann::json cut = nlohmann::json::parse(a->SaveCheckpoint());
    cut["scales"].erase(cut["scales"].size() - 1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MakeRunner(adaptive_model)->RestoreCheckpoint(cut.dump()));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::PmmhAdaptiveTest)
#include "pmmh_adaptive_test.moc"
