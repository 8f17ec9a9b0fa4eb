// The steppable comparison (core/compare/comparison.h): it runs every run of the plan through
// ExperimentRunner exactly as a hand-driven runner with the run's seed does, scores it by the
// test run from the shared initial state, counts progress, and its table rows summarise it.
#include <cmath>
#include <memory>
#include <vector>

#include <QtTest>

#include "compare/compare_plan.h"
#include "compare/compare_table.h"
#include "compare/comparison.h"
#include "experiment/run/experiment_runner.h"
#include "metrics/balance_rate.h"
#include "metrics/test_run.h"
#include "support/experiment_access.h"

// The typed-section accessors (PmmhOf, CartPoleOf, ...).
using namespace bps::testing;

namespace bps {

namespace {

ComparePlan SmallPlan(const std::string& group, int runs, int iterations) {
  CompareOptions options;
  options.runs = runs;
  options.iterations = iterations;
  return PlanGroup(group, options);
}

// Steps until done, checking the progress counters on the way.
void RunToTheEnd(Comparison& comparison) {
  long long last = -1;
  while (!comparison.done()) {
    comparison.Step();
    // >=: a tempered SMC stage is M steps (one record each), so not every step ends one.
    QVERIFY(comparison.iterations_done() >= last);
    QVERIFY(comparison.iterations_done() <= comparison.iterations_planned());
    last = comparison.iterations_done();
  }
}

}  // namespace

class ComparisonTest : public QObject {
  Q_OBJECT

 private slots:
  void RunsAreThoseOfAHandDrivenRunner() {
    Comparison comparison(SmallPlan("thesis-5.2-interval", 2, 3));
    QVERIFY(comparison.between_runs());
    QVERIFY(comparison.runner() == nullptr);
    RunToTheEnd(comparison);
    const std::vector<CompareRun>& runs = comparison.finished_runs();
    // The thesis' four methods and the tempered SMC sampler (issue 13), 2 runs each.
    QCOMPARE(runs.size(), std::size_t{5 * 2});
    QCOMPARE(comparison.iterations_done(), comparison.iterations_planned());
    QCOMPARE(comparison.rollouts_done(), comparison.rollouts_planned());
    for (const CompareRun& run : runs) {
      const CompareEntry& entry = comparison.plan().entries[run.entry];
      const Experiment experiment = RunExperimentOf(entry, run.run);
      QCOMPARE(run.seed, experiment.seed);
      // The same run by hand: the same curve and point estimate, bit for bit.
      const ExperimentModel model(experiment);
      std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
      runner->Initialize();
      while (!runner->done()) runner->Step();
      QVERIFY(run.curve == runner->LearningCurve());
      if (experiment.algorithm.type() != "smc_tempered") {
        // One value per record: PMMH from its initial state, the gradient methods from 1.
        QCOMPARE(run.curve.size(), runner->records().size());
        for (std::size_t i = 0; i < run.curve.size(); ++i) {
          QCOMPARE(run.curve[i], runner->records()[i].objective);
        }
      }
      QCOMPARE(run.curve_first_iteration, experiment.algorithm.Holds<PmmhSpec>() ||
                                                  experiment.algorithm.type() == "smc_tempered"
                                              ? 0
                                              : 1);
      QVERIFY(run.point_estimate == runner->PointEstimate());
      // Scored from the first entry's test-run state, which is the cart-pole's phi = 10 deg.
      const TestRunScore score =
          ScoreTestRun(model, run.point_estimate, comparison.test_initial_state());
      QCOMPARE(run.score.figures.back().step_sum, score.figures.back().step_sum);
      QCOMPARE(run.score.balanced, score.balanced);
      // And from the 100 random starts, as MeasureBalanceRate counts them itself.
      QCOMPARE(run.balance.starts, kBalanceStarts);
      QCOMPARE(run.balance.balanced, MeasureBalanceRate(model, run.point_estimate).balanced);
    }
    QVERIFY(comparison.test_initial_state() ==
            TestRunInitialState(ExperimentModel(comparison.plan().entries.front().experiment)));
  }

  void StepReportsTheRunItFinished() {
    Comparison comparison(SmallPlan("thesis-5.3", 1, 2));
    int finished = 0;
    while (!comparison.done()) {
      const int entry = comparison.between_runs() ? comparison.next_entry()
                                                  : comparison.current_entry();
      if (comparison.Step()) {
        ++finished;
        QCOMPARE(comparison.finished_runs().back().entry, entry);
        QVERIFY(comparison.runner()->done());  // still there until the next Step()
        QCOMPARE(comparison.between_runs(), true);
      }
    }
    QCOMPARE(finished, 3);
    // The pantograph tracks a path; it has no success bounds, so no balance rate.
    for (const CompareRun& run : comparison.finished_runs()) QCOMPARE(run.balance.starts, 0);
    QVERIFY(std::isnan(CompareTable(comparison).front().mean_balance_rate));
    QVERIFY_THROWS_EXCEPTION(std::logic_error, comparison.Step());
  }

  void ReturnCurvesOverlay() {
    CompareRun pmmh;
    pmmh.curve_quantity = "log_J_hat";
    pmmh.curve = {-10.0, -5.0};
    QVERIFY(ReturnCurve(pmmh, 0.5) == std::vector<double>({-20.0, -10.0}));
    CompareRun gradient;
    gradient.curve_quantity = "average_return";
    gradient.curve = {1.0, 2.0};
    QVERIFY(ReturnCurve(gradient, 0.5) == gradient.curve);
    CompareRun adaptive;
    adaptive.curve_quantity = "mean_abs_error_mm";
    adaptive.curve = {0.3};
    QVERIFY(ReturnCurve(adaptive, 1.0).empty());
  }

  void TableRowsSummariseTheRuns() {
    Comparison comparison(SmallPlan("thesis-5.2-quadratic", 2, 2));
    RunToTheEnd(comparison);
    const std::vector<CompareRow> rows = CompareTable(comparison);
    QCOMPARE(rows.size(), std::size_t{5});
    for (std::size_t e = 0; e < rows.size(); ++e) {
      const CompareRow& row = rows[e];
      const std::vector<CompareRun> runs = comparison.RunsOf(static_cast<int>(e));
      QCOMPARE(row.runs, 2);
      QVERIFY(row.figure_names == std::vector<std::string>({"phi", "p", "a", "phi+p+a"}));
      // The total's step sum: FiniteMoments of the two runs' values.
      const MeanSd expected = FiniteMoments(
          {runs[0].score.figures.back().step_sum, runs[1].score.figures.back().step_sum});
      QCOMPARE(row.step_sum.back().mean, expected.mean);
      QCOMPARE(row.step_sum.back().sd, expected.sd);
      QCOMPARE(row.mean_point_estimate, (runs[0].point_estimate + runs[1].point_estimate) / 2.0);
      const double settled = (SettledIteration(runs[0].curve, runs[0].curve_first_iteration) +
                              SettledIteration(runs[1].curve, runs[1].curve_first_iteration)) /
                             2.0;
      QCOMPARE(row.mean_settled_iteration, settled);
      QCOMPARE(row.mean_balance_rate,
               (runs[0].balance.rate() + runs[1].balance.rate()) / 2.0);
    }
    // The references of thesis table 5.3, from the preset files.
    QCOMPARE(rows[0].reference, std::string("378.2"));
    QCOMPARE(rows[1].algorithm, std::string("smc_tempered"));
    QCOMPARE(rows[1].reference, std::string());  // not in the thesis
    QCOMPARE(rows[2].reference, std::string("418.8"));
    QCOMPARE(rows[3].reference, std::string("454.8"));
    QCOMPARE(rows[4].reference, std::string("did not converge"));
    // A row of no runs yet keeps its name and reference.
    const CompareRow empty = SummarizeRuns(comparison.plan().entries[0], {});
    QCOMPARE(empty.runs, 0);
    QVERIFY(empty.iae.empty());
    QCOMPARE(empty.reference, std::string("378.2"));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ComparisonTest)
#include "comparison_test.moc"
