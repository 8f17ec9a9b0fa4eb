// Making a figure (core/figures/figure_run.h): the plan from the spec's presets or group with
// the options applied (runs, seed, iterations scaled by the fraction, an adaptive pre-run with
// them), the refusals naming what is wrong, the records kept of each run, the progress, the
// layout of a figure of several parts and the notes beneath it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <QtTest>

#include "core/figures/figure_test_support.h"
#include "figures/entry_labels.h"
#include "experiment/presets/presets.h"
#include "experiment/types/algorithms/pmmh_type.h"

namespace bps {

namespace {

// The message of the std::invalid_argument that FigureRun(spec, options) throws; "" if none.
std::string Refusal(const FigureSpec& spec, const FigureOptions& options) {
  try {
    FigureRun run(spec, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool HasNote(const FigureData& figure, const std::string& note) {
  return std::find(figure.notes.begin(), figure.notes.end(), note) != figure.notes.end();
}

}  // namespace

class FigureRunTest : public QObject {
  Q_OBJECT

 private slots:
  void PlansTheSpecsPresetsWithTheOptions() {
    const FigureSpec& spec = *FindFigure("5.8");
    const FigureRun plain(spec, FigureOptions{});
    QCOMPARE(plain.plan().runs, 5);
    FigureOptions options;
    options.runs = 2;
    options.iteration_fraction = 0.01;
    options.seed = 77;
    const FigureRun run(spec, options);
    QCOMPARE(run.plan().runs, 2);
    // The group's thesis runs: all its members but this project's tempered SMC (issue 13).
    QCOMPARE(run.plan().entries.size(), PresetsInGroup("thesis-5.2-interval").size() - 1);
    QCOMPARE(run.plan().entries.size(), spec.presets.size());
    for (std::size_t e = 0; e < run.plan().entries.size(); ++e) {
      const CompareEntry& entry = run.plan().entries[e];
      const CompareEntry& full = plain.plan().entries[e];
      QCOMPARE(entry.name, full.name);
      QCOMPARE(entry.experiment.seed, std::uint64_t{77});
      // PMMH 50,000 -> 500, the gradient methods 500 -> 5: the equal load holds.
      QCOMPARE(entry.iterations,
               static_cast<int>(std::max(1L, std::lround(full.iterations * 0.01))));
    }
    QCOMPARE(run.plan().entries[0].iterations, 500);
    QCOMPARE(run.plan().entries[1].iterations, 5);
    QCOMPARE(run.plan().entries[0].rollouts_per_run, run.plan().entries[1].rollouts_per_run + 1);
  }

  void ScalesAnAdaptivePreRun() {
    FigureOptions options;
    options.iteration_fraction = 0.01;
    const FigureRun run(*FindFigure("5.30"), options);
    const PmmhSpec& pmmh = run.plan().entries[0].experiment.algorithm.As<PmmhSpec>();
    QVERIFY(pmmh.adaptive.has_value());
    QCOMPARE(run.plan().entries[0].iterations, 500);  // of 50,000
    QCOMPARE(pmmh.adaptive->pre_run, 50);             // of 5000
  }

  void PresetsRunInThePlansOrder() {
    // Fig. 5.2 lists absolute eNAC, absolute GPOMDP, interval eNAC, interval GPOMDP; the plan
    // keeps table 5.3's algorithm order and, within an algorithm, the spec's.
    const FigureRun run(*FindFigure("5.2"), FigureOptions{});
    std::vector<std::string> names;
    for (const CompareEntry& entry : run.plan().entries) names.push_back(entry.name);
    QVERIFY(names == std::vector<std::string>({"cartpole-fuzzy-absolute-enac",
                                               "cartpole-fuzzy-interval-enac",
                                               "cartpole-fuzzy-absolute-gpomdp",
                                               "cartpole-fuzzy-interval-gpomdp"}));
  }

  void RefusesBadOptions() {
    const FigureSpec& spec = *FindFigure("5.8");
    FigureOptions options;
    options.runs = 0;
    QVERIFY(Contains(Refusal(spec, options), "fig-5.8: runs must be at least 1, got 0"));
    options.runs = -3;
    QVERIFY(Contains(Refusal(spec, options), "got -3"));
    for (double fraction : {0.0, 1.5, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
      FigureOptions scaled;
      scaled.iteration_fraction = fraction;
      QVERIFY2(Contains(Refusal(spec, scaled), "iteration fraction must be in (0, 1]"),
               std::to_string(fraction).c_str());
    }
    FigureSpec unknown = spec;
    unknown.group.clear();
    unknown.presets = {"cartpole-interval-enac", "no-such-preset"};
    QVERIFY(Contains(Refusal(unknown, FigureOptions{}), "unknown preset 'no-such-preset'"));
    unknown.presets.clear();
    unknown.group = "no-such-group";
    QVERIFY(Contains(Refusal(unknown, FigureOptions{}), "unknown comparison group 'no-such-group'"));
    unknown.group.clear();
    QVERIFY(Contains(Refusal(unknown, FigureOptions{}), "names neither presets nor a group"));
    // The edge of the range is allowed.
    FigureOptions whole;
    whole.iteration_fraction = 1.0;
    QCOMPARE(Refusal(spec, whole), std::string());
  }

  void KeepsEveryRunsRecords() {
    const auto run = testing::RunFigure("5.8", 2, 0.001);
    QCOMPARE(run->progress(), 1.0);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, run->Step());
    QCOMPARE(run->records().size(), 2 * run->plan().entries.size());
    for (const FigureRunRecord& record : run->records()) {
      const CompareEntry& entry = run->plan().entries[record.run.entry];
      QCOMPARE(record.run.seed, RunSeed(entry.experiment.seed, record.run.run));
      const int rows = entry.iterations + (record.run.algorithm == "pmmh" ? 1 : 0);
      QCOMPARE(static_cast<int>(record.iterations.size()), rows);
      QCOMPARE(record.iterations.front(), record.run.curve_first_iteration);
      QCOMPARE(static_cast<int>(record.theta.size()), ParameterDim(entry.experiment));
      for (const std::vector<double>& values : record.theta) {
        QCOMPARE(static_cast<int>(values.size()), rows);
      }
      // PMMH's point estimate is the mean of its last-quarter samples (one chain), summed in
      // the same order: the records are the chain's samples.
      if (record.run.algorithm == "pmmh") {
        const int first = rows - std::max(1, (rows - 1) / 4);
        for (int k = 0; k < static_cast<int>(record.theta.size()); ++k) {
          double sum = 0.0;
          for (int i = first; i < rows; ++i) sum += record.theta[k][i];
          QCOMPARE(sum / (rows - first), record.run.point_estimate[k]);
        }
      }
    }
  }

  void ProgressRisesToOne() {
    FigureOptions options;
    options.runs = 1;
    options.iteration_fraction = 0.001;
    FigureRun run(*FindFigure("5.9"), options);
    QCOMPARE(run.progress(), 0.0);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, run.Build());
    double last = 0.0;
    int finished = 0;
    while (!run.done()) {
      finished += run.Step() ? 1 : 0;
      QVERIFY(run.progress() >= last);
      QVERIFY(run.progress() <= 1.0);
      last = run.progress();
      QCOMPARE(run.records().size(), std::size_t(finished));
    }
    QCOMPARE(finished, 4);
    QCOMPARE(run.progress(), 1.0);
  }

  void SeveralPartsFollowOneAnother() {
    // Fig. 5.17: the small and the large Sigma_q, traces (4 rows x 2 columns), convergence,
    // then one histogram per gain.
    const auto run = testing::RunFigure("5.17", 1, 0.002);
    const FigureData figure = run->Build();
    QCOMPARE(figure.columns, 2);
    QCOMPARE(figure.panels.size(), std::size_t{4 * 2 + 1 + 4});
    for (int p = 0; p < 8; ++p) QCOMPARE(figure.panels[p].x.quantity, std::string("iteration"));
    QCOMPARE(figure.panels[8].x.quantity, std::string("rollouts"));
    for (int p = 9; p < 13; ++p) {
      QCOMPARE(figure.panels[p].y.quantity, std::string("count"));
      QCOMPARE(figure.panels[p].series.size(), std::size_t{2});  // small and large overlaid
    }
    QCOMPARE(figure.panels[0].title, EntryLabels(run->plan())[0]);
    QCOMPARE(figure.panels[1].title, EntryLabels(run->plan())[1]);
    QCOMPARE(figure.panels[2].title, std::string());
  }

  void NotesSayWhereTheFigureDiffers() {
    FigureOptions options;
    options.runs = 2;
    options.iteration_fraction = 0.001;
    options.seed = 5;
    FigureRun run(*FindFigure("6.6"), options);
    while (!run.done()) run.Step();
    const FigureData figure = run.Build();
    QCOMPARE(figure.id, std::string("fig-6.6"));
    QCOMPARE(figure.numbers, std::string("6.6"));
    QCOMPARE(figure.title, FindFigure("6.6")->title);
    QCOMPARE(figure.notes.front(), FindFigure("6.6")->note);
    QVERIFY(HasNote(figure, "2 runs, not 1"));
    QVERIFY(HasNote(figure, "iterations scaled by 0.001"));
    QVERIFY(HasNote(figure, "first seed 5"));
    // The spec's own figure says nothing beyond its note.
    const FigureData plain = BuildFigure(run.spec(), run.plan(), run.records(), FigureOptions{});
    QVERIFY(!HasNote(plain, "iterations scaled by 0.001"));
  }

  void BuildRefusesARunOfNoEntry() {
    const FigureRun planned(*FindFigure("5.25"), FigureOptions{});
    FigureRunRecord stray;
    stray.run.entry = 3;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             BuildFigure(planned.spec(), planned.plan(), {stray}, {}));
    // No runs at all: every part says so instead of drawing.
    const FigureData empty = BuildFigure(planned.spec(), planned.plan(), {}, {});
    QVERIFY(empty.panels.empty());
    QVERIFY(HasNote(empty, "no run of pantograph-5p3-pmmh"));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureRunTest)
#include "figure_run_test.moc"
